#include <chord/app/mass_check.hpp>
#include <chord/core/assembler.hpp>

namespace chord {

std::string mass_elements(const Registry& registry) {
  std::string names;
  for (const std::string& name : registry.names(PluginKind::element))
    if (registry.find(PluginKind::element, name)->shape.carries_mass)
      names += (names.empty() ? "" : " or ") + name;
  return names.empty() ? "elements that carry mass" : names + " elements";
}

void require_mass_for_eigen(Model& model, const Value& root, const Registry& registry) {
  const int n = model.num_freedoms();
  const Vector zero = Vector::Zero(n);
  // The tangent with factors (0, 0, 1) is the mass matrix (as in run_eigen_analysis).
  const GlobalKinematics at_rest{&zero, &zero, EffectiveFactors{0.0, 0.0, 1.0}};
  Assembler assembler(model);
  ForceFamilies forces;
  assembler.evaluate(zero, zero, &at_rest, true, forces);
  bool any = false;
  for (std::size_t e = 0; e < assembler.element_nodes().size() && !any; ++e) {
    const auto& dofs = assembler.element_freedoms(e);
    const Matrix& m = assembler.tangent(e);
    for (std::size_t i = 0; i < dofs.size() && !any; ++i)
      any = !model.restrained()[static_cast<std::size_t>(dofs[i])] &&
            m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) > 0.0;
  }
  assembler.revert();
  if (any) return;
  const Value* analysis = root.find("analysis");
  const Value* type = analysis && analysis->is_map() ? analysis->find("type") : nullptr;
  throw InputError(type ? type->mark() : root.mark(), "eigen analysis",
                   "no element gives mass at a free freedom (K·φ = ω²·M·φ needs M): add " +
                       mass_elements(registry));
}

}  // namespace chord
