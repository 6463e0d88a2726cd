/// Automatic subdivision (thesis 3.4, 7.3.2.2): the kernel side of Element::refine.

#include <algorithm>
#include <chord/errors.hpp>
#include <chord/subdivision.hpp>
#include <iomanip>
#include <sstream>

namespace chord {
namespace {

using PendingNode = Equilibrium::PendingNode;

/// What every refinement context shares: initial coordinates, and the nodes proposed in
/// this round (not yet in the model).
class PendingNodesContext : public RefinementContext {
 public:
  PendingNodesContext(const Model& model, std::vector<PendingNode>& pending, long element_id)
      : model_(model), pending_(pending), element_id_(element_id) {}

  int dimension() const override { return model_.dimension(); }
  Eigen::Vector3d coordinates(int node) const override {
    return node < model_.num_nodes() ? model_.node(node).position : pending(node).position;
  }
  Vector displacements(int node) const override { return value(node, 0); }
  Vector velocities(int node) const override { return value(node, 1); }
  Vector accelerations(int node) const override { return value(node, 2); }
  int add_node(const Eigen::Vector3d& position, const Vector& displacement, const Vector& velocity,
               const Vector& acceleration) override {
    const int per = model_.freedoms_per_node();
    auto sized = [per](const Vector& v) { return v.size() == per ? v : Vector(Vector::Zero(per)); };
    if (displacement.size() != per)
      throw SolutionError("subdivision of element " + std::to_string(element_id_) +
                          ": a new node needs " + std::to_string(per) + " displacements");
    pending_.push_back({position, displacement, sized(velocity), sized(acceleration)});
    return model_.num_nodes() + static_cast<int>(pending_.size()) - 1;
  }
  long element_id() const override { return element_id_; }

 protected:
  /// Displacements (0), velocities (1) or accelerations (2) of a node of the model.
  virtual Vector existing(int node, int which) const = 0;
  const Model& model_;

 private:
  Vector value(int node, int which) const {
    if (node >= model_.num_nodes()) {
      const PendingNode& p = pending(node);
      return which == 0 ? p.displacement : which == 1 ? p.velocity : p.acceleration;
    }
    if (node < 0) throw SolutionError("subdivision: node index out of range");
    return existing(node, which);
  }
  const PendingNode& pending(int node) const {
    return pending_.at(static_cast<std::size_t>(node - model_.num_nodes()));
  }

  std::vector<PendingNode>& pending_;
  long element_id_;
};

/// The live context: the last equilibrium's values, optionally recorded for a checkpoint.
class KernelRefinementContext final : public PendingNodesContext {
 public:
  using NodeValues = std::vector<std::pair<int, std::array<Vector, 3>>>;
  KernelRefinementContext(const Model& model, const std::array<const Vector*, 3>& values,
                          std::vector<PendingNode>& pending, long element_id, NodeValues* record)
      : PendingNodesContext(model, pending, element_id), values_(values), record_(record) {}

 private:
  Vector existing(int node, int which) const override {
    const int per = model_.freedoms_per_node();
    if (record_) {
      auto seen = std::find_if(record_->begin(), record_->end(),
                               [node](const auto& r) { return r.first == node; });
      if (seen == record_->end()) {
        std::array<Vector, 3> all;
        for (int k = 0; k < 3; ++k)
          all[static_cast<std::size_t>(k)] = values_[static_cast<std::size_t>(k)]->segment(
              static_cast<Eigen::Index>(node) * per, per);
        record_->emplace_back(node, std::move(all));
      }
    }
    return values_[static_cast<std::size_t>(which)]->segment(static_cast<Eigen::Index>(node) * per,
                                                             per);
  }

  std::array<const Vector*, 3> values_;
  NodeValues* record_;
};

/// Replaying a recorded refinement (resume from a checkpoint): the node values it read.
class ReplayRefinementContext final : public PendingNodesContext {
 public:
  ReplayRefinementContext(const Model& model, const KernelRefinementContext::NodeValues& values,
                          std::vector<PendingNode>& pending, long element_id)
      : PendingNodesContext(model, pending, element_id), values_(values) {}

 private:
  Vector existing(int node, int which) const override {
    for (const auto& [n, v] : values_)
      if (n == node) return v[static_cast<std::size_t>(which)];
    throw CheckpointError("checkpoint: the replayed subdivision of element " +
                          std::to_string(element_id()) +
                          " reads node values that were not recorded");
  }
  const KernelRefinementContext::NodeValues& values_;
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
  std::vector<RefinementRecord> round;
  auto& elements = model_.elements();
  for (std::size_t e = 0; e < elements.size(); ++e) {
    RefinementRecord record;
    KernelRefinementContext context(model_, {&Uc_, &Vc_, &Ac_}, pending, elements[e].id,
                                    journal_on_ ? &record.node_values : nullptr);
    Refinement r;
    try {
      r = elements[e].element->refine(context);
    } catch (const SolutionError&) {
      throw;
    } catch (const std::exception& ex) {
      throw SolutionError("subdivision of " + assembler_.describe(e) + ": " + ex.what());
    }
    if (r.elements.empty()) continue;
    if (journal_on_) {
      StateWriter state;
      if (!elements[e].element->save_state(state))
        throw CheckpointError("checkpoint: element " + std::to_string(elements[e].id) + " (" +
                              elements[e].type + ") cannot save its state");
      record.element_id = elements[e].id;
      record.parent_state = state.take();
      round.push_back(std::move(record));
    }
    refinements.emplace_back(e, std::move(r));
  }
  if (refinements.empty()) return {};

  // Discard the step: the new elements carry the state of the last equilibrium.
  revert();
  if (journal_on_) journal_.push_back(std::move(round));
  return apply_refinements(pending, refinements);
}

std::vector<std::string> Equilibrium::apply_refinements(
    std::vector<PendingNode>& pending,
    std::vector<std::pair<std::size_t, Refinement>>& refinements) {
  auto& elements = model_.elements();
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
      children.push_back(
          ModelElement{id, r.elements[k].type, parent.mark, std::move(r.elements[k].element)});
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
  refinement_.set_topology(topology_);
  return log;
}

void Equilibrium::save_state(StateWriter& out) const {
  out(journal_, static_cast<std::int64_t>(model_.num_nodes()));
  out(Uc_, Fc_, Vc_, Ac_, lambda_c_);
  out(load_.base_force, load_.base_displacement, load_.nominal_force, load_.nominal_displacement);
  out(families_c_.internal, families_c_.damping, families_c_.inertia);
  out(settings_.reference_force, settings_.reference_moment, settings_.reference_translation,
      settings_.reference_rotation);
  out(topology_.order);
  out(static_cast<std::uint64_t>(model_.elements().size()));
  for (const ModelElement& e : model_.elements()) {
    StateWriter state;
    if (!e.element->save_state(state))
      throw CheckpointError("element " + std::to_string(e.id) + " (" + e.type +
                            ") cannot be checkpointed: its plugin does not save its state");
    out(e.id, e.type, state.data());
  }
}

void Equilibrium::load_state(StateReader& in) {
  std::vector<std::vector<RefinementRecord>> journal;
  std::int64_t nodes = 0;
  in(journal, nodes);
  for (const auto& round : journal) {  // the mesh grows as it did
    std::vector<PendingNode> pending;
    std::vector<std::pair<std::size_t, Refinement>> refinements;
    for (const RefinementRecord& record : round) {
      const int e = model_.element_index(record.element_id);
      if (e < 0)
        in.fail("subdivided element " + std::to_string(record.element_id) + " is not in the model");
      Element& parent = *model_.elements()[static_cast<std::size_t>(e)].element;
      StateReader state(record.parent_state,
                        "state of element " + std::to_string(record.element_id));
      parent.load_state(state);
      state.expect_end();
      ReplayRefinementContext context(model_, record.node_values, pending, record.element_id);
      Refinement r = parent.refine(context);
      if (r.elements.empty())
        in.fail("the subdivision of element " + std::to_string(record.element_id) +
                " does not happen again from its saved state");
      refinements.emplace_back(static_cast<std::size_t>(e), std::move(r));
    }
    apply_refinements(pending, refinements);
  }
  journal_ = std::move(journal);
  if (nodes != model_.num_nodes())
    in.fail("the mesh has " + std::to_string(model_.num_nodes()) +
            " nodes after the replayed subdivisions, the checkpoint " + std::to_string(nodes));
  auto sized = [&](Vector& v, const char* what) {
    in(v);
    if (v.size() != model_.num_freedoms()) in.fail(std::string(what) + " of the wrong size");
  };
  sized(Uc_, "displacements");
  sized(Fc_, "resistance");
  sized(Vc_, "velocities");
  sized(Ac_, "accelerations");
  in(lambda_c_);
  sized(load_.base_force, "base forces");
  sized(load_.base_displacement, "base displacements");
  sized(load_.nominal_force, "nominal forces");
  sized(load_.nominal_displacement, "nominal displacements");
  sized(families_c_.internal, "internal forces");
  sized(families_c_.damping, "damping forces");
  sized(families_c_.inertia, "inertia forces");
  in(settings_.reference_force, settings_.reference_moment, settings_.reference_translation,
     settings_.reference_rotation);
  std::vector<std::size_t> order;
  in(order);
  if (order != topology_.order)
    in.fail("the frontal order after the replayed subdivisions differs from the saved one");
  std::uint64_t count = 0;
  in(count);
  if (count != model_.elements().size())
    in.fail("the checkpoint has " + std::to_string(count) + " elements, the model " +
            std::to_string(model_.elements().size()));
  for (ModelElement& e : model_.elements()) {
    long id = 0;
    std::string type, data;
    in(id, type, data);
    if (id != e.id || type != e.type)
      in.fail("element " + std::to_string(id) + " (" + type + ") where the model has element " +
              std::to_string(e.id) + " (" + e.type + ")");
    StateReader state(data, "state of element " + std::to_string(id) + " (" + type + ")");
    e.element->load_state(state);
    state.expect_end();
  }
  U_ = Uc_;
  V_ = Vc_;
  A_ = Ac_;
  lambda_ = lambda_c_;
  families_ = families_c_;
}

void Equilibrium::grow_freedoms() {
  const int n = model_.num_freedoms();
  const Eigen::Index old = Uc_.size();
  auto grow = [&](Vector& v) {
    v.conservativeResize(n);
    for (Eigen::Index i = old; i < n; ++i) v[i] = 0.0;
  };
  for (Vector* v :
       {&U_, &Uc_, &Fc_, &V_, &A_, &Vc_, &Ac_, &load_.base_force, &load_.base_displacement,
        &load_.nominal_force, &load_.nominal_displacement, &families_.internal, &families_.damping,
        &families_.inertia, &families_c_.internal, &families_c_.damping, &families_c_.inertia})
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
