#pragma once
/// \file assembler.hpp
/// Assembly (thesis eq. 7.23): every element is given its trial displacements and returns
/// global forces and tangent; forces are summed into the structure resistance, tangents are
/// kept per element for the frontal solver, which assembles them in the element order.

#include <chord/core/model.hpp>
#include <chord/element.hpp>
#include <chord/integrator.hpp>
#include <vector>

namespace chord {

/// Global forces by family (thesis eq. 7.23; dynamic families of chapter 6).
struct ForceFamilies {
  Vector internal;   ///< resistance of the structural elements
  Vector damping;    ///< C·v of damping elements
  Vector inertia;    ///< M·a of mass elements
  Vector load_rate;  ///< ∂(member-load equivalent forces)/∂λ (ElementResponse::load_rate)
  void zero(int n);
  Vector total() const { return internal + damping + inertia; }
};

/// Global velocities and accelerations at the trial, with the effective-stiffness factors
/// (dynamic analysis only).
struct GlobalKinematics {
  const Vector* velocity = nullptr;
  const Vector* acceleration = nullptr;
  EffectiveFactors factors;
};

class Assembler {
 public:
  explicit Assembler(Model& model);

  /// Re-read the model's elements and freedoms (after elements are added or replaced).
  void refresh();

  /// Threads for the elements' state determination in evaluate() (1: none). The elements
  /// compute in parallel into per-element buffers, which are then assembled one after the
  /// other in element order: the results are the same, bit for bit, for any count.
  void set_threads(int threads) { threads_ = threads < 1 ? 1 : threads; }

  /// Evaluate every element at trial displacements U (committed: Uc). Fills the force
  /// families (size num_freedoms) and, when want_tangent, the element tangents: K in static
  /// analysis (kinematics null, mass and damping elements left out), the effective
  /// k·K + c·C + m·M in dynamic analysis.
  /// Throws SolutionError naming the element on NaN/Inf or on a plugin exception.
  void evaluate(const Vector& U, const Vector& Uc, const GlobalKinematics* kinematics,
                bool want_tangent, ForceFamilies& forces);
  /// Member-load scales for the next evaluate() calls (null: the elements get none).
  void set_load_scales(const MemberLoadScales* scales) { scales_ = scales; }

  /// The tangent of element e from the last evaluate() with want_tangent.
  const Matrix& tangent(std::size_t e) const { return tangents_[e]; }
  /// Freedom-carrying nodes of each element (for ordering and the front).
  const std::vector<std::vector<int>>& element_nodes() const { return element_nodes_; }
  /// Global freedoms of element e.
  const std::vector<int>& element_freedoms(std::size_t e) const { return freedoms_[e]; }

  /// Commit every element; returns their events, each prefixed with the element named.
  std::vector<std::string> commit();
  void revert();

  /// "element 7 (quartic)"
  std::string describe(std::size_t e) const;

 private:
  /// One element's trial (a chunk of them is computed in parallel).
  struct Slot {
    Vector total, increment, velocity, acceleration;
    bool computed = false;  ///< false: left out (mass/damping element in static analysis)
    std::string error;      ///< the plugin's exception, if it threw
  };
  /// State determination of element e into `slot` (thread-safe across elements).
  void compute(std::size_t e, const Vector& U, const Vector& Uc, const GlobalKinematics* kinematics,
               bool want_tangent, Slot& slot);
  /// Add element e's response to the force families and form its tangent (in order).
  void assemble(std::size_t e, const GlobalKinematics* kinematics, bool want_tangent, Slot& slot,
                ForceFamilies& forces);

  Model& model_;
  std::vector<std::vector<int>> element_nodes_;
  std::vector<std::vector<int>> freedoms_;
  std::vector<Matrix> tangents_;
  /// Per element its response of the last evaluate(), kept between calls: the element
  /// overwrites it in place (element.hpp, ElementResponse), so no call allocates.
  std::vector<ElementResponse> responses_;
  std::vector<Slot> slots_;
  int threads_ = 1;
  const MemberLoadScales* scales_ = nullptr;
};

}  // namespace chord
