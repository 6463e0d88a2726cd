// An out-of-tree chord plugin whose parameter is a list of registered materials: a bar of
// parallel layers (e.g. a steel core and a concrete filling), each its own uniaxial law and
// area. The kernel validates each {type: ..., ...} spec against its material's schema when the
// run file is read; the element builds them with ElementContext::build. Nothing of this
// needs a kernel edit: `objects` parameters of any registered kind work the same way.
//
// Small displacements: elongation e = b·u, strain ε = e / L; axial force N = Σ σ_i(ε) A_i,
// tangent k = Σ E_t,i A_i / L.

#include <chord/plugin.hpp>
#include <memory>
#include <vector>

namespace {

class LayeredBar final : public chord::Element {
 public:
  LayeredBar(const chord::ElementContext& ctx, const chord::ParamSet& params)
      : nodes_(ctx.nodes()), per_node_(ctx.dimension() == 2 ? 3 : 6) {
    const Eigen::Vector3d d = ctx.coordinates(nodes_[1]) - ctx.coordinates(nodes_[0]);
    length_ = d.norm();
    const int n = 2 * per_node_;
    b_ = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < (per_node_ == 3 ? 2 : 3); ++i) {
      b_[i] = -d[i] / length_;
      b_[per_node_ + i] = d[i] / length_;
    }
    const chord::Value& specs = params.value("layers");
    areas_ = params.reals("areas");
    if (areas_.size() != specs.items().size())
      params.fail("areas", "give one area for each of the " + std::to_string(specs.items().size()) +
                               " layers");
    for (std::size_t i = 0; i < specs.items().size(); ++i)
      layers_.push_back(ctx.build<chord::UniaxialMaterial>(
                               "material", specs.items()[i],
                               params.entity() + " 'layers[" + std::to_string(i) + "]'")
                            ->fresh_copy());
  }
  const std::vector<int>& nodes() const override { return nodes_; }
  void compute(const chord::ElementTrial& trial, chord::ElementResponse& out) override {
    const double strain_increment = b_.dot(trial.increment) / length_;
    double force = 0.0, stiffness = 0.0;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const chord::MaterialResponse r = layers_[i]->trial(strain_increment);
      force += r.stress * areas_[i];
      stiffness += r.tangent * areas_[i] / length_;
    }
    axial_force_ = force;
    out.force = force * b_;
    out.stiffness = stiffness * b_ * b_.transpose();
  }
  void commit() override {
    for (auto& layer : layers_) layer->commit();
    committed_force_ = axial_force_;
  }
  void revert() override {
    for (auto& layer : layers_) layer->revert();
    axial_force_ = committed_force_;
  }
  chord::ElementReport report() const override { return {{"N", committed_force_}}; }

 private:
  std::vector<int> nodes_;
  int per_node_;
  double length_ = 0.0;
  Eigen::VectorXd b_;
  std::vector<double> areas_;
  std::vector<std::unique_ptr<chord::UniaxialMaterial>> layers_;
  double axial_force_ = 0.0, committed_force_ = 0.0;
};

void register_layered_bar(chord::Registry& registry) {
  chord::ParamSchema schema;
  schema
      .required("layers", chord::ParamType::objects,
                "the layers' materials, each a registered material {type: ..., parameters}")
      .of_kind("material");
  schema.required("areas", chord::ParamType::reals, "the layers' areas, one per layer").positive();
  registry.add_element(
      "layered_bar",
      "truss bar of parallel layers, each its own registered material (plugin SDK example of "
      "a parameter that is a list of registered objects)",
      chord::ElementShape{2}, schema,
      [](const chord::ElementContext& ctx, const chord::ParamSet& params) {
        return std::make_unique<LayeredBar>(ctx, params);
      });
}

}  // namespace

CHORD_PLUGIN(register_layered_bar)
