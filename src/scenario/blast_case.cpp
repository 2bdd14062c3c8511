// kind = "blast": the underwater bench blast of the reference study, end to end (SPEC 1-3).
// Settle the stack (plaster on), place the charge gas, run the coupled CFD-DEM until every
// block rests or end_time, then write summary.json, series, VTK, figures and the HTML report.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "uwblast/analysis/pile.hpp"
#include "uwblast/analysis/plot.hpp"
#include "uwblast/analysis/report.hpp"
#include "uwblast/cfddem/case_section.hpp"
#include "uwblast/cfddem/driver.hpp"
#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/progress.hpp"
#include "uwblast/core/run_control.hpp"
#include "uwblast/dem/case_section.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/scenario/blast/output.hpp"
#include "uwblast/scenario/blast/setup.hpp"
#include "uwblast/scenario/kind.hpp"
#include "uwblast/scenario/rank_summary.hpp"
#include "uwblast/scenario/restart.hpp"
#include "uwblast/scenario/sanity.hpp"
#include "uwblast/scenario/still_water.hpp"

namespace uwb::scenario {
namespace {

using namespace blast;
using cfddem::CoupledDriver;
using cfddem::CoupledOptions;

// The shot's DEM system: the walls and blocks of the settled stack, plaster gone (t_off = 0),
// blocks at rest at the settled positions.
std::unique_ptr<dem::System> shot_system(const BlastSetup& b, const dem::Params& par,
                                         const std::vector<Vec3>& x, const std::vector<Quat>& q,
                                         std::vector<PlasterFace>& skin) {
  auto shot = std::make_unique<dem::System>(par);
  build_dem(*shot, b, 0.0);  // plaster released at t = 0
  if (x.size() != shot->num_clumps() || q.size() != x.size())
    throw Error(fmt::format("blast: the settled stack has {} blocks, the case {}", x.size(),
                            shot->num_clumps()));
  for (std::size_t c = 0; c < x.size(); ++c) shot->set_position(int(c), x[c], q[c]);
  // The skin's bonds start unstressed on the settled stack; they damp as the blocks' contacts
  // do (the damping ratio of the restitution coefficient e).
  const double ln_e = std::log(b.block.interaction.restitution);
  const double zeta = -ln_e / std::sqrt(M_PI * M_PI + ln_e * ln_e);
  skin = add_plaster_bonds(*shot, b.geom, b.geom.block_centres(), b.plaster, zeta);
  return shot;
}

// The stack settled under gravity and buoyancy (plaster on): its block positions and
// orientations, or nothing when a stop signal came first (a checkpoint of the settle is written).
// A run resumed in the shot reads them from its checkpoint.
std::optional<std::pair<std::vector<Vec3>, std::vector<Quat>>> settle_stack(const BlastSetup& b,
                                                                            const dem::Params& par,
                                                                            double rho_w,
                                                                            Checkpointer& ckpt,
                                                                            const par::Comm& comm) {
  std::vector<Vec3> x;
  std::vector<Quat> q;
  if (ckpt.resumed_phase() == "shot") {
    ckpt.resume()->get("settled/position", x);
    ckpt.resume()->get("settled/orientation", q);
    return std::make_pair(x, q);
  }
  dem::Params settle_par = par;
  settle_par.sleep_speed = 0;  // the stack settles whole
  dem::System settle(settle_par);
  build_dem(settle, b, 1e300);
  set_still_water_buoyancy(settle, rho_w, par.gravity, b.geom.water_level);
  if (settle.can_distribute()) dem::split_by_blocks(settle, comm);
  if (ckpt.resumed_phase() == "settle") settle.load(*ckpt.resume(), "settle/dem/");
  Progress prog("settle", b.settle_time);
  const long long n = std::llround(b.settle_time / settle.dt());
  while (settle.steps() < n) {
    const bool stop = ckpt.stop_here(settle.time());
    ckpt.at_step_boundary(settle.time(), stop, "settle",
                          [&](checkpoint::Writer& w) { settle.save(w, "settle/dem/"); });
    if (stop) return std::nullopt;
    settle.advance(std::min(n - settle.steps(), 1000LL));
    prog.update(settle.time(), settle.steps());
  }
  settle.synchronize();  // split over the ranks: every block's state on each
  return std::make_pair(settle.position(), settle.orientation());
}

// The late DEM step, if it resolves the fastest impact with 20 steps or more. The impact speed
// is twice the fastest block's surface speed (two blocks meeting head on), and at least 1 m/s
// (about twice a block's settling speed in water: the impacts still to come). Tried at every
// coupling step of the late phase until it is taken (the blocks slow down); `report` logs why
// the step stays (the first try only).
void switch_to_late_step(dem::System& dem, double dt_late, bool report) {
  if (dt_late == dem.dt()) return;
  double v_max = 0;
  for (std::size_t c = 0; c < dem.num_clumps(); ++c) {
    const double rim = dem::bounding_radius(dem.templates()[dem.template_of()[c]]);
    v_max = std::max(v_max, norm(dem.velocity()[c]) + norm(dem.angular_velocity()[c]) * rim);
  }
  const double v_impact = std::max(2 * v_max, 1.0);
  const double steps = dem.contact_time(v_impact) / dt_late;
  if (steps < 20) {
    if (report)
      log::info(
          "blast: DEM step stays {:.3g} s for now: {:.3g} s would resolve an impact at {:.2f} m/s "
          "(the fastest block's surface moves at {:.2f} m/s) with {:.0f} steps only",
          dem.dt(), dt_late, v_impact, v_max, steps);
    return;
  }
  log::info(
      "blast: t = {:.0f} ms, the fastest block's surface moves at {:.2f} m/s: a head-on impact "
      "({:.2f} m/s) takes {:.0f} steps of {:.3g} s",
      1e3 * dem.time(), v_max, v_impact, steps, dt_late);
  dem.set_dt(dt_late);
}

// The shot's parameters, read once from the case: DEM, fluid, coupling, the late phase, the
// rest criterion.
struct ShotPlan {
  dem::Params dem;
  fluid::FluidParams fluid;
  CoupledOptions coupled;
  double dt_early = 0;  // the fluid step cap before late_after (the interval N dt_dem caps it)
  double late_after = 0, dt_late = 0;
  int late_interval = 0;
  double end_time = 0, rest_hold = 0, rest_speed = 0;
};

ShotPlan plan_shot(const config::Table& c, const BlastSetup& b) {
  ShotPlan p;
  p.dem = dem::dem_params(c.sub("dem"));
  dem::Params& par = p.dem;
  par.bounds_lo = {-1e-3, -1e-3, -1e-3};
  par.bounds_hi = b.geom.tank + Vec3{1e-3, 1e-3, 0.5};  // the open top: blocks may fly up
  p.fluid = fluid_params(b);
  p.coupled = cfddem::coupled_options(c.sub("coupling"));
  // The fluid's own cap is the late one; the early phase is capped by the interval N dt_dem.
  p.dt_early = p.fluid.dt_max;
  p.late_after = c.real("coupling.late_after");
  p.late_interval = int(c.integer("coupling.late_dem_steps_per_fluid_step"));
  p.dt_late = c.real("dem.dt_late") > 0 ? c.real("dem.dt_late") : par.dt;
  p.fluid.dt_max = std::max(p.dt_early, p.late_interval * std::max(par.dt, p.dt_late));
  // Over MPI ranks the fluid's boxes carry the DEM (co-located): a cell of the stack weighs its
  // blocks' DEM steps of the early shot, a block-step costing about 3.2 cell-steps (1.35 us and
  // 0.42 us, docs/performance.md).
  const double steps =
      par.dt > 0 ? std::min(double(p.coupled.dem_steps_per_fluid_step), p.dt_early / par.dt)
                 : double(p.coupled.dem_steps_per_fluid_step);
  const double blocks_per_cell = std::pow(b.grid.fine_cell / b.geom.block_size, 3);
  p.fluid.partition_work.push_back({b.geom.cavity_box(), 3.2 * steps * blocks_per_cell});
  const auto& run = c.sub("run");
  p.end_time = run.real("end_time");
  p.rest_hold = run.real("rest_hold");
  p.rest_speed = run.real("rest_speed");
  return p;
}

int moving_blocks(const dem::System& dem, double v_rest) {
  int moving = 0;
  for (auto& v : dem.velocity()) moving += norm(v) > v_rest;
  return moving;
}

// The shot's loop state besides the objects' own: the late phase, when the blocks came to rest.
struct ShotLoop {
  bool late = false;
  double rest_since = -1;
  void save(checkpoint::Writer& w) const {
    checkpoint::put_member(w, "shot/late", late);
    checkpoint::put_member(w, "shot/rest_since", rest_since);
  }
  void load(const checkpoint::Reader& r) {
    checkpoint::get_member(r, "shot/late", late);
    checkpoint::get_member(r, "shot/rest_since", rest_since);
  }
};

// Everything a shot checkpoint holds: the settled stack (the shot's set-up is rebuilt from it),
// the solvers, the driver, the recorder, the loop.
struct ShotState {
  const std::vector<Vec3>& settled_x;
  const std::vector<Quat>& settled_q;
  dem::System& dem;
  fluid::Solver& fluid;
  CoupledDriver& drv;
  BlastRecorder& rec;
  PlasterSeal& seal;
  ShotLoop loop;
  void save(checkpoint::Writer& w) const {
    w.put("settled/position", settled_x);
    w.put("settled/orientation", settled_q);
    dem.save(w, "dem/");
    fluid.save(w, "fluid");
    drv.save(w, "coupled");
    rec.save(w, "recorder/");
    seal.save(w);
    loop.save(w);
  }
  void load(const checkpoint::Reader& r) {
    dem.load(r, "dem/");
    seal.load(r);
    seal.apply(dem, fluid);  // the faces closed as they were saved
    fluid.load(r, "fluid");
    drv.load(r, "coupled");
    rec.load(r, "recorder/");
    loop.load(r);
  }
};

// The coupled shot until every block rests for rest_hold (after the first 10 ms), end_time or a
// stop signal; from late_after on, the late DEM step and the longer coupling interval. The DEM's
// energy is checked every 10 fluid steps (a blow-up fails loud).
void shoot_to_rest(ShotState& st, const ShotPlan& p, const DemSanity& sanity, Checkpointer& ckpt) {
  CoupledDriver& drv = st.drv;
  dem::System& dem = st.dem;
  const fluid::Solver& fluid = st.fluid;
  ShotLoop& loop = st.loop;
  Progress prog("blast", p.end_time);
  prog.expect_change_at(p.late_after, "the coupling interval grows then");
  prog.may_end_early("when every block rests");
  while (fluid.time() < p.end_time - 0.5 * dem.dt()) {
    st.seal.apply(dem, st.fluid);  // before a checkpoint: it saves the faces as used
    const bool stop = ckpt.stop_here(fluid.time());
    ckpt.at_step_boundary(fluid.time(), stop, "shot", [&](checkpoint::Writer& w) { st.save(w); });
    if (stop) break;
    if (!loop.late && fluid.time() >= p.late_after) {
      loop.late = true;
      switch_to_late_step(dem, p.dt_late, true);
      drv.set_dem_steps_per_fluid_step(p.late_interval);
      log::info("blast: t = {:.0f} ms, coupling interval now up to {} DEM steps",
                1e3 * fluid.time(), p.late_interval);
    } else if (loop.late) {
      switch_to_late_step(dem, p.dt_late, false);
    }
    drv.step(loop.late ? 1e300 : p.dt_early);
    st.rec.sample(drv, dem, fluid, false);
    if (drv.fluid_steps() % 10 == 0) sanity.check(dem);
    const int moving = moving_blocks(dem, p.rest_speed);
    prog.set_note(fmt::format("{} blocks moving, {} asleep", moving, dem.num_asleep()));
    prog.update(fluid.time(), drv.fluid_steps());
    if (moving == 0 && fluid.time() > 0.01) {
      if (loop.rest_since < 0) loop.rest_since = fluid.time();
      if (fluid.time() - loop.rest_since >= p.rest_hold) break;
    } else {
      loop.rest_since = -1;
    }
  }
  sanity.check(dem);
  prog.finish(fluid.time(), drv.fluid_steps());
}

// The skin: its bonds per face, the share broken and when the first broke (0 without a skin:
// released at detonation; null while none broke).
void add_plaster_summary(nlohmann::json& s, const dem::BondSet& bonds,
                         const std::vector<PlasterFace>& faces) {
  for (const auto& [face, name] :
       {std::pair{PlasterFace::front, "front"}, std::pair{PlasterFace::top, "top"}}) {
    std::size_t n = 0, broken = 0;
    double first = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < faces.size(); ++k) {
      if (faces[k] != face) continue;
      ++n;
      if (bonds.broken[k]) ++broken, first = std::min(first, bonds.t_break[k]);
    }
    const std::string key = std::string("plaster_") + name;
    s[key + "_bonds"] = n;
    s[key + "_broken_fraction"] = n > 0 ? double(broken) / n : 1.0;
    s[key + "_break_ms"] = n == 0                 ? nlohmann::json(0.0)
                           : std::isfinite(first) ? nlohmann::json(first * 1e3)
                                                  : nlohmann::json(nullptr);
  }
}

// The run's cost and DEM statistics for summary.json.
void add_cost(nlohmann::json& s, const CoupledDriver& drv, const dem::System& dem) {
  const double n = double(std::max(1LL, drv.fluid_steps()));
  s["coupling_s_per_fluid_step"] = drv.timings().coupling_s / n;
  s["fluid_s_per_step"] = drv.timings().fluid_s / n;
  s["dem_s_per_fluid_step"] = drv.timings().dem_s / n;
  const auto& sleep = dem.sleep_stats();
  s["dem_sleeps"] = sleep.sleeps;  // how often a block fell asleep, and why blocks woke
  s["dem_wakes_by_contact"] = sleep.wakes_by_contact;
  s["dem_wakes_by_load"] = sleep.wakes_by_load;
}

// The measured values named by run.measured (a path relative to the case file), read before
// the run so that a bad file fails at once.
std::vector<analysis::ReportRow> measurements(const config::Table& c, const RunContext& ctx) {
  const std::filesystem::path m = c.str("run.measured");
  if (m.empty()) return {};
  const auto path = m.is_absolute() ? m : std::filesystem::path(ctx.source.path).parent_path() / m;
  if (!std::filesystem::exists(path))
    throw Error(fmt::format("{}: key 'run.measured': file '{}' not found", c.where("run.measured"),
                            path.string()));
  return analysis::load_measurements(path.string());
}

// Settle the stack, place the charge, shoot until the blocks rest, summarise. A resumed run
// rebuilds the shot from the settled stack saved in its checkpoint, then loads the state.
nlohmann::json run(const config::Table& c, const RunContext& ctx) {
  const BlastSetup b = BlastSetup::from(c);
  const auto measured = measurements(c, ctx);
  ShotPlan p = plan_shot(c, b);
  Checkpointer ckpt(c.sub("run"), ctx);
  const auto settled = settle_stack(b, p.dem, p.fluid.rho_water, ckpt, ctx.comm);
  if (!settled) return {{"stopped_in", "settle"}};
  std::vector<PlasterFace> skin;
  auto dem = shot_system(b, p.dem, settled->first, settled->second, skin);
  const std::vector<Vec3> initial = dem->position();
  const uwb::Grid grid = build_grid(b);
  ChargeLoad::add_region(b, p.fluid);
  fluid::Solver fluid(
      grid, p.fluid, ctx.comm,
      cfddem::coupling_ghost_layers(p.coupled, dem->equivalent_diameter(), b.grid.fine_cell));
  CoupledDriver drv(*dem, fluid, p.coupled);
  const ChargeLoad charge = ChargeLoad::place(b, drv, fluid);  // primes the blocks' eps

  const auto& run = c.sub("run");
  BlastRecorder rec(ctx.out_dir, b, initial, dem->tag(), run.real("series_interval"),
                    run.real("vtk_interval"), run.reals("snapshot_times"), ctx.comm.root());
  rec.set_late_vtk_interval(p.late_after, run.real("vtk_interval_late"));
  const DemSanity sanity(*dem, "dem.dt", charge.state.energy);  // from the shot's start
  PlasterSeal seal = b.plaster.seals ? PlasterSeal(b.geom, dem->bonds(), skin, b.fluid.eps_min,
                                                   b.plaster.seal_opens_at_break)
                                     : PlasterSeal();
  ShotState st{settled->first, settled->second, *dem, fluid, drv, rec, seal, {}};
  if (ckpt.resumed_phase() == "shot")
    st.load(*ckpt.resume());  // over the fresh shot's state: the charge placed as at t = 0
  else
    rec.sample(drv, *dem, fluid, true);
  try {
    shoot_to_rest(st, p, sanity, ckpt);
  } catch (const std::exception& e) {
    rec.abort();  // keep the series and snapshots up to the last good step
    throw Error(fmt::format("blast: the run stopped at t = {:.4g} ms after {} fluid steps: {}",
                            fluid.time() * 1e3, drv.fluid_steps(), e.what()));
  }
  nlohmann::json s = rec.finish(drv, *dem, fluid);
  if (!measured.empty()) s["comparison"] = analysis::to_json(measured);
  s.update(charge.summary(b.charge_mass, b.eta, fluid.charge_heat_released(),
                          fluid.charge_mass_added()));
  add_plaster_summary(s, dem->bonds(), skin);
  if (b.plaster.seals) s["plaster_sealed_faces"] = seal.sealed();  // block faces still sealed
  s["cells"] = grid.cells();
  s["end_time_s"] = fluid.time();
  add_cost(s, drv, *dem);
  add_rank_share(s, *dem, drv.rebalances(), drv.dem_rebalances());
  return s;
}

}  // namespace

Kind blast_kind() {
  return {"blast",          "The underwater bench blast of the reference study (coupled CFD-DEM)",
          add_blast_schema, run,
          check_blast_case, true};
}

}  // namespace uwb::scenario
