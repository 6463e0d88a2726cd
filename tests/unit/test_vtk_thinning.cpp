// Which steps the ParaView series keeps (vtk_thinning.hpp, issue 23).

#include <gtest/gtest.h>

#include <chord/app/vtk_thinning.hpp>

using chord::VtkThinning;

namespace {
long states(const VtkThinning& t, long steps) {
  long n = 0;
  for (long s = 0; s <= steps; ++s) n += t.due(s) ? 1 : 0;
  return n;
}
}  // namespace

TEST(VtkThinning, ExactlyEveryIsAFixedStrideWithoutExtras) {
  const VtkThinning t = VtkThinning::exactly_every(10);
  EXPECT_FALSE(t.keeps_notable());
  EXPECT_TRUE(t.due(0));
  EXPECT_FALSE(t.due(5));
  EXPECT_TRUE(t.due(10));
  EXPECT_EQ(states(t, 87), 9);  // 0, 10, ..., 80
  EXPECT_EQ(states(VtkThinning::exactly_every(1), 87), 88);
}

TEST(VtkThinning, KnownLengthWritesAboutThirtyStatesOnHistoryRows) {
  const VtkThinning t = VtkThinning::thinned(1, 1000, false);
  EXPECT_TRUE(t.keeps_notable());
  // Every 34th and the initial state.
  EXPECT_EQ(states(t, 1000), 30);
  // Short runs: every step; 60 steps: every 2nd.
  EXPECT_EQ(states(VtkThinning::thinned(1, 30, true), 30), 31);
  EXPECT_EQ(states(VtkThinning::thinned(1, 60, true), 60), 31);
  // Step reductions add steps past the planned 25 (all written): then every 2nd.
  const VtkThinning reduced = VtkThinning::thinned(1, 25, true);
  EXPECT_TRUE(reduced.due(25));
  EXPECT_FALSE(reduced.due(27));
  EXPECT_TRUE(reduced.due(28));
  EXPECT_EQ(states(reduced, 49), 26 + 10 + 1);  // 0-25, 26-44 by 2, 48
  // With history.csv every 3rd step, only its rows: every 36th of 1000 (a multiple of 3).
  const VtkThinning every3 = VtkThinning::thinned(3, 1000, false);
  for (long s = 1; s <= 1000; ++s)
    if (every3.due(s)) {
      EXPECT_EQ(s % 36, 0) << s;
    }
}

TEST(VtkThinning, UnknownLengthDoublesTheSpacingAsTheRunGoes) {
  const VtkThinning t = VtkThinning::thinned(1, 0, true);
  // Every step for the first 10, then every 2nd to step 30, every 4th to 70, ...
  for (long s = 0; s < 10; ++s) EXPECT_TRUE(t.due(s)) << s;
  EXPECT_FALSE(t.due(11));
  EXPECT_TRUE(t.due(12));
  EXPECT_TRUE(t.due(28));
  EXPECT_FALSE(t.due(30));
  EXPECT_TRUE(t.due(32));
  EXPECT_FALSE(t.due(34));
  // The series grows with the logarithm of the length: 10 states a doubling.
  EXPECT_EQ(states(t, 9), 10);
  EXPECT_NEAR(static_cast<double>(states(t, 600)), 10.0 * 5.9, 7.0);
  EXPECT_LT(states(t, 100000), 170);
  // Steps are history rows: multiples of output.every.
  const VtkThinning every5 = VtkThinning::thinned(5, 0, true);
  for (long s = 1; s <= 5000; ++s)
    if (every5.due(s)) {
      EXPECT_EQ(s % 5, 0) << s;
    }
}
