#pragma once
/// \file analysis_settings.hpp
/// What an analysis is asked to do (thesis 7.1–7.3, B.1.12–B.1.13): the phases of
/// proportional loading, the stages of a time history, the iterative strategy and its
/// convergence criteria, the tracked quantities. Plain data: the application fills it from
/// a run file (chord/app/run_settings.hpp).

#include <chord/core/curve.hpp>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/registry.hpp>
#include <map>
#include <string>
#include <vector>

namespace chord {

/// The phase ends as soon as its quantity leaves [lower, upper] (thesis B.1.12.1).
struct StopCondition {
  enum class Quantity { load_factor, displacement } quantity = Quantity::load_factor;
  int freedom = -1;  ///< global freedom for displacement
  double lower = 0.0, upper = 0.0;
  std::string label;  ///< for messages: "load factor", "node 3 uy"
};

/// Sign rule of the increment (thesis 7.5.1.9): follow the loading or the unloading path,
/// or keep the sign as given.
enum class SignRule { load, unload, keep };

/// One proportional-loading phase (thesis 7.1).
struct Phase {
  enum class Control { load, displacement, element_displacement, automatic };
  Control control = Control::load;
  double increment = 0.0;   ///< load-factor or displacement increment per step
  int steps = 0;            ///< number of level-0 steps (automatic: an upper bound)
  bool steps_given = true;  ///< false: automatic control without 'steps' (a large bound)
  SignRule sign = SignRule::keep;
  int freedom = -1;              ///< displacement control: global freedom
  int freedom2 = -1;             ///< element control: freedom at the element's second end
  bool rotation = false;         ///< automatic: control by rotations instead of translations
  bool element_control = false;  ///< automatic: element (differential) control
  std::vector<StopCondition> stop;
  SourceMark mark;
  std::string label;  ///< "phase 2 (displacement control, node 3 uy)"
};

/// A linear solver chosen by name (analysis.solver; absent: `frontal` when registered, and
/// with no entry at all the kernel's frontal solver).
struct SolverChoice {
  const RegistryEntry* entry = nullptr;
  ParamSet params;
};

/// Iterative strategy and convergence criteria (thesis 7.3.1, B.1.13).
struct SolutionSettings {
  int iterations = 10;     ///< maximum iterations per step
  int reformations = 10;   ///< stiffness reformations at the first iterations
  int step_reduction = 4;  ///< n_R: sub-steps per reduction level, up to 3 levels
  int divergence_check_after = 4;
  double tolerance = 1.0e-6;
  enum class Norm { force, displacement } norm = Norm::force;
  double reference_force = 0.0;  ///< 0: the largest nominal (or initial) force, or 1
  double reference_moment = 0.0;
  double reference_translation = 0.0;
  double reference_rotation = 0.0;
  double max_norm = 1.0e10;
  int threads = 1;      ///< threads for element state determination (results do not depend on it)
  SolverChoice solver;  ///< the linear solver of the iterations
  bool refine_solves = false;  ///< double-double refinement of each solve (same bits, any solver)
};

struct Track {
  enum class Kind {
    displacement,
    reaction,
    velocity,
    acceleration,
    element
  } kind = Kind::displacement;
  int freedom = -1;
  int element = -1;      ///< element tracks: index in the model's elements
  std::string quantity;  ///< element tracks: a name the element reports (e.g. M1, yielded)
  std::string name;      ///< column name: node3.uy, reaction.node1.uy, velocity.node2.ux
};

/// An equilibrium stage of time-history analysis (B.1.12.2): up to `end` in `steps` steps.
struct Stage {
  double end = 0.0;
  int steps = 1;
  SourceMark mark;
};

/// The time integrator chosen by name (dynamic analysis).
struct IntegratorChoice {
  const RegistryEntry* entry = nullptr;
  ParamSet params;
};

/// The analysis part of a run file.
struct AnalysisSettings {
  std::string type = "static";          ///< static | time_history | dynamic | eigen
  std::vector<Phase> phases;            ///< static
  std::map<std::string, Curve> curves;  ///< time_history, dynamic
  double start_time = 0.0;
  std::vector<Stage> stages;
  IntegratorChoice integrator;  ///< dynamic
  int modes = 0;                ///< eigen
  SolutionSettings solution;
};

}  // namespace chord
