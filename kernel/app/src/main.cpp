// chord — nonlinear static and dynamic analysis of framed structures.
// Command line (config-format.md): run | check | plot | batch | plugins | describe |
// reference, with documented exit codes.

#include <chord/app/batch.hpp>
#include <chord/app/checkpoint.hpp>
#include <chord/app/describe.hpp>
#include <chord/app/file_text.hpp>
#include <chord/app/mass_check.hpp>
#include <chord/app/model_builder.hpp>
#include <chord/app/plots.hpp>
#include <chord/app/plugin_loader.hpp>
#include <chord/app/results_lock.hpp>
#include <chord/app/run_analysis.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/app/startup_trace.hpp>
#include <chord/app/yaml_reader.hpp>
#include <chord/version.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace chord;

void usage(std::ostream& out) {
  out << "chord " CHORD_VERSION_STRING
         " — nonlinear analysis of framed structures\n\n"
         "usage:\n"
         "  chord run FILE.yaml [--out DIR] [--quiet] [--checkpoint-every N]\n"
         "      [--threads N] [--solver NAME]           run an analysis (a checkpoint every N "
         "steps;\n"
         "                                              override solution.threads, solver)\n"
         "  chord resume RESULTS_DIR [--quiet]          continue a killed run from its last "
         "checkpoint\n"
         "  chord check FILE.yaml [--allow-run-file-plugins]\n"
         "                                              read and validate only (the run "
         "file's\n"
         "                                              plugins: loaded only when allowed)\n"
         "  chord plot RESULTS_DIR                      SVG and PNG (gnuplot) plots in "
         "RESULTS_DIR/plots\n"
         "  chord batch PLAN.yaml [--out DIR] [--jobs N] run a batch plan (docs/batch.md;\n"
         "                                              mpirun: runs spread over the ranks)\n"
         "  chord plugins                               list registered names\n"
         "  chord describe NAME                         parameters of NAME (also: phase, "
         "stage, curve, solution, output)\n"
         "  chord reference                             every name's parameters as Markdown\n\n"
         "exit codes: 0 success, 1 analysis stopped early, 2 bad input, 3 plugin problem, "
         "4 internal error, 5 results could not be written (disk full, file size limit)\n";
}

struct Options {
  std::string command;
  std::string file;
  std::string out;
  bool quiet = false;
  bool allow_run_file_plugins = false;  ///< chord check: load the run file's plugins
  int jobs = 1;
  RunOptions run;  ///< --checkpoint-every, --threads, --solver
};

/// `chord resume DIR`: the run file of DIR's checkpoint, unchanged, continued from it.
int resume(const std::string& directory, bool quiet, PluginLibraries& libraries,
           Registry& registry) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec))
    throw CheckpointError("'" + directory + "' is not a results folder");
  const ResultsLock lock(directory, false);  // before reading: another process may be writing
  const Checkpoint checkpoint = read_checkpoint(directory);
  const std::string& file = checkpoint.header.run_file;
  const std::optional<std::string> text = file_text(file);
  if (!text)
    throw InputError(SourceMark{file, 0, 0}, "run file",
                     "the checkpoint's run file cannot be read (moved or deleted?)");
  if (*text != checkpoint.header.run_file_text)
    throw InputError(SourceMark{file, 0, 0}, "run file",
                     "changed since the run started: a checkpoint continues the same run only");
  const Value root = read_yaml_file(file);
  load_run_file_plugins(root, file, libraries, registry);
  // Records, curve files and plugin libraries too: a resumed run reads what the run read.
  if (const std::string changed = changed_input(checkpoint.header.inputs); !changed.empty())
    throw CheckpointError(changed +
                          " since the run started: a checkpoint continues the same run only "
                          "(run it again from the start)");
  return run_analysis(root, file, directory, quiet, registry, nullptr, true,
                      RunOptions{checkpoint.header.every, &checkpoint, checkpoint.header.threads,
                                 checkpoint.header.solver, true});
}

/// `chord plot DIR`: SVG and PNG (gnuplot). Exit 0 when every picture was drawn, 1 when
/// some were not (gnuplot missing or failed: the SVGs are there; nothing to plot), 2 when
/// DIR is not a folder.
int plot(const std::string& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    std::cerr << "chord plot: '" << directory << "' is not a results folder\n";
    return exit_bad_input;
  }
  const PlotOutcome outcome = write_plots(directory, PlotFormats{true, true}, find_gnuplot());
  for (const auto& f : outcome.files) std::cout << f.string() << "\n";
  if (!outcome.message.empty()) {
    std::cerr << "chord plot: " << outcome.message << "\n";
    return exit_stopped;
  }
  return exit_success;
}

int run_or_check(const Options& options, PluginLibraries& libraries, Registry& registry) {
  const Value root = read_yaml_file(options.file);
  // Loading a library runs its code: checking a run file runs none of its plugins unless
  // asked (issue 20; the built-in folder and CHORD_PLUGIN_PATH are loaded as always).
  if (const Value* p = root.find("plugins");
      options.command == "check" && !options.allow_run_file_plugins && p && !p->is_null() &&
      !(p->is_sequence() && p->items().empty()))
    throw PluginError(p->mark().str() +
                      ": plugins: chord check does not load a run file's plugin libraries "
                      "(loading a library runs its code); give --allow-run-file-plugins to "
                      "check the run file with them");
  load_run_file_plugins(root, options.file, libraries, registry);
  if (options.command != "check")
    return run_analysis(root, options.file, options.out, options.quiet, registry, nullptr, true,
                        options.run);
  Model model = build_model(root, registry);
  const RunSettings settings = read_run_settings(root, model, registry);
  if (settings.type == "eigen") require_mass_for_eigen(model, root, registry);
  std::cout << options.file << ": ok — " << model.num_nodes() << " nodes, "
            << model.elements().size() << " elements, " << settings.type << " analysis";
  if (settings.type == "static") std::cout << ", " << settings.phases.size() << " phase(s)";
  if (!settings.stages.empty()) std::cout << ", " << settings.stages.size() << " stage(s)";
  std::cout << "\n";
  return exit_success;
}

/// The end of `chord run` and `chord check`, once every result file is written and closed
/// (run_analysis has returned: its writers, the checkpoint and the results lock are gone):
/// the standard streams are flushed and the process ends with `code` without tearing down
/// the registry and the plugin libraries (destructors, dlclose, the libraries' own exit
/// code), whose memory and mappings the system frees at once (issue 23: 0.2-0.4 ms of CPU of
/// every short run). When a stream cannot be flushed (a closed pipe) the usual exit is
/// taken; builds with AddressSanitizer end normally, for its leak check at exit.
int finished(int code) {
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CHORD_SANITIZED_EXIT
#endif
#endif
#if !defined(__SANITIZE_ADDRESS__) && !defined(CHORD_SANITIZED_EXIT)
  std::cout.flush();
  std::cerr.flush();
  if (std::fflush(nullptr) == 0 && std::cout && std::cerr) std::_Exit(code);
#endif
  return code;
}

int list_plugins(const Registry& registry) {
  for (const RegistryEntry* e : registry.entries())
    std::cout << e->name << "\t" << e->kind_name() << "\t" << e->library << "\n";
  return exit_success;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  Options options;
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) {
      options.out = args[++i];
    } else if (args[i] == "--jobs" && i + 1 < args.size()) {
      const std::string n = args[++i];
      if (n.empty() || n.size() > 6 || n.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(n) < 1) {
        std::cerr << "chord: --jobs expects a positive integer, not '" << n << "'\n";
        return exit_bad_input;
      }
      options.jobs = std::stoi(n);
    } else if (args[i] == "--checkpoint-every" && i + 1 < args.size()) {
      const std::string n = args[++i];
      if (n.empty() || n.size() > 8 || n.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(n) < 1) {
        std::cerr << "chord: --checkpoint-every expects a positive number of steps, not '" << n
                  << "'\n";
        return exit_bad_input;
      }
      options.run.checkpoint_every = std::stoi(n);
    } else if (args[i] == "--threads" && i + 1 < args.size()) {
      const std::string n = args[++i];
      if (n.empty() || n.size() > 3 || n.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(n) < 1 || std::stoi(n) > 256) {
        std::cerr << "chord: --threads expects an integer from 1 to 256, not '" << n << "'\n";
        return exit_bad_input;
      }
      options.run.threads = std::stoi(n);
    } else if (args[i] == "--solver" && i + 1 < args.size()) {
      options.run.solver = args[++i];
    } else if (args[i] == "--allow-run-file-plugins") {
      options.allow_run_file_plugins = true;
    } else if (args[i] == "--quiet" || args[i] == "-q") {
      options.quiet = true;
    } else if (args[i] == "--help" || args[i] == "-h") {
      usage(std::cout);
      return exit_success;
    } else if (!args[i].empty() && args[i][0] == '-') {
      std::cerr << "chord: unknown option '" << args[i] << "'\n";
      usage(std::cerr);
      return exit_bad_input;
    } else {
      positional.push_back(args[i]);
    }
  }
  if (positional.empty()) {
    usage(std::cerr);
    return exit_bad_input;
  }
  options.command = positional[0];
  const bool needs_file =
      options.command == "run" || options.command == "check" || options.command == "batch";
  const bool needs_name = options.command == "describe" || options.command == "resume";
  if (options.command == "plot") {
    if (positional.size() != 2) {
      std::cerr << "chord plot: expected one RESULTS_DIR\n";
      return exit_bad_input;
    }
    return plot(positional[1]);
  }
  if (!needs_file && !needs_name && options.command != "plugins" &&
      options.command != "reference") {
    std::cerr << "chord: unknown command '" << options.command << "'\n";
    usage(std::cerr);
    return exit_bad_input;
  }
  if ((needs_file || needs_name) && positional.size() != 2) {
    std::cerr << "chord " << options.command << ": expected one "
              << (needs_file                    ? "FILE"
                  : options.command == "resume" ? "RESULTS_DIR"
                                                : "NAME")
              << "\n";
    return exit_bad_input;
  }
  if (needs_file) options.file = positional[1];
  StartupTrace startup_trace;  // CHORD_TRACE_STARTUP=1: time to the first iteration (issue 23)
  if (options.command == "run" && StartupTrace::requested()) options.run.listener = &startup_trace;

  // Libraries outlive the registry and every object made through it (their code lives there).
  PluginLibraries libraries;
  Registry registry;
  try {
    libraries.load_standard(registry);
    if (options.command == "plugins") return list_plugins(registry);
    if (options.command == "reference") {
      reference_markdown(std::cout, registry);
      return exit_success;
    }
    if (options.command == "describe") {
      if (!describe(std::cout, registry, positional[1])) {
        std::cerr << "chord describe: nothing is registered as '" << positional[1] << "'\n";
        return exit_bad_input;
      }
      return exit_success;
    }
    if (options.command == "resume")
      return resume(positional[1], options.quiet, libraries, registry);
    if (options.command == "batch")
      return run_batch(BatchOptions{options.file, options.out, options.jobs, options.quiet},
                       libraries, registry);
    return finished(run_or_check(options, libraries, registry));
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const CheckpointError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const PluginError& e) {
    std::cerr << "plugin error: " << e.what() << "\n";
    return exit_plugin;
  } catch (const OutputFolderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << " — the results are incomplete\n";
    return exit_output_failed;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_internal;
  }
}
