// The geometric error indicator of the 3D elastic quartic (docs/geometric-refinement.md, 3D):
// the halves' full 3D chord states as the 3D split builds them (quartic3d_subdivision.hpp)
// and the energy released by freeing the new node, with the 3D element's own chord system.

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <chord/errors.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/quartic3d_geometric.hpp>
#include <chord_beam/quartic3d_subdivision.hpp>
#include <cmath>
#include <limits>

namespace chord::beam {

namespace {

using Matrix6d6 = Eigen::Matrix<double, 6, 6>;

Quartic3dIndicator infinite() {
  Quartic3dIndicator out;
  out.eta = out.released_energy = out.field_eta = std::numeric_limits<double>::infinity();
  return out;
}

/// Global end forces and tangent (12, at zero increment) of one half [xa, xb] of `parent`.
struct HalfResponse {
  Vector12d force;
  Matrix12d tangent;
};

/// The half over [xa, xb] between deflected points ca, cb with end triads tri_a, tri_b and
/// the twist over its span, carrying the parent's axial force F: its chord state is the
/// split's (Quartic3dSubdivision::child_state); its chord elongation is corrected by a
/// misfit (Newton on F_half = F, as the 2D estimate's quartic2d_part: the new node's axial
/// position is only second-order exact, eq. 2.19).
HalfResponse half_response(const Quartic3dSubdivision& parent, const BeamSection3d& section,
                           double F, double xa, double xb, const Triad3d& tri_a,
                           const Triad3d& tri_b, const Eigen::Vector3d& ca,
                           const Eigen::Vector3d& cb, double twist) {
  const QuarticChild3d g = parent.child(xa, xb);
  const double lc = g.chord.initial_length();
  Quartic3d law(section, lc, g.imperfection);
  law.start_from(parent.part_midside(g, xa, xb));
  const ChildChordState3d s = parent.child_state(tri_a, tri_b, ca, cb, xa, xb, lc, twist);
  Chord3d chord = g.chord;
  chord.set_committed(s.chord, s.y, s.q);
  const Chord3dState st = chord.evaluate(Vector12d::Zero(), true);
  Vector6d q = st.q;
  const double tolerance =
      1e-8 * (std::abs(F) + (section.EIy + section.EIz) / (lc * lc)) + 1e-11 * section.EA;
  for (int it = 0;; ++it) {
    const ChordResponse3d r = law.evaluate(q, true);
    const double residual = r.force(Chord3dIndex::delta) - F;
    if (std::abs(residual) <= tolerance || it == QuarticIteration::max_iterations) {
      if (!(std::abs(residual) <= 1e3 * tolerance))
        throw SolutionError("geometric indicator: no half state carrying the member's axial force");
      return {st.global_force(r.force), st.global_tangent(r.force, r.tangent)};
    }
    const double k = r.tangent(Chord3dIndex::delta, Chord3dIndex::delta);
    if (!(k > 0.0))
      throw SolutionError("geometric indicator: no half state carrying the member's axial force");
    q(Chord3dIndex::delta) -= residual / k;
  }
}

}  // namespace

Quartic3dIndicator quartic3d_geometric_indicator(const Quartic3d& quartic, const Vector6d& q,
                                                 const Eigen::Vector2d& t) {
  const BeamSection3d& s = quartic.section();
  const double L = quartic.length();
  Quartic3d::Vector8d q8;
  q8 << q, t;
  const double eps = quartic.axial_strain(q8);
  const double U = 0.5 * s.EA * L * eps * eps + 0.5 * q8.dot(quartic.bending_stiffness() * q8);
  // The parent along its own chord: end 1 at the origin, the initial chord on the x axis
  // with local y = Y; currently the chord (L + Δ, 0, 0), end 1's y = Y and end 2's turned by
  // the twist φ about it (eq. 2.10.c). Its state is then (θ, Δ, φ, t) alone: the estimate
  // does not depend on where the member is or how far it has turned.
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero(), end(L, 0.0, 0.0);
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  const double phi = q(Chord3dIndex::twist);
  Chord3d axis(origin, end, Y);
  axis.set_committed({L + q(Chord3dIndex::delta), 0.0, 0.0},
                     {Y, std::cos(phi) * Y + std::sin(phi) * Z}, q);
  Vector d1 = Vector::Zero(6), d2 = Vector::Zero(6);
  d2(0) = q(Chord3dIndex::delta);
  d2(3) = phi;
  try {
    const Quartic3dSubdivision parent(origin, end, Y, axis, quartic, q, t, d1, d2);
    const double F = s.EA * eps;
    const Triad3d tri1 = parent.end_triad(0), tri2 = parent.end_triad(1);
    const Triad3d mid = parent.triad_at(0.0);
    const Eigen::Vector3d pc = parent.current_point(0.0);
    const HalfResponse a = half_response(parent, s, F, -0.5 * L, 0.0, tri1, mid,
                                         parent.end_position(0), pc, 0.5 * phi);
    const HalfResponse b =
        half_response(parent, s, F, 0.0, 0.5 * L, mid, tri2, pc, parent.end_position(1), 0.5 * phi);
    // What one quartic cannot represent: the halves' resistance at the new node (forces and
    // moments conjugate to its translations and rotation vector). Released with the ends
    // held, the node moves by K⁻¹ R (first order) and releases ΔU_node = ½ Rᵀ K⁻¹ R.
    const Vector6d R = a.force.tail<6>() + b.force.head<6>();
    const Matrix6d6 K = a.tangent.bottomRightCorner<6, 6>() + b.tangent.topLeftCorner<6, 6>();
    const Eigen::LDLT<Matrix6d6> node(0.5 * (K + K.transpose()));
    if (node.info() != Eigen::Success || !(node.vectorD().array() > 0.0).all()) return infinite();
    const Vector6d release = -node.solve(R);
    // The pair's end forces after the release against the parent's, as chord forces Δf
    // (least squares on ΔF = T Δf: both sets are self-equilibrated, the residual is the
    // release's second order), and the end displacements one quartic misses under them,
    // k⁻¹ Δf (k its condensed chord tangent, eq. 2.29): ΔU_end = ½ Δfᵀ k⁻¹ Δf.
    Vector12d ends;
    ends << a.force.head<6>() + a.tangent.topRightCorner<6, 6>() * release,
        b.force.tail<6>() + b.tangent.bottomLeftCorner<6, 6>() * release;
    const Chord3dState st = axis.evaluate(Vector12d::Zero(), false);
    const Vector12d dF = ends - st.global_force(quartic.forces(q8).head<6>());
    const Vector6d df = (st.T.transpose() * st.T).ldlt().solve(st.T.transpose() * dF);
    const Quartic3d::Matrix8d k8 = quartic.tangent(q8);
    const Matrix6d6 k = k8.topLeftCorner<6, 6>() - k8.topRightCorner<6, 2>() *
                                                       k8.bottomRightCorner<2, 2>().inverse() *
                                                       k8.bottomLeftCorner<2, 6>();
    // A member beyond a pinned Euler load of its own (a slender plane under compression,
    // held by the frame) has an indefinite k: its modes are weighted by |λ| (the energy norm
    // of |k|), and a force error along a mode near λ = 0 is amplified, as a member near its
    // own buckling amplifies it.
    const Eigen::SelfAdjointEigenSolver<Matrix6d6> modes(0.5 * (k + k.transpose()));
    if (modes.info() != Eigen::Success) return infinite();
    const Vector6d along = modes.eigenvectors().transpose() * df;
    double dU = 0.0;
    for (int i = 0; i < 6; ++i) dU += 0.5 * along(i) * along(i) / std::abs(modes.eigenvalues()(i));
    const double floor = U + energy_floor(s.EA, L);
    Quartic3dIndicator out;
    out.strain_energy = U;
    out.released_energy = dU;
    out.eta = std::sqrt(dU / floor);
    out.field_eta = std::sqrt(std::max(0.0, -0.5 * R.dot(release)) / floor);
    if (!std::isfinite(out.eta) || !std::isfinite(out.field_eta)) return infinite();
    return out;
  } catch (const SolutionError&) {
    return infinite();  // the halves cannot take this state: far beyond the range
  }
}

}  // namespace chord::beam
