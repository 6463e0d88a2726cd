#pragma once
/// \file element.hpp
/// The element interface: the only thing the kernel knows about an element.
///
/// The kernel gives an element the trial displacements of its freedoms; the element
/// gives back global forces and the global tangent. After equilibrium the kernel commits
/// every element; after a failed step it reverts them. Elements keep their own trial and
/// committed state (never globals).

#include <Eigen/Core>
#include <chord/state_archive.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

/// Velocities and accelerations of the element's freedoms at the trial (dynamic runs only).
struct ElementKinematics {
  Eigen::Ref<const Vector> velocity;
  Eigen::Ref<const Vector> acceleration;
};

/// A load along a beam-column element (beyond the thesis; docs/member-loads.md): uniform
/// over the original length or concentrated at a fraction of it, in global axes (fixed
/// direction) or in the element's local axes (following the member as it rotates).
struct MemberLoad {
  enum class Kind { distributed, point };
  Kind kind = Kind::distributed;
  bool local_axes = false;  ///< true: components along the element's local x, y (, z)
  /// Force per unit original length (distributed) or force (point); 2D uses x and y.
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  double at = 0.0;  ///< point loads: distance from the first node / length, in [0, 1]
  int source = 0;   ///< the load scale that multiplies it (MemberLoadScales)
};

/// The load scales at a trial: member loads of source k are multiplied by value[k];
/// rate[k] = ∂value[k]/∂λ, λ the load factor of the step (the nominal part).
struct MemberLoadScales {
  Eigen::Ref<const Vector> value;
  Eigen::Ref<const Vector> rate;
};

/// Trial displacements of the element's freedoms, in the order of nodes() with the
/// model's freedoms per node (2D: ux uy rz; 3D: ux uy uz rx ry rz) for each node.
struct ElementTrial {
  Eigen::Ref<const Vector> total;      ///< from the initial configuration (thesis 7.24, 2D)
  Eigen::Ref<const Vector> increment;  ///< from the last committed state (thesis 7.24, 3D)
  const ElementKinematics* kinematics = nullptr;  ///< null in static analysis
  bool want_tangent = true;  ///< false: forces only (tangent may be left empty)
  /// Scales of the element's member loads (null when the model has none).
  const MemberLoadScales* loads = nullptr;
};

/// What an element returns for a trial. Structural elements fill `force`/`stiffness`;
/// non-structural dynamic elements (mass, damping) fill the inertia or damping parts.
/// Empty vectors/matrices mean "no contribution". The kernel combines them with the
/// time integrator's weights and effective-stiffness factors (thesis eq. 6.4, 6.6).
///
/// The kernel keeps one response per element between calls, so that no call allocates: on
/// entry to Element::compute() the fields hold what this element returned at its previous
/// call (all empty at its first call, and again after the model's elements change). So an
/// element sets, at every call, every field it contributes — assigning a vector or matrix
/// of the size it already has reuses its storage (`response.force = f;` with a fixed-size
/// f, or writing the entries after `resize`, which keeps the storage when the size is the
/// same) — and empties (`resize(0)`) a field it filled before and contributes nothing to
/// now. The matrices need not be set when `want_tangent` is false (the kernel reads them
/// only with the tangent). An element that assigns fresh vectors at every call, as before
/// this rule, is as correct (it allocates).
struct ElementResponse {
  Vector force;          ///< resistance forces (global, element freedoms)
  Matrix stiffness;      ///< tangent of `force` with respect to the displacements
  Vector damping_force;  ///< damping forces C·v
  Matrix damping;        ///< tangent of damping_force with respect to velocities
  Vector inertia_force;  ///< inertia forces M·a
  Matrix mass;           ///< tangent of inertia_force with respect to accelerations
  /// Elements with member loads: ∂(member-load equivalent forces)/∂λ at the trial, global,
  /// on the element's freedoms (`force` is the resistance minus those equivalent forces at
  /// the scales' values, `stiffness` includes their load stiffness). Empty: none.
  Vector load_rate;
  /// Empties every field (frees its storage); for a response a caller keeps itself.
  void clear();
};

/// Named scalar quantities an element reports for output (committed state only).
using ElementReport = std::vector<std::pair<std::string, double>>;

class Element;

/// What the kernel offers an element that refines itself (automatic subdivision, thesis 3.4).
class RefinementContext {
 public:
  virtual ~RefinementContext() = default;
  virtual int dimension() const = 0;
  /// Initial coordinates of a model node (z = 0 in 2D).
  virtual Eigen::Vector3d coordinates(int node) const = 0;
  /// Global displacements of a node at the last equilibrium (model freedoms per node).
  virtual Vector displacements(int node) const = 0;
  /// Velocities and accelerations of a node at the last equilibrium (zero in statics).
  virtual Vector velocities(int node) const = 0;
  virtual Vector accelerations(int node) const = 0;
  /// A new node at `position` (initial configuration) with global displacements,
  /// velocities and accelerations at the last equilibrium (empty: zero); returns its model
  /// node index.
  virtual int add_node(const Eigen::Vector3d& position, const Vector& displacement,
                       const Vector& velocity = {}, const Vector& acceleration = {}) = 0;
  /// Id of the element being refined.
  virtual long element_id() const = 0;
  /// Goal-oriented refinement for the first limit load (docs/geometric-refinement.md, "The
  /// limit-load goal"): the critical mode φ at the converged trial — the tangent's
  /// eigenvector of smallest |eigenvalue| (inverse iteration from K⁻¹p) — on a node's
  /// freedoms (model freedoms per node), scaled so that λ·φᵀp = 1 (p the nominal loads, λ
  /// the trial's load factor). A change Δf of the internal forces then changes the critical
  /// load factor by δλ_c/λ ≈ −φᵀΔf. The kernel computes it on the first call of a round and
  /// keeps it for the round; it offers it in static runs until the first limit point has
  /// been passed (a committed step whose tangent had a negative eigenvalue). Empty: not
  /// offered (the default; also dynamics, no nominal load, a singular tangent).
  virtual Vector limit_mode(int /*node*/) { return {}; }
};

/// One element of a replacement: its type name (for output and counts) and the instance,
/// already carrying the state of the last equilibrium.
struct RefinedElement {
  std::string type;
  std::unique_ptr<Element> element;
};

/// An element's replacement: the new elements in assembly order, lines for progress.log and
/// the reason in one word (e.g. "geometric"), by which progress.log and summary.json count
/// the splits apart; empty: the element's ordinary subdivision (counted only in the total).
struct Refinement {
  std::vector<RefinedElement> elements;
  std::vector<std::string> log;
  std::string reason;
};

class Element {
 public:
  virtual ~Element() = default;

  /// Model node indices carrying the element's freedoms, in freedom order.
  virtual const std::vector<int>& nodes() const = 0;

  /// Forces and tangent for a trial. Must not change the committed state. `response` holds
  /// this element's previous response (see ElementResponse): set what you contribute.
  virtual void compute(const ElementTrial& trial, ElementResponse& response) = 0;
  /// Accept the last trial as the committed (equilibrium) state.
  virtual void commit() = 0;
  /// Discard trial state: the next compute() starts from the committed state.
  virtual void revert() = 0;

  /// Committed state for output (e.g. chord forces, end forces, hinge state).
  virtual ElementReport report() const { return {}; }
  /// True for mass/damping elements: they never take part in subdivision and
  /// contribute nothing in static analysis.
  virtual bool is_structural() const { return true; }

  /// Member loads (beam-column elements): take a load along the element, kept through
  /// subdivision (children carry their share). false (the default): this element takes
  /// none, and the run file's load is refused naming it.
  virtual bool add_member_load(const MemberLoad& /*load*/) { return false; }

  /// Events of the last commit, in the engineer's words (e.g. "plastic hinge formed at
  /// end 1"): the kernel writes them to progress.log with the element named, then they are
  /// cleared. Called once after each commit.
  virtual std::vector<std::string> take_events() { return {}; }

  /// Automatic subdivision (thesis 3.4). Called after a step converged, before commit: an
  /// element whose trial state calls for refinement (e.g. plasticity inside its length)
  /// returns its replacement, built from its committed state (the last equilibrium), with
  /// new nodes added through `context`. The kernel then discards the step, puts the new
  /// elements where this one was in the assembly order, and re-applies the step. An empty
  /// Refinement (the default) keeps the element.
  virtual Refinement refine(RefinementContext& /*context*/) { return {}; }

  /// For drawing (VTK output): `segments` + 1 points along the committed deflected element,
  /// ends included, in global coordinates (z = 0 in 2D), given the deflected position of
  /// nodes().front(). Empty (the default): the kernel draws straight lines between the
  /// element's deflected nodes.
  virtual std::vector<Eigen::Vector3d> deflected_shape(const Eigen::Vector3d& /*first_end*/,
                                                       int /*segments*/) const {
    return {};
  }
  /// Checkpoints (`chord run --checkpoint-every N`, `chord resume`): write every member that
  /// changes during the analysis — committed and trial state, materials, curves — so that
  /// load_state() on an element built the same way (from the run file, or by the same
  /// refine() of its parent) restores it to the last bit. The trial part matters: subdivision
  /// is replayed from the parent's state at its converged trial. false (the default): this
  /// element cannot be checkpointed and `--checkpoint-every` refuses the run, naming it.
  virtual bool save_state(StateWriter& /*out*/) const { return false; }
  virtual void load_state(StateReader& in) {
    in.fail("this element type keeps no checkpoint state");
  }
};

}  // namespace chord
