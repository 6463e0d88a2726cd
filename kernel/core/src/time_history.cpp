/// \file time_history.cpp
/// Time stepping (thesis 7.2) as a strategy of the increment loop: each step applies the
/// loads of t → t + h (eq. 7.10–7.11) and, in dynamic analysis, the support accelerations
/// through the integrator's kinematic map; step reduction is automatic time stepping.
#include <algorithm>
#include <chord/core/increment_loop.hpp>
#include <chord/core/initial_loads.hpp>
#include <chord/core/time_history.hpp>
#include <cmath>
#include <memory>

namespace chord {
namespace {

class TimeStepping final : public StepStrategy {
 public:
  TimeStepping(const Model& model, const AnalysisSettings& settings, IncrementLoop& loop,
               TimeIntegrator* integrator)
      : model_(model), settings_(settings), loop_(loop), integrator_(integrator) {}

  /// Start stage `index` (0-based) at the committed time.
  void begin_stage(std::size_t index) {
    stage_ = index;
    dt_ = (settings_.stages[index].end - time_) / settings_.stages[index].steps;
  }
  void resume_stage(std::size_t index) { stage_ = index; }
  /// The stage ended: no drift from summing sub-steps.
  void end_stage() { time_ = settings_.stages[stage_].end; }
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  double dt() const { return dt_; }

  StepControl attempt(const ReductionLevels& levels) override {
    h_ = dt_ * levels.scale();
    prepare_step(time_, h_);
    loop_.state().set_load_factor(0.0);
    StepControl control;
    control.load_increment = 1.0;
    return control;
  }
  std::string failure(const StepResult& failed) const override {
    return "stage " + std::to_string(stage_ + 1) +
           ": no convergence at reduction level 3 at t = " + log_number(time_) + " (" +
           failed.reason + ")" +
           (integrator_ ? "" : "; a static time history cannot pass a limit point");
  }
  void committed(const ReductionLevels& /*levels*/, HistoryRow& row) override {
    time_ += h_;
    row.phase = static_cast<int>(stage_) + 1;
    row.time = time_;
    row.has_load_factor = false;
  }
  std::string step_line(const HistoryRow& row) const override {
    // step      7  stage 1  level 0  time         0.07  iterations  2  norm 1.23e-09
    return progress_step_line(row, 6, "stage", "time", row.time, 12);
  }
  std::optional<std::string> stop() const override {
    if (integrator_ || loop_.newton().front().negative_pivots <= 0) return std::nullopt;
    return "static limit point passed at t = " + log_number(time_) +
           " (the tangent has a negative pivot); a static time history cannot "
           "follow it: use proportional loading with automatic control, or "
           "dynamic analysis";
  }
  double fraction() const override {
    const double span = settings_.stages.back().end - settings_.start_time;
    return span > 0.0 ? (time_ - settings_.start_time) / span : 0.0;
  }
  void save_state(StateWriter& out) const override {
    out(time_, dt_);
    if (integrator_) integrator_->save_state(out);
  }
  void load_state(StateReader& in) override {
    in(time_, dt_);
    if (integrator_) integrator_->load_state(in);
  }

 private:
  /// Applied forces at free freedoms and displacement targets at restrained ones at time t
  /// (initial loads plus every varying load times its curve).
  void loads_at(double t, Vector& force, Vector& displacement) const;
  /// Member-load scales at time t (Model::member_load_source).
  void member_load_scales_at(double t, Vector& scale) const;
  /// Set up the load pattern of a step t → t + h (thesis 7.2: eq. 7.10–7.11).
  void prepare_step(double t, double h);

  const Model& model_;
  const AnalysisSettings& settings_;
  IncrementLoop& loop_;
  TimeIntegrator* integrator_;  // nullptr: static time history
  std::size_t stage_ = 0;
  double time_ = 0.0;  // committed time
  double dt_ = 0.0;    // the stage's step
  double h_ = 0.0;     // the step of the last attempt
  /// prepare_step()'s work vectors, kept between steps.
  struct StepWork {
    Vector force_t, force_h, displacement_t, displacement_h, scale_t, scale_h;
    Vector zero, ones, v0, a0, v1, a1, target;
    std::vector<char> accelerated;
  };
  StepWork work_;
};

void TimeStepping::member_load_scales_at(double t, Vector& scale) const {
  // Initial member loads held, reference ones absent, varying ones by their curves.
  scale = Vector::Unit(model_.member_load_sources(), Model::initial_load_source);
  const std::vector<std::string>& curves = model_.member_load_curves();
  for (std::size_t k = 0; k < curves.size(); ++k)
    scale[2 + static_cast<Eigen::Index>(k)] = settings_.curves.at(curves[k]).value(t);
}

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
  StructureState& state = loop_.state();
  LoadPattern& load = state.load;
  // Work vectors kept between steps (no allocation once sized; the same values).
  StepWork& w = work_;
  loads_at(t, w.force_t, w.displacement_t);
  loads_at(t + h, w.force_h, w.displacement_h);
  const Vector& U = state.Uc;
  load.base_force = w.force_t;
  load.nominal_force = w.force_h - w.force_t;
  member_load_scales_at(t, w.scale_t);
  member_load_scales_at(t + h, w.scale_h);
  load.base_scale = w.scale_t;
  load.nominal_scale = w.scale_h - w.scale_t;
  // Restrained freedoms: move from where they are to their target at t + h.
  load.base_displacement = U;
  load.nominal_displacement.setZero(U.size());
  for (int g = 0; g < model_.num_freedoms(); ++g)
    if (model_.restrained()[static_cast<std::size_t>(g)])
      load.nominal_displacement[g] = w.displacement_h[g] - w.displacement_t[g];
  if (!integrator_) return;
  // Support accelerations (ground motion): the displacement increment that gives the target
  // acceleration at t + h, from the integrator's (affine) kinematic map.
  NewtonIteration& newton = loop_.newton();
  newton.start_dynamic_step(state, h);
  w.zero.setZero(U.size());
  w.ones.setOnes(U.size());
  newton.kinematics_for(w.zero, w.v0, w.a0);
  newton.kinematics_for(w.ones, w.v1, w.a1);
  w.target.setZero(U.size());
  w.accelerated.assign(static_cast<std::size_t>(U.size()), 0);
  for (const VaryingLoad& l : model_.varying_loads())
    if (l.kind == VaryingLoad::Kind::acceleration) {
      w.target[l.freedom] += l.value * settings_.curves.at(l.curve).value(t + h);
      w.accelerated[static_cast<std::size_t>(l.freedom)] = 1;
    }
  for (int g = 0; g < model_.num_freedoms(); ++g)
    if (w.accelerated[static_cast<std::size_t>(g)]) {
      const double slope = w.a1[g] - w.a0[g];
      load.nominal_displacement[g] += (w.target[g] - w.a0[g]) / slope;
    }
}

}  // namespace

void run_time_history(Model& model, const AnalysisSettings& settings, AnalysisObserver& observer,
                      RunSummary& summary) {
  const bool dynamic = settings.type == "dynamic";
  IncrementLoop loop(model, settings, observer, summary,
                     plan_assembly_order(model, observer, summary), dynamic);
  StructureState& state = loop.state();
  const std::string* checkpoint = observer.resume_body();
  if (!checkpoint &&
      !apply_initial_loads(loop.newton(), state, model, settings.solution, observer, summary)) {
    summary.status = "stopped";
    return;
  }
  // Norm references from the peaks of the varying forces (and, for ground motions, of the
  // support reactions they cause: unknown before the run, so the mass-free fallback is 1).
  double largest_force = 0.0, largest_moment = 0.0;
  for (const VaryingLoad& l : model.varying_loads()) {
    if (l.kind != VaryingLoad::Kind::force) continue;
    const double peak = settings.curves.at(l.curve).peak();
    double& target =
        model.is_rotation(l.freedom % model.freedoms_per_node()) ? largest_moment : largest_force;
    target = std::max(target, std::abs(l.value) * peak);
  }
  if (!checkpoint) loop.newton().default_references(state, largest_force, largest_moment);
  std::unique_ptr<TimeIntegrator> integrator;
  if (dynamic) {
    integrator =
        std::get<IntegratorFactory>(settings.integrator.entry->factory)(settings.integrator.params);
    loop.newton().set_integrator(integrator.get());
    // Start from rest, supports at the ground acceleration of the start time.
    Vector velocity = Vector::Zero(model.num_freedoms());
    Vector acceleration = Vector::Zero(model.num_freedoms());
    for (const VaryingLoad& l : model.varying_loads())
      if (l.kind == VaryingLoad::Kind::acceleration)
        acceleration[l.freedom] += l.value * settings.curves.at(l.curve).value(settings.start_time);
    if (!checkpoint) {
      state.set_kinematics(velocity, acceleration);
      observer.log("dynamic analysis, integrator " + settings.integrator.entry->name);
    }
  } else {
    // stop(): a static time history ends where the tangent has a negative pivot.
    loop.newton().count_negative_pivots_in_steps(true);
    if (!checkpoint) observer.log("static time-history analysis");
  }
  TimeStepping stepping(model, settings, loop, integrator.get());
  stepping.set_time(settings.start_time);
  LoopPosition position;
  bool resumed = false;
  if (checkpoint) {
    position = loop.read_checkpoint(*checkpoint, "checkpoint", [&](int segment) -> StepStrategy& {
      if (segment < 0 || segment >= static_cast<int>(settings.stages.size()))
        throw CheckpointError("checkpoint: stage " + std::to_string(segment + 1) +
                              " is not in the run file");
      stepping.resume_stage(static_cast<std::size_t>(segment));
      return stepping;
    });
    resumed = true;
    observer.log("resumed from the checkpoint of step " + std::to_string(loop.steps()) +
                 " (stage " + std::to_string(position.segment + 1) +
                 ", t = " + log_number(stepping.time(), 10) + "; " +
                 std::to_string(model.elements().size()) + " elements, " +
                 std::to_string(model.num_nodes()) + " nodes after its subdivisions)");
  } else {
    HistoryRow initial;  // step 0: the initial state at the start time
    initial.time = stepping.time();
    initial.has_load_factor = false;
    observer.initial_state(initial, model, state, dynamic);
  }
  for (std::size_t s = static_cast<std::size_t>(position.segment); s < settings.stages.size();
       ++s) {
    const Stage& stage = settings.stages[s];
    if (!resumed) {
      stepping.begin_stage(s);
      position =
          LoopPosition{static_cast<int>(s), 0, ReductionLevels(settings.solution.step_reduction)};
      observer.log("stage " + std::to_string(s + 1) + ": to t = " + log_number(stage.end) + " in " +
                   std::to_string(stage.steps) + " steps of " + log_number(stepping.dt()));
    }
    resumed = false;
    const IncrementLoop::End end = loop.run(stepping, stage.steps, position);
    if (end != IncrementLoop::End::steps_done) {
      summary.status = "stopped";
      if (end == IncrementLoop::End::stopped) summary.message = *stepping.stop();
      return;
    }
    stepping.end_stage();
  }
  summary.status = "completed";
  summary.message = "all stages completed at t = " + log_number(stepping.time());
}

}  // namespace chord
