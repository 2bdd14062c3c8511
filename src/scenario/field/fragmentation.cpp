#include "uwblast/scenario/field/fragmentation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"

namespace uwb::scenario::field {

double RosinRammler::passing(double x) const {
  return x <= 0 ? 0.0 : 1 - std::exp(-std::log(2.0) * std::pow(x / x50, n));
}

double RosinRammler::size_passing(double p) const {
  return x50 * std::pow(-std::log1p(-p) / std::log(2.0), 1 / n);
}

double powder_factor(const BlastDesign& d) {
  return d.charge_mass / (d.burden * d.spacing * d.bench_height);
}

RosinRammler kuz_ram(const BlastDesign& d) {
  for (double v : {d.burden, d.spacing, d.bench_height, d.hole_diameter, d.charge_length,
                   d.charge_mass, d.rock_factor, d.relative_weight_strength})
    if (!(v > 0)) throw Error("Kuz-Ram: every length, the charge, A and E must be > 0");
  const double K = powder_factor(d);
  RosinRammler rr;
  const double x50_cm = d.rock_factor * std::pow(K, -0.8) * std::pow(d.charge_mass, 1.0 / 6.0) *
                        std::pow(115 / d.relative_weight_strength, 19.0 / 20.0);
  rr.x50 = x50_cm / 100;
  const double B = d.burden, D_mm = d.hole_diameter * 1e3;
  rr.n = (2.2 - 14 * B / D_mm) * std::sqrt((1 + d.spacing / B) / 2) * (1 - d.drill_deviation / B) *
         (d.charge_length / d.bench_height);
  if (!(rr.n > 0))
    throw Error(fmt::format(
        "Kuz-Ram: uniformity index n = {:.3g} <= 0: the burden {:.3g} m is too large for a "
        "{:.3g} mm hole (n needs B[m] < 0.157 D[mm]) or the drilling deviation reaches it",
        rr.n, B, D_mm));
  return rr;
}

double SplitMix64::uniform() {
  std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return (double(z >> 11) + 0.5) * 0x1.0p-53;
}

double truncated_size(const RosinRammler& rr, double x_min, double x_max, double u) {
  const double p_lo = rr.passing(x_min), p_hi = rr.passing(x_max);
  return std::clamp(rr.size_passing(p_lo + u * (p_hi - p_lo)), x_min, x_max);
}

std::vector<double> sample_sizes(const RosinRammler& rr, double x_min, double x_max,
                                 std::size_t count, std::uint64_t seed) {
  if (!(x_min > 0 && x_max > x_min)) throw Error("sample_sizes: needs 0 < x_min < x_max");
  std::vector<double> x(count);
  SplitMix64 rng(seed);
  for (auto& v : x) v = truncated_size(rr, x_min, x_max, rng.uniform());
  return x;
}

}  // namespace uwb::scenario::field
