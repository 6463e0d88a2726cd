#pragma once
/// \file geometric_refinement.hpp
/// Geometric adaptivity of the quartic elements (docs/geometric-refinement.md): the run-file
/// key `geometric_refinement` (true, or {tolerance, min_length}) and what it means for one
/// element: split into halves when the error indicator of its converged state exceeds the
/// tolerance, as long as the halves are no shorter than the minimum length.

#include <Eigen/Core>
#include <chord/element.hpp>
#include <chord/params.hpp>
#include <string>
#include <utility>
#include <vector>

namespace chord::beam {

struct GeometricRefinement {
  /// Indicator above which an element splits: the relative energy-norm error estimate of
  /// docs/geometric-refinement.md, chosen there from Lee's frame, the elastica and the arch.
  static constexpr double default_tolerance = 0.015;
  /// Default minimum child length as a fraction of the run file's element (5 levels of halving).
  static constexpr double default_min_fraction = 1.0 / 32.0;

  /// The limit-load goal (docs/geometric-refinement.md, "The limit-load goal"): the share
  /// above which an element splits, and the looser η that still guards the formulation's
  /// range (after the limit, and where the kernel offers no mode), both chosen there from
  /// Lee's frame, the arch and the elastica.
  static constexpr double default_goal_tolerance = 2e-3;
  static constexpr double default_range_tolerance = 0.04;

  enum class Goal { none, limit_load };

  bool enabled = false;
  double tolerance = default_tolerance;  ///< η above which an element splits
  double min_length = 0.0;               ///< absolute; children shorter than this are never made
  Goal goal = Goal::none;
  double goal_tolerance = default_goal_tolerance;  ///< limit-load share above which it splits

  /// Whether an element of initial length L may split into halves.
  bool may_split(double L) const { return enabled && 0.5 * L >= min_length * (1.0 - 1e-9); }
  /// Whether an element with indicator `eta` and limit-load share `share` (negative: no
  /// goal or no mode offered) splits.
  bool splits(double eta, double share) const {
    return eta > tolerance || (goal == Goal::limit_load && share > goal_tolerance);
  }
};

/// The limit-load share of an element (docs/geometric-refinement.md): |φ_eᵀ Δf_e|, φ_e the
/// kernel's critical mode on the element's `nodes` (2D: ux uy rz per node, scaled so that
/// λ·φᵀp = 1) and Δf_e the split's end-force change in global axes: the relative change of
/// the limit load the split would make. Negative when the kernel offers no mode; +∞ when the
/// change is not finite (η infinite).
double limit_load_share(RefinementContext& ctx, const std::vector<int>& nodes,
                        const Eigen::Matrix<double, 6, 1>& global_change);

/// Declares `geometric_refinement` (any: true/false or {tolerance, min_length}).
void add_geometric_refinement_param(ParamSchema& schema);

/// The element's `geometric_refinement` for a run-file element of initial length L; fails
/// (InputError with the key's position) on a bad value.
GeometricRefinement geometric_refinement(const ParamSet& params, double L);
/// The same for a 3D element: the limit-load goal is 2D only (InputError when asked for).
GeometricRefinement geometric_refinement_3d(const ParamSet& params, double L);

/// "geometric refinement (indicator 0.0312 > tolerance 0.02): split into halves of length 60
/// (axial misfit 1.2e-05 of the length)" for progress.log; `misfit` the largest relative
/// correction of a half's chord length (quartic2d_part), left out when negative.
std::string geometric_split_note(double indicator, double tolerance, double half_length,
                                 double misfit = -1.0);
/// The note of a split under the limit-load goal: as above, with the share and its tolerance
/// ("geometric refinement (limit-load share 0.0021 > 0.001, indicator 0.0162): split ...").
std::string goal_split_note(const GeometricRefinement& g, double indicator, double share,
                            double half_length, double misfit = -1.0);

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
