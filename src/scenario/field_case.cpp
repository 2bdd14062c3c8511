// kind = "field": a field-scale underwater channel bench (issue 17). A row of holes fires one
// after the other (delayed gas regions) behind the free face of a rock bench under water; the
// broken row is flat-faced fragments from the design's fragment-size distribution; the water
// domain is sized from each charge's bubble. Settle, shoot until the blocks rest or end_time,
// then summary.json, series, VTK, the pile profile and figures. Runs over MPI ranks.
#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "uwblast/cfddem/case_section.hpp"
#include "uwblast/cfddem/driver.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/core/progress.hpp"
#include "uwblast/dem/case_section.hpp"
#include "uwblast/scenario/blast/charge.hpp"
#include "uwblast/scenario/blast/grain_burn.hpp"
#include "uwblast/scenario/field/bubble_size.hpp"
#include "uwblast/scenario/field/output.hpp"
#include "uwblast/scenario/field/setup.hpp"
#include "uwblast/scenario/kind.hpp"
#include "uwblast/scenario/rank_summary.hpp"
#include "uwblast/scenario/restart.hpp"
#include "uwblast/scenario/sanity.hpp"
#include "uwblast/scenario/still_water.hpp"

namespace uwb::scenario {
namespace {

using namespace field;
using cfddem::CoupledDriver;

struct Settled {
  std::vector<Vec3> x;
  std::vector<Quat> q;
};

// The fragments settled under gravity and buoyancy, or nothing when a stop came first.
std::optional<Settled> settle(const FieldSetup& f, const std::vector<Fragment>& frags,
                              const dem::Params& par, Checkpointer& ckpt, const par::Comm& comm) {
  Settled s;
  if (ckpt.resumed_phase() == "shot") {
    ckpt.resume()->get("settled/position", s.x);
    ckpt.resume()->get("settled/orientation", s.q);
    return s;
  }
  dem::Params sp = par;
  sp.sleep_speed = 0;  // the bench settles whole
  dem::System d(sp);
  build_dem(d, f, frags);
  set_still_water_buoyancy(d, f.fluid.rho_water, par.gravity, f.bench.water_level());
  dem::split_by_blocks(d, comm);
  if (ckpt.resumed_phase() == "settle") d.load(*ckpt.resume(), "settle/dem/");
  Progress prog("settle", f.settle_time);
  const long long n = std::llround(f.settle_time / d.dt());
  while (d.steps() < n) {
    const bool stop = ckpt.stop_here(d.time());
    ckpt.at_step_boundary(d.time(), stop, "settle",
                          [&](checkpoint::Writer& w) { d.save(w, "settle/dem/"); });
    if (stop) return std::nullopt;
    d.advance(std::min(n - d.steps(), 500LL));
    prog.update(d.time(), d.steps());
  }
  d.synchronize();
  return Settled{d.position(), d.orientation()};
}

// A detonating hole's gas from the pores of its region at t = 0 (the first hole sets the charge
// gas's adiabat; the later ones take their pressure on it).
nlohmann::json detonating_hole(const FieldSetup& f, int k, const fluid::ChargeFill& fill,
                               fluid::Solver& fl) {
  const FieldBench& b = f.bench;
  const double share = region_energy_share(f, fill.pore_volume, fill.ambient_pressure);
  const blast::ChargeState st =
      blast::charge_state(b.explosive->products(), b.charge_mass, share, fill.pore_volume);
  if (k == 0)
    fl.start_charge(st.density, st.pressure);
  else
    fl.set_region_pressure(std::size_t(k), st.pressure);
  log::info(
      "field: hole {} at {:.0f} ms: E = {:.3g} MJ ({:.3g} m Q) in {:.3g} m^3 of pores ({:.3g} "
      "m^3 region, {} cells) under {:.3g} kPa of water: p0 = {:.3g} MPa",
      k, 1e3 * k * b.delay, 1e-6 * st.energy, share, fill.pore_volume, fill.region_volume,
      fill.cells, 1e-3 * fill.ambient_pressure, 1e-6 * st.pressure);
  return {{"energy_J", st.energy}, {"energy_share", share}, {"pressure_Pa", st.pressure}};
}

// A black-powder hole: its region starts with products at the water's pressure and the flame
// temperature (they count as the first part burnt); its grains burn from when it fires, at its
// own bubble's pressure (the laboratory's Vieille charge, hole by hole).
nlohmann::json burning_hole(const FieldSetup& f, int k, const fluid::ChargeFill& fill,
                            fluid::Solver& fl, blast::RegionGrainBurns& burns) {
  const FieldBench& b = f.bench;
  const blast::Explosive gas = b.explosive->products();
  const double R = blast::gas_constant(gas), T = f.grains.flame_temperature;
  const double gas_mass = gas.gas_mass_fraction * b.charge_mass;
  const double p0 =
      k == 0 ? fl.start_charge(fill.ambient_pressure / (R * T), 0.0) : fill.ambient_pressure;
  if (k > 0) fl.set_region_pressure(std::size_t(k), p0);
  const double at_start = p0 * fill.pore_volume / (R * T);
  if (!(at_start < gas_mass))
    throw Error(fmt::format(
        "field: hole {}'s {:.3g} kg of black-powder gas do not fill its region's {:.3g} m^3 of "
        "pores at {:.3g} kPa and {:.0f} K; raise holes.charge_mass or make holes.region_radius "
        "smaller",
        k, gas_mass, fill.pore_volume, 1e-3 * p0, T));
  const double heat_per_kg = R / (gas.gamma - 1) * T;
  burns.regions.push_back({gas_mass, at_start, heat_per_kg, 0.5 * f.grains.grain_diameter,
                           f.grains.burn_rate, f.grains.burn_rate_exponent});
  log::info(
      "field: hole {} at {:.0f} ms: {:.3g} kg of gas at {:.0f} K, E = {:.3g} MJ, burning from "
      "{:.3g} mm grains at {:.3g} mm/s (p / 0.1 MPa)^{:.2g}, in {:.3g} m^3 of pores under {:.3g} "
      "kPa of water",
      k, 1e3 * k * b.delay, gas_mass, T, 1e-6 * gas_mass * heat_per_kg,
      1e3 * f.grains.grain_diameter, 1e3 * f.grains.burn_rate, f.grains.burn_rate_exponent,
      fill.pore_volume, 1e-3 * fill.ambient_pressure);
  return {{"energy_J", gas_mass * heat_per_kg},
          {"pressure_Pa", p0},
          {"gas_mass_kg", gas_mass},
          {"gas_at_fill_kg", at_start}};
}

// Each hole's charge from the pores of its region at t = 0.
nlohmann::json place_charges(const FieldSetup& f, CoupledDriver& drv, fluid::Solver& fl) {
  drv.prime_fraction();
  const FieldBench& b = f.bench;
  nlohmann::json holes = nlohmann::json::array();
  blast::RegionGrainBurns burns;
  for (int k = 0; k < b.holes; ++k) {
    fluid::ChargeFill fill = fl.region_fill(std::size_t(k));
    // The first hole's cells hold its placeholder gas: the water column's pressure on them is
    // the solver's, from before the gas was put in.
    if (k == 0) fill.ambient_pressure = fl.charge_fill().ambient_pressure;
    if (fill.cells == 0 || !(fill.pore_volume > 0))
      throw Error(fmt::format(
          "field: hole {}'s gas region reaches no open fluid cell; refine fluid.fine_cell or "
          "enlarge holes.region_radius",
          k));
    nlohmann::json h = b.explosive->detonates ? detonating_hole(f, k, fill, fl)
                                              : burning_hole(f, k, fill, fl, burns);
    h["t_fire_ms"] = 1e3 * k * b.delay;
    h["pore_volume_m3"] = fill.pore_volume, h["region_volume_m3"] = fill.region_volume;
    holes.push_back(h);
  }
  if (!burns.regions.empty()) fl.set_charge_burn({burns, false, true});
  return holes;
}

// A burning hole's share of its gas made so far (the fill's products counted).
nlohmann::json burnt_shares(nlohmann::json holes, const fluid::Solver& fl) {
  for (std::size_t k = 0; k < holes.size(); ++k)
    if (holes[k].contains("gas_mass_kg"))
      holes[k]["burnt_fraction"] =
          (holes[k]["gas_at_fill_kg"].get<double>() + fl.region_mass_added()[k]) /
          holes[k]["gas_mass_kg"].get<double>();
  return holes;
}

struct ShotState {
  const Settled& settled;
  dem::System& dem;
  fluid::Solver& fluid;
  CoupledDriver& drv;
  FieldRecorder& rec;
  double rest_since = -1;
  // Wall time of the fluid's phases (momentum, pressure, VOF, other) and of its ghost
  // exchanges within them (not saved: a cost).
  double fluid_phase_s[4] = {0, 0, 0, 0}, fluid_halo_s = 0;
  void save(checkpoint::Writer& w) const {
    w.put("settled/position", settled.x);
    w.put("settled/orientation", settled.q);
    dem.save(w, "dem/");
    fluid.save(w, "fluid");
    drv.save(w, "coupled");
    rec.save(w, "recorder/");
    checkpoint::put_member(w, "shot/rest_since", rest_since);
  }
  void load(const checkpoint::Reader& r) {
    dem.load(r, "dem/");
    fluid.load(r, "fluid");
    drv.load(r, "coupled");
    rec.load(r, "recorder/");
    checkpoint::get_member(r, "shot/rest_since", rest_since);
  }
};

// Until every block rests for 50 ms after the last hole's bubble had time to act (a Cole
// period after it fired), end_time, or a stop.
void shoot(ShotState& st, const FieldSetup& f, double end_time, Checkpointer& ckpt,
           const DemSanity& sanity) {
  const double period =
      cole_bubble(f.bench.explosive->tnt_equivalent(f.bench.charge_mass), f.bench.water_level())
          .period;
  const double quiet_from = (f.bench.holes - 1) * f.bench.delay + period;
  Progress prog("field", end_time);
  prog.may_end_early("when every block rests");
  while (st.fluid.time() < end_time - 0.5 * st.dem.dt()) {
    const bool stop = ckpt.stop_here(st.fluid.time());
    ckpt.at_step_boundary(st.fluid.time(), stop, "shot",
                          [&](checkpoint::Writer& w) { st.save(w); });
    if (stop) break;
    st.drv.step(1e300);
    const auto& li = st.fluid.last_step();
    st.fluid_phase_s[0] += li.wall_momentum, st.fluid_phase_s[1] += li.wall_pressure;
    st.fluid_phase_s[2] += li.wall_vof, st.fluid_phase_s[3] += li.wall_other;
    st.fluid_halo_s += li.wall_halo;
    st.rec.sample(st.drv, st.dem, st.fluid, false);
    if (st.drv.fluid_steps() % 10 == 0) sanity.check(st.dem);
    int moving = 0;
    for (auto& v : st.dem.velocity()) moving += norm(v) > f.rest_speed;
    prog.set_note(fmt::format("{} of {} holes fired, {} blocks moving", st.fluid.regions_fired(),
                              f.bench.holes, moving));
    prog.update(st.fluid.time(), st.drv.fluid_steps());
    if (moving > 0 || st.fluid.time() < quiet_from) {
      st.rest_since = -1;
      continue;
    }
    if (st.rest_since < 0) st.rest_since = st.fluid.time();
    if (st.fluid.time() - st.rest_since >= 0.05) break;
  }
  sanity.check(st.dem);
  prog.finish(st.fluid.time(), st.drv.fluid_steps());
}

// The design's keys: what the bench, its fragments and its bubbles came out as.
nlohmann::json design_keys(const FieldSetup& f, const std::vector<Fragment>& frags) {
  const FieldBench& b = f.bench;
  return {{"explosive", b.explosive->name},
          {"holes", b.holes},
          {"charge_mass_kg", b.charge_mass},
          {"charge_length_m", b.charge_length()},
          {"powder_factor_kg_m3", b.charge_mass / (b.burden * b.spacing() * b.height)},
          {"cole_bubble_radius_m", b.bubble_radius()},
          {"fragment_sizes", f.kuz_ram_sizes ? "kuz_ram" : "given"},
          {"rosin_rammler_x50_m", f.sizes.x50},
          {"rosin_rammler_n", f.sizes.n},
          {"fragments_x50_by_volume_m", size_passing_by_volume(frags, 0.5)},
          {"domain_m", {b.domain().hi.x, b.domain().hi.y, b.domain().hi.z}}};
}

nlohmann::json run(const config::Table& c, const RunContext& ctx) {
  const FieldSetup f = FieldSetup::from(c);
  const auto frags = fragments(f);
  dem::Params dp = dem::dem_params(c.sub("dem"));
  const Box d = f.bench.domain();
  dp.bounds_lo = d.lo - Vec3{0.1, 0.1, 0.1}, dp.bounds_hi = d.hi + Vec3{0.1, 0.1, 20.0};
  log::info(
      "field: {} fragments of the broken row (x50 {:.3g} m by volume; {} x50 {:.3g} m, n {:.3g})",
      frags.size(), size_passing_by_volume(frags, 0.5), f.kuz_ram_sizes ? "Kuz-Ram" : "given",
      f.sizes.x50, f.sizes.n);
  Checkpointer ckpt(c.sub("run"), ctx);
  const auto settled = settle(f, frags, dp, ckpt, ctx.comm);
  if (!settled) return {{"stopped_in", "settle"}};
  dem::System dem(dp);
  build_dem(dem, f, frags);
  for (std::size_t i = 0; i < frags.size(); ++i)
    dem.set_position(int(i), settled->x[i], settled->q[i]);
  const auto opt = cfddem::coupled_options(c.sub("coupling"));
  fluid::FluidParams fp = fluid_params(f);
  // Over MPI ranks a cell weighs its blocks' DEM steps too (docs/performance.md).
  const double steps = std::min(double(opt.dem_steps_per_fluid_step), fp.dt_max / dem.dt());
  fp.partition_points = dem.position(), fp.partition_point_weight = 3.2 * steps;
  // Columns: a horizontal cut would give one rank the bench and the other the water over it.
  fp.partition_columns = true;
  fp.partition_by_phase = c.str("fluid.partition") == "by_phase";
  fluid::Solver fluid(build_grid(f), fp, ctx.comm,
                      cfddem::coupling_ghost_layers(opt, dem.equivalent_diameter(), f.fine_cell));
  CoupledDriver drv(dem, fluid, opt);
  const nlohmann::json holes = place_charges(f, drv, fluid);
  std::vector<Vec3> half(frags.size());
  for (std::size_t i = 0; i < frags.size(); ++i) half[i] = 0.5 * frags[i].edges;
  const auto& r = c.sub("run");
  FieldRecorder rec(ctx.out_dir, f, dem.position(), dem.tag(), half, r.real("series_interval"),
                    r.real("vtk_interval"), ctx.comm.root());
  double energy = 0;
  for (auto& h : holes) energy += h["energy_J"].get<double>();
  const DemSanity sanity(dem, "dem.dt", energy);
  ShotState st{*settled, dem, fluid, drv, rec};
  if (ckpt.resumed_phase() == "shot")
    st.load(*ckpt.resume());
  else
    rec.sample(drv, dem, fluid, true);
  try {
    shoot(st, f, r.real("end_time"), ckpt, sanity);
  } catch (const std::exception& e) {
    rec.abort();
    throw Error(fmt::format("field: the run stopped at t = {:.4g} ms after {} fluid steps: {}",
                            fluid.time() * 1e3, drv.fluid_steps(), e.what()));
  }
  nlohmann::json s = rec.finish(drv, dem, fluid);
  s.update(design_keys(f, frags));
  s["holes_fired"] = fluid.regions_fired();
  s["hole_charges"] = burnt_shares(holes, fluid);
  s["charge_heat_released_J"] = fluid.charge_heat_released();
  s["cells"] = fluid.global_grid().cells();
  s["end_time_s"] = fluid.time();
  s["fluid_steps"] = drv.fluid_steps();
  s["cavitation_cells_max"] = fluid.max_cavitating_cells();
  const double n = double(std::max(1LL, drv.fluid_steps()));
  s["fluid_s_per_step"] = drv.timings().fluid_s / n;
  s["dem_s_per_fluid_step"] = drv.timings().dem_s / n;
  s["coupling_s_per_fluid_step"] = drv.timings().coupling_s / n;
  const char* phases[4] = {"momentum", "pressure", "vof", "other"};
  for (int i = 0; i < 4; ++i)
    s[fmt::format("fluid_ms_per_step_{}", phases[i])] = 1e3 * st.fluid_phase_s[i] / n;
  if (ctx.comm.size() > 1) s["mpi_fluid_halo_s_per_step"] = st.fluid_halo_s / n;  // within fluid_s
  add_rank_share(s, dem, drv.rebalances(), drv.dem_rebalances());
  return s;
}

void check(const config::Table& c, CaseCheck& k) {
  const auto &h = c.sub("holes"), &r = c.sub("rock"), &b = c.sub("bench");
  k.require(h.real("region_radius") >= 1.5 * c.real("fluid.fine_cell") * (1 - 1e-9), h,
            "region_radius",
            fmt::format("the gas region needs at least 1.5 fine cells ({:g} m)",
                        1.5 * c.real("fluid.fine_cell")));
  k.require(r.real("x_max") > r.real("x_min"), r, "x_max", "must exceed rock.x_min");
  const double zone = b.real("broken_depth") > 0 ? b.real("broken_depth") : 2 * b.real("burden");
  k.require(zone > b.real("burden"), b, "broken_depth", "must exceed bench.burden");
  if (!k.diagnostics().empty()) return;
  FieldSetup f;
  try {
    f = FieldSetup::from(c);
  } catch (const Error& e) {  // the design outside Kuz-Ram's range
    k.require(false, r, "x50", e.what());
    return;
  }
  const Box z = f.bench.broken_zone();
  const double blocks = z.size().x * z.size().y * z.size().z / std::pow(f.sizes.x50, 3);
  const Box d = f.bench.domain();
  const double cells = d.size().x * d.size().y * d.size().z / std::pow(f.fine_cell, 3) * 0.5;
  const double fluid_steps = c.real("run.end_time") / c.real("fluid.dt_max");
  k.estimate(
      {blocks * 8 * kBytesPerSphere + cells * kBytesPerCell,
       blocks * 8 * fluid_steps * 30 / kSphereStepsPerS + cells * fluid_steps / kCellStepsPerS,
       fmt::format("about {:.0f} blocks, {:.3g} cells, {:.3g} fluid steps", blocks, cells,
                   fluid_steps)},
      c, "rock.x_min");
}

}  // namespace

Kind field_kind() {
  return {"field",
          "A field-scale underwater channel bench: delayed holes, Rosin-Rammler fragments, a "
          "water domain from Cole's bubble (coupled CFD-DEM, over MPI ranks)",
          add_field_schema,
          run,
          check,
          true};
}

}  // namespace uwb::scenario
