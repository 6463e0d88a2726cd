#pragma once
/// \file mesh_refiner.hpp
/// Automatic subdivision (thesis 3.4, 7.3.2.2), the kernel side of Element::refine: after a
/// converged trial every element may propose a replacement; the refiner adds the new nodes
/// (with the displacements of the last equilibrium), puts the new elements in the parent's
/// place in the model and the assembly order, and says what it did. The caller discards the
/// trial and re-applies the step.
///
/// For checkpoints it keeps a journal: what each refinement read (the parent's state at its
/// converged trial, the node values), so that a resumed run grows the same mesh.

#include <Eigen/Core>
#include <array>
#include <chord/core/model.hpp>
#include <chord/core/newton_iteration.hpp>
#include <chord/core/structure_state.hpp>
#include <chord/state_archive.hpp>
#include <string>
#include <utility>
#include <vector>

namespace chord {

/// One element replaced by its children.
struct ElementSplit {
  long parent_id = 0;
  std::string parent_type;
  std::vector<std::string> notes;  ///< the element's own lines (Refinement::log)
  std::string reason;              ///< Refinement::reason (empty: not given)
  struct Child {
    long id = 0;
    std::string type;
    std::vector<long> node_ids;
  };
  std::vector<Child> children;
};

/// A node created by subdivision.
struct CreatedNode {
  long id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// What one round of subdivision did (empty: nothing was refined).
struct SubdivisionRound {
  std::vector<ElementSplit> splits;
  std::vector<CreatedNode> nodes;
  bool empty() const { return splits.empty(); }
  /// Lines for progress.log, in the engineer's words.
  std::vector<std::string> describe(int dimension) const;
};

/// Rounds of subdivision allowed before a step is accepted as it is (each round re-applies
/// the step; refined elements do not refine again at once, so this is only a safeguard).
constexpr int kMaxRefinementsPerStep = 5;

class MeshRefiner {
 public:
  MeshRefiner(Model& model, NewtonIteration& newton) : model_(model), newton_(newton) {}

  /// Let every element refine from `state`'s converged trial. When any does, the trial is
  /// discarded (elements and state reverted), the mesh grows and the round is returned.
  SubdivisionRound subdivide(StructureState& state);

  /// Checkpoints: from now on, keep what each subdivision needs to be replayed.
  void keep_journal() { journal_on_ = true; }
  /// The journal (written first in a checkpoint).
  void save_journal(StateWriter& out) const;
  /// Replay a saved journal on a model built from the same run file: the mesh grows as it
  /// did (the state's vectors grow with it). Throws CheckpointError.
  void replay_journal(StateReader& in, StructureState& state);

  /// What one element's refinement read (journal entry).
  struct RefinementRecord {
    long element_id = 0;
    std::string parent_state;  ///< Element::save_state at the converged trial
    /// Node values the element's refine() read: node, then displacements, velocities,
    /// accelerations.
    std::vector<std::pair<int, std::array<Vector, 3>>> node_values;
    /// The critical mode it read (RefinementContext::limit_mode): node, values.
    std::vector<std::pair<int, Vector>> mode_values;
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.element_id, self.parent_state, self.node_values, self.mode_values);
    }
  };
  struct PendingNode {
    Eigen::Vector3d position;
    Vector displacement, velocity, acceleration;
  };

 private:
  /// The model side of a round: add the pending nodes, put each replacement in its
  /// parent's place (model and assembly order), grow the state.
  SubdivisionRound apply(std::vector<PendingNode>& pending,
                         std::vector<std::pair<std::size_t, Refinement>>& refinements,
                         StructureState& state);

  Model& model_;
  NewtonIteration& newton_;
  bool journal_on_ = false;
  /// A committed step's tangent had a negative eigenvalue (seen through the critical mode):
  /// the first limit point is passed, the limit-load goal is no longer offered.
  bool limit_passed_ = false;
  std::vector<std::vector<RefinementRecord>> journal_;  ///< one entry per round
};

}  // namespace chord
