#include <gtest/gtest.h>

#include "uwblast/core/error.hpp"
#include "uwblast/coupling/subcycle.hpp"

using namespace uwb;
using namespace uwb::coupling;

TEST(Subcycle, HoldKeepsTheNewForceRampBlendsFromThePrevious) {
  HeldForces hold(HoldMode::hold), ramp(hold_mode("ramp"));
  const std::vector<Vec3> f0{{1, 0, 0}}, f1{{3, 0, 0}}, t0{{0, 1, 0}}, t1{{0, 5, 0}};
  for (auto* h : {&hold, &ramp}) h->set(f0, t0);
  EXPECT_EQ(ramp.force(0, 0.5).x, 1.0);  // first exchange: nothing to ramp from
  for (auto* h : {&hold, &ramp}) h->set(f1, t1);
  EXPECT_EQ(hold.force(0, 0.0).x, 3.0);
  EXPECT_EQ(hold.force(0, 1.0).x, 3.0);
  EXPECT_EQ(ramp.force(0, 0.0).x, 1.0);
  EXPECT_EQ(ramp.force(0, 0.25).x, 1.5);
  EXPECT_EQ(ramp.torque(0, 1.0).y, 5.0);
  EXPECT_THROW(hold_mode("spline"), Error);
}

TEST(Subcycle, IntervalCheckFlagsIntervalsLongAgainstTheResponseTime) {
  const std::vector<double> beta{0.0, 2.0, 0.5}, mass{1.0, 1.0, 1.0};
  auto ok = check_interval(beta, mass, {}, 0.1);
  EXPECT_DOUBLE_EQ(ok.tau_min, 0.5);
  EXPECT_EQ(ok.block, 1u);
  EXPECT_DOUBLE_EQ(ok.ratio, 0.2);
  EXPECT_FALSE(ok.too_long);
  auto bad = check_interval(beta, mass, {}, 1.5);
  EXPECT_TRUE(bad.too_long);
  EXPECT_NE(bad.message().find("unstable"), std::string::npos);
  const std::vector<double> am{1.0, 1.0, 1.0};  // added mass lengthens the response
  EXPECT_DOUBLE_EQ(check_interval(beta, mass, am, 0.1).tau_min, 1.0);
  EXPECT_FALSE(check_interval({}, {}, {}, 1.0).too_long);
}
