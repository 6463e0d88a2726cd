#pragma once
/// \file member_load_set.hpp
/// What the 2D and 3D member loads of an element share (member_loads2d.hpp,
/// member_loads3d.hpp): the loads with their span weights, the transverse intensities s·p_n
/// of the trial and of the last equilibrium (for the in-span moment checks), the load scales
/// of both (children of a subdivision start from the parent's committed ones), and the split
/// of the loads over a stretch of the member.

#include <Eigen/Core>
#include <algorithm>
#include <chord/element.hpp>
#include <type_traits>
#include <vector>

namespace chord::beam {

/// Simply supported span moment of a unit transverse load (distributed per length, or at
/// `at`) at chord abscissa x ∈ [−L/2, L/2], sagging positive: s(L − s)/2 or the triangle.
double unit_span_moment(const MemberLoad& load, double L, double x);

/// `SpanLoad` has a member `load` (MemberLoad); `Intensity` is s·p_n of one load (a number
/// in 2D, (p_y, p_z) in 3D).
template <class SpanLoad, class Intensity>
class MemberLoadSet {
 public:
  void add(const SpanLoad& load) { loads_.push_back(load); }
  bool empty() const { return loads_.empty(); }
  const std::vector<SpanLoad>& loads() const { return loads_; }

  /// Span moment of the loads' transverse components at x (sign as eq. 3.49 per plane),
  /// with the intensities of the trial or of the last equilibrium.
  Intensity span_moment(double L, double x, bool committed) const {
    const std::vector<Intensity>& pn = committed ? committed_pn_ : trial_pn_;
    Intensity m{};
    if constexpr (std::is_arithmetic_v<Intensity>)
      m = 0.0;
    else
      m.setZero();
    if (pn.size() != loads_.size()) return m;
    for (std::size_t i = 0; i < loads_.size(); ++i)
      m -= pn[i] * unit_span_moment(loads_[i].load, L, x);
    return m;
  }

  /// The load scales of the trial, kept so that children of a subdivision start from the
  /// parent's committed ones.
  void set_trial_scales(const MemberLoadScales& scales) {
    trial_value_ = scales.value;
    trial_rate_ = scales.rate;
  }
  void set_committed_scales(const Vector& value, const Vector& rate) {
    committed_value_ = trial_value_ = value;
    committed_rate_ = trial_rate_ = rate;
  }
  const Vector& trial_value() const { return trial_value_; }
  const Vector& committed_value() const { return committed_value_; }
  const Vector& committed_rate() const { return committed_rate_; }
  bool has_committed_scales() const { return committed_value_.size() > 0; }

  /// The loads of the stretch [a, b] (fractions of the length from end 1) re-expressed for
  /// an element over it: distributed loads unchanged (per original length), point loads in
  /// [a, b) with `at` rescaled (the last stretch also takes one at its end b = 1).
  std::vector<MemberLoad> stretch(double a, double b) const {
    std::vector<MemberLoad> out;
    for (const SpanLoad& s : loads_) {
      MemberLoad load = s.load;
      if (load.kind == MemberLoad::Kind::point) {
        if (!(load.at >= a && (load.at < b || b >= 1.0))) continue;
        load.at = std::clamp((load.at - a) / (b - a), 0.0, 1.0);
      }
      out.push_back(load);
    }
    return out;
  }

  void commit() {
    committed_pn_ = trial_pn_;
    committed_value_ = trial_value_;
    committed_rate_ = trial_rate_;
  }
  void revert() {
    trial_pn_ = committed_pn_;
    trial_value_ = committed_value_;
    trial_rate_ = committed_rate_;
  }
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.trial_pn_, self.committed_pn_, self.trial_value_, self.committed_value_,
       self.trial_rate_, self.committed_rate_);
  }

 protected:
  std::vector<SpanLoad> loads_;
  std::vector<Intensity> trial_pn_;  ///< s·p_n of each load at the last trial
  std::vector<Intensity> committed_pn_;
  Vector trial_value_, committed_value_, trial_rate_, committed_rate_;
};

}  // namespace chord::beam
