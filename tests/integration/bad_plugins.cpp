// Deliberately faulty plugin libraries for the robustness tests (built once per
// BAD_PLUGIN_KIND): 1 is built for another ABI version, 2 registers a taken name, 3 loads
// cleanly but registers objects that fail during the analysis (docs/robustness.md).

#include <chord/plugin.hpp>

#if BAD_PLUGIN_KIND == 1
CHORD_PLUGIN_EXPORT const char* chord_plugin_abi_tag() { return "sdk 0000000000000000; cxx 0; eigen align 0/0; asan 0"; }
CHORD_PLUGIN_EXPORT void chord_plugin_register(chord::Registry&) {}
#elif BAD_PLUGIN_KIND == 2
static void register_duplicate(chord::Registry& registry) {
  registry.add_material(
      "elastic", "a second 'elastic' (must be refused)", chord::ParamSchema{},
      [](const chord::ParamSet&) -> std::unique_ptr<chord::UniaxialMaterial> { return nullptr; });
}
CHORD_PLUGIN(register_duplicate)
#else
#include <limits>
#include <stdexcept>
#include <string>

namespace {

/// Uncoupled linear springs between like freedoms of two nodes that go wrong in the
/// `at_step`-th step: `fault: throw` throws from compute(), `fault: nan` returns NaN forces.
class FaultySpring final : public chord::Element {
 public:
  FaultySpring(std::vector<int> nodes, int per_node, double k, std::string fault, long at_step)
      : nodes_(std::move(nodes)),
        per_node_(per_node),
        k_(k),
        fault_(std::move(fault)),
        at_step_(at_step) {}
  const std::vector<int>& nodes() const override { return nodes_; }
  void compute(const chord::ElementTrial& trial, chord::ElementResponse& response) override {
    if (committed_ + 1 >= at_step_ && fault_ == "throw")
      throw std::runtime_error("deliberate fault in step " + std::to_string(committed_ + 1));
    const Eigen::Index n = per_node_;
    response.force.setZero(2 * n);
    response.stiffness.setZero(2 * n, 2 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double f = k_ * (trial.total[n + i] - trial.total[i]);
      response.force[i] = -f;
      response.force[n + i] = f;
      response.stiffness(i, i) = response.stiffness(n + i, n + i) = k_;
      response.stiffness(i, n + i) = response.stiffness(n + i, i) = -k_;
    }
    if (committed_ + 1 >= at_step_ && fault_ == "nan")
      response.force[0] = std::numeric_limits<double>::quiet_NaN();
  }
  void commit() override { ++committed_; }
  void revert() override {}

 private:
  std::vector<int> nodes_;
  int per_node_;
  double k_;
  std::string fault_;
  long at_step_;
  long committed_ = 0;
};

/// Linear elastic, but trial() throws once `at_step` − 1 states have been committed.
class FaultyMaterial final : public chord::UniaxialMaterial {
 public:
  FaultyMaterial(double E, long at_step) : E_(E), at_step_(at_step) {}
  chord::MaterialResponse trial(double strain_increment) override {
    if (committed_ + 1 >= at_step_)
      throw std::runtime_error("faulty_material: deliberate fault in step " +
                               std::to_string(committed_ + 1));
    trial_ = strain_ + strain_increment;
    return {E_ * trial_, E_};
  }
  void commit() override {
    strain_ = trial_;
    ++committed_;
  }
  void revert() override { trial_ = strain_; }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return E_ / 2.6; }
  std::unique_ptr<chord::UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<FaultyMaterial>(E_, at_step_);
  }

 private:
  double E_;
  long at_step_;
  long committed_ = 0;
  double strain_ = 0.0;
  double trial_ = 0.0;
};

void register_faulty(chord::Registry& registry) {
  chord::ParamSchema spring;
  spring.required("stiffness", chord::ParamType::real, "spring stiffness").positive();
  spring.required("fault", chord::ParamType::string, "throw or nan").allowed({"throw", "nan"});
  spring.required("at_step", chord::ParamType::integer, "first step that fails").positive();
  registry.add_element("faulty_spring", "springs that fail in step at_step (tests only)",
                       chord::ElementShape{2, false}, spring,
                       [](const chord::ElementContext& context,
                          const chord::ParamSet& p) -> std::unique_ptr<chord::Element> {
                         return std::make_unique<FaultySpring>(
                             context.nodes(), context.dimension() == 2 ? 3 : 6, p.real("stiffness"),
                             p.string("fault"), p.integer("at_step"));
                       });
  chord::ParamSchema material;
  material.required("E", chord::ParamType::real, "Young's modulus").positive();
  material.required("at_step", chord::ParamType::integer, "first step that fails").positive();
  registry.add_material("faulty_material", "elastic material that throws in step at_step", material,
                        [](const chord::ParamSet& p) -> std::unique_ptr<chord::UniaxialMaterial> {
                          return std::make_unique<FaultyMaterial>(p.real("E"),
                                                                  p.integer("at_step"));
                        });
}

}  // namespace

CHORD_PLUGIN(register_faulty)
#endif
