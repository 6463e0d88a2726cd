#pragma once
/// \file checkpoint.hpp
/// Checkpoints of a run (`chord run --checkpoint-every N`, `chord resume RESULTS_DIR`): every
/// N committed steps the complete committed state — driver counters, displacements,
/// velocities, accelerations, load pattern, every element's internal state, the subdivisions
/// that grew the mesh, where the result files stood — goes to RESULTS_DIR/checkpoint.bin,
/// written atomically (a temporary file, flushed to disk, renamed over the old one). A run
/// killed at any moment leaves either the previous checkpoint or the new one, never half of
/// one. Resuming rebuilds the model from the same run file, restores the state and continues:
/// the results are the same, to the last bit, as those of an uninterrupted run.

#include <chord/app/results.hpp>
#include <chord/state_archive.hpp>
#include <filesystem>
#include <optional>
#include <string>

namespace chord {

/// What a checkpoint says about the run it belongs to.
struct CheckpointHeader {
  std::string run_file;       ///< as given on the command line, made absolute
  std::string run_file_text;  ///< its contents when the run started (a changed file is refused)
  std::string analysis;       ///< static | static_time_history | dynamic
  int every = 0;              ///< checkpoint interval in committed steps
  long step = 0;              ///< committed steps at this checkpoint
  int threads = 0;            ///< --threads of the run (0: the run file's)
  std::string solver;         ///< --solver of the run (empty: the run file's)

  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.run_file, self.run_file_text, self.analysis, self.every, self.step, self.threads,
       self.solver);
  }
};

struct Checkpoint {
  CheckpointHeader header;
  ResultsCheckpoint results;  ///< where the result files stood
  std::string body;           ///< the driver's state (read by the driver that wrote it)
};

/// RESULTS_DIR/checkpoint.bin
std::filesystem::path checkpoint_path(const std::filesystem::path& directory);

/// Write atomically; throws std::runtime_error when the file cannot be written.
void write_checkpoint(const std::filesystem::path& directory, const Checkpoint& checkpoint);

/// Read and check (format, ABI tag of this build, checksum); throws CheckpointError.
Checkpoint read_checkpoint(const std::filesystem::path& directory);

/// Where a driver writes its checkpoints: every `every` committed steps (0: never), or, when
/// resuming, the checkpoint it starts from.
class Checkpoints {
 public:
  Checkpoints() = default;
  Checkpoints(std::filesystem::path directory, CheckpointHeader header)
      : directory_(std::move(directory)), header_(std::move(header)) {}

  bool enabled() const { return header_.every > 0; }
  bool due(long step) const { return enabled() && step % header_.every == 0; }
  void write(long step, ResultsCheckpoint results, std::string body);

  /// Resuming: the state to start from (nullptr for a fresh run).
  const Checkpoint* resume() const { return resume_ ? &*resume_ : nullptr; }
  void set_resume(Checkpoint checkpoint) { resume_ = std::move(checkpoint); }
  /// The run ended (completed or stopped): the checkpoint has served.
  void remove() const;

 private:
  std::filesystem::path directory_;
  CheckpointHeader header_;
  std::optional<Checkpoint> resume_;
};

}  // namespace chord
