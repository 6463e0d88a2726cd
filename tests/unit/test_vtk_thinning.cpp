// Which steps the ParaView series keeps (vtk_thinning.hpp, issue 23).

#include <gtest/gtest.h>

#include <chord/app/vtk_thinning.hpp>

using chord::VtkThinning;

namespace {
long states(const VtkThinning& t, long steps) {
  long n = 0;
  for (long s = 0; s <= steps; ++s)
    n += t.due(s, static_cast<double>(s)) ? 1 : 0;  // no step reduced: time = step
  return n;
}
}  // namespace

TEST(VtkThinning, ExactlyEveryIsAFixedStrideWithoutExtras) {
  const VtkThinning t = VtkThinning::exactly_every(10);
  EXPECT_FALSE(t.keeps_notable());
  EXPECT_TRUE(t.due(0, 0.0));
  EXPECT_FALSE(t.due(5, 5.0));
  EXPECT_TRUE(t.due(10, 10.0));
  EXPECT_EQ(states(t, 87), 9);  // 0, 10, ..., 80
  EXPECT_EQ(states(VtkThinning::exactly_every(1), 87), 88);
}

TEST(VtkThinning, KnownLengthWritesAboutTwentyStatesOnHistoryRows) {
  const VtkThinning t = VtkThinning::thinned(1, 1000, false);
  EXPECT_TRUE(t.keeps_notable());
  // Every 50th and the initial state.
  EXPECT_EQ(states(t, 1000), 21);
  // Short runs: every 2nd step at most (kMinVtkSpacing); 60 steps: every 3rd.
  EXPECT_EQ(states(VtkThinning::thinned(1, 25, true), 25), 13);
  EXPECT_EQ(states(VtkThinning::thinned(1, 30, true), 30), 16);
  EXPECT_EQ(states(VtkThinning::thinned(1, 60, true), 60), 21);
  // Step reductions add steps (sub-steps of 1/5) but not states: the steps that complete
  // every 2nd planned step are written, as in the run without them.
  const VtkThinning reduced = VtkThinning::thinned(1, 25, true);
  long step = 0, written = 1;
  double time = 0.0;
  for (int planned = 1; planned <= 25; ++planned) {
    const int parts = planned >= 10 && planned <= 14 ? 5 : 1;
    for (int k = 0; k < parts; ++k) {
      time += 1.0 / parts;
      ++step;
      const bool due = reduced.due(step, time);
      written += due ? 1 : 0;
      if (k + 1 < parts) {
        EXPECT_FALSE(due) << step;
      }
    }
  }
  EXPECT_EQ(step, 45);
  EXPECT_EQ(written, 13);  // 0 and every 2nd of the 25 planned steps
  // With history.csv every 3rd step, only its rows: every 51st of 1000 (a multiple of 3).
  const VtkThinning every3 = VtkThinning::thinned(3, 1000, false);
  for (long s = 1; s <= 1000; ++s)
    if (every3.due(s, s)) {
      EXPECT_EQ(s % 51, 0) << s;
    }
}

TEST(VtkThinning, UnknownLengthDoublesTheSpacingAsTheRunGoes) {
  const VtkThinning t = VtkThinning::thinned(1, 0, true);
  // Every 2nd step for the first 6 states, then every 4th to step 36, every 8th to 84, ...
  for (long s = 0; s <= 10; s += 2) EXPECT_TRUE(t.due(s, s)) << s;
  EXPECT_FALSE(t.due(1, 1.0));
  EXPECT_FALSE(t.due(9, 9.0));
  EXPECT_TRUE(t.due(12, 12.0));
  EXPECT_FALSE(t.due(14, 14.0));
  EXPECT_TRUE(t.due(32, 32.0));
  EXPECT_FALSE(t.due(36, 36.0));
  EXPECT_TRUE(t.due(40, 40.0));
  // The series grows with the logarithm of the length: 6 states a doubling.
  EXPECT_EQ(states(t, 10), 6);
  EXPECT_EQ(states(t, 100), 19);
  EXPECT_EQ(states(t, 600), 34);
  EXPECT_LT(states(t, 100000), 80);
  // Steps are history rows: multiples of output.every.
  const VtkThinning every5 = VtkThinning::thinned(5, 0, true);
  for (long s = 1; s <= 5000; ++s)
    if (every5.due(s, s)) {
      EXPECT_EQ(s % 5, 0) << s;
    }
}

TEST(VtkThinning, ATimeHistoryIsThinnedByItsStagesSteps) {
  // Stages 0–1 s in 100 steps and 1–3 s in 50: 150 planned steps, every 8th.
  const VtkThinning t = VtkThinning::thinned(1, 150, false, {{0.0, 1.0, 100}, {1.0, 3.0, 50}});
  EXPECT_DOUBLE_EQ(t.progress(0.5), 50.0);
  EXPECT_DOUBLE_EQ(t.progress(2.0), 125.0);
  long step = 0, written = 1;
  double time = 0.0;
  for (int k = 0; k < 100; ++k) written += t.due(++step, time += 0.01) ? 1 : 0;
  time = 1.0;  // the stage's end, exactly
  for (int k = 0; k < 50; ++k) written += t.due(++step, time += 0.04) ? 1 : 0;
  EXPECT_EQ(written, 19);  // 0, then every 8th planned step: 12 in stage 1, 6 in stage 2
  EXPECT_TRUE(t.due(104, 1.16));
  EXPECT_FALSE(t.due(102, 1.08));
}

TEST(VtkThinning, AnEventsStateTakesThePlaceOfTheDueOnesLessThanASpacingAfterIt) {
  // 60 planned steps: every 3rd. A plastic hinge written at step 5: 6 is not, 9 is.
  const VtkThinning known = VtkThinning::thinned(1, 60, true);
  EXPECT_TRUE(known.due_after(3, 3.0, 0, 0.0));
  EXPECT_FALSE(known.due_after(6, 6.0, 5, 5.0));
  EXPECT_TRUE(known.due_after(9, 9.0, 5, 5.0));
  EXPECT_TRUE(known.due_after(6, 6.0, 3, 3.0));   // the due state before: a spacing apart
  EXPECT_FALSE(known.due_after(7, 7.0, 3, 3.0));  // not due at all
  // Unknown length: the spacing of the state written (every 2nd step up to 10, every 4th
  // from 12 to 32).
  const VtkThinning unknown = VtkThinning::thinned(1, 0, true);
  EXPECT_TRUE(unknown.due_after(12, 12.0, 10, 10.0));   // the first of the wider spacing
  EXPECT_FALSE(unknown.due_after(16, 16.0, 15, 15.0));  // an event at 15
  EXPECT_TRUE(unknown.due_after(20, 20.0, 15, 15.0));
  // Exactly every n-th step: nothing takes a place.
  EXPECT_TRUE(VtkThinning::exactly_every(2).due_after(6, 6.0, 5, 5.0));
}
