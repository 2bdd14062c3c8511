// Bonds (dem::BondSet): a hanging sphere carries its weight and breaks at its strength; two
// bonded free spheres oscillate at the spring's frequency and keep their energy; a bond survives
// a checkpoint; stiff strips damped on their anchors' mass keep a held cube's spin stable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/dem/system.hpp"

using namespace uwb;
using namespace uwb::dem;

namespace {
System concrete(Params p) {
  System s(p);
  s.add_material({"concrete", 2.12e10, 0.25});
  return s;
}
}  // namespace

// A sphere hangs from a world anchor at its top: at rest the bond's force is its weight and its
// extension m g / k; pulled harder than the bond's strength it breaks at once and falls freely.
TEST(DemBonds, HoldsItsLoadBelowItsStrengthAndBreaksAbove) {
  Params p;
  p.dt = 1e-6;
  System s = concrete(p);
  s.add_clump(s.add_template(Template::sphere("b", 2.5e-3, 2100)), {0, 0, 0});
  const double m = s.mass()[0], weight = m * 9.81, k = 1e5;
  const double c = 2 * std::sqrt(k * m);  // critical: it comes to rest in a few periods
  const int b = s.add_bond(0, -1, {0, 0, 2.5e-3}, {k, c, 5 * weight});
  s.advance(20000);  // 20 ms, period 2 pi sqrt(m/k) = 0.73 ms
  EXPECT_NEAR(s.bonds().force[b].z, weight, 1e-6 * weight);
  EXPECT_NEAR(s.position()[0].z, -weight / k, 1e-6 * weight / k);
  s.external_force()[0] = {0, 0, -3 * weight};  // 4 weights: it holds
  s.advance(20000);
  EXPECT_FALSE(s.bonds().broken[b]);
  EXPECT_NEAR(s.bonds().force[b].z, 4 * weight, 1e-6 * weight);
  const double t_pull = s.time();
  s.external_force()[0] = {0, 0, -5 * weight};  // 6 weights: it breaks
  s.advance(2000);
  ASSERT_TRUE(s.bonds().broken[b]);
  EXPECT_GT(s.bonds().t_break[b], t_pull);
  EXPECT_LT(s.bonds().t_break[b], t_pull + 0.2e-3);  // within a third of a period
  EXPECT_EQ(s.bonds().num_broken(), 1u);
  const double v0 = s.velocity()[0].z;
  s.advance(1000);  // free fall at 6 g from now on
  EXPECT_NEAR(s.velocity()[0].z - v0, -6 * 9.81 * 1e-3, 1e-9);
}

// Two free spheres joined at their touching point, pushed apart: the gap follows
// (2 v / omega) sin(omega t), omega = sqrt(k / mu) (mu = m/2), and kinetic + elastic energy is
// kept while it is open. The anchors sit on the
// line of centres, so the spheres do not spin.
TEST(DemBonds, TwoSpheresOscillateAtTheSpringFrequency) {
  Params p;
  p.gravity = {};
  p.dt = 1e-7;
  System s = concrete(p);
  const double r = 2.5e-3, k = 2e5;
  const int t = s.add_template(Template::sphere("b", r, 2100));
  s.add_clump(t, {-r, 0, 0});
  s.add_clump(t, {r, 0, 0});
  s.add_bond(0, 1, {0, 0, 0}, {k, 0, 1e9});
  const double v = 0.01;
  s.prepare();
  s.set_velocity(0, {-v, 0, 0}, {});
  s.set_velocity(1, {v, 0, 0}, {});
  const double e0 = s.energies().total();
  ASSERT_GT(e0, 0);
  const double omega = std::sqrt(k / (0.5 * s.mass()[0])), amp = 2 * v / omega;
  const long long quarter = std::llround(0.5 * M_PI / omega / p.dt);
  for (int n = 1; n <= 2; ++n) {  // the gap opens to amp and closes again
    s.advance(quarter);
    const double t = s.time();
    const double gap = s.position()[1].x - s.position()[0].x - 2 * r;
    EXPECT_NEAR(gap, amp * std::sin(omega * t), 1e-3 * amp) << "quarter " << n;
    EXPECT_NEAR(s.velocity()[1].x, v * std::cos(omega * t), 1e-3 * v) << "quarter " << n;
    // Velocity Verlet keeps a shadow energy: the sampled one wanders by O((omega dt)^2).
    EXPECT_NEAR(s.energies().total(), e0, 10 * std::pow(omega * p.dt, 2) * e0) << "quarter " << n;
  }
  EXPECT_NEAR(norm(s.angular_velocity()[0]), 0, 1e-9);
}

// Broken flags, break times and the forces come back from a checkpoint: the resumed run goes on
// bit for bit.
TEST(DemBonds, CheckpointResumesBitForBit) {
  const auto path = std::filesystem::temp_directory_path() / "uwblast_bonds_ckpt.h5";
  auto build = [] {
    Params p;
    p.dt = 1e-6;
    System s = concrete(p);
    const int t = s.add_template(Template::sphere("b", 2.5e-3, 2100));
    s.add_clump(t, {0, 0, 0});
    s.add_clump(t, {0, 0, -5e-3});
    const double w = s.mass()[0] * 9.81;
    s.add_bond(0, -1, {0, 0, 2.5e-3}, {1e5, 1.0, 1.8 * w});  // two weights hang on it: it breaks
    s.add_bond(0, 1, {0, 0, -2.5e-3}, {1e5, 1.0, 10 * w});
    return s;
  };
  System a = build();
  a.advance(300);
  {
    checkpoint::Writer w(path);
    a.save(w, "dem/");
    w.commit();
  }
  a.advance(3000);
  System b = build();
  b.load(checkpoint::Reader(path), "dem/");
  b.advance(3000);
  EXPECT_EQ(a.bonds().num_broken(), 1u);
  EXPECT_EQ(a.bonds().t_break, b.bonds().t_break);
  EXPECT_EQ(a.position()[1].z, b.position()[1].z);
  EXPECT_EQ(a.bonds().force[1].z, b.bonds().force[1].z);
  std::filesystem::remove(path);
}

// A cube held by six stiff strips at the midpoints of its edges (the front's top row of a 6 mm
// skin: k = E t = 3e7 N/m), damped at the contacts' ratio zeta = 0.56 (e = 0.12), 1 us steps.
// The force at an edge's midpoint moves m / 4 of it (1/m + (a^2/2) / (m a^2/6) = 4/m). Damped
// on that mass, a small spin dies out; damped on m, the spin's explicit damping passes its
// step's limit (6 strips: 2.4 against 2) and grows without bound.
TEST(DemBonds, StiffStripsDampedOnTheAnchorMassKeepACubesSpinStable) {
  const double a = 0.01, k = 3e7, zeta = 0.56;
  const Vec3 anchors[6] = {{a / 2, a / 2, 0}, {a / 2, -a / 2, 0}, {a / 2, 0, -a / 2},
                           {0, a / 2, a / 2}, {0, -a / 2, a / 2}, {-a / 2, 0, a / 2}};
  auto energy_after = [&](bool anchor_damped) {
    Params p;
    p.gravity = {};
    p.dt = 1e-6;
    System s = concrete(p);
    s.add_clump(s.add_template(Template::cube_block("block", a, 2100, 2.5e-3, 2.5e-3)), {});
    const double m = s.mass()[0];
    for (const Vec3& x : anchors) {
      EXPECT_NEAR(s.anchor_mass(0, -1, x), m / 4, 1e-12 * m);
      const double mass = anchor_damped ? s.anchor_mass(0, -1, x) : m;
      s.add_bond(0, -1, x, {k, 2 * zeta * std::sqrt(k * mass), 1e9});
    }
    s.prepare();
    s.set_velocity(0, {1e-3, 0, 0}, {3, 2, 1});
    const double e0 = s.energies().total();
    s.advance(500);  // 0.5 ms: 40 periods of the spin
    return s.energies().total() / e0;
  };
  EXPECT_LT(energy_after(true), 1e-6);
  EXPECT_GT(energy_after(false), 1e3);
}
