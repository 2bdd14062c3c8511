#pragma once
// Result files. Everything is written atomically (to a temporary file, then renamed), so a
// crash or a kill never leaves a half-written file behind, only the previous good one.
#include <filesystem>
#include <string>
#include <vector>

namespace uwb::checkpoint {
class Writer;
class Reader;
}  // namespace uwb::checkpoint

namespace uwb::output {

/// Write `content` to `path` atomically; creates parent folders.
void atomic_write(const std::filesystem::path& path, const std::string& content);

/// Remove the temporaries atomic_write() leaves when its process is killed mid-write (NAME.tmpPID,
/// anywhere under `dir`): a resumed run's folder then holds what the uninterrupted run's holds.
/// Returns how many were removed. Call it only while no process writes into `dir`.
int remove_stale_temporaries(const std::filesystem::path& dir);

/// Every run writes its resolved case first under this name (how --force knows a run folder).
inline constexpr const char* kResolvedCaseFile = "resolved-case.txt";

/// Make `dir` an empty folder for a new run: create it, or refuse an existing non-empty one
/// unless `force`, which clears it (only if it is a run folder: it holds kResolvedCaseFile).
void prepare_run_folder(const std::filesystem::path& dir, bool force);

/// A time series kept in memory and rewritten atomically on flush() (a CSV file).
class CsvSeries {
 public:
  CsvSeries() = default;
  /// An empty path keeps the rows in memory only (the ranks of a distributed run but the first).
  CsvSeries(std::filesystem::path path, std::vector<std::string> columns);
  void add(const std::vector<double>& row);  // one value per column
  void flush() const;
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& data() const { return rows_; }
  /// The rows so far into a checkpoint under `name`, and back (a resumed run rewrites the file
  /// with every row, as the run that never stopped would have).
  void save(checkpoint::Writer& w, const std::string& name) const;
  void load(const checkpoint::Reader& r, const std::string& name);

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace uwb::output
