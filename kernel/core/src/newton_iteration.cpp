/// \file newton_iteration.cpp
#include <chord/core/frontal_solver.hpp>
#include <chord/core/newton_iteration.hpp>
#include <chord/errors.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace chord {

NewtonIteration::NewtonIteration(Model& model, const SolutionSettings& settings,
                                 std::vector<std::size_t> order)
    : model_(model), settings_(settings), assembler_(model) {
  assembler_.set_threads(settings.threads);
#ifdef _OPENMP
  // `threads` also bounds Eigen's matrix products (the front's rank-k updates), which
  // otherwise take every core: the analysing thread's own OpenMP setting, not a global one.
  omp_set_num_threads(std::max(1, settings.threads));
#endif
  // The solver chosen in the run file (a registry entry); without one, the kernel's own.
  if (settings.solver.entry)
    solver_ = std::get<SolverFactory>(settings.solver.entry->factory)(settings.solver.params);
  else
    solver_ = std::make_unique<FrontalSolver>();
  topology_.dofs_per_node = model.freedoms_per_node();
  topology_.num_nodes = model.num_nodes();
  topology_.element_nodes = assembler_.element_nodes();
  topology_.order = std::move(order);
  solver_->set_topology(topology_);
  refinement_.set_topology(topology_);
  size_freedoms();
}

void NewtonIteration::size_freedoms() {
  const int n = model_.num_freedoms();
  fixed_ = model_.restrained();
  rotation_.resize(static_cast<std::size_t>(n));
  for (int g = 0; g < n; ++g)
    rotation_[static_cast<std::size_t>(g)] = model_.is_rotation(g % model_.freedoms_per_node());
  rhs_.resize(n, 2);
}

void NewtonIteration::mesh_changed(std::vector<std::size_t> order) {
  size_freedoms();
  assembler_.refresh();
  topology_.num_nodes = model_.num_nodes();
  topology_.element_nodes = assembler_.element_nodes();
  topology_.order = std::move(order);
  solver_->set_topology(topology_);
  refinement_.set_topology(topology_);
}

void NewtonIteration::set_load_scales(const StructureState& state, double lambda) {
  if (!model_.has_member_loads()) return;
  // Every iteration: written in place (no allocation once sized); the scales' references
  // are rebound only when the vectors are resized.
  const Eigen::Index n = model_.member_load_sources();
  if (scale_value_.size() != n || !scales_) {
    scale_value_.resize(n);
    scale_rate_.resize(n);
    scales_ = std::make_unique<MemberLoadScales>(MemberLoadScales{scale_value_, scale_rate_});
  }
  if (state.load.nominal_scale.size() == n)
    scale_rate_ = state.load.nominal_scale;
  else
    scale_rate_.setZero();
  if (state.load.base_scale.size() == n)
    scale_value_ = state.load.base_scale + lambda * scale_rate_;
  else
    scale_value_ = lambda * scale_rate_;
  assembler_.set_load_scales(scales_.get());
}

void NewtonIteration::default_references(const StructureState& state, double largest_force,
                                         double largest_moment) {
  double fmax = largest_force, mmax = largest_moment;
  const Model& model = model_;
  if (model.has_member_loads()) {
    // Member loads: their equivalent nodal forces with every source at 1, at the committed
    // state.
    const Eigen::Index n = model.member_load_sources();
    scale_value_ = state.load.base_scale.size() == n ? state.load.base_scale : Vector::Zero(n);
    scale_rate_ = Vector::Ones(n);
    scales_ = std::make_unique<MemberLoadScales>(MemberLoadScales{scale_value_, scale_rate_});
    assembler_.set_load_scales(scales_.get());
    ForceFamilies probe;
    assembler_.evaluate(state.Uc, state.Uc, nullptr, false, probe);
    assembler_.revert();
    // Their forces only: the equivalent end moments of a fine mesh cancel at inner nodes
    // and would make a needlessly small moment reference (then: force × model size).
    for (Eigen::Index g = 0; g < probe.load_rate.size(); ++g)
      if (!rotation_[static_cast<std::size_t>(g)])
        fmax = std::max(fmax, std::abs(probe.load_rate[g]));
  }
  for (const Vector* v : {&state.load.nominal_force, &state.load.base_force,
                          &model.initial_loads().force, &model.nominal_loads().force})
    for (Eigen::Index g = 0; g < v->size(); ++g) {
      const double x = std::abs((*v)[g]);
      if (rotation_[static_cast<std::size_t>(g)])
        mmax = std::max(mmax, x);
      else
        fmax = std::max(fmax, x);
    }
  // Model size: the diagonal of the nodes' bounding box.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const Node& node : model_.nodes()) {
    lo = lo.cwiseMin(node.position);
    hi = hi.cwiseMax(node.position);
  }
  const double size = model_.num_nodes() ? std::max((hi - lo).norm(), 1e-30) : 1.0;
  if (settings_.reference_force <= 0.0) settings_.reference_force = fmax > 0.0 ? fmax : 1.0;
  if (settings_.reference_moment <= 0.0)
    settings_.reference_moment = mmax > 0.0 ? mmax : settings_.reference_force * size;
  if (settings_.reference_translation <= 0.0) settings_.reference_translation = size;
  if (settings_.reference_rotation <= 0.0) settings_.reference_rotation = 1.0;
}

double NewtonIteration::force_norm(const Vector& residual) const {
  // Eq. 7.20 (out-of-balance forces), free freedoms only.
  double sum = 0.0;
  for (Eigen::Index g = 0; g < residual.size(); ++g) {
    if (fixed_[static_cast<std::size_t>(g)]) continue;
    const double r = rotation_[static_cast<std::size_t>(g)] ? settings_.reference_moment
                                                            : settings_.reference_force;
    sum += (residual[g] / r) * (residual[g] / r);
  }
  return std::sqrt(sum);
}

double NewtonIteration::displacement_norm(const Vector& du) const {
  // Eq. 7.20 (iterative displacement increments).
  double sum = 0.0;
  for (Eigen::Index g = 0; g < du.size(); ++g) {
    const double r = rotation_[static_cast<std::size_t>(g)] ? settings_.reference_rotation
                                                            : settings_.reference_translation;
    sum += (du[g] / r) * (du[g] / r);
  }
  return std::sqrt(sum);
}

LinearSolver::ElementMatrix NewtonIteration::tangents() const {
  return [this](std::size_t e) -> const Eigen::MatrixXd& { return assembler_.tangent(e); };
}

void NewtonIteration::factorize(bool count) {
  solver_->count_negative_pivots(count);
  solver_->factorize(tangents(), fixed_);
}

void NewtonIteration::solve(Eigen::Ref<Eigen::MatrixXd> rhs) {
  if (!settings_.refine_solves) {
    solver_->solve(rhs);
    return;
  }
  // The right-hand sides kept for the residuals (room for two: no allocation per solve).
  if (solve_rhs_.rows() != rhs.rows() || solve_rhs_.cols() < rhs.cols())
    solve_rhs_.resize(rhs.rows(), std::max<Eigen::Index>(rhs.cols(), 2));
  solve_rhs_.leftCols(rhs.cols()) = rhs;
  solver_->solve(rhs);
  refinement_.refine(*solver_, tangents(), fixed_, solve_rhs_.leftCols(rhs.cols()), rhs);
}

namespace {
std::string pivot_message(const SingularPivot& p, const Model& model) {
  std::ostringstream os;
  os << "singular tangent (a mechanism or a limit point) at node " << model.node(p.node()).id
     << " freedom " << model.freedom_names()[static_cast<std::size_t>(p.freedom())];
  return os.str();
}
}  // namespace

void NewtonIteration::start_dynamic_step(const StructureState& state, double dt) {
  integrator_->start_step(dt, state.Uc, state.Vc, state.Ac);
}

void NewtonIteration::kinematics_for(const Vector& du, Vector& velocity,
                                     Vector& acceleration) const {
  integrator_->kinematics(du, velocity, acceleration);
}

Vector NewtonIteration::nominal_load(const StructureState& state,
                                     const ForceFamilies& forces) const {
  // Eq. 7.4's nominal load vector: the nodal nominal loads plus the member loads' rate
  // ∂f/∂λ at the evaluated state, at free freedoms (zero at fixed ones).
  const Eigen::Index n = model_.num_freedoms();
  Vector p = Vector::Zero(n);
  for (Eigen::Index g = 0; g < n; ++g)
    if (!fixed_[static_cast<std::size_t>(g)])
      p[g] = state.load.nominal_force[g] + forces.load_rate[g];
  return p;
}

Vector NewtonIteration::nominal_response(StructureState& state, int& negative_pivots) {
  set_load_scales(state, state.lambda_c);
  assembler_.evaluate(state.Uc, state.Uc, nullptr, true, state.forces);
  factorize(true);
  negative_pivots = solver_->statistics().negative_pivots;
  Eigen::MatrixXd column = nominal_load(state, state.forces);
  for (Eigen::Index g = 0; g < column.rows(); ++g)
    if (fixed_[static_cast<std::size_t>(g)]) column(g, 0) = state.load.nominal_displacement[g];
  solve(column);
  assembler_.revert();
  return column.col(0);
}

Vector NewtonIteration::limit_mode(StructureState& state, int& negative_pivots) {
  negative_pivots = 0;
  if (integrator_) return {};
  // The tangent at the converged trial (the last factors may be of an earlier iterate).
  set_load_scales(state, state.lambda);
  assembler_.evaluate(state.U, state.Uc, nullptr, true, mode_forces_);
  try {
    factorize(true);  // the negative pivots tell the limit passed
  } catch (const SingularPivot&) {
    return {};
  }
  negative_pivots = solver_->statistics().negative_pivots;
  const Vector p = nominal_load(state, mode_forces_);
  // Inverse iteration: the factors' eigenvector of smallest |eigenvalue| (fixed freedoms
  // carry zero right-hand sides, so the iterates stay zero there).
  constexpr int kInverseIterations = 6;
  Eigen::MatrixXd v = p;
  solve(v);
  for (int k = 0; k < kInverseIterations; ++k) {
    const double size = v.norm();
    if (!(size > 0.0) || !v.allFinite()) return {};
    v /= size;
    solve(v);
  }
  // A mode (numerically) orthogonal to the load is a bifurcation's, not a limit point's: the
  // limit-load estimate −φᵀΔf/φᵀp does not apply, and no mode is offered.
  const double along = v.col(0).dot(p);
  if (!(std::abs(along) > 1e-8 * v.norm() * p.norm())) return {};
  const double work = state.lambda * along;
  if (!(std::abs(work) > 0.0) || !std::isfinite(work)) return {};
  return v.col(0) / work;
}

StepResult NewtonIteration::try_step(StructureState& state, const StepControl& control) {
  StepResult result;
  state.U = state.Uc;
  state.lambda = state.lambda_c;
  const int n = model_.num_freedoms();
  // Work vectors kept between steps (no allocation once sized).
  Vector& residual = residual_;
  Vector& du = du_;
  Vector& step_increment = step_increment_;
  residual.resize(n);
  du.resize(n);
  step_increment.resize(n);
  double previous_norm = std::numeric_limits<double>::infinity();
  const bool force_norm_used = settings_.norm == SolutionSettings::Norm::force;
  const int reformations = std::max(1, settings_.reformations);
  const ResidualWeights w = integrator_ ? integrator_->weights() : ResidualWeights{};
  GlobalKinematics kinematics;
  if (integrator_) {
    kinematics.velocity = &state.V;
    kinematics.acceleration = &state.A;
    kinematics.factors = integrator_->factors();
  }
  for (int i = 0;; ++i) {  // i: iterations (solves) done so far in this step
    const bool reform = i < reformations;
    try {
      if (integrator_) {
        // Kinematic update from the step's displacement increment; at i = 0 this is the
        // predictor, whose inertia and damping forces update the resistance (eq. 7.17–7.19).
        step_increment = state.U - state.Uc;
        integrator_->kinematics(step_increment, state.V, state.A);
      }
      set_load_scales(state, state.lambda);
      assembler_.evaluate(state.U, state.Uc, integrator_ ? &kinematics : nullptr, reform,
                          state.forces);
    } catch (const SolutionError& e) {
      result.reason = e.what();
      return result;
    }
    // Out-of-balance forces G = P − F at free freedoms (eq. 7.2, 7.11): each force family
    // weighted on its new and old values by the integrator (Newmark: 1 and 0).
    for (int g = 0; g < n; ++g) {
      if (fixed_[static_cast<std::size_t>(g)]) {
        residual[g] = 0.0;
        continue;
      }
      const double resistance =
          w.internal_new * state.forces.internal[g] + w.internal_old * state.forces_c.internal[g] +
          w.damping_new * state.forces.damping[g] + w.damping_old * state.forces_c.damping[g] +
          w.inertia_new * state.forces.inertia[g] + w.inertia_old * state.forces_c.inertia[g];
      residual[g] = state.load.base_force[g] +
                    w.load_time * state.lambda * state.load.nominal_force[g] - resistance;
    }
    if (i > 0) {
      const double norm = force_norm_used ? force_norm(residual) : displacement_norm(du);
      result.norm = norm;
      result.iterations = i;
      const bool norm_meaningful = force_norm_used || i > 1;  // first δU is the predictor
      if (norm_meaningful && norm < settings_.tolerance) {
        result.converged = true;
        return result;
      }
      if (!std::isfinite(norm) || norm > settings_.max_norm) {
        result.reason = "convergence norm exceeds max_norm";
        return result;
      }
      if (norm_meaningful && i > settings_.divergence_check_after && norm > previous_norm) {
        result.reason =
            "diverging after iteration " + std::to_string(settings_.divergence_check_after);
        return result;
      }
      if (norm_meaningful) previous_norm = norm;
      if (i >= settings_.iterations) {
        result.reason = "no convergence in " + std::to_string(settings_.iterations) + " iterations";
        return result;
      }
    }
    if (reform) {
      try {
        factorize(pivots_in_steps_);
      } catch (const SingularPivot& p) {
        result.reason = pivot_message(p, model_);
        return result;
      }
    }
    // Two right-hand sides (eq. 7.4): nominal loads → pU, out-of-balance → gU.
    for (int g = 0; g < n; ++g) {
      if (fixed_[static_cast<std::size_t>(g)]) {
        rhs_(g, 0) = state.load.nominal_displacement[g];
        rhs_(g, 1) = state.load.base_displacement[g] +
                     state.lambda * state.load.nominal_displacement[g] - state.U[g];
      } else {
        // The load as the residual weights it; member loads sit in the resistance.
        rhs_(g, 0) =
            w.load_time * state.load.nominal_force[g] + w.internal_new * state.forces.load_rate[g];
        rhs_(g, 1) = residual[g];
      }
    }
    // Under load control the nominal response is used at the first iteration only.
    const bool nominal_used = control.kind != StepControl::Kind::load || i == 0;
    if (nominal_used)
      solve(rhs_);
    else
      solve(rhs_.rightCols(1));
    const auto pU = rhs_.col(0);
    const auto gU = rhs_.col(1);
    double dlambda = 0.0;
    switch (control.kind) {
      case StepControl::Kind::load:
        dlambda = i == 0 ? control.load_increment : 0.0;
        break;
      case StepControl::Kind::displacement: {
        const int f = control.freedom;
        const double target = state.Uc[f] + control.displacement_increment;
        if (std::abs(pU[f]) < 1e-300) {
          result.reason = "no response of the controlled freedom to the nominal loads";
          return result;
        }
        dlambda = (target - state.U[f] - gU[f]) / pU[f];
        break;
      }
      case StepControl::Kind::element_displacement: {
        const int f1 = control.freedom, f2 = control.freedom2;
        const double target = state.Uc[f2] - state.Uc[f1] + control.displacement_increment;
        const double p = pU[f2] - pU[f1];
        if (std::abs(p) < 1e-300) {
          result.reason = "no response of the controlled element freedoms to the nominal loads";
          return result;
        }
        dlambda = (target - (state.U[f2] - state.U[f1]) - (gU[f2] - gU[f1])) / p;  // eq. 7.5
        break;
      }
    }
    if (nominal_used)
      du = dlambda * pU + gU;
    else
      du = gU;  // column 0 holds no solution here
    if (!du.allFinite()) {
      result.reason = "NaN in the iterative displacements";
      return result;
    }
    state.U += du;
    state.lambda += dlambda;
  }
}

std::vector<std::string> NewtonIteration::commit(StructureState& state) {
  std::vector<std::string> events = assembler_.commit();
  state.commit();
  return events;
}

void NewtonIteration::revert(StructureState& state) {
  assembler_.revert();
  state.revert();
}

}  // namespace chord
