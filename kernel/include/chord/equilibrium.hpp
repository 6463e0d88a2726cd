#pragma once
/// \file equilibrium.hpp
/// One equilibrium step of proportional loading (thesis 7.1, 7.3.1): the structure state
/// (trial and committed displacements and load factor), the iterations with a set number of
/// stiffness reformations, the two right-hand sides of displacement control (eq. 7.4), the
/// convergence norms (eq. 7.20–7.21) and the termination tests (eq. 7.22).

#include <array>
#include <chord/assembler.hpp>
#include <chord/linear_solver.hpp>
#include <chord/model.hpp>
#include <chord/run_settings.hpp>
#include <chord/solution_refinement.hpp>
#include <chord/state_archive.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord {

/// Applied loading P = base + λ·nominal (forces at free freedoms, displacements at fixed).
struct LoadPattern {
  Vector base_force, base_displacement;
  Vector nominal_force, nominal_displacement;
};

/// What a step controls (thesis 7.1.1, 7.1.2 eq. 7.4–7.5).
struct StepControl {
  enum class Kind { load, displacement, element_displacement } kind = Kind::load;
  double load_increment = 0.0;          ///< load control: Δλ
  double displacement_increment = 0.0;  ///< displacement control: ΔU_f (or ΔU_f2 − ΔU_f1)
  int freedom = -1, freedom2 = -1;

  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.kind, self.load_increment, self.displacement_increment, self.freedom, self.freedom2);
  }
};

struct StepResult {
  bool converged = false;
  int iterations = 0;
  double norm = 0.0;
  std::string reason;  ///< why the step was terminated
};

class Equilibrium {
 public:
  Equilibrium(Model& model, const SolutionSettings& settings, std::vector<std::size_t> order);

  /// Iterate one step from the committed state. On failure the trial state is left as it
  /// was: call revert().
  StepResult try_step(const StepControl& control);
  /// Accept the trial state; returns the elements' events (for progress.log).
  std::vector<std::string> commit();
  void revert();

  /// Automatic subdivision (thesis 3.4), after a converged trial and before commit: every
  /// element may propose a replacement (Element::refine). When any does, the trial is
  /// discarded, new nodes get their freedoms (displacements of the last equilibrium), the
  /// new elements take the parent's place in the frontal order (7.3.2.2), and the caller
  /// re-applies the step. Returns the progress.log lines (empty: nothing refined).
  std::vector<std::string> subdivide();

  /// One element's refinement, as subdivide() needs it replayed (checkpoints).
  struct RefinementRecord {
    long element_id = 0;
    std::string parent_state;  ///< Element::save_state at the converged trial
    /// Node values the element's refine() read: node, then displacements, velocities,
    /// accelerations.
    std::vector<std::pair<int, std::array<Vector, 3>>> node_values;
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.element_id, self.parent_state, self.node_values);
    }
  };
  struct PendingNode {
    Eigen::Vector3d position;
    Vector displacement, velocity, acceleration;
  };
  /// Checkpoints: from now on, keep what each subdivision needs to be replayed (the refined
  /// element's state at its converged trial and the node values its refine() read).
  void keep_refinement_journal() { journal_on_ = true; }
  /// Write the committed state: the refinement journal, displacements, velocities,
  /// accelerations, resistance, load factor, load pattern, norm references, frontal order
  /// and every element's state. Throws CheckpointError naming an element whose type cannot
  /// be checkpointed.
  void save_state(StateWriter& out) const;
  /// Read what save_state() wrote into an Equilibrium built the same way from the same run
  /// file: the journal's subdivisions are replayed first (the mesh grows as it did), then
  /// the vectors and the elements' states are restored. Throws CheckpointError.
  void load_state(StateReader& in);

  /// Dynamic analysis (thesis 6, 7.2): steps are integrated by `integrator` (nullptr: static).
  void set_integrator(TimeIntegrator* integrator) { integrator_ = integrator; }
  /// Begin a dynamic step of length dt from the committed state.
  void start_dynamic_step(double dt);
  /// Velocities and accelerations of the committed state; set them for the initial state.
  const Vector& velocities() const { return Vc_; }
  const Vector& accelerations() const { return Ac_; }
  void set_kinematics(const Vector& velocity, const Vector& acceleration);
  /// Trial accelerations for a displacement increment (integrator's map; dynamic only).
  void kinematics_for(const Vector& du, Vector& velocity, Vector& acceleration) const;

  /// Tangential response pU = K⁻¹·nominal at the committed state (eq. 7.4), with the
  /// number of negative pivots of K (its stability sign).
  Vector nominal_response(int& negative_pivots);

  LoadPattern& load() { return load_; }
  double load_factor() const { return lambda_c_; }
  void set_load_factor(double lambda) { lambda_ = lambda_c_ = lambda; }
  const Vector& displacements() const { return Uc_; }
  /// Resistance forces at the committed state (reactions at restrained freedoms).
  const Vector& resistance() const { return Fc_; }
  const ForceFamilies& committed_forces() const { return families_c_; }
  /// Statistics of the linear solver's last factorization (front, negative pivots).
  const SolverStatistics& front() const { return solver_->statistics(); }
  /// The committed value of a tracked quantity (history.csv column).
  double tracked(const Track& track) const;
  /// Fill reference values of the norm left at 0 from the loads and the model size;
  /// `largest_force` / `largest_moment` add loads the patterns do not show yet (the peaks of
  /// time-varying loads).
  void default_references(double largest_force = 0.0, double largest_moment = 0.0);
  const SolutionSettings& settings() const { return settings_; }

 private:
  double force_norm(const Vector& residual) const;
  double displacement_norm(const Vector& du) const;
  /// The element tangents the solver factorizes (the assembler's, element by element).
  LinearSolver::ElementMatrix tangents() const;
  void factorize();
  /// Solve with the factors, each column of `rhs` in place; refined (refine_solves).
  void solve(Eigen::Ref<Eigen::MatrixXd> rhs);
  /// Resize the state vectors after nodes were added (new entries: zero).
  void grow_freedoms();

  /// The model side of a subdivision round: add the pending nodes, put each refined
  /// element's replacement in its place (model and frontal order), grow the state vectors.
  std::vector<std::string> apply_refinements(
      std::vector<PendingNode>& pending,
      std::vector<std::pair<std::size_t, Refinement>>& refinements);

  Model& model_;
  SolutionSettings settings_;
  Assembler assembler_;
  SolverTopology topology_;  // of the solver: the elements' nodes and assembly order
  std::unique_ptr<LinearSolver> solver_;
  SolutionRefinement refinement_;
  Eigen::MatrixXd solve_rhs_;  // the right-hand sides refine() measures residuals against
  LoadPattern load_;
  std::vector<bool> fixed_;
  std::vector<bool> rotation_;
  Vector U_, Uc_, Fc_;
  ForceFamilies families_, families_c_;
  TimeIntegrator* integrator_ = nullptr;
  Vector V_, A_, Vc_, Ac_;
  double lambda_ = 0.0, lambda_c_ = 0.0;
  Eigen::MatrixXd rhs_;
  bool journal_on_ = false;
  std::vector<std::vector<RefinementRecord>> journal_;  ///< one entry per subdivision round
};

}  // namespace chord
