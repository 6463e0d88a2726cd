#pragma once
// Helpers of the concrete_steel unit tests: drive a law along a strain path in committed
// steps, compare the tangent with a central difference, build validated parameter sets,
// check a checkpoint round trip.

#include <gtest/gtest.h>

#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/state_archive.hpp>
#include <chord/value.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace concrete_steel_test {

/// Drives a material in committed steps; the strain of step i is computed from i (not
/// summed), so equal paths give bit-equal increments.
class StrainDriver {
 public:
  explicit StrainDriver(chord::UniaxialMaterial& m) : m_(m) {}
  /// Go to `target` in `steps` equal committed steps; returns the stresses at each step.
  std::vector<double> go(double target, int steps) {
    std::vector<double> out;
    const double start = strain_;
    double previous = start;
    for (int i = 1; i <= steps; ++i) {
      const double next = i == steps ? target : start + (target - start) * i / steps;
      last_ = m_.trial(next - previous);
      m_.commit();
      previous = next;
      out.push_back(last_.stress);
    }
    strain_ = target;
    return out;
  }
  double strain() const { return strain_; }
  const chord::MaterialResponse& last() const { return last_; }

 private:
  chord::UniaxialMaterial& m_;
  double strain_ = 0.0;
  chord::MaterialResponse last_{};
};

/// Central difference of trial() stress about the increment de, and the tangent there
/// (the material is reverted afterwards).
inline std::pair<double, double> fd_and_tangent(chord::UniaxialMaterial& m, double de, double h) {
  const double tangent = m.trial(de).tangent;
  const double plus = m.trial(de + h).stress;
  const double minus = m.trial(de - h).stress;
  m.revert();
  return {(plus - minus) / (2.0 * h), tangent};
}

inline chord::SourceMark here() { return {"test.yaml", 7, 3}; }

/// A validated parameter set from name/number pairs, as a run file would give them.
inline chord::ParamSet params(const chord::ParamSchema& schema,
                              const std::vector<std::pair<std::string, double>>& values) {
  std::vector<std::pair<std::string, chord::Value>> entries;
  for (const auto& [name, x] : values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    entries.emplace_back(name, chord::Value::scalar(buf, here()));
  }
  return chord::validate(schema, "material 'm'", chord::Value::map(std::move(entries), here()));
}

/// Saves the state of `m`, loads it into a fresh copy, and checks both give bit-identical
/// responses along the same continuation path (trial and committed state restored).
inline void expect_checkpoint_round_trip(chord::UniaxialMaterial& m,
                                         const std::vector<double>& continuation) {
  chord::StateWriter out;
  ASSERT_TRUE(m.save_state(out));
  std::unique_ptr<chord::UniaxialMaterial> copy = m.fresh_copy();
  chord::StateReader in(out.data(), "test state");
  copy->load_state(in);
  chord::StateWriter again;
  copy->save_state(again);
  EXPECT_EQ(out.data(), again.data());
  for (double de : continuation) {
    const chord::MaterialResponse a = m.trial(de);
    const chord::MaterialResponse b = copy->trial(de);
    EXPECT_EQ(a.stress, b.stress);
    EXPECT_EQ(a.tangent, b.tangent);
    m.commit();
    copy->commit();
  }
}

/// A trial followed by revert() leaves the state as it was: the same next response and the
/// same saved bytes.
inline void expect_revert_restores(chord::UniaxialMaterial& m, double wild_increment,
                                   double next_increment) {
  chord::StateWriter before;
  m.save_state(before);
  std::unique_ptr<chord::UniaxialMaterial> twin = m.fresh_copy();
  chord::StateReader in(before.data(), "twin");
  twin->load_state(in);
  m.trial(wild_increment);
  m.revert();
  chord::StateWriter after;
  m.save_state(after);
  EXPECT_EQ(before.data(), after.data());
  const chord::MaterialResponse a = m.trial(next_increment);
  const chord::MaterialResponse b = twin->trial(next_increment);
  EXPECT_EQ(a.stress, b.stress);
  EXPECT_EQ(a.tangent, b.tangent);
  m.revert();
}

}  // namespace concrete_steel_test
