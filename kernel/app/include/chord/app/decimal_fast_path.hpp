#pragma once
/// \file decimal_fast_path.hpp
/// Reading history.csv's numbers back for the plots without std::from_chars' general path.

#include <cstdint>

namespace chord {

/// A decimal number of at most 15 significant digits whose power of ten is within ±22,
/// read exactly (Clinger's fast path: the digits and the power are exact doubles, so one
/// IEEE multiplication or division gives the correctly rounded value, the bits
/// std::from_chars gives); false for anything else (more digits, nan, inf), left to it.
/// history.csv's numbers (12 significant digits) nearly all take it.
inline bool decimal_fast_path(const char* at, const char* end, double& value) {
  static constexpr double kTens[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = at < end && *at == '-';
  if (negative) ++at;
  std::uint64_t digits = 0;
  int significant = 0, exponent = 0;
  bool any = false;
  const auto digit = [&](char c, bool fraction) {
    if (digits != 0 || c != '0') ++significant;
    if (significant > 15) return false;
    digits = digits * 10 + static_cast<std::uint64_t>(c - '0');
    if (fraction) --exponent;
    any = true;
    return true;
  };
  for (; at < end && *at >= '0' && *at <= '9'; ++at)
    if (!digit(*at, false)) return false;
  if (at < end && *at == '.')
    for (++at; at < end && *at >= '0' && *at <= '9'; ++at)
      if (!digit(*at, true)) return false;
  if (!any) return false;
  if (at < end && (*at == 'e' || *at == 'E')) {
    ++at;
    const bool down = at < end && *at == '-';
    if (at < end && (*at == '-' || *at == '+')) ++at;
    int e = 0;
    const char* const first = at;
    for (; at < end && *at >= '0' && *at <= '9' && e < 1000; ++at) e = e * 10 + (*at - '0');
    if (at == first) return false;
    exponent += down ? -e : e;
  }
  if (at != end || exponent < -22 || exponent > 22) return false;
  const double m = static_cast<double>(digits);
  const double x = exponent < 0 ? m / kTens[-exponent] : m * kTens[exponent];
  value = negative ? -x : x;
  return true;
}

}  // namespace chord
