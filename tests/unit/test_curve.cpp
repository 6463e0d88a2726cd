// Load curves and ground-motion records (thesis 7.2; PEER AT2 in both header styles).

#include <chord/app/record_files.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using chord::Curve;

namespace {
std::string record(const char* name) {
  return std::string(CHORD_SOURCE_DIR) + "/configs/ground-motions/" + name;
}
std::string scratch(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("chord_curve_" + name);
  std::ofstream(path) << text;
  return path.string();
}
}  // namespace

TEST(Curve, PiecewiseLinearWithEndValuesOutside) {
  const Curve c({0.0, 0.25, 0.5, 4.0}, {0.0, 1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(c.value(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(c.value(0.125), 0.5);
  EXPECT_DOUBLE_EQ(c.value(0.25), 1.0);
  EXPECT_DOUBLE_EQ(c.value(0.375), 0.5);
  EXPECT_DOUBLE_EQ(c.value(10.0), 0.0);
}

TEST(Curve, TimesMustIncrease) {
  EXPECT_THROW(Curve({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}), std::invalid_argument);
}

TEST(Curve, PeerAt2UpperCaseHeader) {
  // El Centro 1940 N-S: 1559 points at 0.02 s; first values 0.00630, 0.00364 (in g).
  const Curve c = chord::read_peer_at2(record("elCentro-1940-NS.AT2"), 9.81);
  ASSERT_EQ(c.size(), 1559u);
  EXPECT_DOUBLE_EQ(c.times()[1], 0.02);
  EXPECT_NEAR(c.end(), 1558 * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(c.values()[0], 0.00630 * 9.81);
  EXPECT_DOUBLE_EQ(c.value(0.01), 0.5 * (0.00630 + 0.00364) * 9.81);
  // Peak ground acceleration of this record is about 0.32 g.
  double peak = 0.0;
  for (double a : c.values()) peak = std::max(peak, std::abs(a));
  EXPECT_NEAR(peak / 9.81, 0.32, 0.03);
}

TEST(Curve, PeerAt2LowerCaseHeader) {
  const Curve c = chord::read_peer_at2(record("EIL-EW.AT2"), 1.0);
  ASSERT_EQ(c.size(), 12000u);
  EXPECT_DOUBLE_EQ(c.times()[1], 0.005);
  EXPECT_DOUBLE_EQ(c.values()[0], -.1998192E-05);
}

TEST(Curve, PeerAt2WrongCountIsAnInputError) {
  const std::string path =
      scratch("short.AT2", "a\nb\nc\nNPTS=  5, DT= .01000 SEC\n 1.0 2.0 3.0\n");
  try {
    chord::read_peer_at2(path, 1.0);
    FAIL() << "no error";
  } catch (const chord::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NPTS = 5 but the file has 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("short.AT2:5"), std::string::npos) << e.what();
  }
}

TEST(Curve, PeerAt2WithoutHeaderIsAnInputError) {
  const std::string path = scratch("noheader.AT2", "1 2 3\n4 5 6\n");
  EXPECT_THROW(chord::read_peer_at2(path, 1.0), chord::InputError);
}

TEST(Curve, TwoColumnFile) {
  const std::string path = scratch("two.txt", "# t a\n0 0\n0.5 2\n1.0 0\n");
  const Curve c = chord::read_two_column(path, 2.0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c.value(0.25), 2.0);
  const std::string back = scratch("back.txt", "0 0\n1 1\n0.5 2\n");
  EXPECT_THROW(chord::read_two_column(back, 1.0), chord::InputError);
}
