#pragma once
/// \file quartic3d_geometric.hpp
/// The geometric error indicator of the 3D elastic quartic (docs/geometric-refinement.md, 3D).
/// The element is seen along its own chord; the two halves a split would make take their full
/// 3D chord states from the deflected shape exactly as the 3D split does
/// (quartic3d_subdivision.hpp: the new node on the deflected shape, its triad from the shape's
/// tangent and the interpolated twist, each half's chord displacements from the triads), each
/// carrying the member's axial force. R, the halves' resistance at the new node (3 forces, 3
/// moments), and K, their 6 × 6 tangent there (both planes, torsion, axial and the chord
/// system's coupling, eq. 2.14), give the node's release K⁻¹R with the ends held. The
/// indicator measures what that changes at the member's ends: the pair's end forces after
/// the release less the parent's, as chord forces Δf, and the end displacements one quartic
/// misses under them, ΔU = ½ Δfᵀ k⁻¹ Δf (k the quartic's condensed chord tangent);
/// η = √(ΔU / U), U the 3D strain energy. (The 2D estimate's ½ RᵀK⁻¹R, the field's error,
/// is kept as `field_eta`: under a large axial force it is dominated by the quartic's
/// interior moment field, which its end forces do not share.)

#include <Eigen/Core>
#include <chord_beam/quartic2d_geometric.hpp>
#include <chord_beam/quartic3d.hpp>

namespace chord::beam {

/// eta: the end-response estimate above (released_energy its ΔU); field_eta: √(½RᵀK⁻¹R / U).
struct Quartic3dIndicator : QuarticIndicator {
  double field_eta = 0.0;
};

/// The indicator of `quartic` at chord displacements q = (θ1y, θ1z, θ2y, θ2z, Δ, φ) and
/// mid-sides t = (ty, tz).
Quartic3dIndicator quartic3d_geometric_indicator(const Quartic3d& quartic, const Vector6d& q,
                                                 const Eigen::Vector2d& t);

}  // namespace chord::beam
