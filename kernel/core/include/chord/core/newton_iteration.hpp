#pragma once
/// \file newton_iteration.hpp
/// One equilibrium step (thesis 7.1, 7.3.1): Newton / modified Newton iterations with a set
/// number of stiffness reformations, the two right-hand sides of displacement control
/// (eq. 7.4–7.5), the convergence norms (eq. 7.20–7.21) and the termination tests
/// (eq. 7.22). It owns the assembly and the linear solver; the state it iterates on is the
/// caller's (structure_state.hpp).

#include <chord/core/analysis_settings.hpp>
#include <chord/core/assembler.hpp>
#include <chord/core/model.hpp>
#include <chord/core/solution_refinement.hpp>
#include <chord/core/structure_state.hpp>
#include <chord/linear_solver.hpp>
#include <memory>
#include <string>
#include <vector>

namespace chord {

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

class NewtonIteration {
 public:
  /// `order`: the elements' assembly order (thesis 7.3.2.1).
  NewtonIteration(Model& model, const SolutionSettings& settings, std::vector<std::size_t> order);

  /// Iterate one step from the committed state. On failure the trial state is left as it
  /// was: call revert().
  StepResult try_step(StructureState& state, const StepControl& control);
  /// Accept the trial state (elements and vectors); returns the elements' events.
  std::vector<std::string> commit(StructureState& state);
  /// Discard the trial state (elements and vectors).
  void revert(StructureState& state);

  /// Tangential response pU = K⁻¹·nominal at the committed state (eq. 7.4), with the
  /// number of negative pivots of K (its stability sign).
  Vector nominal_response(StructureState& state, int& negative_pivots);

  /// The critical mode estimate at the converged trial of `state` (goal-oriented
  /// refinement, RefinementContext::limit_mode): the tangent there factorized, inverse
  /// iteration v₀ = K⁻¹p, v_{k+1} = K⁻¹v_k / |v_k| (p the nominal loads), scaled so that
  /// λ·vᵀp = 1; with the number of negative pivots of that tangent. Empty in dynamics, on a
  /// singular tangent, at λ = 0, or when v is orthogonal to p (|vᵀp| ≤ 1e-8 |v||p|: a
  /// bifurcation mode). Leaves the elements' trial state as it was
  /// (they are evaluated again at the same trial).
  Vector limit_mode(StructureState& state, int& negative_pivots);

  /// Dynamic analysis (thesis 6, 7.2): steps are integrated by `integrator` (nullptr: static).
  void set_integrator(TimeIntegrator* integrator) { integrator_ = integrator; }
  /// Begin a dynamic step of length dt from the committed state.
  void start_dynamic_step(const StructureState& state, double dt);
  /// Trial velocities and accelerations for a displacement increment (dynamic only).
  void kinematics_for(const Vector& du, Vector& velocity, Vector& acceleration) const;

  /// Fill the norm's reference values left at 0 from the loads and the model size;
  /// `largest_force` / `largest_moment` add loads the patterns do not show yet (the peaks of
  /// time-varying loads).
  void default_references(const StructureState& state, double largest_force = 0.0,
                          double largest_moment = 0.0);
  const SolutionSettings& settings() const { return settings_; }
  /// The reference values of the norms (kept in checkpoints).
  SolutionSettings& references() { return settings_; }

  /// Statistics of the linear solver's last factorization (front, negative pivots: those of
  /// try_step()'s factorizations only when asked for by count_negative_pivots_in_steps()).
  const SolverStatistics& front() const { return solver_->statistics(); }
  /// Whether try_step()'s factorizations count the tangent's negative pivots (default no:
  /// only nominal_response() needs them, and a static time history's limit-point stop).
  void count_negative_pivots_in_steps(bool wanted) { pivots_in_steps_ = wanted; }
  /// The assembly order of the elements (model indices).
  const std::vector<std::size_t>& order() const { return topology_.order; }
  /// "element 7 (quartic)", for messages.
  std::string describe(std::size_t element) const { return assembler_.describe(element); }

  /// The model's nodes and elements changed (subdivision): take the new assembly order.
  void mesh_changed(std::vector<std::size_t> order);

 private:
  double force_norm(const Vector& residual) const;
  double displacement_norm(const Vector& du) const;
  /// The element tangents the solver factorizes (the assembler's, element by element).
  LinearSolver::ElementMatrix tangents() const;
  /// Factorize the assembler's tangents, counting the negative pivots when `count`.
  void factorize(bool count);
  /// Solve with the factors, each column of `rhs` in place; refined (refine_solves).
  void solve(Eigen::Ref<Eigen::MatrixXd> rhs);
  /// Freedom flags and work space for the model's current freedoms.
  void size_freedoms();
  /// Member-load scales at load factor λ of `state` (base + λ·nominal), given to the
  /// assembler; nothing when the model has no member loads.
  void set_load_scales(const StructureState& state, double lambda);
  /// Nominal loads plus the member-load rate of `forces` at free freedoms (0 at fixed ones).
  Vector nominal_load(const StructureState& state, const ForceFamilies& forces) const;

  Model& model_;
  SolutionSettings settings_;
  Assembler assembler_;
  SolverTopology topology_;  // of the solver: the elements' nodes and assembly order
  std::unique_ptr<LinearSolver> solver_;
  SolutionRefinement refinement_;
  Eigen::MatrixXd solve_rhs_;  // the right-hand sides refine() measures residuals against
  std::vector<bool> fixed_;
  std::vector<bool> rotation_;
  TimeIntegrator* integrator_ = nullptr;
  bool pivots_in_steps_ = false;
  Eigen::MatrixXd rhs_;
  Vector residual_, du_, step_increment_;  // try_step()'s work vectors
  ForceFamilies mode_forces_;              // limit_mode()'s evaluation
  Vector scale_value_, scale_rate_;        // member-load scales of the current trial
  std::unique_ptr<MemberLoadScales> scales_;
};

}  // namespace chord
