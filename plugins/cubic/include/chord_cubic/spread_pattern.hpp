#pragma once
/// \file spread_pattern.hpp
/// The subdivision pattern of the quartic elements with distributed plasticity (thesis 3.4.2,
/// fig. 3.14–3.15), shared by 2D and 3D: potential cubic sub-elements from length ratios, and
/// the pieces that replace an element once some of them have yielded (a cubic element per
/// yielded potential cubic, one elastic quartic over each stretch between, which keeps the
/// potential cubics it still has to check), and, beyond the thesis, the splitting of a
/// potential cubic toward the yield front inside it (split_toward_front).

#include <algorithm>
#include <array>
#include <chord/element.hpp>
#include <cmath>
#include <cstddef>
#include <vector>

namespace chord::cubic {

/// A potential cubic sub-element: its span [a, b] as fractions of the element's length.
struct PotentialCubic {
  double a = 0.0;
  double b = 1.0;
};

/// Potential cubics from length ratios (fig. 3.14): consecutive spans proportional to them.
inline std::vector<PotentialCubic> potential_cubics(const std::vector<double>& ratios) {
  double total = 0.0;
  for (double r : ratios) total += r;
  std::vector<PotentialCubic> out;
  double at = 0.0;
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    const double next = k + 1 == ratios.size() ? 1.0 : at + ratios[k] / total;
    out.push_back({at, next});
    at = next;
  }
  return out;
}

/// One element of a replacement over [a, b] (fractions of the parent's length): a cubic, or
/// an elastic quartic with the potential cubics it still checks (fractions of its own length).
struct SpreadPiece {
  double a = 0.0, b = 1.0;
  bool cubic = false;
  std::vector<PotentialCubic> cells;
};

/// The replacement of an element whose potential cubics `cells` (still to be checked, as
/// fractions of its length) have `yielded` (fig. 3.15): each yielded cell alone; the cells
/// between (and any part of the length not covered by a cell) merged into one elastic quartic.
inline std::vector<SpreadPiece> spread_pieces(const std::vector<PotentialCubic>& cells,
                                              const std::vector<bool>& yielded) {
  std::vector<SpreadPiece> pieces;
  std::vector<std::vector<PotentialCubic>> owned;
  auto elastic_up_to = [&](double b) {
    if (!pieces.empty() && !pieces.back().cubic) {
      pieces.back().b = b;
    } else {
      const double a = pieces.empty() ? 0.0 : pieces.back().b;
      if (b - a > 1e-12) {
        pieces.push_back({a, b, false, {}});
        owned.emplace_back();
      }
    }
  };
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (yielded[k]) {
      elastic_up_to(cells[k].a);
      pieces.push_back({cells[k].a, cells[k].b, true, {}});
      owned.emplace_back();
    } else {
      elastic_up_to(cells[k].b);
      owned.back().push_back(cells[k]);
    }
  }
  elastic_up_to(1.0);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const double w = pieces[p].b - pieces[p].a;
    for (const PotentialCubic& c : owned[p])
      pieces[p].cells.push_back({(c.a - pieces[p].a) / w, (c.b - pieces[p].a) / w});
  }
  return pieces;
}

/// The potential cubics `cells` (fractions of an element's length) over [a, b] of it, as
/// fractions of [a, b]: a cell across a or b is cut there (geometric halves of a
/// quartic_spread element keep the potential cubics they cover).
inline std::vector<PotentialCubic> cells_within(const std::vector<PotentialCubic>& cells, double a,
                                                double b) {
  std::vector<PotentialCubic> out;
  for (const PotentialCubic& c : cells) {
    const double lo = std::max(c.a, a), hi = std::min(c.b, b);
    if (hi - lo > 1e-12) out.push_back({(lo - a) / (b - a), (hi - a) / (b - a)});
  }
  return out;
}

/// The fractions of an element's length of the two Gauss sections of potential cubic `cell`,
/// x = (L_i/2)(1 ∓ 1/√3) along it (where its cubic element would integrate).
inline std::array<double, 2> gauss_fractions(const PotentialCubic& cell) {
  const double w = cell.b - cell.a, g = 1.0 / std::sqrt(3.0);
  return {cell.a + 0.5 * (1.0 - g) * w, cell.a + 0.5 * (1.0 + g) * w};
}

/// The utilisations at the two Gauss sections of potential cubic `cell` (gauss_fractions),
/// `section(x)` the utilisation of the section at fraction x of the element's length.
template <class Section>
std::array<double, 2> gauss_utilisations(const PotentialCubic& cell, const Section& section) {
  const std::array<double, 2> x = gauss_fractions(cell);
  return {section(x[0]), section(x[1])};
}

/// The potential cubics after the yield check, with the cells that yield (`yielded`), ready
/// for spread_pieces; `worst` the largest utilisation over the cells checked.
struct YieldedCells {
  std::vector<PotentialCubic> cells;
  std::vector<bool> yielded;
  double worst = 0.0;
  bool any() const { return std::find(yielded.begin(), yielded.end(), true) != yielded.end(); }
};

/// Splitting toward the yield front (beyond thesis 3.4.2, which makes every yielded potential
/// cubic one cubic element): a cell whose one Gauss section yields and the other not holds
/// the front of a plastic zone; converted whole, its cubic gives a linear curvature over a
/// stretch mostly elastic (too stiff). It is bisected instead, recursively while its halves
/// are at least `min_width` long (a fraction of the element's length): the halves whose
/// Gauss sections both yield are yielded cells, those with none stay potential cubics (of the
/// quartic_spread between, checked as the zone spreads), those still holding the front are
/// split again or, at the smallest width, yielded. If all its parts yield, or none at its own
/// Gauss sections, the cell yields whole (as without the splitting): a split is kept only
/// where it parts yielded from elastic. `section(x)`: the utilisation of the section at
/// fraction x of the element's length.
template <class Section>
void split_toward_front(const PotentialCubic& cell, const std::array<double, 2>& u,
                        const Section& section, double min_width, YieldedCells& out) {
  const bool first = u[0] >= 1.0, second = u[1] >= 1.0;
  const double half = 0.5 * (cell.b - cell.a);
  if (first == second || !(min_width > 0.0) || half < min_width * (1.0 - 1e-9)) {
    out.cells.push_back(cell);
    out.yielded.push_back(first || second);
    return;
  }
  const std::size_t start = out.cells.size();
  for (const PotentialCubic& part :
       {PotentialCubic{cell.a, cell.a + half}, PotentialCubic{cell.a + half, cell.b}})
    split_toward_front(part, gauss_utilisations(part, section), section, min_width, out);
  const auto from = out.yielded.begin() + static_cast<std::ptrdiff_t>(start);
  const bool some = std::find(from, out.yielded.end(), true) != out.yielded.end();
  const bool all = std::find(from, out.yielded.end(), false) == out.yielded.end();
  if (!some || all) {
    out.cells.resize(start);
    out.yielded.resize(start);
    out.cells.push_back(cell);
    out.yielded.push_back(true);
  }
}

/// The yield check of the potential cubics `cells` at the trial (utilisation ≥ 1 at a Gauss
/// section: the extreme-fibre check of 3.4.2.1), `section(x)` the utilisation of the section
/// at fraction x of the element's length; the cells holding a yield front split toward it
/// down to `min_width` (0: never; split_toward_front).
template <class Section>
YieldedCells yielded_cells(const std::vector<PotentialCubic>& cells, const Section& section,
                           double min_width = 0.0) {
  YieldedCells out;
  for (const PotentialCubic& cell : cells) {
    const std::array<double, 2> u = gauss_utilisations(cell, section);
    out.worst = std::max({out.worst, u[0], u[1]});
    if (u[0] >= 1.0 || u[1] >= 1.0) {
      split_toward_front(cell, u, section, min_width, out);
    } else {
      out.cells.push_back(cell);
      out.yielded.push_back(false);
    }
  }
  return out;
}

/// The plastic half of a quartic_spread element's refinement (3.4.2.1): the potential cubics
/// still to check (fractions of its length), whether to check them, and the smallest cell
/// toward a yield front (a length; 0: no splitting, split_toward_front).
struct SpreadYieldCheck {
  std::vector<PotentialCubic> cells;
  bool subdivide = true;
  double front_cell = 0.0;

  /// The subdivision check of both quartic_spread elements (3.4.2.1) for an element of
  /// length L, `section(x)` the utilisation at fraction x at the trial: where any potential
  /// cubic yields, the replacement `replace(checked)` (checked: a YieldedCells); otherwise none.
  template <class Section, class Replace>
  Refinement refine(double L, const Section& section, const Replace& replace) const {
    if (!subdivide || cells.empty()) return {};
    const YieldedCells checked = yielded_cells(cells, section, front_cell / L);
    if (!checked.any()) return {};
    return replace(checked);
  }
};

}  // namespace chord::cubic
