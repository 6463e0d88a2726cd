// An out-of-tree chord plugin: a linear elastic truss bar (axial force only), 2D and 3D.
// Everything it needs comes from the installed <chord/...> headers.

#include <chord/plugin.hpp>

#include <cmath>

namespace {

class UserTruss final : public chord::Element {
 public:
  UserTruss(const chord::ElementContext& ctx, const chord::ParamSet& params)
      : nodes_(ctx.nodes()), per_node_(ctx.dimension() == 2 ? 3 : 6) {
    const Eigen::Vector3d d = ctx.coordinates(nodes_[1]) - ctx.coordinates(nodes_[0]);
    const double length = d.norm();
    direction_ = d / length;
    axial_stiffness_ = params.real("E") * params.real("A") / length;
  }
  const std::vector<int>& nodes() const override { return nodes_; }
  void compute(const chord::ElementTrial& trial, chord::ElementResponse& out) override {
    const int n = 2 * per_node_;
    const int dims = per_node_ == 3 ? 2 : 3;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);  // elongation = b · u
    for (int i = 0; i < dims; ++i) {
      b[i] = -direction_[i];
      b[per_node_ + i] = direction_[i];
    }
    out.stiffness = axial_stiffness_ * b * b.transpose();
    out.force = out.stiffness * trial.total;
    axial_force_ = axial_stiffness_ * b.dot(trial.total);
  }
  void commit() override { committed_force_ = axial_force_; }
  void revert() override { axial_force_ = committed_force_; }
  chord::ElementReport report() const override { return {{"N", committed_force_}}; }

 private:
  std::vector<int> nodes_;
  int per_node_;
  Eigen::Vector3d direction_;
  double axial_stiffness_ = 0.0;
  double axial_force_ = 0.0, committed_force_ = 0.0;
};

void register_user_truss(chord::Registry& registry) {
  chord::ParamSchema schema;
  schema.required("E", chord::ParamType::real, "Young's modulus").positive();
  schema.required("A", chord::ParamType::real, "cross-section area").positive();
  registry.add_element(
      "user_truss", "linear elastic truss bar written outside chord (plugin SDK example)",
      chord::ElementShape{2}, schema,
      [](const chord::ElementContext& ctx, const chord::ParamSet& params) {
        return std::make_unique<UserTruss>(ctx, params);
      });
}

}  // namespace

CHORD_PLUGIN(register_user_truss)
