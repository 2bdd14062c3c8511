#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "uwblast/core/validation.hpp"
#include "uwblast/fluid/rayleigh_plesset.hpp"

using namespace uwb;
using validation::Check;

TEST(Validation, PassRuleAndJsonKeys) {
  auto a = Check::rel("x.a", 1.02, 1.0, 0.03, "m");
  auto b = Check::abs("x.b", 0.2, 0.0, 0.1, "mm");
  auto c = Check::abs("x.c", NAN, 0.0, 1.0, "s");
  EXPECT_TRUE(a.pass);
  EXPECT_FALSE(b.pass);
  EXPECT_FALSE(c.pass);  // NaN never passes
  auto j = nlohmann::json::parse(validation::to_json({a, b, c}));
  ASSERT_EQ(j.size(), 3u);
  for (auto& o : j) {
    EXPECT_EQ(o.size(), 6u);
    for (auto k : {"name", "measured", "reference", "tolerance", "unit", "pass"}) EXPECT_TRUE(o.contains(k)) << k;
  }
  EXPECT_TRUE(j[2]["measured"].is_null());
}

TEST(Validation, SelectByDottedPrefix) {
  validation::Registry r;
  r.add({"dem.a", "", true, [] { return std::vector<Check>{}; }});
  r.add({"dem.ab", "", false, [] { return std::vector<Check>{}; }});
  r.add({"demx.c", "", true, [] { return std::vector<Check>{}; }});
  EXPECT_EQ(r.select("dem", false).size(), 2u);
  EXPECT_EQ(r.select("dem", true).size(), 1u);
  EXPECT_EQ(r.select("dem.a", false).size(), 1u);
  EXPECT_EQ(r.select("", false).size(), 3u);
}

TEST(RayleighPlesset, SmallAmplitudeNaturalFrequency) {
  // Minnaert: omega^2 = 3 gamma p_inf / (rho R0^2) for a bubble slightly off equilibrium.
  fluid::BubbleParams p;
  p.R0 = 1e-3, p.p_inf = 1e5, p.p_gas0 = 1.001e5, p.rho = 1000, p.gamma = 1.4;
  auto r = fluid::integrate_bubble(p, 3e-3, 1e-11, false);
  // Count zero crossings of Rdot to get the mean period over the run.
  int n = 0;
  double first = 0, last = 0;
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    if (r.samples[i - 1].Rdot < 0 && r.samples[i].Rdot >= 0) {
      (n == 0 ? first : last) = r.samples[i].t;
      ++n;
    }
  ASSERT_GT(n, 3);
  const double T = (last - first) / (n - 1);
  const double T_minnaert = 2 * M_PI / std::sqrt(3 * p.gamma * p.p_inf / (p.rho * p.R0 * p.R0));
  EXPECT_NEAR(T / T_minnaert, 1.0, 2e-3);
}
