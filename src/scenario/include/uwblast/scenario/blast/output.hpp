#pragma once
// What a blasting run writes while it runs and at its end (SPEC 3): series/*.csv, block
// snapshots for the figures, VTK series of blocks and fluid, blocks.csv, figures, summary keys.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "uwblast/analysis/group_events.hpp"
#include "uwblast/analysis/pile.hpp"
#include "uwblast/cfddem/driver.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/vtk.hpp"
#include "uwblast/scenario/blast/setup.hpp"

namespace uwb::scenario::blast {

class BlastRecorder {
 public:
  /// `writes`: this process writes the run's files (rank 0 of a distributed run; every rank
  /// still writes its piece of the fluid frames and keeps the series in memory).
  BlastRecorder(std::filesystem::path dir, const BlastSetup& b, std::vector<Vec3> initial,
                std::vector<int> layer, double series_interval, double vtk_interval,
                std::vector<double> snapshot_times, bool writes = true);
  /// Records what is due at the current time (everything when `force`).
  void sample(const cfddem::CoupledDriver& drv, const dem::System& dem, const fluid::Solver& fluid,
              bool force);
  /// From time `after` on, VTK frames every `interval` instead (the slow settling of the pile).
  void set_late_vtk_interval(double after, double interval) {
    vtk_late_after_ = after, vtk_dt_late_ = interval;
  }
  /// After a failed step: flush what was recorded (series, last snapshot kept as they are).
  void abort() const { flush_series(); }
  /// What was recorded so far and what is due next (a checkpoint), under `prefix` (ending in
  /// '/'); load() into a recorder built the same way.
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);
  /// Final files, figures; returns the summary keys of SPEC 3.
  nlohmann::json finish(const cfddem::CoupledDriver& drv, const dem::System& dem,
                        const fluid::Solver& fluid);

 private:
  void write_snapshot(double t, const std::vector<Vec3>& pos);
  void write_vtk(const cfddem::CoupledDriver& drv, const dem::System& dem,
                 const fluid::Solver& fluid);
  void flush_series() const;
  void add_pile_keys(nlohmann::json& o, const std::vector<Vec3>& pos) const;
  void remove_stale_snapshots() const;
  template <class Self, class F>
  static void visit_state(Self& r, F&& f);

  std::filesystem::path dir_;
  bool writes_ = true;
  const BlastSetup* b_;
  std::vector<Vec3> initial_;
  std::vector<int> layer_;
  double series_dt_, vtk_dt_, vtk_late_after_ = 1e300, vtk_dt_late_ = 0;
  std::vector<double> snapshots_;
  std::size_t next_snapshot_ = 0;
  std::string snapshot_files_;  // the snapshots written so far, one name a line
  double next_series_ = 0, next_vtk_ = 0;
  int vtk_frame_ = 0;
  analysis::MotionTracker tracker_;
  // The front block's 100 mm and the top group's fall: state of the run, its own save/load.
  analysis::GroupEvents events_;
  output::CsvSeries groups_, bubble_, energy_, forces_;
  vtk::PvdSeries blocks_pvd_, cubes_pvd_, fluid_pvd_;
  std::vector<double> bubble_t_, bubble_v_;
};

}  // namespace uwb::scenario::blast
