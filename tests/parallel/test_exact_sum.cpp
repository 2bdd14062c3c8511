// ExactSum: the exact sum of doubles rounded once, the same bits in any order, any grouping and
// on any rank count (CTest runs this on 1 to 4 ranks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "uwblast/parallel/comm.hpp"

using uwb::ExactSum;
using uwb::par::Comm;

namespace {

double exact(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s.add(x);
  return s.value();
}

// Terms over 600 binary orders of magnitude, both signs, each with its negative, plus a known
// remainder: the exact sum is the remainder.
std::vector<double> cancelling_terms(std::mt19937_64& rng, double remainder) {
  std::uniform_real_distribution<double> m(1, 2);
  std::uniform_int_distribution<int> e(-300, 300);
  std::vector<double> v;
  for (int i = 0; i < 5000; ++i) {
    const double x = std::ldexp(m(rng), e(rng)) * (i % 2 ? -1 : 1);
    v.push_back(x), v.push_back(-x);
  }
  v.push_back(remainder);
  return v;
}

}  // namespace

TEST(ExactSum, IsExactWhereAPlainSumIsNot) {
  EXPECT_EQ(exact({1e100, 1.0, -1e100}), 1.0);  // a plain sum gives 0
  const double big = std::ldexp(1.0, 53);
  EXPECT_EQ(exact({big, 1.0, 1.0}), big + 2);  // (2^53 + 1) + 1 rounds to 2^53 in a plain sum
  // The doubles nearest 0.1, 0.2 and 0.3 sum exactly to 2^-55 (a plain sum gives 2^-54).
  EXPECT_EQ(exact({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(exact({-3 * tiny, tiny}), -2 * tiny);
  EXPECT_EQ(exact({-1.5, 0.25}), -1.25);
  EXPECT_EQ(exact({}), 0.0);
  const double huge = std::numeric_limits<double>::max();
  EXPECT_EQ(exact({huge, huge, -huge}), huge);  // the intermediate 2 max is kept
}

TEST(ExactSum, NonFiniteTermsGiveNonFiniteSums) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(exact({1.0, std::nan("")})));
  EXPECT_EQ(exact({1.0, inf}), inf);
  EXPECT_EQ(exact({1.0, -inf}), -inf);
  EXPECT_TRUE(std::isnan(exact({inf, -inf})));
}

TEST(ExactSum, AnyOrderAndGroupingGivesTheSameBits) {
  std::mt19937_64 rng(7);
  std::vector<double> v = cancelling_terms(rng, 0.3);
  EXPECT_EQ(exact(v), 0.3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& x : v) x *= 1 + 1e-3 * u(rng);  // no longer cancelling: a sum with no short form
  const double ref = exact(v);
  for (int round = 0; round < 5; ++round) {
    std::shuffle(v.begin(), v.end(), rng);
    EXPECT_EQ(exact(v), ref);
    ExactSum a, b;  // two halves, then merged
    for (std::size_t i = 0; i < v.size(); ++i) (i % 3 ? a : b).add(v[i]);
    a.add(b);
    EXPECT_EQ(a.value(), ref);
  }
}

TEST(ExactSum, OverTheRanksTheOneRankSum) {
  const Comm w = Comm::world();
  std::mt19937_64 rng(11);
  std::vector<double> v = cancelling_terms(rng, -2.5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto& x : v) x *= 1 + 1e-3 * u(rng);
  const double ref = exact(v);  // every rank computes the serial sum itself
  std::vector<ExactSum> mine(2);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (int(i % w.size()) == w.rank()) mine[0].add(v[i]), mine[1].add(2 * v[i]);
  const std::vector<double> s = w.sum(mine);
  EXPECT_EQ(s[0], ref);
  EXPECT_EQ(s[1], 2 * ref);
  EXPECT_EQ(w.sum(mine[0]), ref);
  ExactSum nan;
  if (w.rank() == w.size() - 1) nan.add(std::nan(""));
  EXPECT_TRUE(std::isnan(w.sum(nan)));
}
