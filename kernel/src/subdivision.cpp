/// Automatic subdivision (thesis 3.4, 7.3.2.2): the kernel side of Element::refine.

#include <chord/errors.hpp>
#include <chord/subdivision.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace chord {
namespace {

/// A node proposed by a refining element, not yet in the model.
struct PendingNode {
  Eigen::Vector3d position;
  Vector displacement, velocity, acceleration;
};

class KernelRefinementContext final : public RefinementContext {
 public:
  KernelRefinementContext(const Model& model, const Vector& U, const Vector& V, const Vector& A,
                          std::vector<PendingNode>& pending, long element_id)
      : model_(model), U_(U), V_(V), A_(A), pending_(pending), element_id_(element_id) {}

  int dimension() const override { return model_.dimension(); }
  Eigen::Vector3d coordinates(int node) const override {
    return node < model_.num_nodes() ? model_.node(node).position : pending(node).position;
  }
  Vector displacements(int node) const override { return part(U_, node, &PendingNode::displacement); }
  Vector velocities(int node) const override { return part(V_, node, &PendingNode::velocity); }
  Vector accelerations(int node) const override {
    return part(A_, node, &PendingNode::acceleration);
  }
  int add_node(const Eigen::Vector3d& position, const Vector& displacement,
               const Vector& velocity, const Vector& acceleration) override {
    const int per = model_.freedoms_per_node();
    auto sized = [per](const Vector& v) { return v.size() == per ? v : Vector(Vector::Zero(per)); };
    if (displacement.size() != per)
      throw SolutionError("subdivision of element " + std::to_string(element_id_) +
                          ": a new node needs " + std::to_string(per) + " displacements");
    pending_.push_back({position, displacement, sized(velocity), sized(acceleration)});
    return model_.num_nodes() + static_cast<int>(pending_.size()) - 1;
  }
  long element_id() const override { return element_id_; }

 private:
  const PendingNode& pending(int node) const {
    return pending_.at(static_cast<std::size_t>(node - model_.num_nodes()));
  }
  Vector part(const Vector& global, int node, Vector PendingNode::*field) const {
    if (node >= model_.num_nodes()) return pending(node).*field;
    const int per = model_.freedoms_per_node();
    return global.segment(static_cast<Eigen::Index>(node) * per, per);
  }

  const Model& model_;
  const Vector& U_;
  const Vector& V_;
  const Vector& A_;
  std::vector<PendingNode>& pending_;
  long element_id_;
};

std::string coordinates_text(const Eigen::Vector3d& x, int dimension) {
  std::ostringstream os;
  os << std::setprecision(6) << "(" << x.x() << ", " << x.y();
  if (dimension == 3) os << ", " << x.z();
  os << ")";
  return os.str();
}

}  // namespace

std::vector<std::string> Equilibrium::subdivide() {
  std::vector<PendingNode> pending;
  std::vector<std::pair<std::size_t, Refinement>> refinements;
  auto& elements = model_.elements();
  for (std::size_t e = 0; e < elements.size(); ++e) {
    KernelRefinementContext context(model_, Uc_, Vc_, Ac_, pending, elements[e].id);
    Refinement r;
    try {
      r = elements[e].element->refine(context);
    } catch (const SolutionError&) {
      throw;
    } catch (const std::exception& ex) {
      throw SolutionError("subdivision of " + assembler_.describe(e) + ": " + ex.what());
    }
    if (!r.elements.empty()) refinements.emplace_back(e, std::move(r));
  }
  if (refinements.empty()) return {};

  // Discard the step: the new elements carry the state of the last equilibrium.
  revert();
  std::vector<std::string> log;
  const int first_new = model_.num_nodes();
  long node_id = model_.next_node_id();
  for (const PendingNode& p : pending) model_.add_node(node_id++, p.position, SourceMark{});

  std::vector<std::size_t> order = topology_.order;
  long element_id = model_.next_element_id();
  for (auto& [e, r] : refinements) {
    const ModelElement& parent = elements[e];
    std::ostringstream head;
    head << "subdivision of element " << parent.id << " (" << parent.type << ")";
    log.push_back(head.str());
    for (const std::string& line : r.log) log.push_back("  " + line);
    std::vector<ModelElement> children;
    for (std::size_t k = 0; k < r.elements.size(); ++k) {
      const long id = k == 0 ? parent.id : element_id++;
      std::ostringstream line;
      line << "  element " << id << " (" << r.elements[k].type << "): nodes";
      for (int n : r.elements[k].element->nodes()) {
        if (n < 0 || n >= model_.num_nodes())
          throw SolutionError("subdivision of element " + std::to_string(parent.id) +
                              ": a new element refers to an unknown node");
        line << " " << model_.node(n).id;
      }
      log.push_back(line.str());
      children.push_back(ModelElement{id, r.elements[k].type, parent.mark,
                                      std::move(r.elements[k].element)});
    }
    const std::vector<std::size_t> indices = model_.replace_element(e, std::move(children));
    // The new elements take the parent's place in the frontal order (7.3.2.2).
    auto at = std::find(order.begin(), order.end(), e);
    at = order.erase(at);
    order.insert(at, indices.begin(), indices.end());
  }
  for (int n = first_new; n < model_.num_nodes(); ++n)
    log.push_back("  node " + std::to_string(model_.node(n).id) + " created at " +
                  coordinates_text(model_.node(n).position, model_.dimension()));

  model_.finalize_freedoms();
  grow_freedoms();
  const int per = model_.freedoms_per_node();
  for (std::size_t k = 0; k < pending.size(); ++k) {
    const Eigen::Index at = static_cast<Eigen::Index>(first_new + static_cast<int>(k)) * per;
    Uc_.segment(at, per) = U_.segment(at, per) = pending[k].displacement;
    Vc_.segment(at, per) = V_.segment(at, per) = pending[k].velocity;
    Ac_.segment(at, per) = A_.segment(at, per) = pending[k].acceleration;
  }
  assembler_.refresh();
  topology_.num_nodes = model_.num_nodes();
  topology_.element_nodes = assembler_.element_nodes();
  topology_.order = std::move(order);
  solver_->set_topology(topology_);
  return log;
}

void Equilibrium::grow_freedoms() {
  const int n = model_.num_freedoms();
  const Eigen::Index old = Uc_.size();
  auto grow = [&](Vector& v) {
    v.conservativeResize(n);
    for (Eigen::Index i = old; i < n; ++i) v[i] = 0.0;
  };
  for (Vector* v : {&U_, &Uc_, &Fc_, &V_, &A_, &Vc_, &Ac_, &load_.base_force,
                    &load_.base_displacement, &load_.nominal_force, &load_.nominal_displacement,
                    &families_.internal, &families_.damping, &families_.inertia,
                    &families_c_.internal, &families_c_.damping, &families_c_.inertia})
    grow(*v);
  fixed_ = model_.restrained();
  rotation_.resize(static_cast<std::size_t>(n));
  for (int g = 0; g < n; ++g)
    rotation_[static_cast<std::size_t>(g)] = model_.is_rotation(g % model_.freedoms_per_node());
  rhs_.resize(n, 2);
}

bool subdivide_and_log(Equilibrium& equilibrium, ResultsWriter& results, RunSummary& summary) {
  const std::vector<std::string> lines = equilibrium.subdivide();
  for (const std::string& line : lines) {
    results.log("  " + line);
    if (line.rfind("subdivision", 0) == 0) ++summary.subdivisions;
  }
  return !lines.empty();
}

}  // namespace chord
