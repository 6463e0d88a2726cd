#pragma once
/// \file geometric_refinement.hpp
/// Geometric adaptivity of the quartic elements (docs/geometric-refinement.md): the run-file
/// key `geometric_refinement` (true, or {tolerance, min_length}) and what it means for one
/// element: split into halves when the error indicator of its converged state exceeds the
/// tolerance, as long as the halves are no shorter than the minimum length.

#include <chord/params.hpp>
#include <string>
#include <utility>

namespace chord::beam {

struct GeometricRefinement {
  /// Indicator above which an element splits: the relative energy-norm error estimate of
  /// docs/geometric-refinement.md, chosen there from Lee's frame, the elastica and the arch.
  static constexpr double default_tolerance = 0.015;
  /// Default minimum child length as a fraction of the run file's element (5 levels of halving).
  static constexpr double default_min_fraction = 1.0 / 32.0;

  bool enabled = false;
  double tolerance = default_tolerance;
  double min_length = 0.0;  ///< absolute; children shorter than this are never made

  /// Whether an element of initial length L may split into halves.
  bool may_split(double L) const { return enabled && 0.5 * L >= min_length * (1.0 - 1e-9); }
};

/// Declares `geometric_refinement` (any: true/false or {tolerance, min_length}).
void add_geometric_refinement_param(ParamSchema& schema);

/// The element's `geometric_refinement` for a run-file element of initial length L; fails
/// (InputError with the key's position) on a bad value.
GeometricRefinement geometric_refinement(const ParamSet& params, double L);

/// "geometric refinement (indicator 0.0312 > tolerance 0.02): split into halves of length 60
/// (axial misfit 1.2e-05 of the length)" for progress.log; `misfit` the largest relative
/// correction of a half's chord length (quartic2d_part), left out when negative.
std::string geometric_split_note(double indicator, double tolerance, double half_length,
                                 double misfit = -1.0);

/// The indicator of the state it was last computed for, kept so that the report of the
/// converged state (after commit) reuses what refine() computed for it at the trial instead
/// of computing it again. `Key` identifies the state exactly (operator==, bitwise).
template <class Key, class Value>
class IndicatorMemo {
 public:
  /// The value for `key`, computed by `compute()` unless it was the last one asked for.
  template <class Compute>
  const Value& get(const Key& key, Compute&& compute) const {
    if (!(valid_ && key_ == key)) {
      value_ = std::forward<Compute>(compute)();
      key_ = key;
      valid_ = true;
    }
    return value_;
  }

 private:
  mutable Key key_{};
  mutable Value value_{};
  mutable bool valid_ = false;
};

/// The reason a geometric split gives the kernel (Refinement::reason).
inline constexpr const char* kGeometricReason = "geometric";

}  // namespace chord::beam
