#include <algorithm>
#include <chord/checkpoint.hpp>
#include <chord/equilibrium.hpp>
#include <chord/initial_loads.hpp>
#include <chord/static_analysis.hpp>
#include <chord/step_record.hpp>
#include <chord/step_reduction.hpp>
#include <chord/subdivision.hpp>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace chord {
namespace {

enum class PhaseEnd { steps_done, stop_condition, terminated };

/// Where a phase stands between two steps (what a checkpoint must keep of its loop).
struct PhaseProgress {
  int steps_done = 0;
  StepControl control;  // the level-0 control of the current step
  ReductionLevels levels{1};

  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.steps_done, self.control, self.levels);
  }
};

class ProportionalLoading {
 public:
  ProportionalLoading(Model& model, const RunSettings& settings, ResultsWriter& results,
                      RunSummary& summary, std::vector<std::size_t> order, Checkpoints& checkpoints)
      : model_(model),
        settings_(settings),
        results_(results),
        summary_(summary),
        checkpoints_(checkpoints),
        equilibrium_(model, settings.solution, std::move(order)),
        initial_elements_(static_cast<long>(model.elements().size())) {
    for (const Phase& phase : settings.phases) {
      planned_steps_ += phase.steps;
      if (!phase.steps_given) planned_steps_ = -1;  // no estimate of the run's length
      if (planned_steps_ < 0) break;
    }
  }

  void run();

 private:
  /// Run phase `number` (1-based) from its start, or from `resumed` (a checkpoint).
  PhaseEnd run_phase(const Phase& phase, int number, const PhaseProgress* resumed);
  /// Checkpoints: the driver's counters, the phase's progress, the summary and the
  /// structure's state.
  void write_checkpoint(int phase, const PhaseProgress& progress);
  PhaseProgress read_checkpoint(const Checkpoint& checkpoint, int& phase);
  void record(int phase, int level, const StepResult& step);
  bool stop_reached(const Phase& phase, std::string& which) const;
  std::string freedom_label(int g) const;
  /// Automatic control (7.1.3): freedom of largest nominal tangential response (eq. 7.6),
  /// excluding `exclude`; increment for tangential continuity (eq. 7.8).
  bool choose_automatic(const Phase& phase, double dlambda_equivalent,
                        const std::vector<int>& exclude, StepControl& control);

  Model& model_;
  const RunSettings& settings_;
  ResultsWriter& results_;
  RunSummary& summary_;
  Checkpoints& checkpoints_;
  Equilibrium equilibrium_;
  long step_ = 0;
  double time_ = 0.0;
  double last_dlambda_ = 0.0;  // load-factor change of the last converged step
  bool any_step_ = false;
  long initial_elements_;
  long planned_steps_ = 0;  // level-0 steps of all phases (upper bounds); -1: unknown
  long level0_steps_ = 0;   // level-0 steps done
};

std::string ProportionalLoading::freedom_label(int g) const {
  const int per = model_.freedoms_per_node();
  return "node " + std::to_string(model_.node(g / per).id) + " " +
         model_.freedom_names()[static_cast<std::size_t>(g % per)];
}

void ProportionalLoading::record(int phase, int level, const StepResult& step) {
  ++step_;
  summary_.steps = step_;
  summary_.iterations += step.iterations;
  const double lambda = equilibrium_.load_factor();
  if (!any_step_) {
    summary_.max_load_factor = summary_.min_load_factor = lambda;
    any_step_ = true;
  }
  summary_.max_load_factor = std::max(summary_.max_load_factor, lambda);
  summary_.min_load_factor = std::min(summary_.min_load_factor, lambda);
  std::ostringstream line;
  line << "step " << std::setw(5) << step_ << "  phase " << phase << "  level " << level
       << "  load factor " << std::setw(13) << log_number(lambda, 8) << "  iterations "
       << std::setw(2) << step.iterations << "  norm " << log_number(step.norm, 3);
  results_.log_file_only(line.str());
  HistoryRow row;
  row.step = step_;
  row.phase = phase;
  row.time = time_;
  row.load_factor = lambda;
  row.level = level;
  row.iterations = step.iterations;
  row.norm = step.norm;
  write_converged_step(results_, settings_.output, equilibrium_, model_, row,
                       DrawnState{&equilibrium_.displacements()});
  ProgressState progress;
  progress.steps = step_;
  progress.fraction =
      planned_steps_ > 0 ? static_cast<double>(level0_steps_) / planned_steps_ : -1.0;
  progress.load_factor = lambda;
  progress.time = time_;
  progress.iterations = summary_.iterations;
  progress.step_reductions = summary_.step_reductions;
  progress.elements_created = static_cast<long>(model_.elements().size()) - initial_elements_;
  results_.show_progress(progress);
}

bool ProportionalLoading::stop_reached(const Phase& phase, std::string& which) const {
  for (const StopCondition& c : phase.stop) {
    const double x = c.quantity == StopCondition::Quantity::load_factor
                         ? equilibrium_.load_factor()
                         : equilibrium_.displacements()[c.freedom];
    if (x < c.lower || x > c.upper) {
      which = c.label + " = " + log_number(x) + " left [" + log_number(c.lower) + ", " +
              log_number(c.upper) + "]";
      return true;
    }
  }
  return false;
}

bool ProportionalLoading::choose_automatic(const Phase& phase, double dlambda_equivalent,
                                           const std::vector<int>& exclude, StepControl& control) {
  int negative = 0;
  const Vector pU = equilibrium_.nominal_response(negative);
  const int per = model_.freedoms_per_node();
  double best = 0.0;
  int f1 = -1, f2 = -1;
  auto eligible = [&](int g) {
    return std::find(exclude.begin(), exclude.end(), g) == exclude.end() &&
           !model_.restrained()[static_cast<std::size_t>(g)] && model_.node(g / per).has_freedoms &&
           model_.is_rotation(g % per) == phase.rotation;
  };
  if (!phase.element_control) {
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

PhaseEnd ProportionalLoading::run_phase(const Phase& phase, int number,
                                        const PhaseProgress* resumed) {
  const int nR = settings_.solution.step_reduction;
  PhaseProgress progress;
  progress.levels = ReductionLevels(nR);
  if (resumed) progress = *resumed;
  int& steps_done = progress.steps_done;
  StepControl& control = progress.control;
  ReductionLevels& levels = progress.levels;
  if (!resumed)
    results_.log(phase.label + ": start at load factor " + log_number(equilibrium_.load_factor()));

  if (!resumed) switch (phase.control) {
      case Phase::Control::load:
        control.kind = StepControl::Kind::load;
        control.load_increment = phase.increment;
        break;
      case Phase::Control::displacement:
        control.kind = StepControl::Kind::displacement;
        control.freedom = phase.freedom;
        control.displacement_increment = phase.increment;
        break;
      case Phase::Control::element_displacement:
        control.kind = StepControl::Kind::element_displacement;
        control.freedom = phase.freedom;
        control.freedom2 = phase.freedom2;
        control.displacement_increment = phase.increment;
        break;
      case Phase::Control::automatic: {
        double dlambda = phase.increment != 0.0 ? phase.increment : last_dlambda_;
        if (dlambda == 0.0) {
          summary_.message = phase.label + ": no previous step to continue from; give 'increment'";
          return PhaseEnd::terminated;
        }
        if (phase.sign == SignRule::unload) dlambda = -dlambda;
        if (!choose_automatic(phase, dlambda, {}, control)) {
          summary_.message = phase.label + ": no freedom responds to the nominal loads";
          return PhaseEnd::terminated;
        }
        results_.log("  automatic control: " + freedom_label(control.freedom) +
                     (control.freedom2 >= 0 ? " − " + freedom_label(control.freedom2) : "") +
                     ", increment " + log_number(control.displacement_increment));
        break;
      }
    }

  int refinements = 0;               // subdivisions re-applying the current step
  std::vector<int> failed_controls;  // freedoms that failed since the last converged step
  while (steps_done < phase.steps) {
    StepControl trial = control;
    // Sign rule (7.5.1.9): follow the loading (or unloading) path by the stiffness sign.
    if (levels.at_level0_start() && phase.sign != SignRule::keep &&
        phase.control != Phase::Control::automatic) {
      int negative = 0;
      const Vector pU = equilibrium_.nominal_response(negative);
      double s = (negative % 2 == 0 ? 1.0 : -1.0) * (phase.sign == SignRule::unload ? -1.0 : 1.0);
      if (control.kind == StepControl::Kind::load) {
        trial.load_increment = std::abs(phase.increment) * s * (phase.increment < 0 ? -1.0 : 1.0);
      } else {
        const double p = control.kind == StepControl::Kind::displacement
                             ? pU[control.freedom]
                             : pU[control.freedom2] - pU[control.freedom];
        trial.displacement_increment = std::abs(phase.increment) * s *
                                       (phase.increment < 0 ? -1.0 : 1.0) * (p < 0 ? -1.0 : 1.0);
      }
      control = trial;
    }
    const double scale = levels.scale();
    const int level = levels.level();
    trial.load_increment *= scale;
    trial.displacement_increment *= scale;
    const StepResult r = equilibrium_.try_step(trial);
    if (!r.converged) {
      equilibrium_.revert();
      ++summary_.step_reductions;
      results_.log_file_only("  step terminated at level " + std::to_string(level) + ": " +
                             r.reason);
      if (levels.reduce()) {
        results_.log_file_only("  step reduced to level " + std::to_string(levels.level()));
        continue;
      }
      if (phase.control == Phase::Control::automatic && failed_controls.size() < 6) {
        // Switch the controlled freedom, keeping tangential continuity (eq. 7.8.b).
        int negative = 0;
        const Vector pU = equilibrium_.nominal_response(negative);
        const double p = control.kind == StepControl::Kind::displacement
                             ? pU[control.freedom]
                             : pU[control.freedom2] - pU[control.freedom];
        // Continuity with the failed control at the size it failed with (level 3).
        const double dlambda =
            p != 0.0 ? control.displacement_increment * levels.scale() / p : last_dlambda_;
        failed_controls.push_back(
            control.kind == StepControl::Kind::displacement ? control.freedom : control.freedom2);
        StepControl next;
        if (choose_automatic(phase, dlambda, failed_controls, next)) {
          control = next;
          levels.reset();
          results_.log("  control switched to " + freedom_label(control.freedom) +
                       (control.freedom2 >= 0 ? " − " + freedom_label(control.freedom2) : "") +
                       ", increment " + log_number(control.displacement_increment) +
                       " (after: " + r.reason + ")");
          continue;
        }
      }
      summary_.message = phase.label + " terminated at reduction level 3 at load factor " +
                         log_number(equilibrium_.load_factor()) + ": " + r.reason;
      results_.log(summary_.message);
      return PhaseEnd::terminated;
    }
    // Automatic subdivision (3.4): refine, then re-apply this step on the new mesh.
    if (refinements < kMaxRefinementsPerStep &&
        subdivide_and_log(equilibrium_, results_, summary_)) {
      ++refinements;
      continue;
    }
    refinements = 0;
    const double before = equilibrium_.load_factor();
    for (const std::string& event : equilibrium_.commit()) results_.log_file_only("  " + event);
    failed_controls.clear();
    time_ += scale;
    last_dlambda_ = equilibrium_.load_factor() - before;  // λ(s−1) − λ(s−2), eq. 7.8.b
    record(number, level, r);
    std::string which;
    if (stop_reached(phase, which)) {
      results_.log(phase.label + ": stop condition reached: " + which);
      return PhaseEnd::stop_condition;
    }
    if (levels.converged()) {
      ++steps_done;
      ++level0_steps_;
      if (phase.control == Phase::Control::automatic && level == 0) {
        // Increment adaptation (eq. 7.9): ΔU(s+1) = ΔU(s)·integer(4·i_max / (3·i_s)), bounded
        // to [1, 2] (the thesis's Lee's-frame output doubles the increment after 3–4 of 6
        // iterations and keeps it after 5–6); decreases come from step reduction.
        const int factor =
            std::clamp(4 * settings_.solution.iterations / (3 * std::max(1, r.iterations)), 1, 2);
        double next = control.displacement_increment * factor;
        control.displacement_increment = next;
      }
    }
    if (checkpoints_.due(step_)) write_checkpoint(number, progress);
  }
  results_.log(phase.label + ": " + std::to_string(phase.steps) + " steps done at load factor " +
               log_number(equilibrium_.load_factor()));
  return PhaseEnd::steps_done;
}

void ProportionalLoading::write_checkpoint(int phase, const PhaseProgress& progress) {
  StateWriter out;
  out(phase, progress, step_, time_, last_dlambda_, any_step_, level0_steps_, summary_);
  equilibrium_.save_state(out);
  checkpoints_.write(step_, results_.checkpoint(), out.take());
}

PhaseProgress ProportionalLoading::read_checkpoint(const Checkpoint& checkpoint, int& phase) {
  StateReader in(checkpoint.body, "checkpoint of step " + std::to_string(checkpoint.header.step));
  PhaseProgress progress;
  in(phase, progress, step_, time_, last_dlambda_, any_step_, level0_steps_, summary_);
  equilibrium_.load_state(in);
  in.expect_end();
  if (phase < 1 || phase > static_cast<int>(settings_.phases.size()))
    in.fail("phase " + std::to_string(phase) + " is not in the run file");
  return progress;
}

void ProportionalLoading::run() {
  if (checkpoints_.enabled() || checkpoints_.resume()) equilibrium_.keep_refinement_journal();
  int first_phase = 1;
  PhaseProgress resumed;
  if (const Checkpoint* checkpoint = checkpoints_.resume()) {
    resumed = read_checkpoint(*checkpoint, first_phase);
    results_.log("resumed from the checkpoint of step " + std::to_string(step_) + " (phase " +
                 std::to_string(first_phase) + ", load factor " +
                 log_number(equilibrium_.load_factor(), 8) + "; " +
                 std::to_string(model_.elements().size()) + " elements, " +
                 std::to_string(model_.num_nodes()) + " nodes after its subdivisions)");
  } else {
    if (!apply_initial_loads(equilibrium_, model_, settings_.solution, results_, summary_)) {
      summary_.status = "stopped";
      return;
    }
    LoadPattern& load = equilibrium_.load();
    load.nominal_force = model_.nominal_loads().force;
    load.nominal_displacement = model_.nominal_loads().displacement;
    equilibrium_.default_references();
    HistoryRow initial;  // step 0: the initial state (after any initial loads)
    initial.load_factor = equilibrium_.load_factor();
    results_.write_state(initial, model_, DrawnState{&equilibrium_.displacements()});
  }
  summary_.max_front = std::max(summary_.max_front, equilibrium_.front().max_front_nodes);
  PhaseEnd end = PhaseEnd::steps_done;
  for (std::size_t p = static_cast<std::size_t>(first_phase - 1); p < settings_.phases.size();
       ++p) {
    const bool resuming = checkpoints_.resume() && static_cast<int>(p) + 1 == first_phase;
    end = run_phase(settings_.phases[p], static_cast<int>(p) + 1, resuming ? &resumed : nullptr);
    summary_.max_front = std::max(summary_.max_front, equilibrium_.front().max_front_nodes);
  }
  // A terminated phase hands over to the next (7.3.1.2); only the last one decides.
  if (end == PhaseEnd::terminated) {
    summary_.status = "stopped";
  } else {
    summary_.status = "completed";
    summary_.message = "all phases completed";
  }
}

}  // namespace

void run_static_analysis(Model& model, const RunSettings& settings, ResultsWriter& results,
                         RunSummary& summary, Checkpoints& checkpoints) {
  ProportionalLoading loading(model, settings, results, summary,
                              plan_assembly_order(model, results, summary), checkpoints);
  loading.run();
}

}  // namespace chord
