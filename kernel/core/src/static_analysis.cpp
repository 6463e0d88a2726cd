/// \file static_analysis.cpp
/// Proportional loading (thesis 7.1) as a strategy of the increment loop: load,
/// displacement and element-displacement control, automatic control (7.1.3) with its freedom
/// switch and increment adaptation, the sign rule (7.5.1.9) and stop conditions.
#include <algorithm>
#include <chord/core/increment_loop.hpp>
#include <chord/core/initial_loads.hpp>
#include <chord/core/static_analysis.hpp>
#include <cmath>

namespace chord {
namespace {

class ProportionalLoading final : public StepStrategy {
 public:
  ProportionalLoading(const Model& model, const AnalysisSettings& settings, IncrementLoop& loop,
                      RunSummary& summary)
      : model_(model), settings_(settings), loop_(loop), summary_(summary) {
    for (const Phase& phase : settings.phases) {
      planned_steps_ += phase.steps;
      if (!phase.steps_given) planned_steps_ = -1;  // no estimate of the run's length
      if (planned_steps_ < 0) break;
    }
  }

  /// Start phase `index` (0-based): its first control. False (summary.message set) when an
  /// automatic phase has nothing to continue from or nothing responds.
  bool begin_phase(std::size_t index, AnalysisObserver& observer);
  /// A resumed run continues phase `index` with the control it had.
  void resume_phase(std::size_t index) {
    phase_ = &settings_.phases[index];
    number_ = static_cast<int>(index) + 1;
  }

  StepControl attempt(const ReductionLevels& levels) override;
  bool recover(const StepResult& failed, ReductionLevels& levels) override;
  std::string failure(const StepResult& failed) const override;
  void committed(const ReductionLevels& levels, HistoryRow& row) override;
  std::string step_line(const HistoryRow& row) const override;
  std::optional<std::string> stop() const override;
  void level0_done(const StepResult& last, int level) override;
  double fraction() const override {
    return planned_steps_ > 0 ? static_cast<double>(level0_steps_) / planned_steps_ : -1.0;
  }
  void save_state(StateWriter& out) const override {
    out(control_, time_, last_dlambda_, level0_steps_);
  }
  void load_state(StateReader& in) override { in(control_, time_, last_dlambda_, level0_steps_); }

  /// Switches of the controlled freedom are logged through this observer.
  void set_observer(AnalysisObserver& observer) { observer_ = &observer; }

 private:
  std::string freedom_label(int g) const;
  /// Automatic control (7.1.3): freedom of largest nominal tangential response (eq. 7.6),
  /// excluding `exclude`; increment for tangential continuity (eq. 7.8).
  bool choose_automatic(double dlambda_equivalent, const std::vector<int>& exclude,
                        StepControl& control);

  const Model& model_;
  const AnalysisSettings& settings_;
  IncrementLoop& loop_;
  RunSummary& summary_;
  AnalysisObserver* observer_ = nullptr;
  const Phase* phase_ = nullptr;
  int number_ = 0;                    // the phase's number (1-based)
  StepControl control_;               // the level-0 control of the current step
  std::vector<int> failed_controls_;  // freedoms that failed since the last converged step
  double scale_ = 1.0;                // of the last attempt
  double before_ = 0.0;               // load factor before the last attempt
  double time_ = 0.0;                 // pseudo-time: level-0 steps done, fractions for sub-steps
  double last_dlambda_ = 0.0;         // load-factor change of the last converged step
  long planned_steps_ = 0;            // level-0 steps of all phases (upper bounds); -1: unknown
  long level0_steps_ = 0;             // level-0 steps done
};

std::string ProportionalLoading::freedom_label(int g) const {
  const int per = model_.freedoms_per_node();
  return "node " + std::to_string(model_.node(g / per).id) + " " +
         model_.freedom_names()[static_cast<std::size_t>(g % per)];
}

bool ProportionalLoading::choose_automatic(double dlambda_equivalent,
                                           const std::vector<int>& exclude, StepControl& control) {
  int negative = 0;
  const Vector pU = loop_.newton().nominal_response(loop_.state(), negative);
  const int per = model_.freedoms_per_node();
  double best = 0.0;
  int f1 = -1, f2 = -1;
  auto eligible = [&](int g) {
    return std::find(exclude.begin(), exclude.end(), g) == exclude.end() &&
           !model_.restrained()[static_cast<std::size_t>(g)] && model_.node(g / per).has_freedoms &&
           model_.is_rotation(g % per) == phase_->rotation;
  };
  if (!phase_->element_control) {
    for (int g = 0; g < model_.num_freedoms(); ++g)
      if (eligible(g) && std::abs(pU[g]) > best) {
        best = std::abs(pU[g]);
        f1 = g;
      }
  } else {
    for (const ModelElement& e : model_.elements()) {
      const auto& nodes = e.element->nodes();
      if (nodes.size() < 2 || !e.element->is_structural()) continue;
      for (int k = 0; k < per; ++k) {
        const int a = model_.freedom(nodes.front(), k), b = model_.freedom(nodes.back(), k);
        if (!eligible(a) || !eligible(b)) continue;
        const double d = std::abs(pU[b] - pU[a]);  // eq. 7.7
        if (d > best) {
          best = d;
          f1 = a;
          f2 = b;
        }
      }
    }
  }
  if (f1 < 0 || best == 0.0) return false;
  if (f2 < 0) {
    control.kind = StepControl::Kind::displacement;
    control.freedom = f1;
    control.displacement_increment = dlambda_equivalent * pU[f1];  // eq. 7.8.a
  } else {
    control.kind = StepControl::Kind::element_displacement;
    control.freedom = f1;
    control.freedom2 = f2;
    control.displacement_increment = dlambda_equivalent * (pU[f2] - pU[f1]);
  }
  return control.displacement_increment != 0.0;
}

bool ProportionalLoading::begin_phase(std::size_t index, AnalysisObserver& observer) {
  phase_ = &settings_.phases[index];
  number_ = static_cast<int>(index) + 1;
  const Phase& phase = *phase_;
  observer.log(phase.label + ": start at load factor " + log_number(loop_.state().lambda_c));
  control_ = StepControl{};
  switch (phase.control) {
    case Phase::Control::load:
      control_.kind = StepControl::Kind::load;
      control_.load_increment = phase.increment;
      break;
    case Phase::Control::displacement:
      control_.kind = StepControl::Kind::displacement;
      control_.freedom = phase.freedom;
      control_.displacement_increment = phase.increment;
      break;
    case Phase::Control::element_displacement:
      control_.kind = StepControl::Kind::element_displacement;
      control_.freedom = phase.freedom;
      control_.freedom2 = phase.freedom2;
      control_.displacement_increment = phase.increment;
      break;
    case Phase::Control::automatic: {
      double dlambda = phase.increment != 0.0 ? phase.increment : last_dlambda_;
      if (dlambda == 0.0) {
        summary_.message = phase.label + ": no previous step to continue from; give 'increment'";
        return false;
      }
      if (phase.sign == SignRule::unload) dlambda = -dlambda;
      if (!choose_automatic(dlambda, {}, control_)) {
        summary_.message = phase.label + ": no freedom responds to the nominal loads";
        return false;
      }
      observer.log("  automatic control: " + freedom_label(control_.freedom) +
                   (control_.freedom2 >= 0 ? " − " + freedom_label(control_.freedom2) : "") +
                   ", increment " + log_number(control_.displacement_increment));
      break;
    }
  }
  return true;
}

StepControl ProportionalLoading::attempt(const ReductionLevels& levels) {
  const Phase& phase = *phase_;
  StepControl trial = control_;
  // Sign rule (7.5.1.9): follow the loading (or unloading) path by the stiffness sign.
  if (levels.at_level0_start() && phase.sign != SignRule::keep &&
      phase.control != Phase::Control::automatic) {
    int negative = 0;
    const Vector pU = loop_.newton().nominal_response(loop_.state(), negative);
    double s = (negative % 2 == 0 ? 1.0 : -1.0) * (phase.sign == SignRule::unload ? -1.0 : 1.0);
    if (control_.kind == StepControl::Kind::load) {
      trial.load_increment = std::abs(phase.increment) * s * (phase.increment < 0 ? -1.0 : 1.0);
    } else {
      const double p = control_.kind == StepControl::Kind::displacement
                           ? pU[control_.freedom]
                           : pU[control_.freedom2] - pU[control_.freedom];
      trial.displacement_increment =
          std::abs(phase.increment) * s * (phase.increment < 0 ? -1.0 : 1.0) * (p < 0 ? -1.0 : 1.0);
    }
    control_ = trial;
  }
  scale_ = levels.scale();
  before_ = loop_.state().lambda_c;
  trial.load_increment *= scale_;
  trial.displacement_increment *= scale_;
  return trial;
}

bool ProportionalLoading::recover(const StepResult& failed, ReductionLevels& levels) {
  if (phase_->control != Phase::Control::automatic || failed_controls_.size() >= 6) return false;
  // Switch the controlled freedom, keeping tangential continuity (eq. 7.8.b).
  int negative = 0;
  const Vector pU = loop_.newton().nominal_response(loop_.state(), negative);
  const double p = control_.kind == StepControl::Kind::displacement
                       ? pU[control_.freedom]
                       : pU[control_.freedom2] - pU[control_.freedom];
  // Continuity with the failed control at the size it failed with (level 3).
  const double dlambda =
      p != 0.0 ? control_.displacement_increment * levels.scale() / p : last_dlambda_;
  failed_controls_.push_back(control_.kind == StepControl::Kind::displacement ? control_.freedom
                                                                              : control_.freedom2);
  StepControl next;
  if (!choose_automatic(dlambda, failed_controls_, next)) return false;
  control_ = next;
  levels.reset();
  if (observer_)
    observer_->log("  control switched to " + freedom_label(control_.freedom) +
                   (control_.freedom2 >= 0 ? " − " + freedom_label(control_.freedom2) : "") +
                   ", increment " + log_number(control_.displacement_increment) +
                   " (after: " + failed.reason + ")");
  return true;
}

std::string ProportionalLoading::failure(const StepResult& failed) const {
  return phase_->label + " terminated at reduction level 3 at load factor " +
         log_number(loop_.state().lambda_c) + ": " + failed.reason;
}

void ProportionalLoading::committed(const ReductionLevels& /*levels*/, HistoryRow& row) {
  failed_controls_.clear();
  time_ += scale_;
  last_dlambda_ = loop_.state().lambda_c - before_;  // λ(s−1) − λ(s−2), eq. 7.8.b
  row.phase = number_;
  row.time = time_;
  row.load_factor = loop_.state().lambda_c;
}

std::string ProportionalLoading::step_line(const HistoryRow& row) const {
  return progress_step_line(row, 5, "phase", "load factor", row.load_factor, 13);
}

std::optional<std::string> ProportionalLoading::stop() const {
  const StructureState& state = loop_.state();
  for (const StopCondition& c : phase_->stop) {
    const double x =
        c.quantity == StopCondition::Quantity::load_factor ? state.lambda_c : state.Uc[c.freedom];
    if (x < c.lower || x > c.upper)
      return phase_->label + ": stop condition reached: " + c.label + " = " + log_number(x) +
             " left [" + log_number(c.lower) + ", " + log_number(c.upper) + "]";
  }
  return std::nullopt;
}

void ProportionalLoading::level0_done(const StepResult& last, int level) {
  ++level0_steps_;
  if (phase_->control == Phase::Control::automatic && level == 0) {
    // Increment adaptation (eq. 7.9): ΔU(s+1) = ΔU(s)·integer(4·i_max / (3·i_s)), bounded
    // to [1, 2] (the thesis's Lee's-frame output doubles the increment after 3–4 of 6
    // iterations and keeps it after 5–6); decreases come from step reduction.
    const int factor =
        std::clamp(4 * settings_.solution.iterations / (3 * std::max(1, last.iterations)), 1, 2);
    control_.displacement_increment *= factor;
  }
}

/// A phase that ended before its steps hands over to the next (7.3.1.2): said in the log and
/// kept for summary.json, so that a run that goes on is not reported as if every phase ran.
void hand_over(const Phase& phase, RunSummary& summary, AnalysisObserver& observer) {
  summary.phases_cut_short.push_back(summary.message.empty() ? phase.label + " could not begin"
                                                             : summary.message);
  observer.log(phase.label +
               " ended early: the next phase starts from its last equilibrium "
               "(thesis 7.3.1.2)");
  summary.message.clear();
}

}  // namespace

void run_static_analysis(Model& model, const AnalysisSettings& settings, AnalysisObserver& observer,
                         RunSummary& summary) {
  IncrementLoop loop(model, settings, observer, summary,
                     plan_assembly_order(model, observer, summary), false);
  ProportionalLoading loading(model, settings, loop, summary);
  loading.set_observer(observer);
  StructureState& state = loop.state();
  LoopPosition position;
  bool resumed = false;
  if (const std::string* body = observer.resume_body()) {
    position = loop.read_checkpoint(*body, "checkpoint", [&](int segment) -> StepStrategy& {
      if (segment < 0 || segment >= static_cast<int>(settings.phases.size()))
        throw CheckpointError("checkpoint: phase " + std::to_string(segment + 1) +
                              " is not in the run file");
      loading.resume_phase(static_cast<std::size_t>(segment));
      return loading;
    });
    resumed = true;
    observer.log("resumed from the checkpoint of step " + std::to_string(loop.steps()) +
                 " (phase " + std::to_string(position.segment + 1) + ", load factor " +
                 log_number(state.lambda_c, 8) + "; " + std::to_string(model.elements().size()) +
                 " elements, " + std::to_string(model.num_nodes()) +
                 " nodes after its subdivisions)");
  } else {
    if (!apply_initial_loads(loop.newton(), state, model, settings.solution, observer, summary)) {
      summary.status = "stopped";
      return;
    }
    state.load.nominal_force = model.nominal_loads().force;
    state.load.nominal_displacement = model.nominal_loads().displacement;
    // Member loads: the initial ones held, the reference ones scaled by λ.
    state.load.base_scale = Vector::Unit(model.member_load_sources(), Model::initial_load_source);
    state.load.nominal_scale =
        Vector::Unit(model.member_load_sources(), Model::reference_load_source);
    loop.newton().default_references(state);
    HistoryRow initial;  // step 0: the initial state (after any initial loads)
    initial.load_factor = state.lambda_c;
    observer.initial_state(initial, model, state, false);
  }
  summary.max_front = std::max(summary.max_front, loop.newton().front().max_front_nodes);
  IncrementLoop::End end = IncrementLoop::End::steps_done;
  for (std::size_t p = static_cast<std::size_t>(position.segment); p < settings.phases.size();
       ++p) {
    const Phase& phase = settings.phases[p];
    const bool last = p + 1 == settings.phases.size();
    if (!resumed) {
      position =
          LoopPosition{static_cast<int>(p), 0, ReductionLevels(settings.solution.step_reduction)};
      if (!loading.begin_phase(p, observer)) {
        end = IncrementLoop::End::terminated;
        if (!last) hand_over(phase, summary, observer);
        summary.max_front = std::max(summary.max_front, loop.newton().front().max_front_nodes);
        continue;
      }
    }
    resumed = false;
    end = loop.run(loading, phase.steps, position);
    if (end == IncrementLoop::End::steps_done)
      observer.log(phase.label + ": " + std::to_string(phase.steps) +
                   " steps done at load factor " + log_number(state.lambda_c));
    else if (end == IncrementLoop::End::terminated && !last)
      hand_over(phase, summary, observer);
    summary.max_front = std::max(summary.max_front, loop.newton().front().max_front_nodes);
  }
  // A terminated phase hands over to the next (7.3.1.2); only the last one decides.
  if (end == IncrementLoop::End::terminated) {
    summary.status = "stopped";
  } else {
    summary.status = "completed";
    const std::size_t cut = summary.phases_cut_short.size();
    summary.message = cut == 0 ? "all phases completed"
                               : "all phases run; " + std::to_string(cut) + " of " +
                                     std::to_string(settings.phases.size()) +
                                     " ended early and handed over to the next (thesis "
                                     "7.3.1.2), the first: " +
                                     summary.phases_cut_short.front();
  }
}

}  // namespace chord
