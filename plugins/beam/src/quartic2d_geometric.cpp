#include <Eigen/Cholesky>
#include <chord/errors.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/quartic2d_geometric.hpp>
#include <cmath>
#include <limits>

namespace chord::beam {

double quartic2d_strain_energy(const Quartic2d& quartic, const Quartic2d::Vector4d& q4) {
  const double eps = quartic.axial_strain(q4);
  return 0.5 * quartic.section().EA * quartic.length() * eps * eps +
         0.5 * q4.dot(quartic.bending_stiffness() * q4);
}

template <int N>
QuarticIndicator energy_indicator(const Eigen::Matrix<double, N, 1>& R,
                                  const Eigen::Matrix<double, N, N>& K, double U, double floor) {
  QuarticIndicator out;
  out.strain_energy = U;
  const Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(K);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all()) {
    out.eta = out.released_energy = std::numeric_limits<double>::infinity();
    return out;
  }
  out.released_energy = 0.5 * R.dot(ldlt.solve(R));
  out.eta = std::sqrt(std::max(0.0, out.released_energy) / (U + floor));
  return out;
}

template QuarticIndicator energy_indicator<3>(const Eigen::Matrix<double, 3, 1>&,
                                              const Eigen::Matrix<double, 3, 3>&, double, double);

double energy_floor(double EA, double L) { return 0.5 * EA * L * 1e-20; }

namespace {

/// A part's loads along the indicator's chord: global ones turned by −angle.
std::vector<MemberLoad> turned(std::vector<MemberLoad> loads, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (MemberLoad& m : loads) {
    if (m.local_axes) continue;
    const Eigen::Vector2d v = m.value.head<2>();
    m.value.head<2>() = Eigen::Vector2d(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
  }
  return loads;
}

/// Global forces (and tangent) of a part under its member loads at u; returns its chord
/// forces (M1, M2, F).
Eigen::Vector3d loaded_part(const Chord2d& chord, const Quartic2d& law,
                            const std::vector<MemberLoad>& loads, const Vector& scales,
                            const Vector6d& u, Vector6d& force, Matrix6d* tangent) {
  BeamElement2d<Quartic2d> part({0, 1}, chord, law);
  for (const MemberLoad& m : loads) part.add_member_load(m);
  const Vector rate = Vector::Zero(scales.size());
  Vector6d load_rate;
  part.compute_loaded(u, tangent != nullptr, force, tangent, MemberLoadScales{scales, rate},
                      load_rate);
  return part.trial_chord_force();
}

/// The pair estimate of both indicators: the element along its own chord (end 1 at the
/// origin, the chord on the x axis, end 2 displaced by Δ along it: the end rotations are
/// then θ1, θ2, eq. 2.1), the new node on its deflected shape, each half's global forces f
/// and tangent k from half(xa, xb, parent, F, u, f, k), F the parent's axial force.
template <class Half, class Whole>
QuarticIndicator pair_estimate(const Quartic2d& quartic, const Eigen::Vector3d& q, double t,
                               const Half& half, const Whole& whole) {
  const double L = quartic.length();
  const Chord2d axis(Eigen::Vector2d::Zero(), Eigen::Vector2d(L, 0.0));
  Vector6d u;
  u << 0.0, 0.0, q(0), q(2), 0.0, q(1);
  const Chord2dState st = axis.state(u, 0.0);
  const Quartic2dSubdivision parent(Eigen::Vector2d::Zero(), axis, quartic, q, t, st,
                                    Eigen::Vector2d::Zero());
  const Eigen::Vector3d dm = parent.node_displacement(0.0);
  const double Fp = quartic.section().EA * quartic.axial_strain({q(0), q(1), q(2), t});
  Vector6d fa, fb, ua, ub;
  Matrix6d ka, kb;
  ua << u.head<3>(), dm;
  ub << dm, u.tail<3>();
  try {
    half(-0.5 * L, 0.0, parent, Fp, ua, fa, ka);
    half(0.0, 0.5 * L, parent, Fp, ub, fb, kb);
  } catch (const SolutionError&) {
    // The halves cannot take this state (their t does not converge): far beyond the range.
    QuarticIndicator out;
    out.eta = out.released_energy = std::numeric_limits<double>::infinity();
    return out;
  }
  const Eigen::Vector3d R = fa.tail<3>() + fb.head<3>();
  const Eigen::Matrix3d K = ka.bottomRightCorner<3, 3>() + kb.topLeftCorner<3, 3>();
  QuarticIndicator out =
      energy_indicator<3>(R, K, quartic2d_strain_energy(quartic, {q(0), q(1), q(2), t}),
                          energy_floor(quartic.section().EA, L));
  if (!std::isfinite(out.eta)) {
    out.end_force_change.setConstant(std::numeric_limits<double>::infinity());
    return out;
  }
  // The new node released with the ends held (it moves by −K⁻¹R): the pair's end forces,
  // less the element's own at the same end displacements.
  const Eigen::Vector3d d = -K.ldlt().solve(R);
  Vector6d ends;
  ends << fa.head<3>() + ka.topRightCorner<3, 3>() * d,
      fb.tail<3>() + kb.bottomLeftCorner<3, 3>() * d;
  out.end_force_change = ends - whole(st, u);
  return out;
}

}  // namespace

QuarticIndicator quartic2d_geometric_indicator(const Quartic2d& quartic, const Eigen::Vector3d& q,
                                               double t) {
  return pair_estimate(
      quartic, q, t,
      [&](double xa, double xb, const Quartic2dSubdivision& parent, double F, const Vector6d& uc,
          Vector6d& f, Matrix6d& k) {
        const QuarticPart2d part = quartic2d_part(parent, quartic.section(), F, xa, xb, uc, 0.0);
        const Chord2dState sc = part.chord.state(uc, 0.0);
        const ChordResponse2d r = part.law.evaluate(sc.q, true);
        f = sc.global_force(r.force);
        k = sc.global_tangent(r.force, r.tangent);
      },
      [&](const Chord2dState& st, const Vector6d&) {
        return Vector6d(st.global_force(quartic.forces({q(0), q(1), q(2), t}).head<3>()));
      });
}

QuarticIndicator quartic2d_geometric_indicator(const Quartic2d& quartic, const Eigen::Vector3d& q,
                                               double t, const IndicatorLoads2d& loads) {
  // No loads, or no scales yet (before the first loaded trial): the unloaded indicator.
  if (loads.loads == nullptr || loads.loads->empty() || loads.scales.size() == 0)
    return quartic2d_geometric_indicator(quartic, q, t);
  // Each half with its stretch of the loads.
  const double L = quartic.length();
  return pair_estimate(
      quartic, q, t,
      [&](double xa, double xb, const Quartic2dSubdivision& parent, double F, const Vector6d& uc,
          Vector6d& f, Matrix6d& k) {
        const std::vector<MemberLoad> own =
            turned(loads.loads->stretch(xa / L + 0.5, xb / L + 0.5), loads.chord_angle);
        const QuarticPart2d part =
            quartic2d_part(parent, quartic.section(), F, xa, xb, uc, 0.0, &own, &loads.scales);
        loaded_part(part.chord, part.law, own, loads.scales, uc, f, &k);
      },
      [&](const Chord2dState& st, const Vector6d& u) {
        const std::vector<MemberLoad> all =
            turned(loads.loads->stretch(0.0, 1.0), loads.chord_angle);
        Quartic2d law = quartic;
        law.start_from(t);
        Vector6d f;
        loaded_part(Chord2d(Eigen::Vector2d::Zero(), Eigen::Vector2d(L, 0.0)), law, all,
                    loads.scales, u, f, nullptr);
        (void)st;
        return f;
      });
}

bool geometric_split_2d(const GeometricRefinement& g, RefinementContext& ctx,
                        const std::vector<int>& nodes, const QuarticIndicator& indicator,
                        double angle, double& share) {
  share = -1.0;
  if (g.goal == GeometricRefinement::Goal::none) return indicator.eta > g.tolerance;
  share = limit_load_share(ctx, nodes, global_end_force_change(indicator, angle));
  return g.splits(indicator.eta, share);
}

std::string geometric_split_note_2d(const GeometricRefinement& g, double eta, double share,
                                    double half_length, double misfit) {
  return g.goal == GeometricRefinement::Goal::none
             ? geometric_split_note(eta, g.tolerance, half_length, misfit)
             : goal_split_note(g, eta, share, half_length, misfit);
}

Vector6d global_end_force_change(const QuarticIndicator& indicator, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Vector6d out = indicator.end_force_change;
  for (int end = 0; end < 2; ++end) {
    const double x = out(3 * end), y = out(3 * end + 1);
    out(3 * end) = c * x - s * y;
    out(3 * end + 1) = s * x + c * y;
  }
  return out;
}

}  // namespace chord::beam

namespace chord::beam {

QuarticPart2d quartic2d_part(const Quartic2dSubdivision& parent, const BeamSection2d& section,
                             double F, double xa, double xb, const Vector6d& u,
                             double reference_rotation, const std::vector<MemberLoad>* loads,
                             const Vector* scales) {
  const QuarticChild2d g = parent.child(xa, xb);
  const double Lc = g.chord.length();
  const double t0 = quartic2d_part_midside(parent, g, xa, xb);
  const Eigen::Vector2d pa = g.start, pb = parent.initial_point(xb);
  auto law_of = [&](double length) {
    Quartic2d law(section, length, quartic2d_imperfection(length, g.offsets));
    law.start_from(t0);
    return law;
  };
  const Chord2dState geometric = g.chord.state(u, reference_rotation);
  // First guess: the length at which the part's strain (eq. 2.20, t of T = 0 without axial
  // force) is F/EA; then Newton on F_part(L') − F, dF/dL' = −∂F/∂Δ.
  const Quartic2d first = law_of(Lc);
  const double t_linear = Lc * (geometric.q(0) - geometric.q(1)) / 8.0;
  double length =
      geometric.length -
      Lc * (F / section.EA - first.axial_strain({geometric.q(0), geometric.q(1), 0.0, t_linear}));
  // Converged when F is within what t's own tolerance (1e-10 relative) lets it resolve.
  const double tolerance = 1e-8 * (std::abs(F) + section.EI / (Lc * Lc)) + 1e-11 * section.EA;
  for (int it = 0;; ++it) {
    const Quartic2d law = law_of(length);
    const Chord2d chord(pa, pb, length - Lc);
    const Chord2dState st = chord.state(u, reference_rotation);
    const ChordResponse2d r = law.evaluate(st.q, true);
    // Under member loads the axial force is the loaded part's (the derivative the unloaded
    // one's: the loads hardly change the axial stiffness).
    double axial = r.force(2);
    if (loads != nullptr && !loads->empty()) {
      Vector6d f;
      axial = loaded_part(chord, law, *loads, *scales, u, f, nullptr)(2);
    }
    const double residual = axial - F;
    if (std::abs(residual) <= tolerance || it == QuarticIteration::max_iterations) {
      if (!(std::abs(residual) <= 1e3 * tolerance))
        throw SolutionError("subdivision: no state of a part carrying the member's axial force");
      return {pa, chord, law, length - Lc};
    }
    if (!(r.tangent(2, 2) > 0.0))
      throw SolutionError("subdivision: no state of a part carrying the member's axial force");
    length += residual / r.tangent(2, 2);
  }
}

double quartic2d_part_midside(const Quartic2dSubdivision& parent, const QuarticChild2d& part,
                              double xa, double xb) {
  const Eigen::Vector2d pa = parent.current_point(xa), pb = parent.current_point(xb);
  const Eigen::Vector2d e = (pb - pa).normalized(), n(-e.y(), e.x());
  return (parent.current_point(0.5 * (xa + xb)) - 0.5 * (pa + pb)).dot(n) - part.imperfection.t;
}

Eigen::Vector3d hermite_midpoint_2d(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                    const Eigen::Vector2d& along, double length) {
  const Eigen::Vector2d normal(-along.y(), along.x());
  const double w1 = a1.head<2>().dot(normal), w2 = a2.head<2>().dot(normal);
  const double axial = 0.5 * (a1.head<2>() + a2.head<2>()).dot(along);
  // Hermite cubic at ξ = 1/2: w = (w1 + w2)/2 + L(ω1 − ω2)/8, w' = 3(w2 − w1)/(2L) − (ω1 + ω2)/4.
  const double w = 0.5 * (w1 + w2) + length * (a1(2) - a2(2)) / 8.0;
  const double rate = 1.5 * (w2 - w1) / length - 0.25 * (a1(2) + a2(2));
  Eigen::Vector3d out;
  out << axial * along + w * normal, rate;
  return out;
}

}  // namespace chord::beam
