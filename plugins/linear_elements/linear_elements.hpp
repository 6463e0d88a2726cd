#pragma once
/// \file linear_elements.hpp
/// Linear elements: `elastic_beam` (small-displacement Euler–Bernoulli frame member, 2D and
/// 3D) and `spring` (uncoupled linear springs between the freedoms of two nodes). Classes,
/// schemas and factories are header-only so unit tests can build them through a fake
/// context; linear_elements_plugin.cpp only registers them.

#include <chord/context.hpp>
#include <chord/element.hpp>
#include <chord/params.hpp>
#include <chord/section.hpp>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "beam_matrices.hpp"
#include "member_axes.hpp"

namespace chord::linear {

/// Both linear elements: force = K·u, with the state being the total displacements.
class LinearElement : public Element {
 public:
  LinearElement(std::vector<int> nodes, Matrix stiffness)
      : nodes_(std::move(nodes)),
        K_(std::move(stiffness)),
        committed_(Vector::Zero(K_.rows())),
        trial_(Vector::Zero(K_.rows())) {}

  const std::vector<int>& nodes() const override { return nodes_; }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    const Eigen::Index n = K_.rows();
    if (trial.total.size() == n)
      trial_ = trial.total;
    else if (trial.increment.size() == n)
      trial_ = committed_ + trial.increment;
    else
      throw std::logic_error("linear element: trial displacements have size " +
                             std::to_string(trial.total.size()) + ", expected " +
                             std::to_string(n));
    response.force = K_ * trial_;
    if (trial.want_tangent) response.stiffness = K_;
  }
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }

  const Matrix& stiffness() const { return K_; }
  const Vector& committed_displacements() const { return committed_; }

 protected:
  std::vector<int> nodes_;
  Matrix K_;  ///< global stiffness
  Vector committed_;
  Vector trial_;
};

/// Linear elastic frame member. report(): end forces in local axes (forces the nodes exert
/// on the element): 2D N1 V1 M1 N2 V2 M2; 3D N Vy Vz T My Mz at end 1 then end 2.
/// A member in tension T has N1 = −T, N2 = +T.
class ElasticBeam final : public LinearElement {
 public:
  /// `R`: rows are the local axes (3×3; in 2D the z row is global Z).
  ElasticBeam(std::vector<int> nodes, int dimension, const Matrix& local_stiffness,
              const Eigen::Matrix3d& R)
      : LinearElement(std::move(nodes), global_stiffness(local_stiffness, R, dimension)),
        dimension_(dimension),
        k_local_(local_stiffness),
        T_(block_transformation(R, blocks(dimension))) {}

  /// Tᵀ k T.
  static Matrix global_stiffness(const Matrix& k, const Eigen::Matrix3d& R, int dimension) {
    const Matrix T = block_transformation(R, blocks(dimension));
    return T.transpose() * k * T;
  }

  /// Local end forces k·T·u for global displacements u.
  Vector local_end_forces(const Vector& u) const { return k_local_ * (T_ * u); }

  ElementReport report() const override {
    static constexpr const char* names2d[] = {"N1", "V1", "M1", "N2", "V2", "M2"};
    static constexpr const char* names3d[] = {"N1", "Vy1", "Vz1", "T1", "My1", "Mz1",
                                              "N2", "Vy2", "Vz2", "T2", "My2", "Mz2"};
    const Vector f = local_end_forces(committed_);
    ElementReport out;
    for (Eigen::Index i = 0; i < f.size(); ++i)
      out.emplace_back(dimension_ == 2 ? names2d[i] : names3d[i], f[i]);
    return out;
  }

  const Matrix& transformation() const { return T_; }
  const Matrix& local_stiffness() const { return k_local_; }

 private:
  static int blocks(int dimension) { return dimension == 2 ? 2 : 4; }

  int dimension_;
  Matrix k_local_;
  Matrix T_;
};

/// Uncoupled springs between like freedoms of two nodes: f1 = k (u1 − u2), f2 = −f1.
/// report(): spring forces f_<dof> = k (u2 − u1) (positive when node 2 moves further).
class Spring final : public LinearElement {
 public:
  Spring(std::vector<int> nodes, int dimension, const std::vector<double>& k)
      : LinearElement(std::move(nodes), matrix(k)), dimension_(dimension), k_(k) {}

  static Matrix matrix(const std::vector<double>& k) {
    const Eigen::Index m = static_cast<Eigen::Index>(k.size());
    Matrix K = Matrix::Zero(2 * m, 2 * m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double ki = k[static_cast<std::size_t>(i)];
      K(i, i) = K(m + i, m + i) = ki;
      K(i, m + i) = K(m + i, i) = -ki;
    }
    return K;
  }

  ElementReport report() const override {
    static constexpr const char* names2d[] = {"f_ux", "f_uy", "f_rz"};
    static constexpr const char* names3d[] = {"f_ux", "f_uy", "f_uz", "f_rx", "f_ry", "f_rz"};
    const std::size_t m = k_.size();
    ElementReport out;
    for (std::size_t i = 0; i < m; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      out.emplace_back(dimension_ == 2 ? names2d[i] : names3d[i],
                       k_[i] * (committed_[e + static_cast<Eigen::Index>(m)] - committed_[e]));
    }
    return out;
  }

 private:
  int dimension_;
  std::vector<double> k_;
};

// ----------------------------------------------------------------------------- schemas

inline ParamSchema elastic_beam_schema() {
  ParamSchema s;
  s.required("section", ParamType::section_ref,
             "section giving E, A, I (2D) or E, G, A, Iy, Iz, J (3D)")
      .optional_no_default("orientation", ParamType::reals,
                           "3D only: vector [vx, vy, vz] in the local x-y plane (default: "
                           "global Z, or global X for a member parallel to Z)")
      .optional_no_default("orient_node", ParamType::node_ref,
                           "3D only: node whose position relative to node 1 gives the "
                           "orientation vector (instead of `orientation`)");
  return s;
}

inline ParamSchema spring_schema() {
  ParamSchema s;
  s.required("k", ParamType::reals,
             "stiffness of each freedom's spring between node 1 and node 2: [kx, ky, krz] in "
             "2D, [kx, ky, kz, krx, kry, krz] in 3D (global axes)")
      .non_negative();
  return s;
}

// ----------------------------------------------------------------------------- factories

inline std::unique_ptr<Element> make_elastic_beam(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) p.fail("", "an elastic_beam needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]);
  const Eigen::Vector3d x2 = ctx.coordinates(nodes[1]);
  const double L = (x2 - x1).norm();
  if (!(L > 0.0)) p.fail("", "the two nodes coincide (zero length)");

  const std::string& section_name = p.string("section");
  const ElasticResultants r = ctx.section(section_name).elastic();
  const std::string where = "section '" + section_name + "' ";
  if (!(r.E > 0.0)) p.fail("section", where + "has no positive Young's modulus E");
  if (!(r.A > 0.0)) p.fail("section", where + "has no positive area A");
  if (!(r.Iz > 0.0)) p.fail("section", where + "has no positive I (Iz)");

  if (dim == 2)
    return std::make_unique<ElasticBeam>(nodes, 2, local_stiffness_2d(r.E, r.A, r.Iz, L),
                                         member_axes(ctx, p, x1, x2));
  if (dim != 3) p.fail("", "unsupported dimension " + std::to_string(dim));
  if (!(r.Iy > 0.0)) p.fail("section", where + "has no positive Iy (needed in 3D)");
  if (!(r.J > 0.0)) p.fail("section", where + "has no positive torsion constant J (needed in 3D)");
  if (!(r.G > 0.0)) p.fail("section", where + "has no positive shear modulus G (needed in 3D)");
  return std::make_unique<ElasticBeam>(
      nodes, 3, local_stiffness_3d(r.E, r.G, r.A, r.Iy, r.Iz, r.J, L), member_axes(ctx, p, x1, x2));
}

inline std::unique_ptr<Element> make_spring(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) p.fail("", "a spring needs exactly 2 nodes");
  const std::vector<double> k = p.reals("k");
  const std::size_t m = dim == 2 ? 3 : 6;
  if (k.size() != m)
    p.fail("k", "needs " + std::to_string(m) + " values (one per freedom) in " +
                    std::to_string(dim) + "D, found " + std::to_string(k.size()));
  for (double ki : k)
    if (!(ki >= 0.0)) p.fail("k", "stiffnesses must be >= 0");
  return std::make_unique<Spring>(nodes, dim, k);
}

}  // namespace chord::linear
