#pragma once
/// \file spread_replacement.hpp
/// What the 2D and 3D quartic_spread elements share when they replace themselves once some of
/// their potential cubics have yielded (thesis 3.4.2.2, fig. 3.15): the new nodes at the
/// pieces' boundaries and the progress-log note naming the cubic spans.

#include <Eigen/Core>
#include <chord/element.hpp>
#include <chord_cubic/spread_pattern.hpp>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace chord::cubic {

/// The nodes at the ends of `pieces` (fractions of the element's length L, ascending), end
/// node n1 first and n2 last; a new node at each boundary in between, at fraction f: position
/// `initial(x)` and displacement `displacement(x)` of the parent's committed shape at chord
/// abscissa x = (f − 1/2)·L (thesis 3.4.2.2), velocity and acceleration linear between the ends.
template <class Initial, class Displacement>
std::vector<int> piece_end_nodes(RefinementContext& ctx, int n1, int n2,
                                 const std::vector<SpreadPiece>& pieces, double L,
                                 const Initial& initial, const Displacement& displacement) {
  std::vector<int> at{n1};
  const Vector v1 = ctx.velocities(n1), v2 = ctx.velocities(n2);
  const Vector a1 = ctx.accelerations(n1), a2 = ctx.accelerations(n2);
  for (std::size_t p = 1; p < pieces.size(); ++p) {
    const double f = pieces[p].a, x = (f - 0.5) * L;
    at.push_back(
        ctx.add_node(initial(x), displacement(x), (1 - f) * v1 + f * v2, (1 - f) * a1 + f * a2));
  }
  at.push_back(n2);
  return at;
}

/// The note of a replacement: the worst utilisation of the check (`fibre_check`: the per-fibre
/// first yield of fibre_yield.hpp; otherwise the extreme-fibre stress of eq. 3.49, `equation`
/// naming it) and the spans of the cubic pieces, "a-b, c-d" in fractions of the length.
inline std::string spread_yield_note(double worst, const std::vector<SpreadPiece>& pieces,
                                     bool fibre_check, const char* equation) {
  std::string which;
  for (const SpreadPiece& piece : pieces) {
    if (!piece.cubic) continue;
    char span[64];
    std::snprintf(span, sizeof span, "%s%.4g-%.4g", which.empty() ? "" : ", ", piece.a, piece.b);
    which += span;
  }
  char line[160];
  if (fibre_check)
    std::snprintf(line, sizeof line,
                  "first yield of a fibre (strain over its elastic limit up to %.4f times, "
                  "fibre_yield.hpp): cubic elements over",
                  worst);
  else
    std::snprintf(line, sizeof line,
                  "yield at the extreme fibres (sigma/fy up to %.4f, %s): cubic elements over",
                  worst, equation);
  return std::string(line) + " " + which + " of the length (3.4.2)";
}

}  // namespace chord::cubic
