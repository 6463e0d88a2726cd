// The 3D elastic quartic beam-column (thesis 2.3; docs/derivations/chord3d.md): per-plane
// agreement with the 2D quartic, cubic stiffness at F = 0, pinned-strut buckling per
// plane, the condensed chord tangent and the full global tangent (eq. 2.14) against
// finite differences at large-rotation states.

#include <chord/errors.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic3d.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using chord::beam::BeamSection3d;
using chord::beam::Chord3d;
using chord::beam::Chord3dIndex;
using chord::beam::Chord3dState;
using chord::beam::ChordResponse3d;
using chord::beam::Matrix12d;
using chord::beam::Matrix6d;
using chord::beam::Quartic2d;
using chord::beam::Quartic3d;
using chord::beam::QuarticImperfection3d;
using chord::beam::QuarticShape2d;
using chord::beam::Vector12d;
using chord::beam::Vector6d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr int kY1 = Chord3dIndex::theta1y, kZ1 = Chord3dIndex::theta1z;
constexpr int kY2 = Chord3dIndex::theta2y, kZ2 = Chord3dIndex::theta2z;
constexpr int kD = Chord3dIndex::delta, kT = Chord3dIndex::twist;

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-300);
}

const BeamSection3d kSection{120.0, 1.7, 2.9, 1.3};  // EA, EIy, EIz, GJ

QuarticImperfection3d some_imperfection(double L) {
  return chord::beam::quartic3d_imperfection(L, {0.004 * L, 0.006 * L, 0.003 * L},
                                             {-0.002 * L, 0.005 * L, 0.001 * L});
}

TEST(Quartic3d, ImperfectionThroughOffsets) {
  const double L = 3.0;
  const QuarticImperfection3d imp = some_imperfection(L);
  const double ys[3] = {0.004 * L, 0.006 * L, 0.003 * L},
               zs[3] = {-0.002 * L, 0.005 * L, 0.001 * L};
  for (int i = 0; i < 3; ++i) {
    const double x = (0.25 * (i + 1) - 0.5) * L;
    EXPECT_NEAR(chord::beam::quartic2d_shape(L, imp.y, x), ys[i], 1e-15);
    EXPECT_NEAR(chord::beam::quartic2d_shape(L, imp.z, x), zs[i], 1e-15);
  }
  EXPECT_THROW(Quartic3d({1, 1, 1, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(Quartic3d({1, 0, 1, 1}, 1.0), std::invalid_argument);
  EXPECT_THROW(Quartic3d({1, 1, 1, 1}, 0.0), std::invalid_argument);
}

TEST(Quartic3d, CondensedStiffnessAtZeroAxialForce) {
  const double L = 2.5;
  const Quartic3d q(kSection, L);
  const ChordResponse3d r = q.evaluate(Vector6d::Zero());
  Matrix6d k = Matrix6d::Zero();
  const double ay = kSection.EIz / L, az = kSection.EIy / L;
  k(kY1, kY1) = k(kY2, kY2) = 4.0 * ay;
  k(kY1, kY2) = k(kY2, kY1) = 2.0 * ay;
  k(kZ1, kZ1) = k(kZ2, kZ2) = 4.0 * az;
  k(kZ1, kZ2) = k(kZ2, kZ1) = 2.0 * az;
  k(kD, kD) = kSection.EA / L;
  k(kT, kT) = kSection.GJ / L;
  EXPECT_LT((r.tangent - k).cwiseAbs().maxCoeff(), 1e-13 * k.norm());
  EXPECT_LT(r.force.norm(), 1e-15);
  // Linear torsion: T = GJ/L·φ, independent of bending and axial force.
  Vector6d qv = Vector6d::Zero();
  qv(kT) = 0.7;
  qv(kY1) = 0.02;
  qv(kD) = -0.01;
  EXPECT_NEAR(q.evaluate(qv).force(kT), kSection.GJ / L * 0.7, 1e-14);
}

// With bending in one plane only, the other plane stays straight and the element is the
// 2D quartic of that plane.
TEST(Quartic3d, BendingInOnePlaneEqualsQuartic2d) {
  const double L = 3.2;
  const QuarticImperfection3d full = some_imperfection(L);
  double worst = 0.0;
  for (int plane = 0; plane < 2; ++plane) {
    QuarticImperfection3d imp;
    (plane == 0 ? imp.y : imp.z) = plane == 0 ? full.y : full.z;
    const Quartic3d q3(kSection, L, imp);
    const double EI = plane == 0 ? kSection.EIz : kSection.EIy;
    const double EIo = plane == 0 ? kSection.EIy : kSection.EIz;
    Quartic2d q2({kSection.EA, EI}, L, plane == 0 ? imp.y : imp.z);
    const int i1 = plane == 0 ? kY1 : kZ1, i2 = plane == 0 ? kY2 : kZ2;
    const int o1 = plane == 0 ? kZ1 : kY1, o2 = plane == 0 ? kZ2 : kY2;
    for (const Eigen::Vector3d& c :
         {Eigen::Vector3d(0.05, -0.02, 0.003), Eigen::Vector3d(0.1, 0.08, -0.004),
          Eigen::Vector3d(-0.03, 0.06, -0.0002)}) {
      Vector6d qv = Vector6d::Zero();
      qv(i1) = c(0);
      qv(i2) = c(1);
      qv(kD) = c(2) * L;
      qv(kT) = 0.1;
      const ChordResponse3d r3 = q3.evaluate(qv);
      const auto r2 = q2.compute(Eigen::Vector3d(c(0), c(1), c(2) * L));
      const Eigen::Vector3d f3(r3.force(i1), r3.force(i2), r3.force(kD));
      worst = std::max(worst, rel_err(f3, r2.force));
      EXPECT_NEAR(r3.midside(plane), q2.trial_t(), 1e-14 * L);
      EXPECT_EQ(r3.midside(1 - plane), 0.0);
      EXPECT_EQ(r3.force(o1), 0.0);
      EXPECT_EQ(r3.force(o2), 0.0);
      const int idx[3] = {i1, i2, kD};
      Eigen::Matrix3d k3;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) k3(a, b) = r3.tangent(idx[a], idx[b]);
      worst = std::max(worst, rel_err(k3, r2.tangent));
      // The straight plane: the perfect quartic's condensed stiffness under F.
      const Eigen::Matrix2d ko = chord::beam::quartic2d_bending_stiffness(EIo, L, r3.force(kD));
      Eigen::Matrix2d k3o;
      k3o << r3.tangent(o1, o1), r3.tangent(o1, o2), r3.tangent(o2, o1), r3.tangent(o2, o2);
      worst = std::max(worst, rel_err(k3o, ko));
      // No coupling between the straight plane and the rest.
      for (int a : {i1, i2, kD, kT}) {
        EXPECT_EQ(r3.tangent(o1, a), 0.0);
        EXPECT_EQ(r3.tangent(o2, a), 0.0);
      }
    }
  }
  std::printf("one-plane bending vs 2D quartic: max rel. difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(Quartic3d, ChordTangentMatchesFiniteDifferences) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const double L = 2.7;
  const Quartic3d q(kSection, L, some_imperfection(L));
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    Vector6d qv;
    qv << 0.1 * d(rng), 0.1 * d(rng), 0.1 * d(rng), 0.1 * d(rng), 0.01 * L * d(rng), 0.5 * d(rng);
    const ChordResponse3d r = q.evaluate(qv);
    Matrix6d fd;
    for (int j = 0; j < 6; ++j) {
      const double h = (j == kD ? L : 1.0) * 1e-6;
      Vector6d p = qv, m = qv;
      p(j) += h;
      m(j) -= h;
      fd.col(j) = (q.evaluate(p, false).force - q.evaluate(m, false).force) / (2.0 * h);
    }
    worst = std::max(worst, rel_err(r.tangent, fd));
    EXPECT_LT(rel_err(r.tangent, r.tangent.transpose()), 1e-13);
    // The mid-side forces vanish at the solution (eq. 2.26).
    Quartic3d::Vector8d q8;
    q8 << qv, r.midside;
    const Quartic3d::Vector8d f8 = q.forces(q8);
    EXPECT_LT(f8.tail<2>().norm(), 1e-12 * f8.head<6>().norm());
  }
  std::printf("3D quartic condensed chord tangent vs FD: %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

// Smallest P with det(k(P)) = 0: scan, then bisect.
template <class F>
double first_singular_load(F det, double dp, double pmax) {
  double lo = 0.0, dlo = det(0.0);
  for (double p = dp; p <= pmax; p += dp) {
    const double dv = det(p);
    if ((dv > 0) != (dlo > 0)) {
      double hi = p;
      for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
        const double mid = 0.5 * (lo + hi), dm = det(mid);
        if ((dm > 0) == (dlo > 0))
          lo = mid, dlo = dm;
        else
          hi = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = p;
    dlo = dv;
  }
  return -1.0;
}

TEST(Quartic3d, PinnedStrutBucklingPerPlane) {
  // A pinned strut of one element: the symmetric mode θ2 = −θ1 of each plane has the
  // condensed stiffness k11 − k12; P_cr L²/EI = 90 − 2√1605 = 9.87510 (thesis 2.4.1).
  const double L = 4.0;
  const Quartic3d q(kSection, L);
  const double expected = 90.0 - 2.0 * std::sqrt(1605.0);
  for (int plane = 0; plane < 2; ++plane) {
    const double EI = plane == 0 ? kSection.EIz : kSection.EIy;
    const int i1 = plane == 0 ? kY1 : kZ1, i2 = plane == 0 ? kY2 : kZ2;
    auto k = [&](double P) {
      Vector6d qv = Vector6d::Zero();
      qv(kD) = -P * L / kSection.EA;
      const ChordResponse3d r = q.evaluate(qv);
      return r.tangent(i1, i1) - r.tangent(i1, i2);
    };
    const double p = first_singular_load(k, 0.05 * EI / (L * L), 20.0 * EI / (L * L));
    std::printf("pinned strut, plane %c: P_cr L²/EI = %.6f (expected %.6f)\n",
                plane == 0 ? 'y' : 'z', p * L * L / EI, expected);
    EXPECT_NEAR(p * L * L / EI, expected, 1e-8);
  }
}

TEST(Quartic3d, CommitAndRevertMidside) {
  const double L = 2.0;
  Quartic3d q(kSection, L, some_imperfection(L));
  Vector6d qv;
  qv << 0.05, -0.04, 0.02, 0.03, -0.001, 0.2;
  const ChordResponse3d r = q.compute(qv);
  EXPECT_EQ(q.trial_t(), r.midside);
  EXPECT_EQ(q.committed_t(), Eigen::Vector2d::Zero());
  q.revert();
  EXPECT_EQ(q.trial_t(), Eigen::Vector2d::Zero());
  q.compute(qv);
  q.commit();
  EXPECT_EQ(q.committed_t(), r.midside);
  // From the committed t, the same q converges at once to the same answer.
  const ChordResponse3d again = q.evaluate(qv);
  EXPECT_LT((again.force - r.force).norm(), 1e-13 * r.force.norm());
  std::vector<std::pair<std::string, double>> out;
  q.append_report(out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].first, "ty");
  EXPECT_EQ(out[1].second, r.midside(1));
  Vector6d bad = qv;
  bad(0) = std::nan("");
  EXPECT_THROW(q.evaluate(bad), chord::SolutionError);
}

// --- The element math as a 3D quartic element would call it -----------------------

Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  return scale * Vector3d(d(rng), d(rng), d(rng));
}

Vector3d random_unit(std::mt19937& rng) {
  for (;;) {
    const Vector3d v = random_vector(rng, 1.0);
    if (v.norm() > 0.2 && v.norm() < 1.0) return v.normalized();
  }
}

Vector12d random_increment(std::mt19937& rng, const Chord3d& c, double rot, double def) {
  const double L = c.initial_length();
  const Vector3d w = rot * random_unit(rng), p = random_vector(rng, 0.5 * L);
  const Matrix3d r = chord::beam::rotation_matrix(w);
  Vector12d u;
  u << p, w, p + (r - Matrix3d::Identity()) * c.committed_chord(), w;
  for (int e = 0; e < 2; ++e) {
    u.segment<3>(6 * e) += random_vector(rng, 0.2 * def * L);
    u.segment<3>(6 * e + 3) += random_vector(rng, def);
  }
  return u;
}

struct Element {
  Chord3d chord;
  Quartic3d law;

  struct Global {
    Vector12d force;
    Matrix12d stiffness;
  };
  Global compute(const Vector12d& u, bool want_tangent) const {
    const Chord3dState st = chord.evaluate(u, want_tangent);
    const ChordResponse3d r = law.evaluate(st.q, want_tangent);
    Global g{st.global_force(r.force), Matrix12d::Zero()};
    if (want_tangent) g.stiffness = st.global_tangent(r.force, r.tangent);
    return g;
  }
  void step(const Vector12d& u) {
    const Chord3dState& st = chord.trial(u, false);
    law.compute(st.q, false);
    chord.commit();
    law.commit();
  }
};

TEST(Quartic3d, GlobalTangentMatchesFiniteDifferencesAtLargeRotations) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> len(1.5, 4.0);
  double worst = 0.0, worst_sym = 0.0, max_bend = 0.0, max_twist = 0.0, max_rot = 0.0,
         min_geo = 1.0;
  for (int trial = 0; trial < 12; ++trial) {
    const Vector3d x1 = random_vector(rng, 2.0);
    const double L = len(rng);
    Element el{Chord3d(x1, x1 + L * random_unit(rng), random_unit(rng)),
               Quartic3d(kSection, L, some_imperfection(L))};
    for (int s = 0; s < 1 + trial % 3; ++s) el.step(random_increment(rng, el.chord, 1.4, 0.06));
    const Vector12d u = random_increment(rng, el.chord, 0.3 + 0.2 * trial, 0.06);
    const Element::Global g = el.compute(u, true);
    {
      const Chord3dState st = el.chord.evaluate(u, true);
      const ChordResponse3d r = el.law.evaluate(st.q);
      max_bend = std::max(max_bend, st.q.head<4>().cwiseAbs().maxCoeff());
      max_twist = std::max(max_twist, std::abs(st.q(kT)));
      max_rot = std::max({max_rot, u.segment<3>(3).norm(), u.segment<3>(9).norm()});
      min_geo = std::min(min_geo, st.geometric_stiffness(r.force).norm() / g.stiffness.norm());
    }
    Matrix12d fd;
    for (int j = 0; j < 12; ++j) {
      const double h = (j % 6 < 3 ? L : 1.0) * 1e-5;
      Vector12d up = u, um = u;
      up(j) += h;
      um(j) -= h;
      fd.col(j) = (el.compute(up, false).force - el.compute(um, false).force) / (2.0 * h);
    }
    worst = std::max(worst, rel_err(g.stiffness, fd));
    worst_sym = std::max(worst_sym, rel_err(g.stiffness, g.stiffness.transpose()));
    // Self-equilibrated end forces: Σ forces = 0 and Σ moments about end 1 = 0 (fixed axes
    // at zero rotation increment only; here checked for forces).
    EXPECT_LT((g.force.segment<3>(0) + g.force.segment<3>(6)).norm(), 1e-12 * g.force.norm());
  }
  std::printf(
      "3D quartic global tangent vs FD at large rotations: %.2e (asymmetry %.1e; "
      "|ω| up to %.2f, |θ| up to %.3f, |φ| up to %.3f, |ΣfG|/|K| >= %.2f)\n",
      worst, worst_sym, max_rot, max_bend, max_twist, min_geo);
  EXPECT_LT(worst, 1e-6);
}

// An unstressed element moved rigidly through large rotations stays unstressed.
TEST(Quartic3d, RigidBodyMotionGivesZeroForces) {
  std::mt19937 rng(8);
  const double L = 3.0;
  Element el{Chord3d(Vector3d(0, 0, 0), Vector3d(1, 2, 2), Vector3d(0, 0, 1)),
             Quartic3d(kSection, L)};
  for (int s = 0; s < 6; ++s) {
    el.step(random_increment(rng, el.chord, 2.0, 0.0));
    EXPECT_LT(el.compute(Vector12d::Zero(), false).force.norm(), 1e-12);
  }
}

}  // namespace
