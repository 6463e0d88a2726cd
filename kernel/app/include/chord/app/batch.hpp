#pragma once
/// \file batch.hpp
/// `chord batch PLAN.yaml`: many analyses of one base run file (docs/batch.md). Each run is
/// executed in-process by run_analysis() — in a forked worker process per run on one machine
/// (--jobs N), or on an MPI rank (rank 0 hands out runs) — and leaves its own results folder
/// plus a record (status, message, kept outputs); rank 0 / the parent gathers results.csv.

#include <chord/app/batch_plan.hpp>
#include <chord/app/plugin_loader.hpp>
#include <chord/registry.hpp>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace chord {

struct BatchOptions {
  std::string plan;
  std::string out;  ///< empty: the plan's `out`, else results/<plan stem>
  int jobs = 1;     ///< local worker processes (ignored under mpirun)
  bool quiet = false;
};

/// Run a plan; returns the exit code (0 when every run was executed, whatever its status;
/// 2 bad plan). Under mpirun (and when built with MPI) rank 0 schedules and the others work.
int run_batch(const BatchOptions& options, PluginLibraries& libraries, Registry& registry);

/// What a run left: its status (completed | stopped | failed | skipped), message, last time
/// reached and the kept outputs (text, empty when not available), in plan order.
struct RunRecord {
  std::string status;
  std::string message;
  std::string end_time;
  std::vector<std::string> outputs;
  double wall_seconds = 0.0;
  /// One text block (also the content of a run's batch_record.txt).
  std::string serialize(const BatchPlan& plan) const;
  /// nullopt when the text is not a record; outputs missing from it are left empty.
  static std::optional<RunRecord> parse(const std::string& text, const BatchPlan& plan);
};

/// The folder of one run: <out>/runs/<run id>.
std::filesystem::path run_folder(const std::filesystem::path& out, const PlannedRun& run);

/// Execute one run in this process and write its record file; never throws (a failure is a
/// record with status failed and the message).
RunRecord execute_run(const BatchPlan& plan, const PlannedRun& run,
                      const std::filesystem::path& folder, const Registry& registry);

/// The record a finished run left in its folder (resume), nullopt when it did not finish.
/// Outputs absent from the record are computed again from the folder's history.csv.
std::optional<RunRecord> finished_record(const BatchPlan& plan,
                                         const std::filesystem::path& folder);
/// Write a record file atomically.
void write_record(const BatchPlan& plan, const std::filesystem::path& folder,
                  const RunRecord& record);

/// Hands out runs: in plan order, a record's intensity ladder one level after the other when
/// a stopping rule is active (levels above a collapse are skipped), runs finished by an
/// earlier batch taken from their records instead of executed.
class BatchScheduler {
 public:
  BatchScheduler(const BatchPlan& plan, std::vector<std::optional<RunRecord>> earlier);
  /// A run ready to execute now; nullopt when none is (all done, or waiting on ladders).
  std::optional<int> next();
  void done(int run, RunRecord record);
  bool finished() const;
  /// Whether the record counts as collapse under the stopping rule.
  bool collapsed(const RunRecord& record) const;
  const std::vector<std::optional<RunRecord>>& records() const { return records_; }
  int executed() const { return executed_; }
  int reused() const { return reused_; }
  int skipped() const { return skipped_; }

 private:
  void settle(std::size_t unit);
  const BatchPlan& plan_;
  std::vector<std::optional<RunRecord>> earlier_;
  std::vector<std::optional<RunRecord>> records_;
  std::vector<std::vector<int>> units_;  ///< ladders (stopping rule) or single runs
  std::vector<std::size_t> position_;
  std::vector<bool> busy_;
  int executed_ = 0, reused_ = 0, skipped_ = 0;
};

/// Called with each run's index and record as it ends (progress lines, batch.log).
using RunLog = std::function<void(int, const RunRecord&)>;

/// MPI (batch_mpi.cpp; only when built with MPI and launched by mpirun/srun): initialise MPI
/// and return the number of ranks and this rank (1 and 0 otherwise, MPI untouched).
int start_mpi(int& rank);
/// Rank 0: hand out runs to ranks 1..size-1 as they become free, and execute runs itself in a
/// worker thread (so N ranks are N workers), until the plan is done.
void run_mpi_master(const BatchPlan& plan, const std::filesystem::path& out,
                    BatchScheduler& scheduler, int size, const Registry& registry,
                    const RunLog& log);
/// Ranks > 0: execute the runs rank 0 sends, send back their records.
void run_mpi_worker(const BatchPlan& plan, const std::filesystem::path& out,
                    const Registry& registry);
/// MPI_Finalize when start_mpi initialised MPI (no-op otherwise).
void finish_mpi();

}  // namespace chord
