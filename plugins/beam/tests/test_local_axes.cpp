// The one local-axes rule (orientation.hpp): the nonlinear 3D chord (Chord3d, used by
// quartic, cubic_elastic, cubic, quartic_spread, quartic_hinge) and the linear frame
// matrices (local_axes_3d, used by elastic_beam and the dynamic elements) build the same
// local axes from the same orientation vector, by default and when one is given. The two
// constructions differ (Gram–Schmidt of v against x in Chord3d, cross products x × v and
// z × x in local_axes_3d), so they agree to rounding, not bit for bit.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chord_beam/beam_matrices.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/orientation.hpp>
#include <random>
#include <string>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Rows x, y, z of a fresh chord's committed axes.
Matrix3d chord_axes(const Vector3d& x1, const Vector3d& x2, const Vector3d& v) {
  const chord::beam::Chord3d chord(x1, x2, v);
  Matrix3d R;
  R.row(0) = chord.committed_x().transpose();
  R.row(1) = chord.committed_y(0).transpose();
  R.row(2) = chord.committed_z(0).transpose();
  return R;
}

TEST(LocalAxes, DefaultRuleGlobalZOrGlobalXForVerticalMembers) {
  EXPECT_EQ(chord::beam::default_orientation(Vector3d(1, 0, 0)), Vector3d::UnitZ());
  EXPECT_EQ(chord::beam::default_orientation(Vector3d(0, 1, 0)), Vector3d::UnitZ());
  EXPECT_EQ(chord::beam::default_orientation(Vector3d(0, 0, 1)), Vector3d::UnitX());
  EXPECT_EQ(chord::beam::default_orientation(Vector3d(0, 0, -1)), Vector3d::UnitX());
  // |ex × Z| = 1e-7 < 1e-6: still vertical; 1e-5: not.
  EXPECT_EQ(chord::beam::default_orientation(Vector3d(1e-7, 0, 1).normalized()), Vector3d::UnitX());
  EXPECT_EQ(chord::beam::default_orientation(Vector3d(1e-5, 0, 1).normalized()), Vector3d::UnitZ());
}

TEST(LocalAxes, ChordAndLinearMatricesGiveTheSameAxes) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> d(-10.0, 10.0);
  double worst = 0.0;  // the largest difference relative to its rounding bound
  for (int i = 0; i < 2000; ++i) {
    const Vector3d x1(d(rng), d(rng), d(rng));
    // Every fourth member vertical (the default rule's other branch).
    const Vector3d x2 =
        i % 4 == 0 ? Vector3d(x1 + Vector3d(0, 0, d(rng))) : Vector3d(d(rng), d(rng), d(rng));
    const Vector3d ex = (x2 - x1).normalized();
    const Vector3d given(d(rng), d(rng), d(rng));
    for (const bool by_default : {true, false}) {
      const Vector3d v = by_default ? chord::beam::default_orientation(ex) : given;
      const Matrix3d linear = by_default ? chord::linear::local_axes_3d(x1, x2)
                                         : chord::linear::local_axes_3d(x1, x2, v);
      const Matrix3d chord = chord_axes(x1, x2, v);
      // Both normalise the part of v normal to x, of length s = |x × v/|v||: rounding of a
      // few ulps (2.2e-16) of the members' coordinates, divided by s. 64 ulps/s is the bound.
      const double s = ex.cross(v.normalized()).norm();
      const double bound = 64 * 2.2e-16 / s;
      const double difference = (linear - chord).cwiseAbs().maxCoeff();
      worst = std::max(worst, difference / bound);
      ASSERT_LE(difference, bound) << "member " << i << ", s = " << s;
    }
  }
  RecordProperty("worst_fraction_of_bound", std::to_string(worst));
}

}  // namespace
