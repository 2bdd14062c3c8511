#include "uwblast/scenario/sweep.hpp"

#include <fmt/format.h>

#include <cmath>

#include "uwblast/analysis/plot.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/output.hpp"

namespace uwb::scenario {

std::vector<std::vector<double>> run_sweep(const SweepSpec& s) {
  if (s.values.empty()) throw Error("sweep: no values given");
  // Check every variant before running any (a bad value fails at once, not after hours).
  std::vector<LoadedCase> cases;
  for (auto& v : s.values) {
    auto sets = s.sets;
    sets.push_back(s.key + "=" + v);
    cases.push_back(load_case(s.case_path, sets));
    if (!cases.back().table.is_set(s.key) && !cases.back().table.has(s.key))
      throw Error(fmt::format("sweep: '{}' is not a key of this case", s.key));
  }
  std::vector<std::string> cols = {s.key};
  cols.insert(cols.end(), s.metrics.begin(), s.metrics.end());
  output::CsvSeries table(s.out_dir / "sweep.csv", cols);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    log::info("sweep: {} = {} ({} of {})", s.key, s.values[i], i + 1, cases.size());
    RunContext ctx{s.out_dir / fmt::format("run_{}", i), s.threads, s.case_path};
    const auto sum = run_case(cases[i], ctx);
    std::vector<double> row = {cases[i].table.real(s.key)};
    for (auto& m : s.metrics) {
      if (!sum.contains(m)) throw Error(fmt::format("sweep: summary.json has no '{}'", m));
      row.push_back(sum[m].is_number() ? sum[m].get<double>() : NAN);
    }
    table.add(row);
    table.flush();  // a long sweep keeps what it has measured
    rows.push_back(row);
  }
  for (auto& m : s.metrics)
    analysis::plot_series({s.out_dir / "sweep.csv",
                           s.key,
                           {m},
                           1,
                           1,
                           s.key,
                           m,
                           fmt::format("{} against {}", m, s.key),
                           s.out_dir / "figures" / ("sweep_" + m + ".png")});
  return rows;
}

}  // namespace uwb::scenario
