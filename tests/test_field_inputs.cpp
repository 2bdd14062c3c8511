// The field bench's design inputs: explosives by name, Cole's bubble similitude, Kuz-Ram and the
// Rosin-Rammler block sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/rayleigh_plesset.hpp"
#include "uwblast/scenario/field/bench.hpp"
#include "uwblast/scenario/field/bubble_size.hpp"
#include "uwblast/scenario/field/explosive.hpp"
#include "uwblast/scenario/field/fragmentation.hpp"
#include "uwblast/scenario/field/rock_mass.hpp"
#include "uwblast/scenario/field/setup.hpp"

using uwb::Error;
namespace fld = uwb::scenario::field;  // qualified: unity builds merge test files

TEST(Explosive, ByNameWithItsStrength) {
  const fld::Explosive& anfo = fld::explosive("anfo");
  EXPECT_TRUE(anfo.detonates);
  EXPECT_DOUBLE_EQ(anfo.relative_weight_strength(), 100);
  EXPECT_FALSE(fld::explosive("black_powder").detonates);  // it burns (Vieille)
  // 1 kg of ANFO has the heat of 3.8 / 4.184 kg of TNT.
  EXPECT_NEAR(anfo.tnt_equivalent(1.0), 0.908, 1e-3);
  EXPECT_LT(fld::explosive("emulsion").relative_weight_strength(), 100);
  try {
    fld::explosive("dynamite");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("anfo, emulsion"), std::string::npos) << e.what();
  }
}

TEST(ColeBubble, RadiusAndPeriodOfOneKilogramOfTnt) {
  // 1 kg at 10 m: R = 3.38 (1 / 20.1)^(1/3) = 1.243 m, T = 2.11 / 20.1^(5/6) = 0.1731 s.
  const fld::BubbleSize b = fld::cole_bubble(1.0, 10.0);
  EXPECT_NEAR(b.max_radius, 1.243, 1e-3);
  EXPECT_NEAR(b.period, 0.1731, 1e-4);
  // Deeper, smaller and faster; twice the charge, 2^(1/3) the radius.
  EXPECT_LT(fld::cole_bubble(1.0, 30.0).max_radius, b.max_radius);
  EXPECT_NEAR(fld::cole_bubble(2.0, 10.0).max_radius / b.max_radius, std::cbrt(2.0), 1e-12);
}

TEST(ColeBubble, PeriodAgreesWithRayleighCollapse) {
  // An empty cavity of radius R in water at p = rho g (H + 10.1) collapses in 0.915 R
  // sqrt(rho / p) (Rayleigh 1917); the period of a gas bubble is about twice that, a little
  // longer since the gas cushions the collapse. Two independent constants, J and K, must agree.
  const double g = 9.81;
  for (double W : {0.01, 1.0, 100.0})
    for (double H : {1.0, 8.0, 40.0}) {
      const fld::BubbleSize b = fld::cole_bubble(W, H);
      const double rayleigh = 2 * 0.915 * b.max_radius / std::sqrt(g * (H + 10.1));
      EXPECT_GT(b.period / rayleigh, 1.0);
      EXPECT_LT(b.period / rayleigh, 1.10) << W << " kg at " << H << " m";
    }
}

TEST(KuzRam, MedianAndUniformityOfAQuarryDesign) {
  // B 3 m, S 3.75 m, H 10 m, 89 mm holes, 8 m of ANFO (about 41 kg), drilling 0.3 m off,
  // A 7: K = 41 / 112.5 = 0.364 kg/m^3;
  // x50 = 7 K^-0.8 41^(1/6) 1.15^0.95 cm = 7 x 2.245 x 1.857 x 1.142 = 33.3 cm;
  // n = (2.2 - 14 x 3 / 89) sqrt(1.125) (1 - 0.1) (0.8) = 1.728 x 1.0607 x 0.72 = 1.320.
  fld::BlastDesign d{3.0, 3.75, 10.0, 0.089, 8.0, 0.3, 41.0, 7.0, 100.0};
  const fld::RosinRammler rr = fld::kuz_ram(d);
  EXPECT_NEAR(fld::powder_factor(d), 0.3644, 1e-4);
  EXPECT_NEAR(rr.x50, 0.333, 0.002);
  EXPECT_NEAR(rr.n, 1.320, 0.002);
  // More powder, finer rock: x50 ~ K^-0.8 at a fixed charge.
  fld::BlastDesign tight = d;
  tight.burden = 2.5;
  EXPECT_NEAR(fld::kuz_ram(tight).x50 / rr.x50, std::pow(2.5 / 3.0, 0.8), 1e-9);
  fld::BlastDesign wide = d;
  wide.burden = 20;
  EXPECT_THROW(fld::kuz_ram(wide), Error);  // n <= 0: out of the model
}

TEST(RosinRammler, PassingCurveAndItsInverse) {
  const fld::RosinRammler rr{0.2, 1.4};
  EXPECT_DOUBLE_EQ(rr.passing(0.2), 0.5);
  for (double p : {0.1, 0.5, 0.8, 0.99}) EXPECT_NEAR(rr.passing(rr.size_passing(p)), p, 1e-12);
}

TEST(RosinRammler, SamplesFollowTheTruncatedCurve) {
  // Kolmogorov-Smirnov: the sample's CDF within 1.63 / sqrt(N) of the truncated curve (the 1 %
  // critical value), and the same seed gives the same sizes.
  const fld::RosinRammler rr{0.2, 1.4};
  const double lo = 0.1, hi = 0.4;
  const std::size_t N = 20000;
  std::vector<double> x = fld::sample_sizes(rr, lo, hi, N, 7);
  EXPECT_EQ(x, fld::sample_sizes(rr, lo, hi, N, 7));
  EXPECT_NE(x, fld::sample_sizes(rr, lo, hi, N, 8));
  std::sort(x.begin(), x.end());
  EXPECT_GE(x.front(), lo);
  EXPECT_LE(x.back(), hi);
  const double p_lo = rr.passing(lo), p_hi = rr.passing(hi);
  double d = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double F = (rr.passing(x[i]) - p_lo) / (p_hi - p_lo);
    d = std::max({d, std::abs(F - double(i) / N), std::abs(F - double(i + 1) / N)});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(double(N)));
}

TEST(RockMass, FragmentsFillTheZoneWithTheCurvesSizes) {
  // A 2 x 4.5 x 1.5 m zone, x50 0.2 m, n 1.2, kept between 0.1 and 0.4 m.
  const fld::RosinRammler rr{0.2, 1.2};
  const double lo = 0.1, hi = 0.4;
  const uwb::Box zone{{0, 0, 0}, {2.0, 4.5, 1.5}};
  const auto f = fld::split_rock_mass(zone, rr, lo, hi, 11);
  ASSERT_GT(f.size(), 1000u);
  double v = 0;
  for (const auto& x : f) {
    v += x.volume();
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(x.edges[d], lo * (1 - 1e-12));
      EXPECT_GE(x.centre[d] - 0.5 * x.edges[d], zone.lo[d] - 1e-12);
      EXPECT_LE(x.centre[d] + 0.5 * x.edges[d], zone.hi[d] + 1e-12);
    }
  }
  EXPECT_NEAR(v, 13.5, 1e-9);  // inside the zone and filling it: no overlap, no gap
  // The volume passing each size follows the truncated curve within 0.06 (a guillotine cuts in
  // steps, so the sizes come in bands; measured: 0.238, 0.519, 0.799 at 0.2, 0.5, 0.8; 2124
  // fragments).
  const double p_lo = rr.passing(lo), p_hi = rr.passing(hi);
  for (double p : {0.2, 0.5, 0.8}) {
    const double x = fld::size_passing_by_volume(f, p);
    const double G = (rr.passing(x) - p_lo) / (p_hi - p_lo);
    EXPECT_NEAR(G, p, 0.06) << "size " << x << " m passes " << p << " of the volume";
  }
  EXPECT_EQ(f.size(), fld::split_rock_mass(zone, rr, lo, hi, 11).size());  // seeded
}

TEST(FieldBench, HolesRockAndWaterFromTheDesign) {
  fld::FieldBench b;  // issue 17's default: 3 holes of 1 kg of emulsion, 5 m of row, 8 m of water
  b.explosive = &fld::explosive("emulsion");
  // 1 kg at 1200 kg/m^3 in a 51 mm hole: 0.408 m of column.
  EXPECT_NEAR(b.charge_length(), 1.0 / (1200 * M_PI * 0.051 * 0.051 / 4), 1e-12);
  // Cole at the charge's centre: 0.693 kg of TNT at 9.3 m.
  const double R = fld::cole_bubble(b.explosive->tnt_equivalent(1.0), 9.5 - 0.204).max_radius;
  EXPECT_NEAR(b.bubble_radius(), R, 1e-3);
  const uwb::Box d = b.domain(), z = b.broken_zone();
  EXPECT_NEAR(d.hi.x - b.x_face(), 6 * b.bubble_radius(), 1e-12);  // water ahead of the face
  EXPECT_NEAR(d.hi.z, 1.5 + 8.0 + 1.0, 1e-12);                     // bench, water, air
  EXPECT_NEAR(z.size().x, 2.0, 1e-12);                             // twice the burden
  EXPECT_NEAR(b.hole(0).x, b.x_face() - 1.0, 1e-12);               // a burden behind the face
  EXPECT_NEAR(b.hole(2).y - b.hole(1).y, 5.0 / 3, 1e-12);          // the spacing
  EXPECT_NEAR(b.hole(1).y, b.y_axis(), 1e-12);                     // the middle hole on the axis
  // The rock and the broken zone tile the bench behind the face, without overlap.
  double v = z.size().x * z.size().y * z.size().z;
  for (const auto& r : b.rock()) {
    v += r.size().x * r.size().y * r.size().z;
    double overlap = 1;
    for (int a = 0; a < 3; ++a)
      overlap *= std::max(0.0, std::min(r.hi[a], z.hi[a]) - std::max(r.lo[a], z.lo[a]));
    EXPECT_EQ(overlap, 0.0);
  }
  EXPECT_NEAR(v, b.x_face() * d.hi.y * 1.5, 1e-9);
  // The gas region: the charge column, or two radii when that is taller.
  EXPECT_NEAR(b.charge_region_bounds(0).hi.z, std::max(b.charge_length(), 0.6), 1e-12);
}

TEST(FieldCharge, TheRegionsBubbleIsColes) {
  // The default hole (1 kg of emulsion at 9.3 m, eta 0.38) in a region of 0.3 m radius: the
  // Rayleigh-Plesset bubble of its gas reaches Cole's R_max; with E = eta m Q alone it falls
  // short (the large start volume keeps a third of the energy in the gas).
  fld::FieldSetup f;
  f.bench.explosive = &fld::explosive("emulsion");
  f.eta = 0.38;
  const double depth = 9.3, p_h = 1.01325e5 + 998 * 9.81 * depth, v0 = 4.0 / 3 * M_PI * 0.027;
  const double cole = fld::cole_bubble(f.bench.explosive->tnt_equivalent(1.0), depth).max_radius;
  auto r_max = [&](double share) {
    uwb::fluid::BubbleParams p;
    p.R0 = 0.3, p.p_inf = p_h, p.gamma = 1.25;
    p.p_gas0 = 0.25 * share * 1.0 * f.bench.explosive->heat_of_explosion / v0;
    return uwb::fluid::integrate_bubble(p, 0.5, 1e-9, true).R_max;
  };
  f.bubble_equivalent = true;
  EXPECT_NEAR(r_max(fld::region_energy_share(f, v0, p_h)) / cole, 1.0, 0.02);
  f.bubble_equivalent = false;
  EXPECT_DOUBLE_EQ(fld::region_energy_share(f, v0, p_h), 0.38);
  EXPECT_LT(r_max(0.38) / cole, 0.86);
}
