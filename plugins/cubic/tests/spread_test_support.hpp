#pragma once
// What the 2D and 3D quartic_spread tests (test_spread_element.cpp, test_spread_element3d.cpp)
// share: the steel rectangle they are made of, the yield check of a whole potential cubic, the
// nodal sums of a replacement and the checks of the pieces the refinements give.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chord/element.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_cubic/spread_pattern.hpp>
#include <chord_materials/bilinear_material.hpp>
#include <chord_sections/section_types.hpp>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <vector>

namespace spread_test {

// A 100 (width, along local z) x 200 mm (depth, along local y) rectangle, E = 210000,
// fy = 300 N/mm², 0.1 % hardening, G = 80000.
constexpr double kE = 210000.0, kFy = 300.0, kB = 100.0, kD = 200.0;

inline chord::sections::GeometricSection steel_rectangle() {
  return chord::sections::GeometricSection(
      chord::sections::Shape::rectangular, {kB, kD},
      std::make_unique<chord::materials::BilinearMaterial>(kE, kFy, 0.001, 80000.0));
}

/// The utilisation of potential cubic `cell` of element `e`: the larger at its two Gauss
/// sections (the yield check of thesis 3.4.2.1, eq. 3.49).
template <class Spread>
double cell_utilisation(const Spread& e, const chord::cubic::PotentialCubic& cell) {
  const std::array<double, 2> u =
      chord::cubic::gauss_utilisations(cell, [&](double x) { return e.section_utilisation(x); });
  return std::max(u[0], u[1]);
}

/// The parent's discretisation error in one plane: its curvature moment EI·v''(x) against the
/// equilibrium moment of eq. 3.49 (the quartic is displacement-based), largest along the span.
inline double moment_error(double L, double EI, const Eigen::Vector3d& f,
                           const chord::beam::QuarticShape2d& v,
                           const chord::beam::QuarticShape2d& v0) {
  double error = 0.0;
  const double s1 = v.theta1 + v.theta2, d1 = v.theta1 - v.theta2;
  for (int k = 0; k <= 40; ++k) {
    const double xi = -0.5 + k / 40.0;
    const double curvature = (2.0 * (0.5 * d1 - 8.0 * v.t / L) + 6.0 * s1 * xi +
                              12.0 * (-2.0 * d1 + 16.0 * v.t / L) * xi * xi) /
                             L;
    error = std::max(error,
                     std::abs(EI * curvature - chord::beam::quartic2d_moment(L, f, v, v0, xi * L)));
  }
  return error;
}

/// Global forces of each node (`Dofs` per node) summed over a replacement's elements at their
/// committed state: the quartic_spread pieces (`Spread`) and the cubic ones (`Spread::Cubic`).
template <class Spread, int Dofs>
std::map<int, Eigen::Matrix<double, Dofs, 1>> nodal_sums(const chord::Refinement& r) {
  using Forces = Eigen::Matrix<double, Dofs, 1>;
  std::map<int, Forces> sum;
  for (const auto& child : r.elements)
    for (int n : child.element->nodes()) sum[n] = Forces::Zero();
  for (const auto& child : r.elements) {
    Eigen::Matrix<double, 2 * Dofs, 1> f = Eigen::Matrix<double, 2 * Dofs, 1>::Zero();
    if (auto* q = dynamic_cast<Spread*>(child.element.get()))
      f = q->committed_global_force();
    else if (auto* c = dynamic_cast<typename Spread::Cubic*>(child.element.get()))
      f = c->committed_global_force();
    else
      ADD_FAILURE() << "unexpected child " << child.type;
    const auto& n = child.element->nodes();
    sum[n[0]] += f.template head<Dofs>();
    sum[n[1]] += f.template tail<Dofs>();
  }
  return sum;
}

/// A replacement with the yielded zones at both ends only: cubic pieces first and last, fewer
/// than 10 cubics over the 10 potential cubics of the pattern.
inline void expect_cubics_at_the_ends_only(const chord::Refinement& r) {
  ASSERT_GE(r.elements.size(), 3u);
  EXPECT_EQ(r.elements.front().type, "cubic");
  EXPECT_EQ(r.elements.back().type, "cubic");
  int cubic = 0;
  for (const auto& c : r.elements) cubic += c.type == "cubic";
  EXPECT_LT(cubic, 10) << "only the yielded zones become cubic";
}

/// The replacement of an 8-cell pattern whose two end cells yielded (cubic, quartic, cubic):
/// the quartic between keeps the six middle cells, in fractions of its own length.
template <class Spread>
void expect_middle_keeps_six_cells(const chord::Refinement& r) {
  ASSERT_EQ(r.elements.size(), 3u) << "cubic, quartic between, cubic";
  auto* middle = dynamic_cast<Spread*>(r.elements[1].element.get());
  ASSERT_NE(middle, nullptr);
  ASSERT_EQ(middle->cells().size(), 6u);
  EXPECT_NEAR(middle->cells().front().a, 0.0, 1e-12);
  EXPECT_NEAR(middle->cells().front().b, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(middle->cells().back().b, 1.0, 1e-12);
}

/// The replacement of an 8-cell pattern of length L whose end cells [0, L/8] split toward the
/// yield front (front cell L/32): cubic [0, L/16], cubic [L/16, 3L/32], the quartic between
/// (its potential cubics [3L/32, L/8], [L/8, L/4], … to 1/26, 5/26, … of its length), and the same
/// at end 2; the new nodes at L/16 and 3L/32 within `tolerance`.
template <class Spread>
void expect_end_cells_split_toward_the_front(const chord::Refinement& r,
                                             const std::vector<Eigen::Vector3d>& positions,
                                             double L, double tolerance) {
  ASSERT_EQ(r.elements.size(), 5u);
  const char* types[] = {"cubic", "cubic", "quartic_spread", "cubic", "cubic"};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(r.elements[k].type, types[k]) << k;
  ASSERT_EQ(positions.size(), 6u);
  EXPECT_NEAR(positions[2].x(), L / 16.0, tolerance);
  EXPECT_NEAR(positions[3].x(), 3.0 * L / 32.0, tolerance);
  auto* middle = dynamic_cast<Spread*>(r.elements[2].element.get());
  ASSERT_NE(middle, nullptr);
  ASSERT_EQ(middle->cells().size(), 8u) << "[3L/32, L/8], the six middle cells, [7L/8, 29L/32]";
  EXPECT_NEAR(middle->cells().front().b, 1.0 / 26.0, 1e-12);
  EXPECT_NEAR(middle->cells()[1].b, 5.0 / 26.0, 1e-12);
}

}  // namespace spread_test
