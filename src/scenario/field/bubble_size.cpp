#include "uwblast/scenario/field/bubble_size.hpp"

#include <cmath>

#include "uwblast/core/error.hpp"

namespace uwb::scenario::field {

BubbleSize cole_bubble(double tnt_mass, double depth) {
  if (!(tnt_mass > 0) || !(depth >= 0))
    throw Error("cole_bubble: the TNT mass must be > 0 kg and the depth >= 0 m");
  constexpr double J = 3.38, K = 2.11, head_atm = 10.1;  // m, s; the atmosphere as water head
  const double z = depth + head_atm;
  return {J * std::cbrt(tnt_mass / z), K * std::cbrt(tnt_mass) / std::pow(z, 5.0 / 6.0)};
}

}  // namespace uwb::scenario::field
