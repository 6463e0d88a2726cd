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
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../linear_elements/beam_matrices.hpp"
#include "../linear_elements/member_axes.hpp"
#include "mass_matrices.hpp"
#include "rayleigh_constants.hpp"

namespace chord::dynamics {

inline int freedoms_per_node(int dimension) { return dimension == 2 ? 3 : 6; }

/// Translation of node `n` (0 or 1) in an element vector of freedoms.
inline Eigen::Vector3d node_translation(const Eigen::Ref<const Vector>& u, int n, int dimension) {
  const Eigen::Index k = static_cast<Eigen::Index>(n * freedoms_per_node(dimension));
  return dimension == 2 ? Eigen::Vector3d(u[k], u[k + 1], 0.0) : Eigen::Vector3d(u.segment<3>(k));
}

/// Common part: nodes, size checks, committed force for report(), not structural.
class DynamicElement : public Element {
 public:
  /// `prefix`: "fi" for inertia forces, "fd" for damping forces (report names).
  DynamicElement(std::vector<int> nodes, int dimension, std::string prefix)
      : nodes_(std::move(nodes)),
        dimension_(dimension),
        prefix_(std::move(prefix)),
        trial_force_(Vector::Zero(size())),
        committed_force_(Vector::Zero(size())) {}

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
    static constexpr const char* names2d[] = {"ux", "uy", "rz"};
    static constexpr const char* names3d[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    const int m = freedoms_per_node(dimension_);
    ElementReport out;
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      for (int k = 0; k < m; ++k) {
        const std::string node = nodes_.size() == 1 ? "" : std::to_string(n + 1);
        out.emplace_back(prefix_ + node + "_" + (dimension_ == 2 ? names2d[k] : names3d[k]),
                         committed_force_[static_cast<Eigen::Index>(n) * m + k]);
      }
    return out;
  }

  int dimension() const { return dimension_; }

 protected:
  Eigen::Index size() const {
    return static_cast<Eigen::Index>(nodes_.size()) * freedoms_per_node(dimension_);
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

inline ParamSchema lumped_mass_schema() {
  ParamSchema s;
  s.required("mass", ParamType::real,
             "translational mass M on each translational freedom (eq. 6.7), >= 0")
      .non_negative()
      .optional("rotary_inertia", ParamType::any, "0",
                "rotary inertia on the rotational freedoms (global axes): one value for every "
                "rotation, or a list [Jrz] in 2D, [Jrx, Jry, Jrz] in 3D; each >= 0 (the "
                "thesis's lumped mass has none)");
  return s;
}

inline ParamSchema dashpot_schema() {
  ParamSchema s;
  s.required("c", ParamType::reals,
             "viscous damping constants on the node's global freedoms (eq. 6.15): [cx, cy, "
             "crz] in 2D, [cx, cy, cz, crx, cry, crz] in 3D; the translational ones alone "
             "([cx, cy] or [cx, cy, cz]) leave the rotations undamped; each >= 0")
      .non_negative();
  return s;
}

inline ParamSchema cubic_mass_schema() {
  ParamSchema s;
  s.required("mass_per_length", ParamType::real,
             "mass m per unit length on the centroidal line; total mass m L over the initial "
             "length L (eq. 6.12.b)")
      .non_negative();
  return s;
}

inline ParamSchema rayleigh_schema() {
  ParamSchema s;
  s.optional_no_default("section", ParamType::section_ref,
                        "section giving E, A, Iz (2D) and also Iy, G, J (3D) for the elastic "
                        "member stiffness K (eq. 6.17); needed when a2 > 0")
      .optional("mass_per_length", ParamType::real, "0",
                "mass m per unit length for the cubic mass matrix M (eq. 6.14); needed when "
                "a1 > 0")
      .non_negative()
      .optional("a1", ParamType::real, "0",
                "mass-proportional Rayleigh constant a1 in C = a1 M + a2 K (eq. 6.16), 1/time; "
                "xi = a1/(2 omega) + a2 omega/2 (eq. 6.19)")
      .non_negative()
      .optional("a2", ParamType::real, "0",
                "stiffness-proportional Rayleigh constant a2 in C = a1 M + a2 K (eq. 6.16), "
                "time")
      .non_negative()
      .optional_no_default("damping", ParamType::any,
                           "target damping instead of a1/a2 (eq. 6.19): {ratio: xi, omega: w, "
                           "proportional: mass|stiffness} at one circular frequency, or "
                           "{ratios: [xi1, xi2], omegas: [w1, w2]} met at two")
      .optional_no_default("orientation", ParamType::reals,
                           "3D only: vector [vx, vy, vz] in the local x-y plane (default: "
                           "global Z, or global X for a member parallel to Z), as elastic_beam")
      .optional_no_default("orient_node", ParamType::node_ref,
                           "3D only: node whose position relative to node 1 gives the "
                           "orientation vector (instead of `orientation`)");
  return s;
}

// ----------------------------------------------------------------------------- factories

inline std::unique_ptr<Element> make_lumped_mass(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  if (ctx.nodes().size() != 1) p.fail("", "a lumped_mass takes one node");
  const double mass = p.real("mass");
  const std::size_t rotations = dim == 2 ? 1 : 3;
  std::vector<double> J;
  const Value& rv = p.value("rotary_inertia");
  if (rv.is_sequence()) {
    J = rv.as_reals(p.entity());
    if (J.size() != rotations)
      p.fail("rotary_inertia", "needs " + std::to_string(rotations) + " value(s) in " +
                                   std::to_string(dim) + "D (one per rotation), found " +
                                   std::to_string(J.size()));
  } else {
    J.assign(rotations, rv.as_real(p.entity()));
  }
  for (double j : J)
    if (!(j >= 0.0)) p.fail("rotary_inertia", "rotary inertias must be >= 0");
  const int m = freedoms_per_node(dim);
  const int translations = m - static_cast<int>(rotations);
  Vector diagonal(m);
  for (int k = 0; k < translations; ++k) diagonal[k] = mass;
  for (std::size_t k = 0; k < rotations; ++k)
    diagonal[translations + static_cast<Eigen::Index>(k)] = J[k];
  return std::make_unique<LumpedMass>(ctx.nodes(), dim, diagonal);
}

inline std::unique_ptr<Element> make_dashpot(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  if (ctx.nodes().size() != 1) p.fail("", "a dashpot takes one node");
  const std::vector<double> c = p.reals("c");
  const std::size_t m = static_cast<std::size_t>(freedoms_per_node(dim));
  const std::size_t translations = dim == 2 ? 2 : 3;
  if (c.size() != m && c.size() != translations)
    p.fail("c", "needs " + std::to_string(m) + " values (one per freedom) or the " +
                    std::to_string(translations) + " translational ones in " + std::to_string(dim) +
                    "D, found " + std::to_string(c.size()));
  Vector constants = Vector::Zero(static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!(c[k] >= 0.0)) p.fail("c", "damping constants must be >= 0");
    constants[static_cast<Eigen::Index>(k)] = c[k];
  }
  return std::make_unique<Dashpot>(ctx.nodes(), dim, constants);
}

inline std::unique_ptr<Element> make_cubic_mass(const ElementContext& ctx, const ParamSet& p) {
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) p.fail("", "a cubic_mass needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]), x2 = ctx.coordinates(nodes[1]);
  if (!((x2 - x1).norm() > 0.0)) p.fail("", "the two nodes coincide (zero length)");
  return std::make_unique<CubicMass>(nodes, ctx.dimension(), x1, x2, p.real("mass_per_length"));
}

inline std::unique_ptr<Element> make_rayleigh(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) p.fail("", "a rayleigh element needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]), x2 = ctx.coordinates(nodes[1]);
  const double L = (x2 - x1).norm();
  if (!(L > 0.0)) p.fail("", "the two nodes coincide (zero length)");
  double a1 = p.real("a1"), a2 = p.real("a2");
  const double m = p.real("mass_per_length");
  if (p.has("damping")) {
    // Target ratios → constants (eq. 6.19).
    if (a1 > 0.0 || a2 > 0.0) p.fail("damping", "give either 'damping' or a1/a2, not both");
    const Value& d = p.value("damping");
    const std::string entity = p.entity();
    if (!d.is_map()) p.fail("damping", "expected {ratio, omega, proportional} or {ratios, omegas}");
    try {
      RayleighConstants c;
      if (const Value* ratios = d.find("ratios")) {
        const Value* omegas = d.find("omegas");
        if (!omegas) p.fail("damping", "'ratios' needs 'omegas'");
        const std::vector<double> xi = ratios->as_reals(entity), w = omegas->as_reals(entity);
        if (xi.size() != 2 || w.size() != 2) p.fail("damping", "two ratios at two omegas");
        c = rayleigh_constants(xi[0], w[0], xi[1], w[1]);
      } else {
        const Value* ratio = d.find("ratio");
        const Value* omega = d.find("omega");
        const Value* kind = d.find("proportional");
        if (!ratio || !omega || !kind)
          p.fail("damping", "expected {ratio, omega, proportional: mass|stiffness}");
        const std::string& k = kind->as_string(entity);
        if (k != "mass" && k != "stiffness")
          p.fail("damping", "'proportional' is mass or stiffness, found '" + k + "'");
        c = rayleigh_constants(
            ratio->as_real(entity), omega->as_real(entity),
            k == "mass" ? RayleighProportion::mass : RayleighProportion::stiffness);
      }
      a1 = c.a1;
      a2 = c.a2;
    } catch (const std::invalid_argument& e) {
      p.fail("damping", e.what());
    }
  }
  if (a1 > 0.0 && !(m > 0.0))
    p.fail("mass_per_length", "a mass-proportional constant a1 > 0 needs mass_per_length > 0");
  if (a2 > 0.0 && !p.has("section"))
    p.fail("section", "a stiffness-proportional constant a2 > 0 needs the member's section");

  const int n = 2 * freedoms_per_node(dim);
  Matrix c_local = Matrix::Zero(n, n);
  if (dim == 2)
    c_local += a1 * Matrix(cubic_mass_local_2d(m * L, L));
  else
    c_local += a1 * Matrix(cubic_mass_local_3d(m * L, L));
  if (a2 > 0.0) {
    const std::string& name = p.string("section");
    const ElasticResultants r = ctx.section(name).elastic();
    const std::string where = "section '" + name + "' ";
    if (!(r.E > 0.0)) p.fail("section", where + "has no positive Young's modulus E");
    if (!(r.A > 0.0)) p.fail("section", where + "has no positive area A");
    if (!(r.Iz > 0.0)) p.fail("section", where + "has no positive I (Iz)");
    if (dim == 2) {
      c_local += a2 * Matrix(linear::local_stiffness_2d(r.E, r.A, r.Iz, L));
    } else {
      if (!(r.Iy > 0.0)) p.fail("section", where + "has no positive Iy (needed in 3D)");
      if (!(r.G >= 0.0) || !(r.J >= 0.0)) p.fail("section", where + "has a negative G or J");
      c_local += a2 * Matrix(linear::local_stiffness_3d(r.E, r.G, r.A, r.Iy, r.Iz, r.J, L));
    }
  }

  const Eigen::Matrix3d R = linear::member_axes(ctx, p, x1, x2);
  return std::make_unique<Rayleigh>(nodes, dim, x1, x2, std::move(c_local), R);
}

}  // namespace chord::dynamics
