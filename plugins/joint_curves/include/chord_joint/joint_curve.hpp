#pragma once
/// \file joint_curve.hpp
/// Force–displacement curve of one local freedom of a joint element (thesis 5.3.1): the
/// joint's local freedoms are decoupled, so each has its own curve and the local tangent
/// is diagonal. Like UniaxialMaterial: a trial maps the deformation increment from the last
/// committed state to force and tangent; commit after equilibrium, revert after a failed
/// step. Curves are objects of the plugin-defined kind "joint_curve" (registered with
/// Registry::add_object<JointCurve>, built by the joint element through ElementContext::build):
/// the kernel knows neither the kind nor any curve by name.

#include <chord/state_archive.hpp>
#include <memory>

namespace chord {

struct JointCurveResponse {
  double force = 0.0;    ///< local force (or moment) of the freedom
  double tangent = 0.0;  ///< d force / d deformation at the trial
};

class JointCurve {
 public:
  virtual ~JointCurve() = default;
  /// Trial state for a deformation increment measured from the last committed state
  /// (a displacement for ux/uy/uz, a rotation for rx/ry/rz).
  virtual JointCurveResponse trial(double deformation_increment) = 0;
  /// Accept the current trial state as the committed state.
  virtual void commit() = 0;
  /// Return to the committed state (the next trial starts from it).
  virtual void revert() = 0;
  /// An independent copy in the virgin state.
  virtual std::unique_ptr<JointCurve> fresh_copy() const = 0;
  /// Checkpoints: as UniaxialMaterial::save_state / load_state.
  virtual bool save_state(StateWriter& /*out*/) const { return false; }
  virtual void load_state(StateReader& in) {
    in.fail("this joint curve keeps no checkpoint state");
  }
};

}  // namespace chord
