#pragma once
// The coupled CFD–DEM driver: one fluid step, then N DEM steps with the exchanged forces.
// Glues uwb::dem::System, uwb::fluid::Solver and uwb::coupling::Coupler; owns none of them.
//
//   CoupledDriver drv(dem, fluid, opt);
//   drv.advance_to(t_end, &progress);   // or drv.step() per coupling interval
//   drv.totals();                        // momentum balance of the latest exchange
//
// Per interval: (1) eps and d eps/dt from the block positions into the fluid, (2) forces on the
// blocks from the current flow, reactions (S, K) into the fluid, (3) one fluid step of at most
// N dt_dem, (4) drag re-evaluated with the new fluid velocity (exact momentum balance), (5) the
// DEM catches up with the fluid time holding (or ramping) those forces.
#include <functional>
#include <string>
#include <vector>

#include "uwblast/cfddem/views.hpp"
#include "uwblast/core/progress.hpp"
#include "uwblast/core/vtk.hpp"
#include "uwblast/coupling/coupler.hpp"
#include "uwblast/coupling/output.hpp"
#include "uwblast/coupling/subcycle.hpp"
#include "uwblast/dem/system.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::cfddem {

struct CoupledOptions {
  coupling::CouplingOptions coupling;
  int dem_steps_per_fluid_step = 50;  // N (the study: 50)
  coupling::HoldMode hold = coupling::HoldMode::hold;
  double max_interval_ratio = 0.5;  // warn when N dt_dem > this x the block response time
  bool volume_averaged = true;      // false: eps = 1 in the fluid (blocks do not displace it)
  // Over ranks (a split DEM), every `rebalance_interval` fluid steps: the DEM's regions cut again
  // when the busiest rank has more than `dem_rebalance_above` x the mean block work, the
  // fluid's boxes when one holds more than `rebalance_above` x the mean of the blocks' centres
  // (its coupling work). 0: never.
  double rebalance_above = 1.15;
  double dem_rebalance_above = 1.05;
  int rebalance_interval = 20;
};

/// Wall time spent per part, s (the cost of the coupling per fluid step is coupling_s / steps).
struct CoupledTimings {
  double coupling_s = 0, fluid_s = 0, dem_s = 0;
};

/// The ghost layers a distributed fluid needs for the coupling (at least the fluid's own): a
/// block that reaches an owned cell brings its whole kernel stencil (half-width h for the largest
/// force diameter, on the finest cells `cell`) and its flow sample (two cells more).
int coupling_ghost_layers(const CoupledOptions& o, const std::vector<double>& diameters,
                          double cell);

class CoupledDriver {
 public:
  CoupledDriver(dem::System& dem, fluid::Solver& fluid, CoupledOptions opt);
  /// Logs the wall time per fluid step of the coupling, the fluid and the DEM (any caller's
  /// run then reports the coupling's cost).
  ~CoupledDriver();
  CoupledDriver(const CoupledDriver&) = delete;
  CoupledDriver& operator=(const CoupledDriver&) = delete;

  /// One coupling interval of at most min(N dt_dem, dt_cap); returns the fluid step taken.
  double step(double dt_cap = 1e300);
  /// Coupling intervals until the fluid time is within half a DEM step of t (the last one is
  /// shortened to land on t).
  void advance_to(double t, Progress* progress = nullptr);

  /// Puts the blocks' fluid fraction into the fluid now (step() does it every interval), so
  /// that output at t = 0 sees the volume the blocks displace.
  void prime_fraction();
  /// Change N from the next interval on (e.g. longer intervals once the flow has calmed down).
  void set_dem_steps_per_fluid_step(int n);

  double time() const { return fluid_->time(); }
  long long fluid_steps() const { return fluid_steps_; }
  long long dem_steps() const { return dem_->steps(); }
  const coupling::Coupler& coupler() const { return coupler_; }
  /// The latest exchange's forces on every block and its momentum balance. On several ranks (a
  /// distributed fluid; the DEM split with it, its blocks' states on every rank after each
  /// interval) the coupler works on the rank's part of the grid, and these are gathered from
  /// each block's and cell's owner: the same on every rank.
  const coupling::BlockForces& forces() const { return ranks_ > 1 ? forces_ : coupler_.forces(); }
  const coupling::ExchangeTotals& totals() const {
    return ranks_ > 1 ? totals_ : coupler_.totals();
  }
  const CoupledTimings& timings() const { return timings_; }
  /// Over ranks: the fluid's boxes cut again for where the blocks are now, the coupler's part
  /// moved, and the DEM's regions cut again by its blocks' work (driver_ranks.cpp). Returns
  /// whether the fluid's boxes changed. step() calls it by CoupledOptions::rebalance_*; a caller
  /// may too, between intervals.
  bool rebalance();
  /// The same onto given boxes (a test's).
  void repartition(par::Decomposition next);
  /// Re-partitions of the fluid's boxes, and of the DEM's regions alone, so far.
  long long rebalances() const { return rebalances_; }
  long long dem_rebalances() const { return dem_rebalances_; }
  const CoupledOptions& options() const { return opt_; }
  /// Largest ratio of the coupling interval to the block response time seen so far.
  double max_interval_ratio() const { return max_ratio_; }
  /// Per-block coupling forces for the particle VTK (see coupling::block_fields).
  std::vector<vtk::Field> block_fields() const { return coupling::block_fields(forces()); }
  /// Called after every interval (e.g. to add a row to a TotalsSeries or write output).
  void on_step(std::function<void(const CoupledDriver&)> f) { callback_ = std::move(f); }

  /// The driver's state under `prefix`/ with the coupler's and the held forces' (the fluid and
  /// the DEM, which the driver does not own, save their own). load() into a driver built the
  /// same way, after the fluid and the DEM are loaded, continues bit for bit. Timings restart.
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);

 private:
  double fraction_into_fluid(const coupling::ParticleView& p);  // returns the interval it used
  /// (1), (2): eps into the fluid, the forces on the blocks, S and K into the fluid.
  void exchange();
  /// (4): the drag with the fluid step `dt` taken; the forces held for the DEM.
  void hold_forces(double dt);
  /// (5): the DEM steps up to the fluid time with the held (or ramped) forces.
  void catch_up_dem();
  /// On several ranks: every block's forces and the totals from their owners (driver_ranks.cpp).
  void gather_forces();
  void set_part();
  coupling::GridPart part() const;
  void maybe_rebalance();                  // by CoupledOptions::rebalance_*, at an interval's start
  void follow_fluid_boxes();               // after the fluid's load: the coupler on its boxes
  std::vector<par::IndexBox> part_boxes_;  // the fluid's boxes the coupler's part is of
  /// A DEM of flat-faced blocks split over the ranks with the fluid's boxes (the coupling's
  /// blocks then stay on their rank's part); others run whole on every rank.
  void split_dem();

  dem::System* dem_;
  fluid::Solver* fluid_;
  CoupledOptions opt_;
  coupling::Coupler coupler_;
  coupling::HeldForces held_;
  BlockView blocks_;
  FlowView flow_;
  std::vector<Vec3> applied_;  // ramp mode: mean force of the last interval per block
  double last_fraction_time_ = 0;
  bool first_ = true, warned_ = false;
  double max_ratio_ = 0;
  long long fluid_steps_ = 0;
  long long steps_timed_ = 0;  // the steps of timings_ (this driver's, not a resumed run's)
  CoupledTimings timings_;
  std::function<void(const CoupledDriver&)> callback_;
  int ranks_ = 1;
  long long rebalances_ = 0, dem_rebalances_ = 0;
  coupling::BlockForces forces_;     // gathered (several ranks)
  coupling::ExchangeTotals totals_;  // summed in rank order (several ranks)
};

}  // namespace uwb::cfddem
