#pragma once
// A 2D (or, with dim = 3, 3D) RefinementContext over a fixed set of node positions and
// displacements (the last equilibrium), for unit tests of elements that subdivide (thesis 3.4).

#include <Eigen/Core>
#include <chord/element.hpp>
#include <cstddef>
#include <vector>

namespace chord_test {

class FakeRefinementContext final : public chord::RefinementContext {
 public:
  std::vector<Eigen::Vector3d> position;
  std::vector<chord::Vector> displacement;
  int dim = 2;
  int dimension() const override { return dim; }
  Eigen::Vector3d coordinates(int n) const override {
    return position.at(static_cast<std::size_t>(n));
  }
  chord::Vector displacements(int n) const override {
    return displacement.at(static_cast<std::size_t>(n));
  }
  chord::Vector velocities(int) const override { return chord::Vector::Zero(per_node()); }
  chord::Vector accelerations(int) const override { return chord::Vector::Zero(per_node()); }
  int add_node(const Eigen::Vector3d& p, const chord::Vector& d, const chord::Vector&,
               const chord::Vector&) override {
    position.push_back(p);
    displacement.push_back(d);
    return static_cast<int>(position.size()) - 1;
  }
  long element_id() const override { return 1; }
  int per_node() const { return dim == 3 ? 6 : 3; }
};

}  // namespace chord_test
