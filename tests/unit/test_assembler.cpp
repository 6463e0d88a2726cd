// The assembler keeps one ElementResponse per element between calls (element.hpp): an
// element finds its own previous response on entry and overwrites it in place; an element
// written to the older rule (fresh vectors at every call) is as correct.
#include <gtest/gtest.h>

#include <chord/core/assembler.hpp>
#include <chord/core/model.hpp>
#include <chord/errors.hpp>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using chord::ElementResponse;
using chord::ElementTrial;
using chord::Matrix;
using chord::Vector;

/// A 2D axial spring along x between two nodes (k on ux), written to the kept-response rule:
/// it records what it finds on entry, then writes into the same storage.
class ReusingSpring final : public chord::Element {
 public:
  ReusingSpring(std::vector<int> nodes, double k) : nodes_(std::move(nodes)), k_(k) {}
  const std::vector<int>& nodes() const override { return nodes_; }
  void compute(const ElementTrial& trial, ElementResponse& response) override {
    entry_force_size = response.force.size();
    entry_force_data = response.force.data();
    if (response.force.size() == 6) entry_force = response.force;
    const double stretch = trial.total[3] - trial.total[0];
    response.force.resize(6);  // the same size: the same storage
    response.force.setZero();
    response.force[0] = -k_ * stretch;
    response.force[3] = k_ * stretch;
    if (trial.want_tangent) {
      response.stiffness.setZero(6, 6);
      response.stiffness(0, 0) = response.stiffness(3, 3) = k_;
      response.stiffness(0, 3) = response.stiffness(3, 0) = -k_;
    }
    last_force_data = response.force.data();
  }
  void commit() override {}
  void revert() override {}

  Eigen::Index entry_force_size = -1;
  const double* entry_force_data = nullptr;
  const double* last_force_data = nullptr;
  Vector entry_force;

 private:
  std::vector<int> nodes_;
  double k_;
};

/// The same spring to the older rule: fresh vectors at every call.
class FreshSpring final : public chord::Element {
 public:
  FreshSpring(std::vector<int> nodes, double k) : nodes_(std::move(nodes)), k_(k) {}
  const std::vector<int>& nodes() const override { return nodes_; }
  void compute(const ElementTrial& trial, ElementResponse& response) override {
    const double stretch = trial.total[3] - trial.total[0];
    Vector f = Vector::Zero(6);
    f[0] = -k_ * stretch;
    f[3] = k_ * stretch;
    response.force = f;
    Matrix k = Matrix::Zero(6, 6);
    k(0, 0) = k(3, 3) = k_;
    k(0, 3) = k(3, 0) = -k_;
    response.stiffness = k;
  }
  void commit() override {}
  void revert() override {}

 private:
  std::vector<int> nodes_;
  double k_;
};

/// A one-node mass on ux (a non-structural element: inertia only).
class PointMass final : public chord::Element {
 public:
  PointMass(int node, double m) : nodes_{node}, m_(m) {}
  const std::vector<int>& nodes() const override { return nodes_; }
  void compute(const ElementTrial& trial, ElementResponse& response) override {
    response.inertia_force = Vector::Zero(3);
    response.inertia_force[0] = m_ * trial.kinematics->acceleration[0];
    response.mass = Matrix::Zero(3, 3);
    response.mass(0, 0) = m_;
  }
  void commit() override {}
  void revert() override {}
  bool is_structural() const override { return false; }

 private:
  std::vector<int> nodes_;
  double m_;
};

chord::ModelElement model_element(long id, const char* type, std::unique_ptr<chord::Element> e) {
  chord::ModelElement m;
  m.id = id;
  m.type = type;
  m.element = std::move(e);
  return m;
}

struct Springs {
  chord::Model model{2};
  ReusingSpring* reusing = nullptr;

  Springs() {
    for (int i = 0; i < 3; ++i)
      model.add_node(i + 1, Eigen::Vector3d(static_cast<double>(i), 0.0, 0.0), chord::SourceMark{});
    auto reusing_spring = std::make_unique<ReusingSpring>(std::vector<int>{0, 1}, 100.0);
    reusing = reusing_spring.get();
    model.add_element(model_element(1, "reusing", std::move(reusing_spring)));
    model.add_element(
        model_element(2, "fresh", std::make_unique<FreshSpring>(std::vector<int>{1, 2}, 10.0)));
    model.add_element(model_element(3, "mass", std::make_unique<PointMass>(2, 2.0)));
    model.finalize_freedoms();
  }
};

TEST(Assembler, EachElementFindsItsOwnPreviousResponseInTheSameStorage) {
  Springs s;
  chord::Assembler assembler(s.model);
  const int n = s.model.num_freedoms();
  Vector U = Vector::Zero(n), Uc = Vector::Zero(n);
  U[3] = 0.01;  // node 2 ux
  chord::ForceFamilies forces;
  assembler.evaluate(U, Uc, nullptr, true, forces);
  EXPECT_EQ(s.reusing->entry_force_size, 0);  // the first call: empty
  const double* storage = s.reusing->last_force_data;
  // Two elements of other kinds computed in between: the spring still finds its own.
  assembler.evaluate(U, Uc, nullptr, true, forces);
  ASSERT_EQ(s.reusing->entry_force_size, 6);
  EXPECT_EQ(s.reusing->entry_force_data, storage);
  EXPECT_DOUBLE_EQ(s.reusing->entry_force[3], 100.0 * 0.01);
  EXPECT_DOUBLE_EQ(s.reusing->entry_force[0], -100.0 * 0.01);
  EXPECT_EQ(s.reusing->last_force_data, storage);  // no reallocation
  // The forces are those of the trial: 100·0.01 on node 2 from the first spring, 10·(−0.01)
  // from the second; nothing of one element's response in another's.
  EXPECT_DOUBLE_EQ(forces.internal[0], -1.0);
  EXPECT_DOUBLE_EQ(forces.internal[3], 1.0 - 10.0 * -0.01);
  EXPECT_DOUBLE_EQ(forces.internal[6], 10.0 * -0.01);
  EXPECT_DOUBLE_EQ(assembler.tangent(0)(0, 3), -100.0);
  EXPECT_DOUBLE_EQ(assembler.tangent(1)(0, 0), 10.0);
  EXPECT_EQ(assembler.tangent(2).norm(), 0.0);  // the mass in static analysis: nothing
}

TEST(Assembler, DynamicTangentSumsTheFamiliesWithTheirFactors) {
  Springs s;
  chord::Assembler assembler(s.model);
  const int n = s.model.num_freedoms();
  Vector U = Vector::Zero(n), Uc = Vector::Zero(n), V = Vector::Zero(n), A = Vector::Zero(n);
  A[6] = 3.0;
  chord::GlobalKinematics kinematics;
  kinematics.velocity = &V;
  kinematics.acceleration = &A;
  kinematics.factors.stiffness = 1.0;
  kinematics.factors.mass = 400.0;
  chord::ForceFamilies forces;
  for (int call = 0; call < 2; ++call) {
    assembler.evaluate(U, Uc, &kinematics, true, forces);
    EXPECT_DOUBLE_EQ(forces.inertia[6], 6.0);
    EXPECT_DOUBLE_EQ(assembler.tangent(2)(0, 0), 800.0);
    EXPECT_DOUBLE_EQ(assembler.tangent(1)(3, 3), 10.0);
  }
}

TEST(Assembler, ResponsesStartEmptyAfterTheElementsChange) {
  Springs s;
  chord::Assembler assembler(s.model);
  const int n = s.model.num_freedoms();
  const Vector U = Vector::Zero(n);
  chord::ForceFamilies forces;
  assembler.evaluate(U, U, nullptr, true, forces);
  assembler.evaluate(U, U, nullptr, true, forces);
  ASSERT_EQ(s.reusing->entry_force_size, 6);
  assembler.refresh();  // e.g. after subdivision
  assembler.evaluate(U, U, nullptr, true, forces);
  EXPECT_EQ(s.reusing->entry_force_size, 0);
}

TEST(Assembler, NonFiniteForcesNameTheElement) {
  class Broken final : public chord::Element {
   public:
    const std::vector<int>& nodes() const override { return nodes_; }
    void compute(const ElementTrial& /*trial*/, ElementResponse& response) override {
      response.force = Vector::Zero(6);
      response.stiffness = Matrix::Identity(6, 6);
      response.stiffness(2, 4) = std::numeric_limits<double>::infinity();
    }
    void commit() override {}
    void revert() override {}

   private:
    std::vector<int> nodes_{0, 1};
  };
  chord::Model model(2);
  model.add_node(1, Eigen::Vector3d::Zero(), chord::SourceMark{});
  model.add_node(2, Eigen::Vector3d(1.0, 0.0, 0.0), chord::SourceMark{});
  model.add_element(model_element(7, "broken", std::make_unique<Broken>()));
  model.finalize_freedoms();
  chord::Assembler assembler(model);
  const Vector U = Vector::Zero(model.num_freedoms());
  chord::ForceFamilies forces;
  try {
    assembler.evaluate(U, U, nullptr, true, forces);
    FAIL() << "no error";
  } catch (const chord::SolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("element 7 (broken): NaN or Inf"), std::string::npos)
        << e.what();
  }
  // Forces only: the tangent is not read.
  EXPECT_NO_THROW(assembler.evaluate(U, U, nullptr, false, forces));
}

}  // namespace
