#pragma once
/// \file batch_plan.hpp
/// A batch plan (docs/batch.md): a base run file and the dimensions to sweep — ground-motion
/// records, intensity levels (scale factors or target PGA), run-file parameters by path and
/// random samples of parameters — expanded into a deterministic list of runs. The same plan
/// expands to the same runs on every rank and with any number of processes.

#include <chord/registry.hpp>
#include <chord/value.hpp>
#include <random>
#include <string>
#include <vector>

namespace chord {

/// One value put into the base run file at a path such as materials.steel.fy.
struct Override {
  std::vector<std::string> path;
  Value value;
};

/// A quantity kept from each run: `of` (max_abs | max | min | final) of a tracked column,
/// optionally minus another column and divided by a length (a storey drift).
struct KeptOutput {
  std::string name;
  std::string track;
  std::string minus;
  double divide_by = 1.0;
  std::string of = "max_abs";
  SourceMark mark;
};

/// IDA stopping rule: a record's intensity ladder stops at the first run that collapses.
struct StopRule {
  bool active = false;
  std::vector<std::string> on_status;  ///< collapse statuses (default: stopped)
  int output = -1;                     ///< index in outputs; -1: no drift limit
  double above = 0.0;                  ///< collapse when that output exceeds this
};

struct PlannedRun {
  std::string id;                    ///< deterministic from the run's parameters
  std::vector<std::string> columns;  ///< values of BatchPlan::columns, as text
  std::vector<Override> overrides;
  int chain = 0;           ///< index in BatchPlan::chains
  double intensity = 0.0;  ///< the intensity level (IDA), when the plan has one
};

struct BatchPlan {
  std::string file;       ///< the plan file
  std::string base_file;  ///< the base run file as read
  Value base;             ///< its Value tree
  std::string title;
  std::string out;                   ///< results folder named in the plan (may be empty)
  std::vector<std::string> columns;  ///< dimension columns of the table
  std::vector<KeptOutput> outputs;
  StopRule stop;
  bool has_intensity = false;
  std::string intensity_measure;  ///< scale | pga
  std::vector<PlannedRun> runs;
  /// With an intensity ladder: each record's (and parameter set's) runs in ladder order,
  /// executed one after the other when a stopping rule is active. Else one run per chain.
  std::vector<std::vector<int>> chains;
  std::vector<std::string> chain_labels;
};

class PluginLibraries;
/// Read and expand a plan. Loads the base file's plugins into `registry`, checks the base run
/// file and that every kept output names a tracked column. Bad input: InputError with the place.
BatchPlan read_batch_plan(const std::string& path, PluginLibraries& libraries, Registry& registry);

/// The run file of one planned run: the base tree with the run's overrides.
Value run_file_of(const BatchPlan& plan, const PlannedRun& run);

/// `node` with the value at `path` (map keys; list indices as numbers) replaced by `leaf`; a
/// missing last key is added. Throws InputError at `where` when the path does not exist.
Value with_value_at(const Value& node, const std::vector<std::string>& path, const Value& leaf,
                    const SourceMark& where);

/// The deterministic random numbers of a plan's samples: std::mt19937_64 words (fully
/// specified by the standard) turned into uniforms and Box–Muller normals by our own code, so
/// samples do not depend on the standard library's distributions nor on the number of ranks.
class SampleStream {
 public:
  explicit SampleStream(unsigned long long seed) : engine_(seed) {}
  double uniform();  ///< in (0, 1)
  double normal();   ///< standard normal

 private:
  std::mt19937_64 engine_;
};

}  // namespace chord
