// history.csv's numbers read back for the plots (decimal_fast_path.hpp): the bits of
// std::from_chars wherever the fast path answers, and no answer where it must not.

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <chord/app/decimal_fast_path.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace {

double by_from_chars(const std::string& s) {
  double v = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

}  // namespace

TEST(DecimalFastPath, GivesFromCharsBitsOnHistoryNumbers) {
  // history.csv's text: %.12g of doubles over many magnitudes, both signs.
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> power(-14, 14);
  long taken = 0;
  for (int k = 0; k < 200000; ++k) {
    char text[40];
    const int n =
        std::snprintf(text, sizeof text, "%.12g", mantissa(random) * std::pow(10.0, power(random)));
    const std::string s(text, static_cast<std::size_t>(n));
    double v = 0.0;
    if (chord::decimal_fast_path(s.data(), s.data() + s.size(), v)) {
      ++taken;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(by_from_chars(s)))
          << s;
    }
  }
  EXPECT_GT(taken, 150000);  // most: those below ~1e-10 need a 10^k beyond 10^-22
}

TEST(DecimalFastPath, LeavesWhatItCannotReadExactlyToFromChars) {
  double v = 0.0;
  const auto fast = [&](const std::string& s) {
    return chord::decimal_fast_path(s.data(), s.data() + s.size(), v);
  };
  EXPECT_TRUE(fast("-0") && std::signbit(v));
  EXPECT_TRUE(fast("0.000123") && v == 0.000123);
  EXPECT_TRUE(fast("1.5e3") && v == 1500.0);
  EXPECT_TRUE(fast("7") && v == 7.0);
  EXPECT_FALSE(fast("nan"));
  EXPECT_FALSE(fast("inf"));
  EXPECT_FALSE(fast(""));
  EXPECT_FALSE(fast("-"));
  EXPECT_FALSE(fast("+5"));                           // from_chars does not take a '+' either
  EXPECT_FALSE(fast("1.5x"));                         // not all of it
  EXPECT_FALSE(fast("1e"));                           // no exponent digits
  EXPECT_FALSE(fast("1.23456789012345678"));          // over 15 significant digits
  EXPECT_FALSE(fast("1e-30"));                        // beyond 10^±22
  EXPECT_FALSE(fast("0.0000000000000000000000001"));  // 10^-25
}
