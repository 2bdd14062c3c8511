// The keys of black powder's grain burn (GrainBurn), shared by the laboratory's charge
// (charge.model = vieille) and the field's holes (holes.explosive = black_powder).
#include "uwblast/scenario/blast/grain_burn.hpp"

namespace uwb::scenario::blast {

void declare_grain_burn_keys(config::Section& s, const std::string& when) {
  s.real("grain_diameter", "m")
      .def(0.6e-3)
      .gt(0)
      .le(0.01)
      .doc(when +
           "diameter of the powder's grains, taken as spheres burning from "
           "their surface (a fine 3Fg grade, 0.3-0.85 mm).");
  s.real("burn_rate", "m/s")
      .def(0.020)
      .gt(0)
      .le(10)
      .doc(when +
           "a of Vieille's law r = a (p / 0.1 MPa)^n, the linear burn rate "
           "at 0.1 MPa (compacted black powder: of the order of 1 cm/s; the burn-rate knob, "
           "fitted on the 0.8 g front with the flat-faced block and the sealing skin).");
  s.real("burn_rate_exponent", "-")
      .def(0.5)
      .ge(0)
      .le(1.5)
      .doc(when +
           "n of Vieille's law (1/2 for black powder: Sarrau's law of the "
           "classical interior ballistics).");
  s.real("flame_temperature", "K")
      .def(2300)
      .gt(300)
      .le(5000)
      .doc(when +
           "temperature at which the products leave the burning grain "
           "(black powder: 2000-2500 K); each kilogram of gas made brings c_v T of energy.");
}

void read_grain_burn_keys(const config::Table& s, ChargeModelParams& p) {
  p.grain_diameter = s.real("grain_diameter");
  p.burn_rate = s.real("burn_rate");
  p.burn_rate_exponent = s.real("burn_rate_exponent");
  p.flame_temperature = s.real("flame_temperature");
}

}  // namespace uwb::scenario::blast
