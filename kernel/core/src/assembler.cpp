#include <algorithm>
#include <chord/core/assembler.hpp>
#include <chord/core/element_crash_scope.hpp>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

namespace chord {

Assembler::Assembler(Model& model) : model_(model) { refresh(); }

void Assembler::refresh() {
  const std::size_t n = model_.elements().size();
  element_nodes_.resize(n);
  freedoms_.resize(n);
  tangents_.resize(n);
  // The elements may have changed (subdivision puts new ones where others were): every
  // response starts empty again (element.hpp: ElementResponse).
  responses_.clear();
  responses_.resize(n);
  const int per_node = model_.freedoms_per_node();
  for (std::size_t e = 0; e < n; ++e) {
    element_nodes_[e] = model_.elements()[e].element->nodes();
    freedoms_[e].clear();
    for (int node : element_nodes_[e])
      for (int k = 0; k < per_node; ++k) freedoms_[e].push_back(model_.freedom(node, k));
  }
}

std::string Assembler::describe(std::size_t e) const {
  const ModelElement& m = model_.elements()[e];
  return "element " + std::to_string(m.id) + " (" + m.type + ")";
}

void ForceFamilies::zero(int n) {
  internal.setZero(n);
  damping.setZero(n);
  inertia.setZero(n);
  load_rate.setZero(n);
}

namespace {

/// Every entry finite: x - x is +0 (all bits zero) for a finite x and NaN for an infinite or
/// NaN one, so the bits of all the differences or-ed together are zero exactly when every
/// entry is finite (integer or: vectorized, no branch per entry).
bool all_finite(const double* x, Eigen::Index n) {
  std::uint64_t bits = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double zero_if_finite = x[i] - x[i];
    std::uint64_t b = 0;
    std::memcpy(&b, &zero_if_finite, sizeof b);
    bits |= b;
  }
  return bits == 0;
}
template <class Derived>
bool all_finite(const Eigen::PlainObjectBase<Derived>& x) {
  return all_finite(x.data(), x.size());
}

/// Check a returned force/matrix pair; empty means no contribution. `who()` names the
/// element, built only for a message (not at every assembly).
template <class Who>
bool present(const Vector& f, const Matrix& k, Eigen::Index m, bool want_tangent, const Who& who,
             const char* what) {
  if (f.size() == 0) return false;
  if (f.size() != m || (want_tangent && (k.rows() != m || k.cols() != m)))
    throw SolutionError(who() + ": the plugin returned " + what + " of the wrong size");
  if (!all_finite(f) || (want_tangent && !all_finite(k)))
    throw SolutionError(who() + ": NaN or Inf in the element " + what);
  return true;
}

}  // namespace

void Assembler::compute(std::size_t e, const Vector& U, const Vector& Uc,
                        const GlobalKinematics* kinematics, bool want_tangent, Slot& slot) {
  const std::vector<int>& dofs = freedoms_[e];
  const Eigen::Index m = static_cast<Eigen::Index>(dofs.size());
  Element& element = *model_.elements()[e].element;
  slot.error.clear();
  slot.computed = kinematics || element.is_structural();
  if (!slot.computed) return;
  slot.total.resize(m);
  slot.increment.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int g = dofs[static_cast<std::size_t>(i)];
    slot.total[i] = U[g];
    slot.increment[i] = U[g] - Uc[g];
  }
  std::optional<ElementKinematics> element_kinematics;
  if (kinematics) {
    slot.velocity.resize(m);
    slot.acceleration.resize(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const int g = dofs[static_cast<std::size_t>(i)];
      slot.velocity[i] = (*kinematics->velocity)[g];
      slot.acceleration[i] = (*kinematics->acceleration)[g];
    }
    element_kinematics.emplace(ElementKinematics{slot.velocity, slot.acceleration});
  }
  // The element's own response of its previous call: it overwrites what it contributes, in
  // the same storage (no allocation once sized; element.hpp).
  ElementResponse& response = responses_[e];
  ElementTrial trial{slot.total, slot.increment,
                     element_kinematics ? &*element_kinematics : nullptr, want_tangent, scales_};
  try {
    const ElementCrashScope computing(e);  // a crash inside names the element (crash_guard.hpp)
    element.compute(trial, response);
  } catch (const std::exception& ex) {
    slot.error = ex.what();
  } catch (...) {
    slot.error = "unknown exception";
  }
}

void Assembler::assemble(std::size_t e, const GlobalKinematics* kinematics, bool want_tangent,
                         Slot& slot, ForceFamilies& forces) {
  const std::vector<int>& dofs = freedoms_[e];
  const Eigen::Index m = static_cast<Eigen::Index>(dofs.size());
  if (!slot.computed) {
    if (want_tangent) tangents_[e].setZero(m, m);
    return;
  }
  const auto who = [this, e] { return describe(e); };
  if (!slot.error.empty()) throw SolutionError(who() + ": " + slot.error);
  const ElementResponse& response = responses_[e];
  const EffectiveFactors factors = kinematics ? kinematics->factors : EffectiveFactors{};
  auto scatter = [&](const Vector& f, Vector& global) {
    for (Eigen::Index i = 0; i < m; ++i) global[dofs[static_cast<std::size_t>(i)]] += f[i];
  };
  // The tangent k·K + c·C + m·M summed onto zero in that order: the first part present is
  // written as (factor × matrix) + 0 (the same bits as adding it to a zeroed matrix, signed
  // zeros included), the others added.
  Matrix& tangent = tangents_[e];
  bool formed = false;
  const auto add_tangent = [&](double factor, const Matrix& part) {
    if (formed) {
      tangent += factor * part;
    } else {
      tangent.resize(m, m);
      tangent.array() = factor * part.array() + 0.0;
      formed = true;
    }
  };
  if (present(response.force, response.stiffness, m, want_tangent, who, "forces")) {
    scatter(response.force, forces.internal);
    if (want_tangent) add_tangent(factors.stiffness, response.stiffness);
  } else if (model_.elements()[e].element->is_structural()) {
    throw SolutionError(who() + ": the plugin returned no forces");
  }
  if (response.load_rate.size() != 0) {
    if (response.load_rate.size() != m || !all_finite(response.load_rate))
      throw SolutionError(who() + ": member-load rate of the wrong size or not finite");
    scatter(response.load_rate, forces.load_rate);
  }
  if (kinematics) {
    if (present(response.damping_force, response.damping, m, want_tangent, who, "damping forces")) {
      scatter(response.damping_force, forces.damping);
      if (want_tangent) add_tangent(factors.damping, response.damping);
    }
    if (present(response.inertia_force, response.mass, m, want_tangent, who, "inertia forces")) {
      scatter(response.inertia_force, forces.inertia);
      if (want_tangent) add_tangent(factors.mass, response.mass);
    }
  }
  if (want_tangent && !formed) tangent.setZero(m, m);
}

void Assembler::evaluate(const Vector& U, const Vector& Uc, const GlobalKinematics* kinematics,
                         bool want_tangent, ForceFamilies& forces) {
  forces.zero(model_.num_freedoms());
  const std::size_t num = freedoms_.size();
  // Threads only where there is work to share: below 256 elements a thread, waking the
  // threads costs more than the elements (a 2D quartic takes 0.3 us; measured 4x slower on
  // the K-frame and 2.4x on 230 quartics with 64 a thread, on a loaded machine).
  constexpr std::size_t per_thread = 256;
  const int threads = static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(threads_), std::max<std::size_t>(num / per_thread, 1)));
  if (threads == 1) {
    slots_.resize(1);
    for (std::size_t e = 0; e < num; ++e) {
      compute(e, U, Uc, kinematics, want_tangent, slots_[0]);
      assemble(e, kinematics, want_tangent, slots_[0], forces);
    }
    return;
  }
  // Chunks of elements: state determination in parallel (each element writes only its own
  // state and its slot), then assembly in element order - the sums are formed in the same
  // sequence whatever the number of threads. The elements' shared objects (sections,
  // interaction surfaces: ElementContext::shared) are const during the analysis.
  const std::size_t chunk = per_thread * static_cast<std::size_t>(threads);
  slots_.resize(std::min(chunk, std::max<std::size_t>(num, 1)));
  for (std::size_t first = 0; first < num; first += chunk) {
    const auto count = static_cast<long>(std::min(chunk, num - first));
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
    for (long k = 0; k < count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      compute(first + i, U, Uc, kinematics, want_tangent, slots_[i]);
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
      assemble(first + i, kinematics, want_tangent, slots_[i], forces);
  }
}

std::vector<std::string> Assembler::commit() {
  std::vector<std::string> events;
  for (std::size_t e = 0; e < model_.elements().size(); ++e) {
    Element& element = *model_.elements()[e].element;
    try {
      element.commit();
    } catch (const std::exception& ex) {  // not recoverable: the run ends, naming the element
      throw SolutionError(describe(e) + ": commit failed: " + ex.what());
    }
    for (std::string& event : element.take_events()) events.push_back(describe(e) + ": " + event);
  }
  return events;
}

void Assembler::revert() {
  for (auto& e : model_.elements()) e.element->revert();
}

}  // namespace chord
