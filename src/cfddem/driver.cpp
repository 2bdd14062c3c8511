#include "uwblast/cfddem/driver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/run_control.hpp"

namespace uwb::cfddem {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
// The coupling's gravity is the fluid's (the buoyancy of Eq. 4 must match the hydrostatics).
coupling::CouplingOptions with_gravity(coupling::CouplingOptions o, const fluid::Solver& fluid) {
  o.forces.gravity = fluid.gravity();
  return o;
}
}  // namespace

CoupledDriver::CoupledDriver(dem::System& dem, fluid::Solver& fluid, CoupledOptions opt)
    : dem_(&dem),
      fluid_(&fluid),
      opt_(std::move(opt)),
      coupler_(fluid.grid(), fluid.solid(), with_gravity(opt_.coupling, fluid)),
      held_(opt_.hold) {
  opt_.coupling = coupler_.options();
  ranks_ = fluid.comm().size();
  if (ranks_ > 1) set_part(), split_dem();
  if (opt_.dem_steps_per_fluid_step < 1)
    throw Error("coupled: DEM steps per fluid step must be >= 1");
  if (fluid.params().eps_min > opt_.coupling.kernel.eps_min)
    log::warn("coupled: the fluid clips eps at {} above the coupling's eps_min {}",
              fluid.params().eps_min, opt_.coupling.kernel.eps_min);
  if (std::abs(dem.time() - fluid.time()) > 0.5 * dem.dt())
    throw Error(
        fmt::format("coupled: DEM time {} and fluid time {} differ", dem.time(), fluid.time()));
}

CoupledDriver::~CoupledDriver() {
  if (steps_timed_ == 0) return;
  const double per = 1e3 / static_cast<double>(steps_timed_);
  log::info(
      "coupled: {} fluid steps, {} blocks; wall time per fluid step: coupling {:.3g} ms, fluid "
      "{:.3g} ms, DEM {:.3g} ms",
      steps_timed_, dem_->num_clumps(), timings_.coupling_s * per, timings_.fluid_s * per,
      timings_.dem_s * per);
}

void CoupledDriver::set_dem_steps_per_fluid_step(int n) {
  if (n < 1) throw Error("coupled: DEM steps per fluid step must be >= 1");
  opt_.dem_steps_per_fluid_step = n;
}

double CoupledDriver::fraction_into_fluid(const coupling::ParticleView& p) {
  const double interval = first_ ? 0.0 : fluid_->time() - last_fraction_time_;
  coupler_.update_fraction(p, interval);
  last_fraction_time_ = fluid_->time();
  if (opt_.volume_averaged) put_fraction(coupler_, *fluid_);
  return interval;
}

void CoupledDriver::prime_fraction() {
  if (!first_) return;
  fraction_into_fluid(blocks_.view(*dem_));
}

void CoupledDriver::exchange() {
  coupling::ParticleView p = blocks_.view(*dem_);
  // On several ranks the added mass's history is the held force of every block (a block that
  // comes into a rank's part was not its to compute before), as the ramp's always is.
  if ((held_.mode() == coupling::HoldMode::ramp || ranks_ > 1) && held_.size() == p.size()) {
    applied_.resize(p.size());  // the added mass needs the force the DEM was given
    for (std::size_t b = 0; b < p.size(); ++b) applied_[b] = held_.mean_force(b);
    p.applied_force = applied_;
  }
  const double interval = fraction_into_fluid(p);
  coupler_.exchange(p, flow_.view(*fluid_), interval);
  put_sources(coupler_, *fluid_);
}

void CoupledDriver::hold_forces(double dt) {
  coupler_.finish(flow_.view(*fluid_), dt);
  if (ranks_ > 1) gather_forces();
  const auto& F = forces();
  const std::size_t n = F.beta.size();
  std::vector<Vec3> force(n), torque(n);
  for (std::size_t b = 0; b < n; ++b) force[b] = F.total(b), torque[b] = F.torque[b];
  held_.set(force, torque);
  std::vector<double> added;
  if (opt_.coupling.forces.added_mass) {
    added.resize(n);
    for (std::size_t b = 0; b < n; ++b)
      added[b] = opt_.coupling.forces.added_mass_coefficient * fluid_->params().rho_water *
                 blocks_.volume()[b];
  }
  const auto check =
      coupling::check_interval(F.beta, dem_->mass(), added, dt, opt_.max_interval_ratio);
  max_ratio_ = std::max(max_ratio_, check.ratio);
  if (check.too_long && !warned_) log::warn("{}", check.message()), warned_ = true;
}

void CoupledDriver::catch_up_dem() {
  // The DEM catches up with the fluid (the fluid step may be shorter than N dt_dem).
  const long long n = std::llround((fluid_->time() - dem_->time()) / dem_->dt());
  if (held_.mode() == coupling::HoldMode::hold) {
    put_forces(held_, 1.0, *dem_);
    if (n > 0) dem_->advance(n);
    return;
  }
  for (long long s = 0; s < n; ++s) {
    put_forces(held_, (s + 0.5) / n, *dem_);
    dem_->step();
  }
}

double CoupledDriver::step(double dt_cap) {
  auto t0 = Clock::now();
  maybe_rebalance();
  exchange();
  timings_.coupling_s += since(t0);

  t0 = Clock::now();
  const double dt = fluid_->step(std::min(opt_.dem_steps_per_fluid_step * dem_->dt(), dt_cap));
  ++fluid_steps_, ++steps_timed_;
  timings_.fluid_s += since(t0);

  t0 = Clock::now();
  hold_forces(dt);
  timings_.coupling_s += since(t0);

  t0 = Clock::now();
  catch_up_dem();
  dem_->synchronize();  // a split DEM: every block's state on every rank, for the next exchange
  timings_.dem_s += since(t0);
  first_ = false;
  if (callback_) callback_(*this);
  return dt;
}

void CoupledDriver::advance_to(double t, Progress* progress) {
  const double dt_dem = dem_->dt();
  auto stop = [&] {  // every rank stops at the same step (a signal reaches each at its own)
    return fluid_->comm().any(run_control::at_step_boundary(fluid_->time()));
  };
  while (fluid_->time() < t - 0.5 * dt_dem && !stop()) {
    step(t - fluid_->time());
    if (progress) progress->update(fluid_->time(), fluid_steps_);
  }
}

void CoupledDriver::save(checkpoint::Writer& w, const std::string& prefix) const {
  coupler_.save(w, prefix + "/coupler");
  held_.save(w, prefix + "/held");
  w.put(prefix + "/applied_force", applied_);
  w.put(prefix + "/last_fraction_time", last_fraction_time_);
  w.put(prefix + "/max_interval_ratio", max_ratio_);
  w.put(prefix + "/first", static_cast<long long>(first_));
  w.put(prefix + "/warned", static_cast<long long>(warned_));
  w.put(prefix + "/fluid_steps", fluid_steps_);
  w.put(prefix + "/rebalances", rebalances_);
  w.put(prefix + "/dem_steps_per_fluid_step",
        static_cast<long long>(opt_.dem_steps_per_fluid_step));
}

void CoupledDriver::load(const checkpoint::Reader& r, const std::string& prefix) {
  follow_fluid_boxes();
  coupler_.load(r, prefix + "/coupler");
  held_.load(r, prefix + "/held");
  r.get(prefix + "/applied_force", applied_);
  last_fraction_time_ = r.real(prefix + "/last_fraction_time");
  max_ratio_ = r.real(prefix + "/max_interval_ratio");
  first_ = r.integer(prefix + "/first") != 0;
  warned_ = r.integer(prefix + "/warned") != 0;
  fluid_steps_ = r.integer(prefix + "/fluid_steps");
  rebalances_ = r.has(prefix + "/rebalances") ? r.integer(prefix + "/rebalances") : 0;
  set_dem_steps_per_fluid_step(int(r.integer(prefix + "/dem_steps_per_fluid_step")));
}

}  // namespace uwb::cfddem
