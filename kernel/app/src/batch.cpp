// `chord batch`: read the plan, run it on local worker processes or MPI ranks, gather the
// table (results.csv), the IDA curves (ida.dat) and the fragility fit (fragility.json).
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chord/app/batch.hpp>
#include <chord/app/file_text.hpp>
#include <chord/app/fragility.hpp>
#include <chord/app/input_digests.hpp>
#include <chord/app/output_file.hpp>
#include <chord/app/results_lock.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

namespace chord {
namespace fs = std::filesystem;

namespace {

std::string csv(const std::string& cell) {
  if (cell.find_first_of(",\"\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
  }
  fs::rename(tmp, path);
}

/// results.csv: one row per planned run, in plan order (so any schedule gives the same file).
void write_table(const BatchPlan& plan, const BatchScheduler& s, const fs::path& out) {
  std::ostringstream os;
  os << "run";
  for (const std::string& c : plan.columns) os << ',' << csv(c);
  os << ",status,end_time";
  for (const KeptOutput& k : plan.outputs) os << ',' << csv(k.name);
  os << ",message\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    const RunRecord& r = *s.records()[i];
    os << csv(run.id);
    for (const std::string& c : run.columns) os << ',' << csv(c);
    os << ',' << r.status << ',' << r.end_time;
    for (std::size_t k = 0; k < plan.outputs.size(); ++k)
      os << ',' << (k < r.outputs.size() ? r.outputs[k] : "");
    os << ',' << csv(r.message) << '\n';
  }
  write_atomically(out / "results.csv", os.str());
}

/// ida.dat (one block per ladder: intensity, scale, outputs; for gnuplot's `index`), and with
/// a stopping rule collapse.csv and fragility.json: the lognormal maximum-likelihood fit of
/// the collapse intensities, ladders without collapse censored at their top level.
void write_ida(const BatchPlan& plan, const BatchScheduler& s, const fs::path& out) {
  std::ostringstream ida, collapse;
  ida << "# IDA curves of " << plan.file
      << ": one block per ladder, separated\n# by two blank lines (gnuplot's index); columns: "
         "intensity scale";
  for (const KeptOutput& k : plan.outputs) ida << ' ' << k.name;
  ida << "\n";
  collapse << "ladder,collapse_intensity,status\n";
  std::vector<double> collapsed, survived;  // collapse intensities; top levels reached
  for (std::size_t c = 0; c < plan.chains.size(); ++c) {
    ida << (c ? "\n\n" : "") << "# " << plan.chain_labels[c] << "\n";
    std::string at;
    std::string how = "no collapse";
    double top = 0.0;
    for (int i : plan.chains[c]) {
      const PlannedRun& run = plan.runs[static_cast<std::size_t>(i)];
      const RunRecord& r = *s.records()[static_cast<std::size_t>(i)];
      if (r.status == "skipped") continue;
      ida << run.columns[run.columns.size() - 2] << ' ' << run.columns.back();
      for (const std::string& o : r.outputs) ida << ' ' << (o.empty() ? "NaN" : o);
      ida << "\n";
      if (at.empty()) top = run.intensity;
      if (at.empty() && s.collapsed(r)) {
        at = run.columns[run.columns.size() - 2];
        how = r.status == "completed" ? "drift limit" : r.status;
        collapsed.push_back(run.intensity);
      }
    }
    if (at.empty() && top > 0.0) survived.push_back(top);
    collapse << csv(plan.chain_labels[c]) << ',' << at << ',' << how << "\n";
  }
  write_atomically(out / "ida.dat", ida.str());
  if (!plan.stop.active) return;
  write_atomically(out / "collapse.csv", collapse.str());
  const LognormalFit fit = fit_lognormal(collapsed, survived);
  std::ostringstream f;
  char buffer[200];
  std::snprintf(buffer, sizeof buffer,
                "{\n  \"measure\": \"%s\",\n  \"collapsed\": %zu,\n  \"not_collapsed\": %zu,\n",
                plan.intensity_measure.c_str(), collapsed.size(), survived.size());
  f << buffer;
  if (fit.valid)
    std::snprintf(buffer, sizeof buffer, "  \"median\": %.6g,\n  \"dispersion\": %.6g\n}\n",
                  fit.median, fit.dispersion);
  else
    std::snprintf(buffer, sizeof buffer, "  \"median\": null,\n  \"dispersion\": null\n}\n");
  f << buffer;
  write_atomically(out / "fragility.json", f.str());
}

/// Local workers: one forked process per run (copy-on-write of the loaded plugins), at most
/// `jobs` at a time, a new one started whenever one ends (a work queue). A run whose process
/// dies (a crash) is recorded as failed; the others carry on. Returns the number of runs
/// interrupted from outside (no record: the plan must be run again). A worker ends when
/// the batch process dies (PR_SET_PDEATHSIG), so killing the batch stops its runs.
int run_locally(const BatchPlan& plan, const fs::path& out, BatchScheduler& s, int jobs,
                const Registry& registry, const RunLog& log) {
  std::map<pid_t, int> running;
  int interrupted = 0;
  const pid_t parent = ::getpid();
  while (!s.finished()) {
    while (static_cast<int>(running.size()) < jobs) {
      const std::optional<int> next = s.next();
      if (!next) break;
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("cannot start a worker process (fork failed)");
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != parent) std::_Exit(1);  // the batch died before the prctl
        const PlannedRun& run = plan.runs[static_cast<std::size_t>(*next)];
        execute_run(plan, run, run_folder(out, run), registry);
        std::_Exit(0);  // no static destructors or plugin unloading in the child
      }
      running[pid] = *next;
    }
    if (running.empty()) throw std::logic_error("batch scheduler: nothing running, nothing ready");
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int i = it->second;
    running.erase(it);
    const PlannedRun& run = plan.runs[static_cast<std::size_t>(i)];
    std::optional<RunRecord> r = finished_record(plan, run_folder(out, run));
    if (!r || !WIFEXITED(status)) {
      RunRecord died;
      died.status = "failed";
      died.outputs.assign(plan.outputs.size(), "");
      const int signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      if (signal == SIGINT || signal == SIGTERM || signal == SIGKILL || signal == SIGHUP) {
        // Interrupted from outside (Ctrl-C, a cancelled job): no record, so that running the
        // plan again retries the run.
        died.message = "interrupted (signal " + std::to_string(signal) + "); run the plan again";
        ++interrupted;
      } else {
        died.message = signal ? "the run's process died (signal " + std::to_string(signal) + ")"
                              : "the run's process ended without a record";
        write_record(plan, run_folder(out, run), died);
      }
      r = died;
    }
    log(i, *r);
    s.done(i, std::move(*r));
  }
  return interrupted;
}

/// The plan, the base run file, every record and plugin library the runs read, as digests in
/// OUT/batch_inputs.txt: a later batch into OUT that would reuse finished runs refuses to
/// when one of them changed (its table would mix runs of two models).
void check_batch_inputs(const BatchPlan& plan, const fs::path& out, bool reuses,
                        const Registry& registry) {
  std::vector<fs::path> paths{plan.file, plan.base_file};
  for (const PlannedRun& run : plan.runs)
    for (fs::path& p : run_input_paths(run_file_of(plan, run), plan.base_file, registry))
      paths.push_back(std::move(p));
  const std::vector<InputDigest> now = digests_of(std::move(paths));
  const fs::path file = out / "batch_inputs.txt";
  if (reuses) {
    const std::optional<std::string> recorded = file_text(file);
    const std::vector<InputDigest> earlier = parse_digests(recorded.value_or(""));
    std::string changed = changed_input(earlier);
    for (const InputDigest& d : now)  // a file the earlier batch did not read
      if (changed.empty() && std::none_of(earlier.begin(), earlier.end(),
                                          [&](const auto& e) { return e.path == d.path; }))
        changed = "'" + d.path + "' is new";
    if (recorded && !changed.empty())
      throw InputError(SourceMark{plan.file, 0, 0}, "batch",
                       changed + " since the earlier batch in '" + out.string() +
                           "': its finished runs would be mixed with runs of other inputs in "
                           "one table; give another --out folder or remove that one");
  }
  write_file_atomically(file, digests_text(now));
}

}  // namespace

int run_batch(const BatchOptions& options, PluginLibraries& libraries, Registry& registry) {
  const BatchPlan plan = read_batch_plan(options.plan, libraries, registry);
  fs::path out = options.out;
  if (out.empty()) out = plan.out;
  if (out.empty()) out = fs::path("results") / fs::path(options.plan).stem();
  fs::create_directories(out / "runs");
  const ResultsLock lock(out);  // one batch per folder (results_lock.hpp)

  std::vector<std::optional<RunRecord>> earlier;
  for (const PlannedRun& run : plan.runs)
    earlier.push_back(finished_record(plan, run_folder(out, run)));
  BatchScheduler scheduler(plan, std::move(earlier));
  check_batch_inputs(plan, out, scheduler.reused() > 0, registry);

  int rank = 0;
  const int ranks = start_mpi(rank);
  const bool master = rank == 0;
  if (!master && ranks == 1) return exit_success;  // mpirun without MPI support: rank 0 works
  const int total = static_cast<int>(plan.runs.size());
  std::ofstream batch_log;
  if (master) {
    batch_log.open(out / "batch.log", std::ios::app);
    batch_log << "batch " << options.plan << ": " << total << " runs, " << scheduler.reused()
              << " finished earlier, "
              << (ranks > 1 ? std::to_string(ranks) + " MPI ranks (rank 0 schedules and works)"
                            : std::to_string(options.jobs) + " local worker process(es)")
              << "\n";
  }
  int reported = 0;
  const RunLog log = [&](int i, const RunRecord& r) {
    char line[64];
    std::snprintf(line, sizeof line, "[%d/%d] ", ++reported, total - scheduler.reused());
    std::ostringstream os;
    os << line << plan.runs[static_cast<std::size_t>(i)].id << ": " << r.status;
    if (!r.message.empty() && r.status != "completed") os << " — " << r.message;
    char t[32];
    std::snprintf(t, sizeof t, " (%.2f s)", r.wall_seconds);
    os << t;
    batch_log << os.str() << "\n" << std::flush;
    if (!options.quiet) std::cout << os.str() << "\n" << std::flush;
  };

  if (ranks > 1 && master)
    run_mpi_master(plan, out, scheduler, ranks, registry, log);
  else if (ranks > 1)
    run_mpi_worker(plan, out, registry);

  int missing = 0;
  if (ranks <= 1) missing = run_locally(plan, out, scheduler, options.jobs, registry, log);
  if (master) {
    write_table(plan, scheduler, out);
    if (plan.has_intensity) write_ida(plan, scheduler, out);
    std::ostringstream os;
    os << "batch: " << scheduler.executed() << " runs executed, " << scheduler.reused()
       << " finished earlier, " << scheduler.skipped() << " skipped (ladder stopped); "
       << (out / "results.csv").string();
    batch_log << os.str() << "\n";
    std::cout << os.str() << "\n";
    if (missing > 0) {  // issue 20: an interrupted batch is not a finished one
      const std::string says = "batch: " + std::to_string(missing) + " of " +
                               std::to_string(total) +
                               " runs are missing (interrupted): run the plan again to complete "
                               "the table";
      batch_log << says << "\n";
      std::cerr << says << "\n";
    }
  }
  finish_mpi();
  return missing > 0 ? exit_stopped : exit_success;
}

}  // namespace chord
