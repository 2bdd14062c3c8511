#include "uwblast/analysis/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "uwblast/analysis/report_format.hpp"
#include "uwblast/core/config.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/vtk.hpp"

namespace uwb::analysis {

namespace fs = std::filesystem;

std::vector<ReportRow> load_measurements(const std::string& path) {
  config::Section schema;
  auto& row = schema.array("row", "One measured quantity.");
  row.string("label").doc("What was measured.");
  row.string("key").doc("The summary.json key it is compared with.");
  row.string("unit").doc("Unit of both values.");
  row.real("experiment", "").def(NAN).doc("The measured value (NaN: none).");
  row.real("reference_sim", "").def(NAN).doc("The study's own simulation (NaN: none).");
  const config::Table t = config::Document::from_file(path).validate(schema);
  std::vector<ReportRow> rows;
  for (const auto& r : t.array("row"))
    rows.push_back({r.str("label"), r.str("key"), r.str("unit"), r.real("experiment"),
                    r.real("reference_sim")});
  return rows;
}

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
const auto& esc = html_escape;
}  // namespace

nlohmann::json to_json(const std::vector<ReportRow>& rows) {
  nlohmann::json a = nlohmann::json::array();
  for (auto& r : rows)
    a.push_back({{"label", r.label},
                 {"key", r.summary_key},
                 {"unit", r.unit},
                 {"experiment", r.experiment},
                 {"reference_sim", r.reference_sim}});
  return a;
}

namespace {

// The page's head and the run's own keys: case, title, kind, version, threads (and ranks), wall
// time, status.
std::string page_head(const nlohmann::json& s) {
  const std::string name = esc(s.value("case", std::string("?")));
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>uwblast report: " + name +
      "</title>\n<style>"
      "body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
      "table{border-collapse:collapse;margin:4px 0}"
      "td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}"
      "td.value{text-align:right}table.sub td,table.sub th{border-color:#eee}"
      "td.key{color:#777;font-size:80%}.reason{color:#a33;font-size:85%}"
      "figure{display:inline-block;margin:8px}"
      "img{max-width:520px;border:1px solid #ddd}</style></head><body>\n";
  h += fmt::format(
      "<h1>uwblast run: {}</h1>\n<p>{} — kind <code>{}</code>, uwblast {}, {} "
      "thread(s){}, wall {} s</p>\n",
      name, esc(s.value("title", std::string())), esc(s.value("kind", std::string("?"))),
      esc(s.value("uwblast_version", std::string("?"))), s.value("threads", 0),
      s.value("mpi_ranks", 1) > 1 ? fmt::format(" on each of {} MPI ranks", s.value("mpi_ranks", 1))
                                  : std::string(),
      format_number(s.value("wall_s", 0.0)));
  if (s.contains("status"))
    h += fmt::format("<p id=\"status\">Status: <b>{}</b> {} ({} warning(s))</p>\n",
                     esc(s.value("status", std::string())),
                     esc(s.value("status_reason", std::string())), s.value("warnings", 0));
  return h;
}

std::string figures(const char* title, const std::vector<fs::path>& figs) {
  if (figs.empty()) return "";
  std::string h = fmt::format("<h2>{}</h2>\n", title);
  for (auto& f : figs) {
    const std::string data = slurp(f);
    h += fmt::format(
        "<figure><img class=\"fig\" alt=\"{0}\" "
        "src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption></figure>\n",
        esc(f.stem().string()), vtk::base64(data.data(), data.size()));
  }
  return h;
}

double number_or_nan(const nlohmann::json& s, const std::string& key) {
  return s.contains(key) && s[key].is_number() ? s[key].get<double>() : NAN;
}

// The measured values whose keys fall in this group, against the run's.
std::string comparison(const nlohmann::json& s, const std::vector<ReportRow>& rows,
                       const std::string& group) {
  std::string h;
  for (auto& r : rows) {
    if (group_of(r.summary_key) != group) continue;
    const double v = number_or_nan(s, r.summary_key);
    h += fmt::format(
        "<tr><td>{}</td><td class=\"value\">{}</td><td class=\"value\">{}</td>"
        "<td class=\"value\">{}</td><td class=\"value\">{}</td><td>{}</td></tr>\n",
        esc(r.label), format_value(r.experiment), format_value(r.reference_sim), format_value(v),
        format_value(v - r.experiment), esc(r.unit));
  }
  if (h.empty()) return h;
  return "<h3>Measured against simulated</h3>\n<table class=\"comparison\"><tr><th>quantity</th>"
         "<th>experiment</th><th>reference simulation</th><th>uwblast</th><th>uwblast − "
         "experiment</th><th>unit</th></tr>\n" +
         h + "</table>\n";
}

// One group of results: its comparison with the measured values, then its other keys.
std::string group_section(const nlohmann::json& s, const std::vector<ReportRow>& rows,
                          const ResultGroup& g) {
  std::vector<std::string> keys;
  for (auto& [k, v] : s.items()) {
    bool compared = false;
    for (auto& r : rows) compared = compared || r.summary_key == k;
    if (group_of(k) == g.id && !compared) keys.push_back(k);
  }
  std::string t;
  for (const std::string& k : in_report_order(keys)) {
    const nlohmann::json& v = s.at(k);
    std::string val = format_value(v);
    if (v.is_null() && s.contains(k + "_reason") && s[k + "_reason"].is_string())
      val += " <span class=\"reason\">(" + esc(s[k + "_reason"].get<std::string>()) + ")</span>";
    t += fmt::format(
        "<tr><td>{}</td><td class=\"value\">{}</td><td>{}</td><td class=\"key\">{}</td></tr>\n",
        esc(label_of(k)), val, esc(unit_of(k)), esc(k));
  }
  const std::string c = comparison(s, rows, g.id);
  if (t.empty() && c.empty()) return "";
  std::string h =
      fmt::format("<section class=\"group\" id=\"group-{}\">\n<h2>{}</h2>\n{}", g.id, g.title, c);
  if (!t.empty())
    h += "<table class=\"results\"><tr><th>quantity</th><th>value</th><th>unit</th><th>summary "
         "key</th></tr>\n" +
         t + "</table>\n";
  return h + "</section>\n";
}

}  // namespace

fs::path write_report(const fs::path& dir) {
  const fs::path sp = dir / "summary.json";
  if (!fs::exists(sp))
    throw Error(fmt::format("report: '{}' not found (run the case first)", sp.string()));
  nlohmann::json s = nlohmann::json::parse(slurp(sp));
  std::vector<ReportRow> rows;
  if (s.contains("comparison"))
    for (auto& r : s["comparison"])
      rows.push_back({r.value("label", std::string()), r.value("key", std::string()),
                      r.value("unit", std::string()), r.value("experiment", NAN),
                      r.value("reference_sim", NAN)});
  // The pile profile and the velocities first: what an engineer looks at before the numbers.
  std::vector<fs::path> lead, rest;
  if (fs::exists(dir / "figures"))
    for (auto& e : fs::directory_iterator(dir / "figures"))
      if (e.path().extension() == ".png") rest.push_back(e.path());
  std::sort(rest.begin(), rest.end());
  for (const char* name : {"pile_profile.png", "velocities.png"}) {
    auto it = std::find(rest.begin(), rest.end(), dir / "figures" / name);
    if (it != rest.end()) lead.push_back(*it), rest.erase(it);
  }
  std::string h = page_head(s) + figures("The pile and the block velocities", lead);
  for (const ResultGroup& g : result_groups()) h += group_section(s, rows, g);
  h += figures(lead.empty() ? "Figures" : "More figures", rest);
  // A self-check a headless browser can read: every figure decoded, none broken.
  h += fmt::format("<p id=\"figcheck\" data-expected=\"{}\">checking figures…</p>\n",
                   lead.size() + rest.size());
  h += "<script>window.addEventListener('load',function(){var "
       "im=document.querySelectorAll('img.fig');"
       "var bad=0;im.forEach(function(i){if(!i.complete||i.naturalWidth===0)bad++;});"
       "document.getElementById('figcheck').textContent='figures loaded: '+(im.length-bad)+' of "
       "'+im.length+"
       "(bad?' BROKEN: '+bad:'');});</script>\n</body></html>\n";
  const fs::path out = dir / "report.html";
  output::atomic_write(out, h);
  return out;
}

}  // namespace uwb::analysis
