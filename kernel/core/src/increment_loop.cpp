/// \file increment_loop.cpp
#include <algorithm>
#include <chord/core/increment_loop.hpp>

namespace chord {

IncrementLoop::IncrementLoop(Model& model, const AnalysisSettings& settings,
                             AnalysisObserver& observer, RunSummary& summary,
                             std::vector<std::size_t> order, bool dynamic)
    : model_(model),
      settings_(settings),
      observer_(observer),
      summary_(summary),
      dynamic_(dynamic),
      newton_(model, settings.solution, std::move(order)),
      refiner_(model, newton_),
      state_(model.num_freedoms()),
      initial_elements_(static_cast<long>(model.elements().size())) {
  if (observer.checkpoints()) refiner_.keep_journal();
}

IncrementLoop::End IncrementLoop::run(StepStrategy& strategy, int steps, LoopPosition& position) {
  const End end = take_steps(strategy, steps, position);
  observer_.segment_ended(model_, state_, dynamic_);  // state_ is the last committed state
  return end;
}

IncrementLoop::End IncrementLoop::take_steps(StepStrategy& strategy, int steps,
                                             LoopPosition& position) {
  ReductionLevels& levels = position.levels;
  int refinements = 0;  // subdivisions re-applying the current step
  while (position.steps_done < steps) {
    const StepControl control = strategy.attempt(levels);
    const StepResult r = newton_.try_step(state_, control);
    if (!r.converged) {
      newton_.revert(state_);
      ++summary_.step_reductions;
      observer_.note("  step terminated at level " + std::to_string(levels.level()) + ": " +
                     r.reason);
      if (levels.reduce()) {
        observer_.note("  step reduced to level " + std::to_string(levels.level()));
        continue;
      }
      if (strategy.recover(r, levels)) continue;
      summary_.message = strategy.failure(r);
      observer_.log(summary_.message);
      return End::terminated;
    }
    // Automatic subdivision (3.4): refine, then re-apply this step on the new mesh.
    if (refinements < kMaxRefinementsPerStep) {
      const SubdivisionRound round = refiner_.subdivide(state_);
      if (!round.empty()) {
        for (const std::string& line : round.describe(model_.dimension()))
          observer_.log("  " + line);
        summary_.subdivisions += static_cast<long>(round.splits.size());
        for (const ElementSplit& split : round.splits)
          if (!split.reason.empty()) summary_.count_subdivision(split.reason);
        ++refinements;
        continue;
      }
    }
    const std::vector<std::string> events = newton_.commit(state_);
    for (const std::string& event : events) observer_.note("  " + event);
    record(strategy, levels, r, !events.empty() || refinements > 0);
    refinements = 0;
    if (const std::optional<std::string> reason = strategy.stop()) {
      observer_.log(*reason);
      return End::stopped;
    }
    const int level = levels.level();
    if (levels.converged()) {
      ++position.steps_done;
      strategy.level0_done(r, level);
    }
    if (observer_.checkpoint_due(step_)) write_checkpoint(strategy, position);
  }
  return End::steps_done;
}

void IncrementLoop::record(StepStrategy& strategy, const ReductionLevels& levels,
                           const StepResult& step, bool notable) {
  ++step_;
  summary_.steps = step_;
  summary_.iterations += step.iterations;
  HistoryRow row;
  row.step = step_;
  row.level = levels.level();
  row.iterations = step.iterations;
  row.norm = step.norm;
  row.notable = notable;
  strategy.committed(levels, row);
  if (row.has_load_factor) {
    if (!any_step_) {
      summary_.max_load_factor = summary_.min_load_factor = row.load_factor;
      any_step_ = true;
    }
    summary_.max_load_factor = std::max(summary_.max_load_factor, row.load_factor);
    summary_.min_load_factor = std::min(summary_.min_load_factor, row.load_factor);
  }
  observer_.note(strategy.step_line(row));
  observer_.converged_step(row, model_, state_, dynamic_);
  ProgressState progress;
  progress.steps = step_;
  progress.fraction = strategy.fraction();
  progress.has_load_factor = row.has_load_factor;
  progress.load_factor = row.load_factor;
  progress.time = row.time;
  progress.iterations = summary_.iterations;
  progress.step_reductions = summary_.step_reductions;
  progress.elements_created = static_cast<long>(model_.elements().size()) - initial_elements_;
  observer_.progress(progress);
}

void IncrementLoop::write_checkpoint(const StepStrategy& strategy, const LoopPosition& position) {
  StateWriter out;
  out(position, step_, any_step_, summary_);
  strategy.save_state(out);
  refiner_.save_journal(out);
  const StructureState& s = state_;
  out(s.Uc, s.Fc, s.Vc, s.Ac, s.lambda_c);
  out(s.load.base_force, s.load.base_displacement, s.load.nominal_force,
      s.load.nominal_displacement, s.load.base_scale, s.load.nominal_scale);
  out(s.forces_c.internal, s.forces_c.damping, s.forces_c.inertia);
  const SolutionSettings& r = newton_.settings();
  out(r.reference_force, r.reference_moment, r.reference_translation, r.reference_rotation);
  out(newton_.order());
  out(static_cast<std::uint64_t>(model_.elements().size()));
  for (const ModelElement& e : model_.elements()) {
    StateWriter element_state;
    if (!e.element->save_state(element_state))
      throw CheckpointError("element " + std::to_string(e.id) + " (" + e.type +
                            ") cannot be checkpointed: its plugin does not save its state");
    out(e.id, e.type, element_state.data());
  }
  observer_.write_checkpoint(step_, out.take());
}

void IncrementLoop::read_counters(StateReader& in, LoopPosition& position) {
  in(position, step_, any_step_, summary_);
}

void IncrementLoop::read_structure(StateReader& in) {
  refiner_.replay_journal(in, state_);
  StructureState& s = state_;
  auto sized = [&](Vector& v, const char* what) {
    in(v);
    if (v.size() != model_.num_freedoms()) in.fail(std::string(what) + " of the wrong size");
  };
  sized(s.Uc, "displacements");
  sized(s.Fc, "resistance");
  sized(s.Vc, "velocities");
  sized(s.Ac, "accelerations");
  in(s.lambda_c);
  sized(s.load.base_force, "base forces");
  sized(s.load.base_displacement, "base displacements");
  sized(s.load.nominal_force, "nominal forces");
  sized(s.load.nominal_displacement, "nominal displacements");
  in(s.load.base_scale, s.load.nominal_scale);
  if (s.load.base_scale.size() != model_.member_load_sources() ||
      s.load.nominal_scale.size() != model_.member_load_sources())
    in.fail("member-load scales of the wrong size");
  sized(s.forces_c.internal, "internal forces");
  sized(s.forces_c.damping, "damping forces");
  sized(s.forces_c.inertia, "inertia forces");
  SolutionSettings& r = newton_.references();
  in(r.reference_force, r.reference_moment, r.reference_translation, r.reference_rotation);
  std::vector<std::size_t> order;
  in(order);
  if (order != newton_.order())
    in.fail("the frontal order after the replayed subdivisions differs from the saved one");
  std::uint64_t count = 0;
  in(count);
  if (count != model_.elements().size())
    in.fail("the checkpoint has " + std::to_string(count) + " elements, the model " +
            std::to_string(model_.elements().size()));
  for (ModelElement& e : model_.elements()) {
    long id = 0;
    std::string type, data;
    in(id, type, data);
    if (id != e.id || type != e.type)
      in.fail("element " + std::to_string(id) + " (" + type + ") where the model has element " +
              std::to_string(e.id) + " (" + e.type + ")");
    StateReader element_state(data, "state of element " + std::to_string(id) + " (" + type + ")");
    e.element->load_state(element_state);
    element_state.expect_end();
  }
  s.U = s.Uc;
  s.V = s.Vc;
  s.A = s.Ac;
  s.lambda = s.lambda_c;
  s.forces = s.forces_c;
}

}  // namespace chord
