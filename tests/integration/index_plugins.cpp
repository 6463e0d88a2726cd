// A user's plugin in two versions, for the plugin index (plugin_index.hpp): version 1
// registers the material `index_test_elastic`, version 2 the same with another description
// and a second material `index_test_stiffer`. The tests copy one or the other into a plugin
// folder and check that a run finds what the folder holds now (test_plugin_index.cpp).

#include <chord/plugin.hpp>

namespace {

/// Linear elastic, E given.
class IndexTestElastic final : public chord::UniaxialMaterial {
 public:
  explicit IndexTestElastic(double e) : e_(e) {}
  chord::MaterialResponse trial(double strain_increment) override {
    trial_ = committed_ + strain_increment;
    return {e_ * trial_, e_};
  }
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  double young_modulus() const override { return e_; }
  double shear_modulus() const override { return e_ / 2.6; }
  std::unique_ptr<chord::UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<IndexTestElastic>(e_);
  }

 private:
  double e_, committed_ = 0.0, trial_ = 0.0;
};

void add(chord::Registry& registry, const std::string& name, const std::string& description) {
  chord::ParamSchema schema;
  schema.required("E", chord::ParamType::real, "Young's modulus");
  registry.add_material(name, description, schema, [](const chord::ParamSet& p) {
    return std::make_unique<IndexTestElastic>(p.real("E"));
  });
}

void register_index_test(chord::Registry& registry) {
#if INDEX_PLUGIN_VERSION == 1
  add(registry, "index_test_elastic", "index test material, version 1");
#else
  add(registry, "index_test_elastic", "index test material, version 2");
  add(registry, "index_test_stiffer", "index test material added in version 2");
#endif
}

}  // namespace

CHORD_PLUGIN(register_index_test)
