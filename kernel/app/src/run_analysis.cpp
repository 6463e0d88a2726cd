#include <algorithm>
#include <chord/app/crash_guard.hpp>
#include <chord/app/eigen_output.hpp>
#include <chord/app/file_text.hpp>
#include <chord/app/mass_check.hpp>
#include <chord/app/model_builder.hpp>
#include <chord/app/plots.hpp>
#include <chord/app/results_lock.hpp>
#include <chord/app/results_observer.hpp>
#include <chord/app/run_analysis.hpp>
#include <chord/app/run_report.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/core/static_analysis.hpp>
#include <chord/core/time_history.hpp>
#include <chord/version.hpp>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

namespace chord {
namespace {

/// The ParaView series' thinning (vtk_thinning.hpp): `vtk_every` exactly, else thinned by
/// the run's length when every phase or stage gives its steps, as it goes when not.
VtkThinning vtk_thinning(const RunSettings& settings) {
  if (settings.output.vtk_every > 0) return VtkThinning::exactly_every(settings.output.vtk_every);
  long planned = 0;
  for (const Phase& phase : settings.phases) {
    if (!phase.steps_given) {
      planned = 0;
      break;
    }
    planned += phase.steps;
  }
  std::vector<PlannedStage> stages;
  if (planned > 0 || settings.phases.empty()) {
    double start = settings.start_time;
    for (const Stage& stage : settings.stages) {
      planned += stage.steps;
      stages.push_back({start, stage.end, stage.steps});
      start = stage.end;
    }
  }
  return VtkThinning::thinned(settings.output.every, planned, settings.type == "static",
                              std::move(stages));
}

void write_plots_and_report(const std::string& file, const RunSettings& settings,
                            ResultsWriter& results, const RunSummary& summary,
                            const std::map<std::string, int>& at_start);

/// After a run: plots, the run report, and where to look.
void look_at_results(const std::string& file, const RunSettings& settings, ResultsWriter& results,
                     const RunSummary& summary, const std::map<std::string, int>& at_start) {
  try {
    write_plots_and_report(file, settings, results, summary, at_start);
  } catch (const OutputError&) {  // a file that cannot be written ends the run (defect 1)
    throw;
  } catch (const std::exception& e) {  // the analysis results are written: keep its exit code
    results.log("plots/report failed: " + std::string(e.what()));
  }
}

void write_plots_and_report(const std::string& file, const RunSettings& settings,
                            ResultsWriter& results, const RunSummary& summary,
                            const std::map<std::string, int>& at_start) {
  ReportInputs report{file, settings.type, at_start, ""};
  const std::filesystem::path& directory = results.directory();
  if (settings.output.plots) {
    const PlotFormats formats{settings.output.plot_svg, settings.output.plot_png};
    const PlotOutcome outcome =
        write_plots(directory, formats, formats.png ? find_gnuplot() : std::filesystem::path());
    if (outcome.drawn)
      results.log("plots: " + std::to_string(outcome.files.size()) + " in " +
                  (directory / "plots").string() + ", e.g. " +
                  (directory / "plots" / outcome.files.front().filename()).string());
    if (!outcome.message.empty()) {
      report.plots_note = (outcome.drawn ? "" : "No plots: ") + outcome.message + ".";
      results.log_file_only("plots: " + outcome.message);
    }
  }
  std::error_code ec;
  for (const char* f : {"steps.pvd", "modes.pvd"})
    if (settings.output.vtk && std::filesystem::exists(directory / f, ec))
      results.log("ParaView: open " + (directory / f).string());
  if (settings.output.report)
    results.log("report: " + write_run_report(directory, summary, report).string());
}

/// The results observer, then the run's listener (run_listener.hpp).
class ListenedObserver final : public AnalysisObserver {
 public:
  ListenedObserver(ResultsObserver& results, RunListener& listener, int every)
      : results_(results), listener_(listener), every_(every) {}
  void log(const std::string& line) override { results_.log(line); }
  void note(const std::string& line) override { results_.note(line); }
  void initial_state(const HistoryRow& row, const Model& model, const StructureState& state,
                     bool dynamic) override {
    results_.initial_state(row, model, state, dynamic);
    listener_.initial_state(model, state);
  }
  void converged_step(HistoryRow& row, const Model& model, const StructureState& state,
                      bool dynamic) override {
    results_.converged_step(row, model, state, dynamic);
    listener_.converged_step(row, row.step % every_ == 0, model, state);
  }
  void segment_ended(const Model& model, const StructureState& state, bool dynamic) override {
    results_.segment_ended(model, state, dynamic);
  }
  void progress(const ProgressState& state) override { results_.progress(state); }
  bool checkpoint_due(long step) const override { return results_.checkpoint_due(step); }
  void write_checkpoint(long step, std::string body) override {
    results_.write_checkpoint(step, std::move(body));
  }
  const std::string* resume_body() const override { return results_.resume_body(); }
  bool checkpoints() const override { return results_.checkpoints(); }

 private:
  ResultsObserver& results_;
  RunListener& listener_;
  int every_;
};

}  // namespace

void load_run_file_plugins(const Value& root, const std::string& file, PluginLibraries& libraries,
                           Registry& registry) {
  const Value* plugins = root.find("plugins");
  if (!plugins || plugins->is_null()) return;
  if (!plugins->is_sequence())
    throw InputError(plugins->mark(), "plugins", "expected a list of library files or folders");
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  for (const Value& p : plugins->items()) {
    std::filesystem::path path = p.as_string("plugins");
    if (path.is_relative()) path = base / path;
    try {
      libraries.load(path, registry);
    } catch (const PluginError& e) {
      throw PluginError(p.mark().str() + ": " + e.what());
    }
  }
}

int run_analysis(const Value& root, const std::string& file, std::filesystem::path directory,
                 bool quiet, const Registry& registry, RunSummary* summary_out, bool look,
                 const RunOptions& options) {
  Model model = options.model ? std::move(*options.model) : build_model(root, registry);
  RunSettings settings = read_run_settings(root, model, registry);
  if (options.threads > 0) settings.solution.threads = options.threads;
  if (!options.solver.empty()) {
    settings.solution.solver.entry = registry.find(PluginKind::solver, options.solver);
    if (!settings.solution.solver.entry) {
      const std::string hint = nearest_name(options.solver, registry.names(PluginKind::solver));
      throw InputError(root.mark(), "--solver",
                       "unknown solver '" + options.solver + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    settings.solution.solver.params =
        validate(settings.solution.solver.entry->schema(), "solver '" + options.solver + "'",
                 Value::map({}, root.mark()));
  }
  if (settings.type == "eigen") require_mass_for_eigen(model, root, registry);  // before any file
  if (directory.empty()) directory = settings.output.directory;
  if (directory.empty())
    directory = std::filesystem::path("results") / std::filesystem::path(file).stem();
  std::vector<std::string> tracks;
  for (const Track& t : settings.output.track) tracks.push_back(t.name);

  const Checkpoint* resume = options.resume;
  CheckpointHeader header;
  if (resume) {
    header = resume->header;
  } else if (options.checkpoint_every > 0) {
    header.run_file = std::filesystem::absolute(file).lexically_normal().string();
    header.run_file_text = file_text(file).value_or("");
    header.analysis = settings.type;
    header.every = options.checkpoint_every;
    header.threads = options.threads;
    header.solver = options.solver;
    header.inputs = run_inputs(root, file, registry);
  }
  if (header.every > 0)  // refuse now, not at the first checkpoint
    for (const ModelElement& e : model.elements()) {
      StateWriter probe;
      if (!e.element->save_state(probe))
        throw InputError(e.mark, "element " + std::to_string(e.id),
                         "type '" + e.type +
                             "' cannot be checkpointed (its plugin does not save "
                             "its state): run without --checkpoint-every");
    }
  if (resume && header.analysis != settings.type)
    throw InputError(SourceMark{file, 0, 0}, "checkpoint",
                     "the checkpoint is of a " + header.analysis +
                         " analysis, the run file asks for " + settings.type);
  // One process per results folder, for the whole run (results_lock.hpp).
  std::optional<ResultsLock> lock;
  if (!options.folder_locked) lock.emplace(directory);
  std::unique_ptr<ResultsWriter> writer =
      resume ? std::make_unique<ResultsWriter>(directory, quiet, resume->results)
             : std::make_unique<ResultsWriter>(directory, tracks, quiet);
  ResultsWriter& results = *writer;
  // A plugin crashing inside an element: summary.json "failed" naming it, exit 3.
  const CrashGuard crash_guard(model, registry, directory, settings.title);
  // A checkpoint left by an earlier run would continue that run over this one's files.
  if (!resume) discard_checkpoint(directory);
  Checkpoints checkpoints(directory, header);
  if (resume) checkpoints.set_resume(*resume);
  if (settings.output.vtk && look)
    results.enable_vtk(vtk_thinning(settings), settings.output.vtk_segments);
  RunSummary summary;
  summary.title = settings.title;
  for (const ModelElement& e : model.elements()) ++summary.elements[e.type];
  const std::map<std::string, int> elements_at_start = summary.elements;
  if (!resume) {
    results.log("chord " CHORD_VERSION_STRING ": " + file +
                (settings.title.empty() ? "" : " — " + settings.title));
    results.log(
        std::to_string(model.num_nodes()) + " nodes, " + std::to_string(model.elements().size()) +
        " elements; results in " + directory.string() +
        (header.every > 0 ? "; a checkpoint every " + std::to_string(header.every) + " steps"
                          : ""));
  }
  auto finish = [&] {
    summary.elements.clear();
    for (const ModelElement& e : model.elements()) ++summary.elements[e.type];
    summary.nodes = model.num_nodes();
    summary.wall_seconds = results.wall_seconds();  // a resumed run's too
    results.write_summary(summary);
    if (summary_out) *summary_out = summary;
    if (options.listener) options.listener->finished(model, summary);
  };
  // A result file that cannot be written (disk full, size limit, folder removed) ends the
  // run: summary.json says "failed" with the file and the reason when it can still be
  // written, and the error goes on to the command line (exit_output_failed).
  auto output_failed = [&](const OutputError& e) {
    summary.status = "failed";
    summary.message = e.what();
    results.finish_progress(false);
    try {
      finish();
    } catch (const OutputError&) {  // the disk is full: the command line still says why
    }
  };
  if (options.listener) options.listener->started(model, settings);
  try {
    try {
      ResultsObserver results_observer(results, settings.output, checkpoints);
      std::optional<ListenedObserver> listened;
      if (options.listener)
        listened.emplace(results_observer, *options.listener, settings.output.every);
      AnalysisObserver& observer =
          listened ? static_cast<AnalysisObserver&>(*listened) : results_observer;
      if (settings.type == "static")
        run_static_analysis(model, settings, observer, summary);
      else if (settings.type == "eigen")
        run_eigen_analysis(model, settings, registry, results, observer, summary);
      else
        run_time_history(model, settings, observer, summary);
    } catch (const OutputError&) {
      throw;
    } catch (const RunInterrupted& e) {  // after a converged step: the steps so far are kept
      summary.status = "stopped";
      summary.message = e.what();
      results.log(summary.message);
    } catch (const std::exception& e) {
      summary.status = "failed";
      summary.message = e.what();
      results.finish_progress(false);
      results.log("analysis failed: " + summary.message);
      finish();
      if (look) look_at_results(file, settings, results, summary, elements_at_start);
      return exit_internal;
    }
    finish();
    checkpoints.remove();  // the run ended: nothing to resume
    results.finish_progress(summary.status == "completed");
    results.log("status: " + summary.status + " — " + summary.message + " (" +
                std::to_string(summary.steps) + " steps, " + std::to_string(summary.iterations) +
                " iterations, " + std::to_string(summary.wall_seconds) + " s)");
    if (look) look_at_results(file, settings, results, summary, elements_at_start);
  } catch (const OutputError& e) {
    output_failed(e);
    throw;
  }
  return summary.status == "completed" ? exit_success : exit_stopped;
}

}  // namespace chord
