#pragma once
// Trials of one element from its initial configuration, for unit tests of elements that
// subdivide (thesis 3.4): its converged state at given displacements, the forces a trial gives
// without changing that state, and an element's displacements gathered from a RefinementContext.

#include <chord/element.hpp>
#include <vector>

namespace chord_test {

/// A trial at total displacements u (no increment) with the tangent, committed: the element's
/// last equilibrium at u.
inline void commit_at(chord::Element& e, const chord::Vector& u) {
  const chord::Vector zero = chord::Vector::Zero(u.size());
  chord::ElementTrial trial{u, zero};
  chord::ElementResponse r;
  e.compute(trial, r);
  e.commit();
}

/// The global end forces at total displacements u (no increment, forces only); the trial is
/// reverted, so the committed state is kept.
inline chord::Vector forces_at(chord::Element& e, const chord::Vector& u) {
  const chord::Vector zero = chord::Vector::Zero(u.size());
  chord::ElementTrial trial{u, zero};
  trial.want_tangent = false;
  chord::ElementResponse r;
  e.compute(trial, r);
  e.revert();
  return r.force;
}

/// The displacements of `nodes` in `ctx`, one after the other: an element's displacement vector.
inline chord::Vector element_displacements(const chord::RefinementContext& ctx,
                                           const std::vector<int>& nodes) {
  std::vector<chord::Vector> each;
  Eigen::Index size = 0;
  for (int n : nodes) {
    each.push_back(ctx.displacements(n));
    size += each.back().size();
  }
  chord::Vector u(size);
  Eigen::Index at = 0;
  for (const chord::Vector& d : each) {
    u.segment(at, d.size()) = d;
    at += d.size();
  }
  return u;
}

}  // namespace chord_test
