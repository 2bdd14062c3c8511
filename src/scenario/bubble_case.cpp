// kind = "bubble": the spherical bubble ODE for a gas charge at depth. A quick estimate of a
// charge's bubble (period, maximum radius) and the reference the CFD bubble is checked against.
#include <cmath>

#include "uwblast/analysis/plot.hpp"
#include "uwblast/core/output.hpp"
#include "uwblast/core/progress.hpp"
#include "uwblast/fluid/rayleigh_plesset.hpp"
#include "uwblast/scenario/kind.hpp"

namespace uwb::scenario {
namespace {

void schema(config::Section& root) {
  auto& b = root.sub("bubble", "A spherical gas bubble in an unbounded liquid.");
  b.real("radius", "m").def(0.02).gt(0).doc("Initial bubble radius R0.");
  b.real("gas_pressure", "Pa").def(1e6).gt(0).doc("Initial gas pressure.");
  b.real("depth", "m").def(0.3).ge(0).doc("Depth below the free surface (sets p_inf).");
  b.real("surface_pressure", "Pa").def(1.01325e5).ge(0).doc("Pressure at the free surface.");
  b.real("gravity", "m/s^2").def(9.81).ge(0).doc("Gravitational acceleration.");
  b.real("liquid_density", "kg/m^3").def(998.0).gt(0).doc("Liquid density.");
  b.real("viscosity", "Pa s").def(0.0).ge(0).doc("Liquid dynamic viscosity.");
  b.real("surface_tension", "N/m").def(0.0).ge(0).doc("Surface tension.");
  b.real("gamma", "-").def(1.4).gt(1).doc("Heat-capacity ratio of the (adiabatic) gas.");
  b.string("model")
      .def(std::string("rayleigh_plesset"))
      .one_of({"rayleigh_plesset", "keller_miksis"})
      .doc("Bubble equation; Keller–Miksis adds liquid compressibility.");
  b.real("sound_speed", "m/s").def(1480.0).gt(0).doc("Liquid sound speed (keller_miksis only).");
  b.real("end_time", "s").def(0.05).gt(0).doc("Simulated time.");
  b.real("max_time_step", "s").def(1e-5).gt(0).doc("Largest step of the adaptive ODE integrator.");
  b.real("output_interval", "s").def(1e-4).gt(0).doc("Spacing of rows in series/bubble.csv.");
}

nlohmann::json run(const config::Table& c, const RunContext& ctx) {
  const auto& b = c.sub("bubble");
  fluid::BubbleParams p;
  p.R0 = b.real("radius");
  p.p_gas0 = b.real("gas_pressure");
  p.rho = b.real("liquid_density");
  p.p_inf = b.real("surface_pressure") + p.rho * b.real("gravity") * b.real("depth");
  p.mu = b.real("viscosity");
  p.sigma = b.real("surface_tension");
  p.gamma = b.real("gamma");
  p.sound_speed = b.str("model") == "keller_miksis" ? b.real("sound_speed") : 0.0;
  const double t_end = b.real("end_time");

  Progress prog("bubble", t_end);
  auto r = fluid::integrate_bubble(p, t_end, 1e-9, false, 0.0, b.real("max_time_step"));
  prog.finish(r.samples.back().t, static_cast<long long>(r.samples.size()));

  output::CsvSeries csv(ctx.out_dir / "series" / "bubble.csv",
                        {"t_s", "R_m", "Rdot_mps", "p_gas_Pa"});
  const double dt_out = b.real("output_interval");
  double next = 0;
  for (auto& s : r.samples)
    if (s.t >= next) csv.add({s.t, s.R, s.Rdot, s.p_gas}), next += dt_out;
  csv.flush();
  analysis::plot_series({ctx.out_dir / "series" / "bubble.csv",
                         "t_s",
                         {"R_m"},
                         1e3,
                         1e3,
                         "time (ms)",
                         "bubble radius (mm)",
                         "Bubble radius",
                         ctx.out_dir / "figures" / "bubble_radius.png"});

  const double V0 = 4.0 / 3.0 * M_PI * std::pow(p.R0, 3);
  const double E = p.p_gas0 * V0 / (p.gamma - 1);
  nlohmann::json s;
  s["bubble_rmax_mm"] = r.R_max * 1e3;
  s["t_rmax_ms"] = r.t_R_max * 1e3;
  s["bubble_first_period_ms"] = r.first_period * 1e3;
  s["bubble_rmin_mm"] = r.R_min * 1e3;
  s["p_inf_Pa"] = p.p_inf;
  s["gas_energy_J"] = E;
  // Rayleigh–Willis: T = 1.14 rho^(1/2) E^(1/3) / p_inf^(5/6) (all of E into p_inf V).
  s["rayleigh_willis_period_ms"] =
      1.14 * std::sqrt(p.rho) * std::cbrt(E) / std::pow(p.p_inf, 5.0 / 6) * 1e3;
  s["ode_steps"] = r.samples.size() - 1;
  return s;
}

}  // namespace

Kind bubble_kind() {
  return {"bubble", "Spherical bubble ODE (Rayleigh–Plesset / Keller–Miksis)", schema, run,
          nullptr};
}

}  // namespace uwb::scenario
