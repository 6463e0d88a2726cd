/// \file material_curves.cpp
/// Writes the stress-strain curves of docs/materials.md: each law driven along a cyclic strain
/// path in small committed steps, and its monotonic envelope, as whitespace-separated columns
/// (strain, stress) for gnuplot. tools/material_curves runs it and draws the PNGs.
///
///   chord_material_curves <output folder>

#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

using Values = std::vector<std::pair<std::string, double>>;

chord::ParamSet params(const chord::ParamSchema& schema, const Values& values) {
  const chord::SourceMark mark{"material_curves", 0, 0};
  std::vector<std::pair<std::string, chord::Value>> entries;
  for (const auto& [name, x] : values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    entries.emplace_back(name, chord::Value::scalar(buf, mark));
  }
  return chord::validate(schema, "material", chord::Value::map(std::move(entries), mark));
}

/// Drives `m` through the strain targets in steps of at most `step`, writing (strain, stress).
void write_path(const std::string& file, chord::UniaxialMaterial& m,
                const std::vector<double>& targets, double step) {
  std::ofstream out(file);
  out << "# strain stress\n0 0\n";
  double strain = 0.0;
  for (double target : targets) {
    const int n = std::max(1, static_cast<int>(std::abs(target - strain) / step + 0.5));
    const double start = strain;
    for (int i = 1; i <= n; ++i) {
      const double next = start + (target - start) * i / n;
      const chord::MaterialResponse r = m.trial(next - strain);
      m.commit();
      strain = next;
      out << strain << ' ' << r.stress << '\n';
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: chord_material_curves <output folder>\n";
    return 2;
  }
  const std::string dir = argv[1];
  namespace cs = chord::concrete_steel;
  try {
    const Values concrete = {{"fc", -30},     {"eps_c0", -0.002}, {"fcu", -6}, {"eps_cu", -0.006},
                             {"lambda", 0.1}, {"ft", 3},          {"Ets", 1500}};
    auto c = cs::make_concrete(params(cs::concrete_schema(), concrete));
    write_path(dir + "/concrete_cyclic.dat", *c,
               {0.0004, -0.0012, 0.0001, -0.0025, -0.0012, -0.0035, 0.0008, -0.0055, -0.002,
                -0.008},
               2e-6);
    auto ce = cs::make_concrete(params(cs::concrete_schema(), concrete));
    write_path(dir + "/concrete_envelope.dat", *ce, {-0.008}, 2e-6);
    auto ct = cs::make_concrete(params(cs::concrete_schema(), concrete));
    write_path(dir + "/concrete_tension_envelope.dat", *ct, {0.0025}, 2e-6);

    const Values confined = {{"fc", -30},       {"eps_c0", -0.002}, {"Ec", 27386}, {"fl", 3},
                             {"eps_cu", -0.02}, {"ft", 2},          {"Ets", 1000}};
    auto m = cs::make_confined_concrete(params(cs::confined_concrete_schema(), confined));
    write_path(dir + "/confined_cyclic.dat", *m,
               {-0.004, 0.0003, -0.009, -0.004, -0.014, 0.001, -0.019}, 5e-6);
    auto me = cs::make_confined_concrete(params(cs::confined_concrete_schema(), confined));
    write_path(dir + "/confined_envelope.dat", *me, {-0.0199999}, 5e-6);
    auto mu = cs::make_concrete(params(cs::concrete_schema(), {{"fc", -30}, {"eps_cu", -0.006}}));
    write_path(dir + "/unconfined_envelope.dat", *mu, {-0.006}, 5e-6);

    const Values steel = {{"fy", 400}, {"E", 200000}, {"b", 0.01}};
    const std::vector<double> cycles = {0.005, -0.005, 0.01, -0.01, 0.02, -0.02, 0.02};
    auto s = cs::make_menegotto_pinto(params(cs::menegotto_pinto_schema(), steel));
    write_path(dir + "/steel_cyclic.dat", *s, cycles, 1e-5);
    Values hardening = steel;
    hardening.insert(hardening.end(), {{"a1", 0.02}, {"a2", 1}, {"a3", 0.02}, {"a4", 1}});
    auto si = cs::make_menegotto_pinto(params(cs::menegotto_pinto_schema(), hardening));
    write_path(dir + "/steel_isotropic.dat", *si, cycles, 1e-5);
    auto sb = cs::make_menegotto_pinto(params(cs::menegotto_pinto_schema(), steel));
    write_path(dir + "/steel_envelope.dat", *sb, {0.02}, 1e-5);
  } catch (const chord::InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  return 0;
}
