#pragma once
/// \file record_files.hpp
/// Curves read from files: ground-motion records (PEER AT2) and two-column time/value files.

#include <chord/core/curve.hpp>
#include <chord/errors.hpp>
#include <istream>
#include <string>

namespace chord {

/// A PEER AT2 record: four header lines, the fourth "NPTS= n, DT= dt [SEC]" (either case),
/// then n values. Values are multiplied by `scale` (e.g. 9.81 for g → m/s²). Throws
/// InputError (file:line) for a wrong header or a wrong number of values.
Curve read_peer_at2(const std::string& path, double scale);
/// The same from a stream; `name` is the file name used in messages.
Curve read_peer_at2(std::istream& in, const std::string& name, double scale);
/// Two numbers per line: time and value (lines starting with # are comments).
Curve read_two_column(const std::string& path, double scale);
/// The same from a stream; `name` is the file name used in messages.
Curve read_two_column(std::istream& in, const std::string& name, double scale);

/// The most points a ground-motion record may have (a 10⁷-point record is 160 MB of times
/// and values; the longest PEER records have about 10⁵): refused before anything is allocated.
inline constexpr long max_curve_points = 10'000'000;

}  // namespace chord
