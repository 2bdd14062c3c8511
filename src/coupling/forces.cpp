#include "uwblast/coupling/forces.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"

namespace uwb::coupling {

double dallavalle_cd(double re) {
  return std::pow(0.63 + 4.8 / std::sqrt(re), 2);
}

double di_felice_chi(double re) {
  if (!(re > 0)) return 3.7;
  const double l = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * l * l);
}

namespace {

// C_d |w| written so that it stays finite as |w| -> 0 (Stokes-like limit, no 0/0).
double dallavalle_cd_times_speed(double speed, double d, double rho, double mu) {
  const double s = 0.63 * std::sqrt(speed) + 4.8 * std::sqrt(mu / (rho * d));
  return s * s;
}

class Dallavalle final : public DragLaw {
 public:
  const char* name() const override { return "dallavalle"; }
  double beta(const DragInput& in) const override {
    const double speed = norm(in.slip);
    return M_PI * in.d * in.d / 8 * in.rho * dallavalle_cd_times_speed(speed, in.d, in.rho, in.mu);
  }
};

class DiFelice final : public DragLaw {
 public:
  const char* name() const override { return "di_felice"; }
  double beta(const DragInput& in) const override {
    const double speed = norm(in.slip);
    const double re = in.eps * in.rho * in.d * speed / in.mu;
    // Re uses the superficial slip eps |w|: C_d |w| with eps folded into the viscous part.
    const double cdw = dallavalle_cd_times_speed(speed, in.d * in.eps, in.rho, in.mu);
    return M_PI * in.d * in.d / 8 * in.rho * cdw * std::pow(in.eps, 2 - di_felice_chi(re));
  }
};

class ErgunWenYu final : public DragLaw {
 public:
  const char* name() const override { return "ergun_wen_yu"; }
  double beta(const DragInput& in) const override {
    const double speed = norm(in.slip), e = in.eps, d = in.d;
    if (e < 0.8)  // Ergun: beta_cell = 150 (1-e)^2 mu/(e d^2) + 1.75 (1-e) rho |w|/d, per block x
                  // V/(1-e)
      return in.volume * (150 * (1 - e) * in.mu / (e * d * d) + 1.75 * in.rho * speed / d);
    const double re_e = e * in.rho * d * speed / in.mu;
    const double cdw = re_e < 1000
                           ? 24 * in.mu / (e * in.rho * d) * (1 + 0.15 * std::pow(re_e, 0.687))
                           : 0.44 * speed;
    return 0.75 * cdw * e * in.rho * in.volume / d * std::pow(e, -2.65);
  }
};

class NoDrag final : public DragLaw {
 public:
  const char* name() const override { return "none"; }
  double beta(const DragInput&) const override { return 0; }
};

class RotationalShearLift final : public LiftModel {
 public:
  const char* name() const override { return "rotational_shear"; }
  Vec3 force(const RotationInput& in) const override {
    return M_PI / 8 * in.rho * in.d * in.d * in.d * cross(in.relative_spin, in.slip);
  }
};

class NoLift final : public LiftModel {
 public:
  const char* name() const override { return "none"; }
  Vec3 force(const RotationInput&) const override { return {}; }
};

class RotationalDrag final : public TorqueModel {
 public:
  const char* name() const override { return "rotational_drag"; }
  Vec3 torque(const RotationInput& in) const override {
    const double spin = norm(in.relative_spin);
    const double re = in.rho * in.d * in.d * spin / in.mu;
    if (re <= 32) return M_PI * in.mu * in.d * in.d * in.d * in.relative_spin;
    const double cr = 12.9 / std::sqrt(re) + 128.4 / re;
    return 0.5 * in.rho * std::pow(0.5 * in.d, 5) * cr * spin * in.relative_spin;
  }
};

class NoTorque final : public TorqueModel {
 public:
  const char* name() const override { return "none"; }
  Vec3 torque(const RotationInput&) const override { return {}; }
};

[[noreturn]] void unknown(const char* what, const std::string& name,
                          const std::vector<std::string>& allowed) {
  std::string list;
  for (auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw Error(fmt::format("coupling: unknown {} \"{}\"; one of: {}", what, name, list));
}

}  // namespace

const std::vector<std::string>& drag_names() {
  static const std::vector<std::string> n = {"dallavalle", "di_felice", "ergun_wen_yu", "none"};
  return n;
}
std::unique_ptr<DragLaw> make_drag(const std::string& name) {
  if (name == "dallavalle") return std::make_unique<Dallavalle>();
  if (name == "di_felice") return std::make_unique<DiFelice>();
  if (name == "ergun_wen_yu") return std::make_unique<ErgunWenYu>();
  if (name == "none") return std::make_unique<NoDrag>();
  unknown("drag law", name, drag_names());
}

const std::vector<std::string>& lift_names() {
  static const std::vector<std::string> n = {"rotational_shear", "none"};
  return n;
}
std::unique_ptr<LiftModel> make_lift(const std::string& name) {
  if (name == "rotational_shear") return std::make_unique<RotationalShearLift>();
  if (name == "none") return std::make_unique<NoLift>();
  unknown("lift model", name, lift_names());
}

const std::vector<std::string>& torque_names() {
  static const std::vector<std::string> n = {"rotational_drag", "none"};
  return n;
}
std::unique_ptr<TorqueModel> make_torque(const std::string& name) {
  if (name == "rotational_drag") return std::make_unique<RotationalDrag>();
  if (name == "none") return std::make_unique<NoTorque>();
  unknown("torque model", name, torque_names());
}

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> n = {"full", "paper"};
  return n;
}

ForceOptions preset(const std::string& name) {
  ForceOptions f;
  if (name == "full") return f;
  if (name == "paper") {
    f.drag = "dallavalle", f.pressure = "buoyancy", f.lift = "rotational_shear";
    f.added_mass = false, f.torque = "none";
    return f;
  }
  unknown("coupling preset", name, preset_names());
}

const std::vector<std::string>& force_names() {
  static const std::vector<std::string> n = {"drag", "buoyancy",   "pressure_gradient",
                                             "lift", "added_mass", "torque"};
  return n;
}

ForceOptions with_forces(ForceOptions base, const std::vector<std::string>& forces) {
  auto has = [&](const char* n) {
    return std::find(forces.begin(), forces.end(), n) != forces.end();
  };
  for (auto& f : forces)
    if (std::find(force_names().begin(), force_names().end(), f) == force_names().end())
      unknown("force", f, force_names());
  if (has("buoyancy") && has("pressure_gradient"))
    throw Error(
        "coupling: forces list both \"buoyancy\" and \"pressure_gradient\": the fluid pressure "
        "includes the hydrostatic part, so -V grad p already is the buoyancy; choose one");
  const ForceOptions defaults = preset("full");
  if (!has("drag"))
    base.drag = "none";
  else if (base.drag == "none")
    base.drag = defaults.drag;
  base.pressure = has("buoyancy")            ? "buoyancy"
                  : has("pressure_gradient") ? "pressure_gradient"
                                             : "none";
  if (!has("lift"))
    base.lift = "none";
  else if (base.lift == "none")
    base.lift = defaults.lift;
  base.added_mass = has("added_mass");
  if (!has("torque"))
    base.torque = "none";
  else if (base.torque == "none")
    base.torque = defaults.torque;
  return base;
}

void validate(const ForceOptions& f) {
  make_drag(f.drag), make_lift(f.lift), make_torque(f.torque);
  static const std::vector<std::string> p = {"buoyancy", "pressure_gradient", "none"};
  if (std::find(p.begin(), p.end(), f.pressure) == p.end())
    unknown("pressure force", f.pressure, p);
  if (!(f.added_mass_coefficient >= 0))
    throw Error("coupling: added-mass coefficient must be >= 0");
}

}  // namespace uwb::coupling
