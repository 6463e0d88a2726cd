// `chord batch` on MPI ranks: rank 0 is the master with the work queue (dynamic load
// balancing: a rank gets its next run when it reports the last one) and also executes runs in
// a thread; the other ranks execute runs in-process with the same kernel and plugins. Without MPI
// at build time every function reports a single rank.
#include <chord/app/batch.hpp>

#ifdef CHORD_HAVE_MPI
#include <mpi.h>
#endif

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

namespace chord {

#ifdef CHORD_HAVE_MPI
namespace {

constexpr int tag_work = 1;    // master -> worker: a run index
constexpr int tag_stop = 2;    // master -> worker: no more runs
constexpr int tag_report = 3;  // worker -> master: "ready" or "<index>\n<record>"
bool initialised_here = false;

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

}  // namespace

int start_mpi(int& rank) {
  rank = 0;
  if (!launched_by_mpi()) return 1;
  int flag = 0;
  MPI_Initialized(&flag);
  if (!flag) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    initialised_here = true;
  }
  int size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

void finish_mpi() {
  if (!initialised_here) return;
  MPI_Finalize();
  initialised_here = false;
}

namespace {

/// Rank 0 works too: a thread executes runs beside the master loop, which alone calls MPI
/// (MPI_THREAD_FUNNELED), so that N ranks are N workers.
class LocalWorker {
 public:
  LocalWorker(const BatchPlan& plan, const std::filesystem::path& out, const Registry& registry)
      : thread_([this, &plan, out, &registry] {
          for (;;) {
            int index = -1;
            {
              std::unique_lock lock(mutex_);
              wake_.wait(lock, [this] { return task_ >= 0 || stop_; });
              if (task_ < 0) return;
              index = task_;
            }
            const PlannedRun& run = plan.runs[static_cast<std::size_t>(index)];
            RunRecord record = execute_run(plan, run, run_folder(out, run), registry);
            std::lock_guard lock(mutex_);
            result_ = std::move(record);
            task_ = -1;
            done_ = index;
          }
        }) {}
  ~LocalWorker() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  bool idle() {
    std::lock_guard lock(mutex_);
    return task_ < 0 && done_ < 0;
  }
  void give(int index) {
    {
      std::lock_guard lock(mutex_);
      task_ = index;
    }
    wake_.notify_one();
  }
  /// The finished run and its record, if one is waiting.
  std::optional<std::pair<int, RunRecord>> take() {
    std::lock_guard lock(mutex_);
    if (done_ < 0) return std::nullopt;
    std::pair<int, RunRecord> r{done_, std::move(result_)};
    done_ = -1;
    return r;
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  int task_ = -1, done_ = -1;
  bool stop_ = false;
  RunRecord result_;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace

void run_mpi_master(const BatchPlan& plan, const std::filesystem::path& out,
                    BatchScheduler& scheduler, int size, const Registry& registry,
                    const RunLog& log) {
  LocalWorker local(plan, out, registry);
  bool local_busy = false;
  std::deque<int> idle;  // worker ranks waiting for a run
  int stopped = 0;
  const int workers = size - 1;
  while (stopped < workers || local_busy) {
    if (!local_busy && !scheduler.finished()) {
      if (const std::optional<int> run = scheduler.next()) {
        local.give(*run);
        local_busy = true;
      }
    }
    while (!idle.empty()) {
      if (const std::optional<int> run = scheduler.next()) {
        int index = *run;
        MPI_Send(&index, 1, MPI_INT, idle.front(), tag_work, MPI_COMM_WORLD);
        idle.pop_front();
      } else if (scheduler.finished()) {
        for (int w : idle) {
          int none = -1;
          MPI_Send(&none, 1, MPI_INT, w, tag_stop, MPI_COMM_WORLD);
          ++stopped;
        }
        idle.clear();
      } else {
        break;  // waiting for a ladder's previous level
      }
    }
    if (stopped == workers && !local_busy) break;
    // Poll (a blocking receive would spin a core that the workers need).
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_report, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      if (std::optional<std::pair<int, RunRecord>> r = local.take()) {
        local_busy = false;
        log(r->first, r->second);
        scheduler.done(r->first, std::move(r->second));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, tag_report, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    idle.push_back(status.MPI_SOURCE);
    if (text == "ready") continue;
    const std::size_t newline = text.find('\n');
    const int index = std::atoi(text.substr(0, newline).c_str());
    std::optional<RunRecord> record = RunRecord::parse(text.substr(newline + 1), plan);
    if (!record) {
      record = RunRecord{};
      record->status = "failed";
      record->message = "rank " + std::to_string(status.MPI_SOURCE) + " sent no record";
      record->outputs.assign(plan.outputs.size(), "");
    }
    log(index, *record);
    scheduler.done(index, std::move(*record));
  }
}

void run_mpi_worker(const BatchPlan& plan, const std::filesystem::path& out,
                    const Registry& registry) {
  send_text("ready", 0, tag_report);
  for (;;) {
    int index = -1;
    MPI_Status status;
    MPI_Recv(&index, 1, MPI_INT, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == tag_stop) return;
    const PlannedRun& run = plan.runs.at(static_cast<std::size_t>(index));
    const RunRecord record = execute_run(plan, run, run_folder(out, run), registry);
    send_text(std::to_string(index) + "\n" + record.serialize(plan), 0, tag_report);
  }
}

#else

// Launched by mpirun although built without MPI: rank 0 runs the whole plan on local worker
// processes, the other ranks do nothing (rather than all running the plan at once).
int start_mpi(int& rank) {
  rank = 0;
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* r = std::getenv(v)) rank = std::atoi(r);
  if (rank == 0 && (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")))
    std::cerr << "chord batch: built without MPI; rank 0 runs the plan on --jobs local "
                 "processes\n";
  return 1;
}
void finish_mpi() {}
void run_mpi_master(const BatchPlan&, const std::filesystem::path&, BatchScheduler&, int,
                    const Registry&, const RunLog&) {}
void run_mpi_worker(const BatchPlan&, const std::filesystem::path&, const Registry&) {}

#endif

}  // namespace chord
