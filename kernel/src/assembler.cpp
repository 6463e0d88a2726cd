#include <chord/assembler.hpp>

#include <string>

namespace chord {

Assembler::Assembler(Model& model) : model_(model) { refresh(); }

void Assembler::refresh() {
  const std::size_t n = model_.elements().size();
  element_nodes_.resize(n);
  freedoms_.resize(n);
  tangents_.resize(n);
  const int per_node = model_.freedoms_per_node();
  for (std::size_t e = 0; e < n; ++e) {
    element_nodes_[e] = model_.elements()[e].element->nodes();
    freedoms_[e].clear();
    for (int node : element_nodes_[e])
      for (int k = 0; k < per_node; ++k) freedoms_[e].push_back(model_.freedom(node, k));
  }
}

std::string Assembler::describe(std::size_t e) const {
  const ModelElement& m = model_.elements()[e];
  return "element " + std::to_string(m.id) + " (" + m.type + ")";
}

void Assembler::evaluate(const Vector& U, const Vector& Uc, bool want_tangent, Vector& resistance) {
  resistance.setZero(model_.num_freedoms());
  for (std::size_t e = 0; e < freedoms_.size(); ++e) {
    const std::vector<int>& dofs = freedoms_[e];
    const Eigen::Index m = static_cast<Eigen::Index>(dofs.size());
    total_.resize(m);
    increment_.resize(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      total_[i] = U[dofs[static_cast<std::size_t>(i)]];
      increment_[i] = total_[i] - Uc[dofs[static_cast<std::size_t>(i)]];
    }
    response_.clear();
    ElementTrial trial{total_, increment_, nullptr, want_tangent};
    Element& element = *model_.elements()[e].element;
    if (!element.is_structural()) {
      if (want_tangent) tangents_[e].setZero(m, m);
      continue;
    }
    try {
      element.compute(trial, response_);
    } catch (const SolutionError&) {
      throw;
    } catch (const std::exception& ex) {
      throw SolutionError(describe(e) + ": " + ex.what());
    }
    if (response_.force.size() != m || (want_tangent && (response_.stiffness.rows() != m ||
                                                         response_.stiffness.cols() != m)))
      throw SolutionError(describe(e) + ": the plugin returned forces or tangent of the wrong size");
    if (!response_.force.allFinite() || (want_tangent && !response_.stiffness.allFinite()))
      throw SolutionError(describe(e) + ": NaN or Inf in the element forces or tangent");
    for (Eigen::Index i = 0; i < m; ++i) resistance[dofs[static_cast<std::size_t>(i)]] += response_.force[i];
    if (want_tangent) tangents_[e] = response_.stiffness;
  }
}

void Assembler::commit() {
  for (auto& e : model_.elements()) e.element->commit();
}

void Assembler::revert() {
  for (auto& e : model_.elements()) e.element->revert();
}

}  // namespace chord
