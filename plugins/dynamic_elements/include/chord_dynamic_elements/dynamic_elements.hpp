#pragma once
/// \file dynamic_elements.hpp
/// Non-structural dynamic elements (thesis 6.3): `lumped_mass` (eq. 6.7), `cubic_mass`
/// (eq. 6.8–6.14), `dashpot` (eq. 6.15) and `rayleigh` (eq. 6.16–6.17). Classes, schemas
/// and factories are header-only so unit tests can build them through a fake context;
/// dynamic_elements_plugin.cpp only registers them.
///
/// Contract with the dynamic driver (element.hpp): in dynamic runs the trial carries the
/// absolute velocities and accelerations of the element's freedoms; mass elements return
/// inertia_force = M·a and mass = M, damping elements damping_force = C·v and damping = C
/// (eq. 6.3, 6.5). The driver turns them into the equivalent static stiffness M/(βΔt²) and
/// γC/(βΔt) (eq. 6.4, 6.6). In static runs (no kinematics) they contribute nothing.
///
/// The two-node elements are Updated Lagrangian (6.3.2, 6.3.4): M and C are formed in the
/// chord orientation of the last equilibrium configuration (initial coordinates + the
/// committed displacements, i.e. total − increment of the trial), held constant within the
/// step, so M·a and C·v are linear in the trial and their tangents exact. Lengths are the
/// initial ones (the total mass m·L0 is conserved).

#include <Eigen/Core>
#include <chord/context.hpp>
#include <chord/element.hpp>
#include <chord/params.hpp>
#include <chord/section.hpp>
#include <chord/value.hpp>
#include <chord_beam/beam_matrices.hpp>
#include <chord_beam/member_axes.hpp>
#include <chord_dynamic_elements/mass_matrices.hpp>
#include <chord_dynamic_elements/rayleigh_constants.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace chord::dynamics {

int freedoms_per_node(int dimension);

/// Translation of node `n` (0 or 1) in an element vector of freedoms.
Eigen::Vector3d node_translation(const Eigen::Ref<const Vector>& u, int n, int dimension);

/// Common part: nodes, size checks, committed force for report(), not structural.
class DynamicElement : public Element {
 public:
  /// `prefix`: "fi" for inertia forces, "fd" for damping forces (report names).
  DynamicElement(std::vector<int> nodes, int dimension, std::string prefix)
      : nodes_(std::move(nodes)),
        dimension_(dimension),
        prefix_(std::move(prefix)),
        trial_force_(Vector::Zero(size())),
        committed_force_(Vector::Zero(size())),
        report_names_(make_report_names()) {}

  const std::vector<int>& nodes() const override { return nodes_; }
  bool is_structural() const override { return false; }
  void commit() override { committed_force_ = trial_force_; }
  void revert() override { trial_force_ = committed_force_; }
  /// Checkpoints: the forces of the last trial and of the last equilibrium (for output).
  bool save_state(StateWriter& out) const override {
    out(trial_force_, committed_force_);
    return true;
  }
  void load_state(StateReader& in) override { in(trial_force_, committed_force_); }

  /// Committed inertia (fi) or damping (fd) forces on the element's freedoms (global axes):
  /// one node fi_ux, fi_uy, …; two nodes fi1_ux, …, fi2_rz.
  ElementReport report() const override {
    ElementReport out;
    out.reserve(report_names_.size());
    for (std::size_t i = 0; i < report_names_.size(); ++i)
      out.emplace_back(report_names_[i], committed_force_[static_cast<Eigen::Index>(i)]);
    return out;
  }

  int dimension() const { return dimension_; }

 protected:
  Eigen::Index size() const {
    return static_cast<Eigen::Index>(nodes_.size()) * freedoms_per_node(dimension_);
  }
  /// The report's names in the order of the element's freedoms.
  std::vector<std::string> make_report_names() const {
    static constexpr const char* names2d[] = {"ux", "uy", "rz"};
    static constexpr const char* names3d[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    const int m = freedoms_per_node(dimension_);
    std::vector<std::string> names;
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      for (int k = 0; k < m; ++k) {
        const std::string node = nodes_.size() == 1 ? "" : std::to_string(n + 1);
        names.push_back(prefix_ + node + "_" + (dimension_ == 2 ? names2d[k] : names3d[k]));
      }
    return names;
  }
  void check_size(Eigen::Index found, const char* what) const {
    if (found != size())
      throw std::logic_error(std::string("dynamic element: ") + what + " has size " +
                             std::to_string(found) + ", expected " + std::to_string(size()));
  }

  std::vector<int> nodes_;
  int dimension_;
  std::string prefix_;
  Vector trial_force_;
  Vector committed_force_;
  std::vector<std::string> report_names_;  ///< report()'s, in the order of the freedoms
};

/// One-node diagonal mass (eq. 6.7, plus optional rotary inertia): f = M·a.
class LumpedMass final : public DynamicElement {
 public:
  LumpedMass(std::vector<int> nodes, int dimension, Vector diagonal)
      : DynamicElement(std::move(nodes), dimension, "fi"), diagonal_(std::move(diagonal)) {
    check_size(diagonal_.size(), "the mass diagonal");
  }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    if (!trial.kinematics) {  // static analysis: no contribution
      trial_force_.setZero();
      response.clear();  // no contribution (the response may hold an earlier one)
      return;
    }
    const auto& a = trial.kinematics->acceleration;
    check_size(a.size(), "the acceleration vector");
    response.inertia_force = diagonal_.cwiseProduct(a);  // eq. 6.3
    if (trial.want_tangent) response.mass = diagonal_.asDiagonal();
    trial_force_ = response.inertia_force;
  }

  const Vector& diagonal() const { return diagonal_; }

 private:
  Vector diagonal_;
};

/// One-node viscous dashpot with constants on the global freedoms (eq. 6.15): f = C·v.
class Dashpot final : public DynamicElement {
 public:
  Dashpot(std::vector<int> nodes, int dimension, Vector constants)
      : DynamicElement(std::move(nodes), dimension, "fd"), c_(std::move(constants)) {
    check_size(c_.size(), "the damping constants");
  }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    if (!trial.kinematics) {
      trial_force_.setZero();
      response.clear();  // no contribution (the response may hold an earlier one)
      return;
    }
    const auto& v = trial.kinematics->velocity;
    check_size(v.size(), "the velocity vector");
    response.damping_force = c_.cwiseProduct(v);  // eq. 6.5
    if (trial.want_tangent) response.damping = c_.asDiagonal();
    trial_force_ = response.damping_force;
  }

  const Vector& constants() const { return c_; }

 private:
  Vector c_;
};

/// Two-node Updated Lagrangian element: chord direction of the last equilibrium.
class ChordDynamicElement : public DynamicElement {
 public:
  ChordDynamicElement(std::vector<int> nodes, int dimension, std::string prefix,
                      const Eigen::Vector3d& x1, const Eigen::Vector3d& x2)
      : DynamicElement(std::move(nodes), dimension, std::move(prefix)), x1_(x1), x2_(x2) {}

  double initial_length() const { return (x2_ - x1_).norm(); }

 protected:
  /// Unit chord vector of the configuration given by element displacements `u` (global).
  Eigen::Vector3d chord_direction(const Eigen::Ref<const Vector>& u) const {
    const Eigen::Vector3d d =
        x2_ - x1_ + node_translation(u, 1, dimension_) - node_translation(u, 0, dimension_);
    const double L = d.norm();
    if (!(L > 0.0) || !std::isfinite(L))
      throw std::runtime_error("the element's chord has collapsed to zero length");
    return d / L;
  }
  /// Chord of the last equilibrium configuration: committed displacements = total − increment.
  Eigen::Vector3d committed_direction(const ElementTrial& trial) const {
    check_size(trial.total.size(), "the trial displacement vector");
    check_size(trial.increment.size(), "the trial increment vector");
    const Vector committed = trial.total - trial.increment;
    return chord_direction(committed);
  }

  Eigen::Vector3d x1_, x2_;  ///< initial coordinates of the two nodes
};

/// Distributed mass on the centroidal line, cubic/linear interpolation (6.3.2): f = gM·a with
/// gM of eq. 6.13/6.14 in the last equilibrium configuration.
class CubicMass final : public ChordDynamicElement {
 public:
  CubicMass(std::vector<int> nodes, int dimension, const Eigen::Vector3d& x1,
            const Eigen::Vector3d& x2, double mass_per_length)
      : ChordDynamicElement(std::move(nodes), dimension, "fi", x1, x2),
        total_mass_(mass_per_length * initial_length()) {}

  /// Global mass matrix for a chord along unit vector ex (eq. 6.13).
  Matrix global_mass(const Eigen::Vector3d& ex) const {
    const double L = initial_length();
    if (dimension_ == 2) return cubic_mass_global_2d(total_mass_, L, ex.x(), ex.y());
    return cubic_mass_global_3d(total_mass_, L, ex);
  }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    if (!trial.kinematics) {
      trial_force_.setZero();
      response.clear();  // no contribution (the response may hold an earlier one)
      return;
    }
    const auto& a = trial.kinematics->acceleration;
    check_size(a.size(), "the acceleration vector");
    const Matrix M = global_mass(committed_direction(trial));
    response.inertia_force = M * a;  // eq. 6.3
    if (trial.want_tangent) response.mass = M;
    trial_force_ = response.inertia_force;
  }

  double total_mass() const { return total_mass_; }

 private:
  double total_mass_;
};

/// Rayleigh damping of a member (6.3.4): C = a1·M + a2·K (eq. 6.16), M the cubic mass
/// (eq. 6.14), K the elastic stiffness of a cubic member (eq. 6.17), both in the local axes of
/// the last equilibrium configuration; f = C·v. In 3D the local axes follow the chord and the
/// mean incremental rotation of the two ends (the local y, z matter when Iy ≠ Iz).
class Rayleigh final : public ChordDynamicElement {
 public:
  /// `local_damping`: a1·M_local + a2·K_local; `axes`: initial local axes (rows; 3D only).
  Rayleigh(std::vector<int> nodes, int dimension, const Eigen::Vector3d& x1,
           const Eigen::Vector3d& x2, Matrix local_damping, const Eigen::Matrix3d& axes)
      : ChordDynamicElement(std::move(nodes), dimension, "fd", x1, x2),
        c_local_(std::move(local_damping)),
        committed_axes_(axes),
        trial_axes_(axes) {
    check_size(c_local_.rows(), "the local damping matrix");
  }

  /// Global C for local axes R (rows; in 2D only the x row is used).
  Matrix global_damping(const Eigen::Matrix3d& R) const {
    Eigen::Matrix3d Q = R;
    if (dimension_ == 2) Q = linear::rotation_2d(R(0, 0), R(0, 1));
    const Matrix T = linear::block_transformation(Q, dimension_ == 2 ? 2 : 4);
    return T.transpose() * c_local_ * T;  // eq. 6.17.a
  }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    const Eigen::Matrix3d R = last_equilibrium_axes(trial);
    // Axes of this trial, committed if it is accepted (also tracked in static steps).
    const Eigen::Vector3d ex = chord_direction(trial.total);
    if (dimension_ == 2) {
      trial_axes_ = linear::rotation_2d(ex.x(), ex.y());
    } else {
      const Eigen::Vector3d mean_rotation =
          0.5 * (trial.increment.segment<3>(3) + trial.increment.segment<3>(9));
      trial_axes_ = follow_chord(R, ex, mean_rotation);
    }
    if (!trial.kinematics) {  // static analysis: no contribution
      trial_force_.setZero();
      response.clear();  // no contribution (the response may hold an earlier one)
      return;
    }
    const auto& v = trial.kinematics->velocity;
    check_size(v.size(), "the velocity vector");
    const Matrix C = global_damping(R);
    response.damping_force = C * v;  // eq. 6.5
    if (trial.want_tangent) response.damping = C;
    trial_force_ = response.damping_force;
  }
  void commit() override {
    DynamicElement::commit();
    committed_axes_ = trial_axes_;
  }
  void revert() override {
    DynamicElement::revert();
    trial_axes_ = committed_axes_;
  }
  /// Checkpoints: the forces and the element axes carried from step to step.
  bool save_state(StateWriter& out) const override {
    DynamicElement::save_state(out);
    out(committed_axes_, trial_axes_);
    return true;
  }
  void load_state(StateReader& in) override {
    DynamicElement::load_state(in);
    in(committed_axes_, trial_axes_);
  }

  const Matrix& local_damping() const { return c_local_; }
  const Eigen::Matrix3d& committed_axes() const { return committed_axes_; }

 private:
  /// The committed axes, turned (minimal rotation) onto the chord of the last equilibrium
  /// when it moved without this element being computed (e.g. static steps).
  Eigen::Matrix3d last_equilibrium_axes(const ElementTrial& trial) const {
    const Eigen::Vector3d ex = committed_direction(trial);
    if (dimension_ == 2) return linear::rotation_2d(ex.x(), ex.y());
    const Eigen::Vector3d old_x = committed_axes_.row(0).transpose();
    if ((old_x - ex).norm() < 1e-13) return committed_axes_;
    return committed_axes_ * minimal_rotation(old_x, ex).transpose();
  }

  Matrix c_local_;
  Eigen::Matrix3d committed_axes_;
  Eigen::Matrix3d trial_axes_;
};

// ----------------------------------------------------------------------------- schemas

ParamSchema lumped_mass_schema();

ParamSchema dashpot_schema();

ParamSchema cubic_mass_schema();

ParamSchema rayleigh_schema();

// ----------------------------------------------------------------------------- factories

std::unique_ptr<Element> make_lumped_mass(const ElementContext& ctx, const ParamSet& p);

std::unique_ptr<Element> make_dashpot(const ElementContext& ctx, const ParamSet& p);

std::unique_ptr<Element> make_cubic_mass(const ElementContext& ctx, const ParamSet& p);

std::unique_ptr<Element> make_rayleigh(const ElementContext& ctx, const ParamSet& p);

}  // namespace chord::dynamics
