// The progress display's text and its terminal protocol (kernel/src/progress.cpp).

#include <gtest/gtest.h>

#include <chord/app/progress.hpp>
#include <sstream>

using chord::ProgressDisplay;
using chord::ProgressState;

namespace {
ProgressState quarter_done() {
  ProgressState s;
  s.steps = 25;
  s.fraction = 0.25;
  s.load_factor = 0.5;
  s.iterations = 100;
  s.step_reductions = 3;
  s.elements_created = 2;
  return s;
}
}  // namespace

TEST(ProgressDisplay, RemainingTimeScalesTheElapsedTimeByTheFractionLeft) {
  std::ostringstream out;
  const ProgressDisplay d(out, ProgressDisplay::Mode::bar);
  // 25 % in 30 s: 75 % left at the same rate takes 90 s.
  const std::string text = d.describe(quarter_done(), 30.0, true);
  EXPECT_EQ(text,
            "[#####...............]  25%  0:30 elapsed  1:30 left  step 25  load factor 0.5  "
            "iterations 100  reductions 3  new elements 2");
  const std::string line = d.describe(quarter_done(), 3700.0, false);
  EXPECT_EQ(line.rfind("progress:  25%, 1:01:40 elapsed, 3:05:00 left, step 25, ", 0), 0u) << line;
}

TEST(ProgressDisplay, UnknownLengthShowsNoPercentageNorTimeLeft) {
  std::ostringstream out;
  const ProgressDisplay d(out, ProgressDisplay::Mode::lines);
  ProgressState s = quarter_done();
  s.fraction = -1.0;
  s.has_load_factor = false;
  s.time = 1.25;
  const std::string line = d.describe(s, 10.0, false);
  EXPECT_EQ(line.find('%'), std::string::npos) << line;
  EXPECT_EQ(line.find("left"), std::string::npos) << line;
  EXPECT_NE(line.find("time 1.25"), std::string::npos) << line;
}

TEST(ProgressDisplay, BarIsClearedForOtherLinesAndRedrawnAfterThem) {
  std::ostringstream out;
  ProgressDisplay d(out, ProgressDisplay::Mode::bar);
  d.update(quarter_done());  // the first update is drawn at once
  EXPECT_EQ(out.str().rfind("\r[#####", 0), 0u);
  out.str("");
  d.interrupt();
  out << "a log line\n";
  d.resume();
  EXPECT_EQ(out.str().rfind("\r\033[Ka log line\n\r[#####", 0), 0u) << out.str();
  out.str("");
  d.finish(true);
  EXPECT_NE(out.str().find("[####################] 100%"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(ProgressDisplay, LinesAndOffModesWriteNoControlCharacters) {
  std::ostringstream lines, off;
  ProgressDisplay l(lines, ProgressDisplay::Mode::lines), o(off, ProgressDisplay::Mode::off);
  for (ProgressDisplay* d : {&l, &o}) {
    d->update(quarter_done());
    d->interrupt();
    d->resume();
    d->finish(true);
  }
  EXPECT_EQ(off.str(), "");
  for (char c : lines.str()) EXPECT_TRUE(c == '\n' || c >= 0x20) << int(c);
  EXPECT_NE(lines.str().find("progress: 100%"), std::string::npos) << lines.str();
}
