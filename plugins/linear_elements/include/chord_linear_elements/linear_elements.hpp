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
#include <chord/trial_committed.hpp>
#include <chord_beam/beam_matrices.hpp>
#include <chord_beam/member_axes.hpp>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace chord::linear {

/// Both linear elements: force = K·u, with the state being the total displacements.
class LinearElement : public Element {
 public:
  LinearElement(std::vector<int> nodes, Matrix stiffness)
      : state_(Vector::Zero(stiffness.rows())),
        nodes_(std::move(nodes)),
        K_(std::move(stiffness)) {}

  const std::vector<int>& nodes() const override { return nodes_; }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    const Eigen::Index n = K_.rows();
    if (trial.total.size() == n)
      state_.trial = trial.total;
    else if (trial.increment.size() == n)
      state_.trial = state_.committed + trial.increment;
    else
      throw std::logic_error("linear element: trial displacements have size " +
                             std::to_string(trial.total.size()) + ", expected " +
                             std::to_string(n));
    response.force = K_ * state_.trial;
    if (trial.want_tangent) response.stiffness = K_;
  }
  void commit() override { state_.commit(); }
  void revert() override { state_.revert(); }
  bool save_state(StateWriter& out) const override { return state_.save(out); }
  void load_state(StateReader& in) override { state_.load(in); }

  const Matrix& stiffness() const { return K_; }
  const Vector& committed_displacements() const { return state_.committed; }

 protected:
  TrialCommitted<Vector> state_;  ///< the total displacements
  std::vector<int> nodes_;
  Matrix K_;  ///< global stiffness
};

/// Linear elastic frame member. report(): end forces in local axes (forces the nodes exert
/// on the element): 2D N1 V1 M1 N2 V2 M2; 3D N Vy Vz T My Mz at end 1 then end 2.
/// A member in tension T has N1 = −T, N2 = +T.
class ElasticBeam final : public LinearElement {
 public:
  /// `R`: rows are the local axes (3×3; in 2D the z row is global Z).
  /// `length` > 0 lets the member take member loads.
  ElasticBeam(std::vector<int> nodes, int dimension, const Matrix& local_stiffness,
              const Eigen::Matrix3d& R, double length = 0.0)
      : LinearElement(std::move(nodes), global_stiffness(local_stiffness, R, dimension)),
        dimension_(dimension),
        length_(length),
        R_(R),
        k_local_(local_stiffness),
        T_(block_transformation(R, blocks(dimension))) {}

  /// Member loads: work-equivalent end forces of the cubic (Hermite) and linear axial shape
  /// functions in the initial local axes (small displacements: they do not turn).
  bool add_member_load(const MemberLoad& load) override {
    if (!(length_ > 0.0)) return false;
    loads_.push_back(load);
    return true;
  }
  void compute(const ElementTrial& trial, ElementResponse& response) override {
    LinearElement::compute(trial, response);
    if (loads_.empty() || !trial.loads) return;
    Vector value = Vector::Zero(K_.rows()), rate = Vector::Zero(K_.rows());
    for (const MemberLoad& load : loads_) {
      const Vector f = equivalent_local(load);
      value += trial.loads->value[load.source] * f;
      rate += trial.loads->rate[load.source] * f;
    }
    trial_load_ = value;
    response.force -= T_.transpose() * value;
    response.load_rate = T_.transpose() * rate;
  }
  void commit() override {
    LinearElement::commit();
    committed_load_ = trial_load_;
  }
  void revert() override {
    LinearElement::revert();
    trial_load_ = committed_load_;
  }
  bool save_state(StateWriter& out) const override {
    if (!LinearElement::save_state(out)) return false;
    out(trial_load_, committed_load_);
    return true;
  }
  void load_state(StateReader& in) override {
    LinearElement::load_state(in);
    in(trial_load_, committed_load_);
  }

  /// Work-equivalent local end forces of one member load at scale 1.
  Vector equivalent_local(const MemberLoad& load) const {
    const double L = length_;
    const Eigen::Vector3d p = load.local_axes ? load.value : Eigen::Vector3d(R_ * load.value);
    // Shape functions over (end-1 translation, end-1 rotation, end-2 translation, end-2
    // rotation): integrated (distributed) or at ξ (point).
    double n[4], a1 = 0.5, a2 = 0.5, m = L;
    if (load.kind == MemberLoad::Kind::distributed) {
      n[0] = 0.5 * L;
      n[1] = L * L / 12.0;
      n[2] = 0.5 * L;
      n[3] = -L * L / 12.0;
    } else {
      const double x = load.at, x2 = x * x, x3 = x2 * x;
      n[0] = 1.0 - 3.0 * x2 + 2.0 * x3;
      n[1] = L * (x - 2.0 * x2 + x3);
      n[2] = 3.0 * x2 - 2.0 * x3;
      n[3] = L * (x3 - x2);
      a1 = 1.0 - x;
      a2 = x;
      m = 1.0;
    }
    const int per = dimension_ == 2 ? 3 : 6;
    Vector f = Vector::Zero(2 * per);
    f[0] = a1 * m * p.x();
    f[per] = a2 * m * p.x();
    // x–y plane: v and θz = dv/dx.
    const int rz = dimension_ == 2 ? 2 : 5;
    f[1] = n[0] * p.y();
    f[rz] = n[1] * p.y();
    f[per + 1] = n[2] * p.y();
    f[per + rz] = n[3] * p.y();
    if (dimension_ == 3) {  // x–z plane: w and θy = −dw/dx.
      f[2] = n[0] * p.z();
      f[4] = -n[1] * p.z();
      f[per + 2] = n[2] * p.z();
      f[per + 4] = -n[3] * p.z();
    }
    return f;
  }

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
    Vector f = local_end_forces(state_.committed);
    if (committed_load_.size() == f.size()) f -= committed_load_;  // member loads
    ElementReport out;
    out.reserve(static_cast<std::size_t>(f.size()));
    for (Eigen::Index i = 0; i < f.size(); ++i)
      out.emplace_back(dimension_ == 2 ? names2d[i] : names3d[i], f[i]);
    return out;
  }

  const Matrix& transformation() const { return T_; }
  const Matrix& local_stiffness() const { return k_local_; }

 private:
  static int blocks(int dimension) { return dimension == 2 ? 2 : 4; }

  int dimension_;
  double length_;
  Eigen::Matrix3d R_;
  Matrix k_local_;
  Matrix T_;
  std::vector<MemberLoad> loads_;
  Vector trial_load_, committed_load_;  ///< local equivalent forces of the member loads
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
    out.reserve(m);
    for (std::size_t i = 0; i < m; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      out.emplace_back(
          dimension_ == 2 ? names2d[i] : names3d[i],
          k_[i] * (state_.committed[e + static_cast<Eigen::Index>(m)] - state_.committed[e]));
    }
    return out;
  }

 private:
  int dimension_;
  std::vector<double> k_;
};

// ----------------------------------------------------------------------------- schemas

ParamSchema elastic_beam_schema();

ParamSchema spring_schema();

// ----------------------------------------------------------------------------- factories

std::unique_ptr<Element> make_elastic_beam(const ElementContext& ctx, const ParamSet& p);

std::unique_ptr<Element> make_spring(const ElementContext& ctx, const ParamSet& p);

}  // namespace chord::linear
