#include "uwblast/core/output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/error.hpp"

namespace uwb::output {

void atomic_write(const std::filesystem::path& path, const std::string& content) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const auto tmp = path.string() + fmt::format(".tmp{}", ::getpid());
  std::error_code ec;
  const auto fail = [&](const std::string& why) {
    std::filesystem::remove(tmp, ec);  // never leave a half-written temporary behind
    throw Error(why);
  };
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) fail(fmt::format("cannot write '{}'", tmp));
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) {
      f.close();
      fail(fmt::format("write to '{}' failed (disk full?)", tmp));
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(fmt::format("cannot rename '{}' to '{}': {}", tmp, path.string(), ec.message()));
}

int remove_stale_temporaries(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string ext = it->path().extension().string();  // ".tmp12345"
    if (ext.size() > 4 && ext.compare(0, 4, ".tmp") == 0 &&
        ext.find_first_not_of("0123456789", 4) == std::string::npos)
      stale.push_back(it->path());
  }
  int removed = 0;
  for (const auto& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

void prepare_run_folder(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw Error(fmt::format("output folder '{}' is a file; pick another --out", dir.string()));
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    if (!force)
      throw Error(fmt::format(
          "output folder '{}' exists and is not empty; pick another --out, or pass --force to "
          "clear it first",
          dir.string()));
    // --force clears only what a run wrote: a run folder always holds its resolved case.
    if (!fs::exists(dir / kResolvedCaseFile))
      throw Error(
          fmt::format("--force: '{}' is not a uwblast output folder (no {}); not clearing it",
                      dir.string(), kResolvedCaseFile));
    for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  }
  fs::create_directories(dir);
}

CsvSeries::CsvSeries(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {}

void CsvSeries::add(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw Error(fmt::format("internal: CSV row of {} values for {} columns in '{}'", row.size(),
                            columns_.size(), path_.string()));
  rows_.push_back(row);
}

void CsvSeries::flush() const {
  if (path_.empty()) return;
  std::string s;
  for (std::size_t i = 0; i < columns_.size(); ++i) s += (i ? "," : "") + columns_[i];
  s += '\n';
  for (auto& r : rows_) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i) s += ',';
      s += fmt::format("{}", r[i]);  // shortest text that reads back to the same double
    }
    s += '\n';
  }
  atomic_write(path_, s);
}

void CsvSeries::save(checkpoint::Writer& w, const std::string& name) const {
  std::vector<double> flat;
  flat.reserve(rows_.size() * columns_.size());
  for (const auto& r : rows_) flat.insert(flat.end(), r.begin(), r.end());
  w.put(name, flat);
}

void CsvSeries::load(const checkpoint::Reader& r, const std::string& name) {
  std::vector<double> flat;
  r.get(name, flat);
  const std::size_t n = columns_.size();
  if (n == 0 || flat.size() % n != 0)
    throw Error(fmt::format("checkpoint: series '{}' does not hold rows of {} columns", name, n));
  rows_.clear();
  for (std::size_t i = 0; i < flat.size(); i += n)
    rows_.emplace_back(flat.begin() + std::ptrdiff_t(i), flat.begin() + std::ptrdiff_t(i + n));
}

}  // namespace uwb::output
