#pragma once
/// \file trial_committed.hpp
/// The trial/committed pair of a plugin object's analysis state: a material, a joint curve
/// or an element computes a trial state from the committed one many times per step; the
/// kernel commits it after equilibrium and reverts it after a failed step (state that must
/// survive a failed step is committed only after equilibrium), and a checkpoint writes both
/// copies (docs/plugin-guide.md, Checkpoints). With State the object's whole state:
///
///     class MyMaterial final : public chord::UniaxialMaterial {
///       MaterialResponse trial(double de) override {
///         state_.trial.strain = state_.committed.strain + de; ...
///       }
///       void commit() override { state_.commit(); }
///       void revert() override { state_.revert(); }
///       bool save_state(chord::StateWriter& out) const override { return state_.save(out); }
///       void load_state(chord::StateReader& in) override { state_.load(in); }
///       chord::TrialCommitted<State> state_;
///     };
///
/// (A base class implementing the four virtuals was tried first: GCC 12.2 -O2 then
/// miscompiled a unit test that calls commit() through a base reference and reads the
/// committed state inline, an ipa-modref fault; -fno-ipa-modref or clang are right.)

#include <chord/state_archive.hpp>

namespace chord {

/// Two copies of `State` (anything state_archive.hpp writes): the last equilibrium and the
/// current trial.
template <class State>
struct TrialCommitted {
  TrialCommitted() = default;
  /// Both copies start as `initial` (e.g. a zero vector of the element's size).
  explicit TrialCommitted(const State& initial) : committed(initial), trial(initial) {}

  void commit() { committed = trial; }
  void revert() { trial = committed; }
  /// Checkpoints: committed, then trial. save() returns true (for save_state()).
  bool save(StateWriter& out) const {
    out(committed, trial);
    return true;
  }
  void load(StateReader& in) { in(committed, trial); }

  State committed{};  ///< the state at the last equilibrium
  State trial{};      ///< the state of the current trial
};

}  // namespace chord
