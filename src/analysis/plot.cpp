#include "uwblast/analysis/plot.hpp"

#include <fmt/format.h>

#include <cstdlib>

#include "uwblast/core/log.hpp"
#include "uwblast/version.hpp"

namespace uwb::analysis {

std::filesystem::path scripts_dir() {
  if (const char* e = std::getenv("UWBLAST_SCRIPTS")) return e;
  return std::filesystem::path(kSourceDir) / "scripts";
}

namespace {
std::string quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}
}  // namespace

bool run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  const auto path = scripts_dir() / "plots" / script;
  // Debian's python3 has python3-matplotlib; a python3 earlier on PATH (pyenv) may not.
  std::string py = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (const char* e = std::getenv("UWBLAST_PYTHON")) py = e;
  std::string cmd = quote(py) + " " + quote(path.string());
  for (auto& a : args) {
    cmd += ' ';
    cmd += quote(a);
  }
  cmd += " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    log::warn("figure script {} failed (exit {}); data files are still written", script, rc);
    return false;
  }
  return true;
}

bool plot_series(const SeriesPlot& p) {
  if (p.png.has_parent_path()) std::filesystem::create_directories(p.png.parent_path());
  std::vector<std::string> a = {"--csv",    p.csv.string(),
                                "--x",      p.x,
                                "--out",    p.png.string(),
                                "--xscale", fmt::format("{:g}", p.x_scale),
                                "--yscale", fmt::format("{:g}", p.y_scale),
                                "--xlabel", p.xlabel,
                                "--ylabel", p.ylabel,
                                "--title",  p.title};
  for (auto& y : p.y) a.insert(a.end(), {"--y", y});
  return run_plot_script("series.py", a);
}

}  // namespace uwb::analysis
