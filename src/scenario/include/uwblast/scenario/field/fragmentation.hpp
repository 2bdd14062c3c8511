#pragma once
// Block sizes of a blasted bench from the blast design: the Kuz-Ram estimate of the median
// fragment size and of the Rosin-Rammler uniformity (Cunningham 1983, 1987, 2005), and a
// seeded sampler of the Rosin-Rammler distribution truncated to the sizes the model keeps.
#include <cstdint>
#include <vector>

namespace uwb::scenario::field {

/// The design of one row of holes, SI units (hole diameter in m).
struct BlastDesign {
  double burden = 0;           // B, m
  double spacing = 0;          // S, m
  double bench_height = 0;     // H, m
  double hole_diameter = 0;    // D, m
  double charge_length = 0;    // L, charge column above grade, m
  double drill_deviation = 0;  // W, standard deviation of the drilling, m
  double charge_mass = 0;      // Q, kg per hole
  double rock_factor = 7;      // A (Cunningham 1987: 0.8-22; 7 medium, 10 hard fissured rock)
  double relative_weight_strength = 100;  // E of the explosive, ANFO = 100
};

struct RosinRammler {
  double x50 = 0;  // median size, m: half the mass passes
  double n = 1;    // uniformity index
  /// Mass fraction passing size x: 1 - exp(-ln 2 (x / x50)^n).
  double passing(double x) const;
  /// The size that fraction p (0 < p < 1) of the mass passes.
  double size_passing(double p) const;
};

/// Powder factor K = Q / (B S H), kg/m^3.
double powder_factor(const BlastDesign& d);
/// Kuz-Ram: x50 = A K^-0.8 Q^(1/6) (115 / E)^(19/20) (cm in the formula; returned in m) and
/// n = (2.2 - 14 B / D[mm]) sqrt((1 + S / B) / 2) (1 - W / B) (L / H). Errors when the design
/// leaves the model (n <= 0).
RosinRammler kuz_ram(const BlastDesign& d);

/// splitmix64: uniform numbers in (0, 1), the same stream for a seed on every machine.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  double uniform();

 private:
  std::uint64_t s_;
};

/// The size that a uniform u in (0, 1) picks from `rr` truncated to [x_min, x_max] (inverse
/// transform of the passing curve).
double truncated_size(const RosinRammler& rr, double x_min, double x_max, double u);

/// `count` sizes drawn from `rr` truncated to [x_min, x_max] (inverse transform of the passing
/// curve; the same seed gives the same sizes on every machine).
std::vector<double> sample_sizes(const RosinRammler& rr, double x_min, double x_max,
                                 std::size_t count, std::uint64_t seed);

}  // namespace uwb::scenario::field
