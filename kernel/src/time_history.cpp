#include <algorithm>
#include <chord/checkpoint.hpp>
#include <chord/equilibrium.hpp>
#include <chord/initial_loads.hpp>
#include <chord/step_record.hpp>
#include <chord/step_reduction.hpp>
#include <chord/subdivision.hpp>
#include <chord/time_history.hpp>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace chord {
namespace {

class TimeStepping {
 public:
  TimeStepping(Model& model, const RunSettings& settings, ResultsWriter& results,
               RunSummary& summary, Checkpoints& checkpoints)
      : model_(model),
        settings_(settings),
        results_(results),
        summary_(summary),
        checkpoints_(checkpoints),
        dynamic_(settings.type == "dynamic"),
        equilibrium_(model, settings.solution, plan_assembly_order(model, results, summary)),
        initial_elements_(static_cast<long>(model.elements().size())) {}

  void run();

 private:
  /// Applied forces at free freedoms and displacement targets at restrained ones at time t
  /// (initial loads plus every varying load times its curve).
  void loads_at(double t, Vector& force, Vector& displacement) const;
  /// Set up the load pattern of a step t → t + h (thesis 7.2: eq. 7.10–7.11).
  void prepare_step(double t, double h);
  void record(int stage, int level, double time, const StepResult& step);
  /// Where a stage stands between two steps (what a checkpoint keeps of the loop).
  struct StageProgress {
    std::size_t stage = 0;  // index in settings.stages
    double time = 0.0;      // committed time
    double dt = 0.0;        // the stage's step
    int steps_done = 0;
    ReductionLevels levels{1};
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.stage, self.time, self.dt, self.steps_done, self.levels);
    }
  };
  void write_checkpoint(const StageProgress& progress);
  /// The committed state for the ParaView files (with velocities, accelerations if dynamic).
  DrawnState drawn_state() const {
    DrawnState state{&equilibrium_.displacements()};
    if (dynamic_) {
      state.velocities = &equilibrium_.velocities();
      state.accelerations = &equilibrium_.accelerations();
    }
    return state;
  }

  Model& model_;
  const RunSettings& settings_;
  ResultsWriter& results_;
  RunSummary& summary_;
  Checkpoints& checkpoints_;
  bool dynamic_;
  Equilibrium equilibrium_;
  std::unique_ptr<TimeIntegrator> integrator_;
  long step_ = 0;
  long initial_elements_;
};

void TimeStepping::loads_at(double t, Vector& force, Vector& displacement) const {
  force = model_.initial_loads().force;
  displacement = model_.initial_loads().displacement;
  for (const VaryingLoad& load : model_.varying_loads()) {
    const double value = load.value * settings_.curves.at(load.curve).value(t);
    if (load.kind == VaryingLoad::Kind::force) force[load.freedom] += value;
    if (load.kind == VaryingLoad::Kind::displacement) displacement[load.freedom] += value;
  }
}

void TimeStepping::prepare_step(double t, double h) {
  LoadPattern& load = equilibrium_.load();
  Vector force_t, force_h, displacement_t, displacement_h;
  loads_at(t, force_t, displacement_t);
  loads_at(t + h, force_h, displacement_h);
  const Vector& U = equilibrium_.displacements();
  load.base_force = force_t;
  load.nominal_force = force_h - force_t;
  // Restrained freedoms: move from where they are to their target at t + h.
  load.base_displacement = U;
  load.nominal_displacement = Vector::Zero(U.size());
  for (int g = 0; g < model_.num_freedoms(); ++g)
    if (model_.restrained()[static_cast<std::size_t>(g)])
      load.nominal_displacement[g] = displacement_h[g] - displacement_t[g];
  if (!dynamic_) return;
  // Support accelerations (ground motion): the displacement increment that gives the target
  // acceleration at t + h, from the integrator's (affine) kinematic map.
  equilibrium_.start_dynamic_step(h);
  const Vector zero = Vector::Zero(U.size());
  const Vector ones = Vector::Ones(U.size());
  Vector v0, a0, v1, a1;
  equilibrium_.kinematics_for(zero, v0, a0);
  equilibrium_.kinematics_for(ones, v1, a1);
  Vector target = Vector::Zero(U.size());
  std::vector<bool> accelerated(static_cast<std::size_t>(U.size()), false);
  for (const VaryingLoad& l : model_.varying_loads())
    if (l.kind == VaryingLoad::Kind::acceleration) {
      target[l.freedom] += l.value * settings_.curves.at(l.curve).value(t + h);
      accelerated[static_cast<std::size_t>(l.freedom)] = true;
    }
  for (int g = 0; g < model_.num_freedoms(); ++g)
    if (accelerated[static_cast<std::size_t>(g)]) {
      const double slope = a1[g] - a0[g];
      load.nominal_displacement[g] += (target[g] - a0[g]) / slope;
    }
}

void TimeStepping::record(int stage, int level, double time, const StepResult& step) {
  ++step_;
  summary_.steps = step_;
  summary_.iterations += step.iterations;
  std::ostringstream line;
  line << "step " << std::setw(6) << step_ << "  stage " << stage << "  level " << level
       << "  time " << std::setw(12) << log_number(time, 8) << "  iterations " << std::setw(2)
       << step.iterations << "  norm " << log_number(step.norm, 3);
  results_.log_file_only(line.str());
  HistoryRow row;
  row.step = step_;
  row.phase = stage;
  row.time = time;
  row.has_load_factor = false;
  row.level = level;
  row.iterations = step.iterations;
  row.norm = step.norm;
  write_converged_step(results_, settings_.output, equilibrium_, model_, row, drawn_state());
  ProgressState progress;
  progress.steps = step_;
  const double span = settings_.stages.back().end - settings_.start_time;
  progress.fraction = span > 0.0 ? (time - settings_.start_time) / span : 0.0;
  progress.has_load_factor = false;
  progress.time = time;
  progress.iterations = summary_.iterations;
  progress.step_reductions = summary_.step_reductions;
  progress.elements_created = static_cast<long>(model_.elements().size()) - initial_elements_;
  results_.show_progress(progress);
}

void TimeStepping::write_checkpoint(const StageProgress& progress) {
  StateWriter out;
  out(progress, step_, summary_);
  equilibrium_.save_state(out);
  if (integrator_) integrator_->save_state(out);
  checkpoints_.write(step_, results_.checkpoint(), out.take());
}

void TimeStepping::run() {
  if (checkpoints_.enabled() || checkpoints_.resume()) equilibrium_.keep_refinement_journal();
  const Checkpoint* checkpoint = checkpoints_.resume();
  if (!checkpoint &&
      !apply_initial_loads(equilibrium_, model_, settings_.solution, results_, summary_)) {
    summary_.status = "stopped";
    return;
  }
  // Norm references from the peaks of the varying forces (and, for ground motions, of the
  // support reactions they cause: unknown before the run, so the mass-free fallback is 1).
  double largest_force = 0.0, largest_moment = 0.0;
  for (const VaryingLoad& l : model_.varying_loads()) {
    if (l.kind != VaryingLoad::Kind::force) continue;
    const double peak = settings_.curves.at(l.curve).peak();
    double& target =
        model_.is_rotation(l.freedom % model_.freedoms_per_node()) ? largest_moment : largest_force;
    target = std::max(target, std::abs(l.value) * peak);
  }
  if (!checkpoint) equilibrium_.default_references(largest_force, largest_moment);
  if (dynamic_) {
    integrator_ = std::get<IntegratorFactory>(settings_.integrator.entry->factory)(
        settings_.integrator.params);
    equilibrium_.set_integrator(integrator_.get());
    // Start from rest, supports at the ground acceleration of the start time.
    Vector velocity = Vector::Zero(model_.num_freedoms());
    Vector acceleration = Vector::Zero(model_.num_freedoms());
    for (const VaryingLoad& l : model_.varying_loads())
      if (l.kind == VaryingLoad::Kind::acceleration)
        acceleration[l.freedom] +=
            l.value * settings_.curves.at(l.curve).value(settings_.start_time);
    if (!checkpoint) equilibrium_.set_kinematics(velocity, acceleration);
    if (!checkpoint)
      results_.log("dynamic analysis, integrator " + settings_.integrator.entry->name);
  } else if (!checkpoint) {
    results_.log("static time-history analysis");
  }

  const int nR = settings_.solution.step_reduction;
  StageProgress progress;
  progress.time = settings_.start_time;
  bool resumed = false;
  if (checkpoint) {
    StateReader in(checkpoint->body,
                   "checkpoint of step " + std::to_string(checkpoint->header.step));
    in(progress, step_, summary_);
    equilibrium_.load_state(in);
    if (integrator_) integrator_->load_state(in);
    in.expect_end();
    if (progress.stage >= settings_.stages.size())
      in.fail("stage " + std::to_string(progress.stage + 1) + " is not in the run file");
    resumed = true;
    results_.log("resumed from the checkpoint of step " + std::to_string(step_) + " (stage " +
                 std::to_string(progress.stage + 1) + ", t = " + log_number(progress.time, 10) +
                 "; " + std::to_string(model_.elements().size()) + " elements, " +
                 std::to_string(model_.num_nodes()) + " nodes after its subdivisions)");
  } else {
    HistoryRow initial;  // step 0: the initial state at the start time
    initial.time = progress.time;
    initial.has_load_factor = false;
    results_.write_state(initial, model_, drawn_state());
  }
  double& time = progress.time;
  for (std::size_t& s = progress.stage; s < settings_.stages.size(); ++s) {
    const Stage& stage = settings_.stages[s];
    const int number = static_cast<int>(s) + 1;
    if (!resumed) {
      progress.dt = (stage.end - time) / stage.steps;
      progress.levels = ReductionLevels(nR);
      progress.steps_done = 0;
      results_.log("stage " + std::to_string(number) + ": to t = " + log_number(stage.end) +
                   " in " + std::to_string(stage.steps) + " steps of " + log_number(progress.dt));
    }
    resumed = false;
    const double dt = progress.dt;
    ReductionLevels& levels = progress.levels;
    int& steps_done = progress.steps_done;
    int refinements = 0;  // subdivisions re-applying the current step
    while (steps_done < stage.steps) {
      const double h = dt * levels.scale();
      prepare_step(time, h);
      equilibrium_.set_load_factor(0.0);
      StepControl control;
      control.load_increment = 1.0;
      const StepResult r = equilibrium_.try_step(control);
      if (!r.converged) {
        equilibrium_.revert();
        ++summary_.step_reductions;
        results_.log_file_only("  step terminated at level " + std::to_string(levels.level()) +
                               ": " + r.reason);
        if (levels.reduce()) continue;
        summary_.status = "stopped";
        summary_.message = "stage " + std::to_string(number) +
                           ": no convergence at reduction level 3 at t = " + log_number(time) +
                           " (" + r.reason + ")" +
                           (dynamic_ ? "" : "; a static time history cannot pass a limit point");
        results_.log(summary_.message);
        return;
      }
      // Automatic subdivision (3.4): refine, then re-apply this step on the new mesh.
      if (refinements < kMaxRefinementsPerStep &&
          subdivide_and_log(equilibrium_, results_, summary_)) {
        ++refinements;
        continue;
      }
      refinements = 0;
      const int level = levels.level();
      for (const std::string& event : equilibrium_.commit()) results_.log_file_only("  " + event);
      time += h;
      record(number, level, time, r);
      if (!dynamic_ && equilibrium_.front().negative_pivots > 0) {
        summary_.status = "stopped";
        summary_.message = "static limit point passed at t = " + log_number(time) +
                           " (the tangent has a negative pivot); a static time history cannot "
                           "follow it: use proportional loading with automatic control, or "
                           "dynamic analysis";
        results_.log(summary_.message);
        return;
      }
      if (levels.converged()) ++steps_done;
      if (checkpoints_.due(step_)) write_checkpoint(progress);
    }
    time = stage.end;  // no drift from summing sub-steps
  }
  summary_.status = "completed";
  summary_.message = "all stages completed at t = " + log_number(time);
}

}  // namespace

void run_time_history(Model& model, const RunSettings& settings, ResultsWriter& results,
                      RunSummary& summary, Checkpoints& checkpoints) {
  TimeStepping stepping(model, settings, results, summary, checkpoints);
  stepping.run();
}

}  // namespace chord
