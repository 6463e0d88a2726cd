#pragma once
/// \file quartic2d_geometric.hpp
/// The geometric error indicator of the 2D elastic quartic (docs/geometric-refinement.md):
/// a hierarchical estimate. The element's converged state (θ1, θ2, Δ, t) is seen along its
/// own chord; the two halves that a split would make take their state from the deflected
/// shape exactly as subdivision does (thesis 3.4.2.2: the new node on the deflected shape
/// with the axial displacement of eq. 2.19, the halves' imperfections from the initial
/// shape). The halves' resistance at the new node, R, is what one quartic could not
/// represent; freeing that node with the ends held releases the energy ΔU = ½ Rᵀ K⁻¹ R
/// (K the halves' tangent there), and the indicator is η = √(ΔU / U), U the element's strain
/// energy (½ EA L ε² + ½ EI ∫ v''², eq. 2.25): the relative energy-norm error of the one
/// quartic against the pair. η = 0 whenever the quartic's field is exact for the pair (small
/// displacements without axial force: the cubic), so linear runs never refine.

#include <Eigen/Core>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/member_loads2d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <string>
#include <vector>

namespace chord::beam {

struct QuarticIndicator {
  double eta = 0.0;              ///< √(ΔU/U); +∞ when K is not positive definite
  double strain_energy = 0.0;    ///< U of the element
  double released_energy = 0.0;  ///< ΔU = ½ Rᵀ K⁻¹ R
  /// The pair's end forces after the new node is released (ends held), less the element's:
  /// what a split changes in the forces the structure sees (the limit-load goal), in axes
  /// along the element's current chord (x from end 1 to end 2), (X1, Y1, M1, X2, Y2, M2).
  /// Not finite when η is not.
  Vector6d end_force_change = Vector6d::Zero();
};

/// The end-force change of an indicator in global axes, the current chord at `angle`.
Vector6d global_end_force_change(const QuarticIndicator& indicator, double angle);

/// Whether a 2D element splits (docs/geometric-refinement.md): η above the tolerance, or,
/// with the limit-load goal, its limit-load share (limit_load_share, the element's `nodes`,
/// its current chord at `angle`) above the goal's tolerance. `share` receives the share
/// (negative: no goal, or no mode offered).
bool geometric_split_2d(const GeometricRefinement& g, RefinementContext& ctx,
                        const std::vector<int>& nodes, const QuarticIndicator& indicator,
                        double angle, double& share);

/// The progress.log note of a 2D geometric split: geometric_split_note, or with the goal
/// goal_split_note.
std::string geometric_split_note_2d(const GeometricRefinement& g, double eta, double share,
                                    double half_length, double misfit = -1.0);

/// Strain energy ½ EA L ε² + ½ q4ᵀ Kb q4 of a quartic at q4 = (θ1, θ2, Δ, t) (eq. 2.25).
double quartic2d_strain_energy(const Quartic2d& quartic, const Quartic2d::Vector4d& q4);

/// The indicator of `quartic` at chord displacements q = (θ1, θ2, Δ) and mid-side t.
QuarticIndicator quartic2d_geometric_indicator(const Quartic2d& quartic, const Eigen::Vector3d& q,
                                               double t);

/// The member loads of an element as the indicator sees them (member_loads2d.hpp): the
/// element's loads, their scales at the converged trial, and the angle of its current chord
/// (the indicator works along that chord, so loads in global axes are turned by −angle).
struct IndicatorLoads2d {
  const MemberLoads2d* loads = nullptr;
  Vector scales;
  double chord_angle = 0.0;
};

/// The indicator of a loaded element: as above, the halves carrying their stretch of the
/// loads (their quartics with their span loads, their R with the loads' equivalent forces at
/// the new node). Without loads, the unloaded indicator.
QuarticIndicator quartic2d_geometric_indicator(const Quartic2d& quartic, const Eigen::Vector3d& q,
                                               double t, const IndicatorLoads2d& loads);

/// √(ΔU/(U + floor)) from R and K at the new node (K not positive definite: +∞).
template <int N>
QuarticIndicator energy_indicator(const Eigen::Matrix<double, N, 1>& R,
                                  const Eigen::Matrix<double, N, N>& K, double U, double floor);

/// The energy below which a state's indicator is round-off: ½ EA L (1e-10)², an axial strain
/// of 1e-10 (an unloaded member's R and U are both round-off, and so would be their ratio).
double energy_floor(double EA, double L);

}  // namespace chord::beam

namespace chord::beam {

/// A part [xa, xb] of a subdivided member at the last equilibrium: end 1's initial position,
/// the initial chord and the quartic (its t started from the parent's shape).
struct QuarticPart2d {
  Eigen::Vector2d start;
  Chord2d chord;
  Quartic2d law;
  double misfit = 0.0;  ///< the chord's length less the one between the initial shape's points
};

/// The part [xa, xb] of `parent` at its end displacements u (global, the part's two nodes,
/// from the deflected shape), carrying the member's axial force F. The part's chord length
/// from the new nodes' positions is only as exact as the parent's axial displacement (eq.
/// 2.19, second order in the rotations); in a member of large EA·L²/EI the fourth-order
/// remainder would load the part axially by many Euler loads. So the part's initial chord
/// length is corrected (along the chord between the initial shape's points, by `misfit`:
/// about L·θ⁴/8 for chord-relative rotations θ) until the part carries F at u (Newton).
/// Throws SolutionError when no such state is found. `loads` (optional, with their `scales`):
/// the part's member loads, in the axes of u; the part then carries F under them.
QuarticPart2d quartic2d_part(const Quartic2dSubdivision& parent, const BeamSection2d& section,
                             double F, double xa, double xb, const Vector6d& u,
                             double reference_rotation,
                             const std::vector<MemberLoad>* loads = nullptr,
                             const Vector* scales = nullptr);

/// The mid-side displacement t of a part [xa, xb] of `parent` (geometry `part`, from
/// parent.child(xa, xb)) at the parent's deflected shape: the offset of the shape's point at
/// the part's middle from the part's current chord, less the part's imperfection there. The
/// part's own solution for t starts from it (Quartic2d::start_from).
double quartic2d_part_midside(const Quartic2dSubdivision& parent, const QuarticChild2d& part,
                              double xa, double xb);

/// Velocities (or accelerations) (ẋ, ẏ, θ̇) of a new node at the middle of a member from
/// those of its ends, a1 and a2: the cubic (Hermite) interpolation of the transverse rate
/// along the current chord (direction `along`, length `length`) and linear axial rate, as the
/// member's deflected shape moves at the last equilibrium.
Eigen::Vector3d hermite_midpoint_2d(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                    const Eigen::Vector2d& along, double length);

}  // namespace chord::beam
