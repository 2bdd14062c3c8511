#pragma once
// The size of an underwater explosion's gas bubble from similitude (Cole, Underwater Explosions,
// Princeton 1948, ch. 8), for sizing the water domain of a field-scale shot: the first maximum
// radius R_max = J (W / (H + 10.1))^(1/3) m and the first period T = K W^(1/3) / (H + 10.1)^(5/6)
// s, W the TNT-equivalent mass (kg), H the depth of the charge (m), H + 10.1 the total head with
// the atmosphere; J = 3.38 and K = 2.11 for TNT.
namespace uwb::scenario::field {

struct BubbleSize {
  double max_radius = 0;  // m
  double period = 0;      // s
};

/// Cole's first maximum radius and period for W kg of TNT equivalent at depth H m.
BubbleSize cole_bubble(double tnt_mass, double depth);

}  // namespace uwb::scenario::field
