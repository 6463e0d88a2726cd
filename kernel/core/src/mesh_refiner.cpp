/// \file mesh_refiner.cpp
/// Automatic subdivision (thesis 3.4, 7.3.2.2): the kernel side of Element::refine.

#include <algorithm>
#include <chord/core/mesh_refiner.hpp>
#include <chord/errors.hpp>
#include <iomanip>
#include <sstream>

namespace chord {
namespace {

using PendingNode = MeshRefiner::PendingNode;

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
  Vector limit_mode(int node) override {
    if (node < 0 || node >= model_.num_nodes()) return {};  // new nodes have no mode
    return mode_of(node);
  }

 protected:
  /// The critical mode on a node of the model (empty: not offered).
  virtual Vector mode_of(int node) = 0;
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

/// The critical mode of a round (RefinementContext::limit_mode), computed by the Newton
/// iteration on the first request and kept for the round.
class LimitModeCache {
 public:
  LimitModeCache(NewtonIteration& newton, StructureState& state, bool offered)
      : newton_(newton), state_(state), offered_(offered) {}
  /// The mode on all freedoms (empty: not offered).
  const Vector& mode() {
    if (offered_ && !computed_) {
      mode_ = newton_.limit_mode(state_, negative_pivots_);
      computed_ = true;
    }
    return mode_;
  }
  /// Whether the mode was computed and its tangent had a negative eigenvalue.
  bool past_critical() const { return computed_ && negative_pivots_ > 0; }

 private:
  NewtonIteration& newton_;
  StructureState& state_;
  bool offered_;
  bool computed_ = false;
  int negative_pivots_ = 0;
  Vector mode_;
};

/// The live context: the last equilibrium's values, optionally recorded for a checkpoint.
class KernelRefinementContext final : public PendingNodesContext {
 public:
  using NodeValues = decltype(MeshRefiner::RefinementRecord::node_values);
  using ModeValues = decltype(MeshRefiner::RefinementRecord::mode_values);
  KernelRefinementContext(const Model& model, const std::array<const Vector*, 3>& values,
                          std::vector<PendingNode>& pending, long element_id, NodeValues* record,
                          LimitModeCache& modes, ModeValues* mode_record)
      : PendingNodesContext(model, pending, element_id),
        values_(values),
        record_(record),
        modes_(modes),
        mode_record_(mode_record) {}

 private:
  Vector mode_of(int node) override {
    const Vector& all = modes_.mode();
    const int per = model_.freedoms_per_node();
    Vector out = all.size() == 0 ? Vector()
                                 : Vector(all.segment(static_cast<Eigen::Index>(node) * per, per));
    if (mode_record_) mode_record_->emplace_back(node, out);
    return out;
  }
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
  LimitModeCache& modes_;
  ModeValues* mode_record_;
};

/// Replaying a recorded refinement (resume from a checkpoint): the node values it read.
class ReplayRefinementContext final : public PendingNodesContext {
 public:
  ReplayRefinementContext(const Model& model, const KernelRefinementContext::NodeValues& values,
                          const KernelRefinementContext::ModeValues& modes,
                          std::vector<PendingNode>& pending, long element_id)
      : PendingNodesContext(model, pending, element_id), values_(values), modes_(modes) {}

 private:
  Vector mode_of(int node) override {
    for (const auto& [n, v] : modes_)
      if (n == node) return v;
    throw CheckpointError("checkpoint: the replayed subdivision of element " +
                          std::to_string(element_id()) +
                          " reads a critical mode that was not recorded");
  }
  Vector existing(int node, int which) const override {
    for (const auto& [n, v] : values_)
      if (n == node) return v[static_cast<std::size_t>(which)];
    throw CheckpointError("checkpoint: the replayed subdivision of element " +
                          std::to_string(element_id()) +
                          " reads node values that were not recorded");
  }
  const KernelRefinementContext::NodeValues& values_;
  const KernelRefinementContext::ModeValues& modes_;
};

std::string coordinates_text(const Eigen::Vector3d& x, int dimension) {
  std::ostringstream os;
  os << std::setprecision(6) << "(" << x.x() << ", " << x.y();
  if (dimension == 3) os << ", " << x.z();
  os << ")";
  return os.str();
}

}  // namespace

SubdivisionRound MeshRefiner::subdivide(StructureState& state) {
  std::vector<PendingNode> pending;
  std::vector<std::pair<std::size_t, Refinement>> refinements;
  std::vector<RefinementRecord> round;
  auto& elements = model_.elements();
  LimitModeCache modes(newton_, state, !limit_passed_);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    RefinementRecord record;
    KernelRefinementContext context(model_, {&state.Uc, &state.Vc, &state.Ac}, pending,
                                    elements[e].id, journal_on_ ? &record.node_values : nullptr,
                                    modes, journal_on_ ? &record.mode_values : nullptr);
    Refinement r;
    try {
      r = elements[e].element->refine(context);
    } catch (const SolutionError&) {
      throw;
    } catch (const std::exception& ex) {
      throw SolutionError("subdivision of " + newton_.describe(e) + ": " + ex.what());
    }
    if (r.elements.empty()) continue;
    if (journal_on_) {
      StateWriter element_state;
      if (!elements[e].element->save_state(element_state))
        throw CheckpointError("checkpoint: element " + std::to_string(elements[e].id) + " (" +
                              elements[e].type + ") cannot save its state");
      record.element_id = elements[e].id;
      record.parent_state = element_state.take();
      round.push_back(std::move(record));
    }
    refinements.emplace_back(e, std::move(r));
  }
  // The step is committed as it is: once a committed tangent has a negative eigenvalue the
  // first limit point is behind, and its load is fixed by the path computed.
  if (refinements.empty()) {
    if (modes.past_critical()) limit_passed_ = true;
    return {};
  }

  // Discard the step: the new elements carry the state of the last equilibrium.
  newton_.revert(state);
  if (journal_on_) journal_.push_back(std::move(round));
  return apply(pending, refinements, state);
}

SubdivisionRound MeshRefiner::apply(std::vector<PendingNode>& pending,
                                    std::vector<std::pair<std::size_t, Refinement>>& refinements,
                                    StructureState& state) {
  auto& elements = model_.elements();
  SubdivisionRound done;
  const int first_new = model_.num_nodes();
  long node_id = model_.next_node_id();
  for (const PendingNode& p : pending) model_.add_node(node_id++, p.position, SourceMark{});

  std::vector<std::size_t> order = newton_.order();
  long element_id = model_.next_element_id();
  for (auto& [e, r] : refinements) {
    const ModelElement& parent = elements[e];
    ElementSplit split;
    split.parent_id = parent.id;
    split.parent_type = parent.type;
    split.notes = r.log;
    split.reason = r.reason;
    std::vector<ModelElement> children;
    for (std::size_t k = 0; k < r.elements.size(); ++k) {
      ElementSplit::Child child;
      child.id = k == 0 ? parent.id : element_id++;
      child.type = r.elements[k].type;
      for (int n : r.elements[k].element->nodes()) {
        if (n < 0 || n >= model_.num_nodes())
          throw SolutionError("subdivision of element " + std::to_string(parent.id) +
                              ": a new element refers to an unknown node");
        child.node_ids.push_back(model_.node(n).id);
      }
      children.push_back(ModelElement{child.id, child.type, parent.mark,
                                      std::move(r.elements[k].element), parent.mass_per_length});
      split.children.push_back(std::move(child));
    }
    done.splits.push_back(std::move(split));
    const std::vector<std::size_t> indices = model_.replace_element(e, std::move(children));
    // The new elements take the parent's place in the frontal order (7.3.2.2).
    auto at = std::find(order.begin(), order.end(), e);
    at = order.erase(at);
    order.insert(at, indices.begin(), indices.end());
  }
  for (int n = first_new; n < model_.num_nodes(); ++n)
    done.nodes.push_back({model_.node(n).id, model_.node(n).position});

  model_.finalize_freedoms();
  state.grow(model_.num_freedoms());
  const int per = model_.freedoms_per_node();
  for (std::size_t k = 0; k < pending.size(); ++k) {
    const Eigen::Index at = static_cast<Eigen::Index>(first_new + static_cast<int>(k)) * per;
    state.Uc.segment(at, per) = state.U.segment(at, per) = pending[k].displacement;
    state.Vc.segment(at, per) = state.V.segment(at, per) = pending[k].velocity;
    state.Ac.segment(at, per) = state.A.segment(at, per) = pending[k].acceleration;
  }
  newton_.mesh_changed(std::move(order));
  return done;
}

std::vector<std::string> SubdivisionRound::describe(int dimension) const {
  std::vector<std::string> lines;
  for (const ElementSplit& split : splits) {
    lines.push_back("subdivision of element " + std::to_string(split.parent_id) + " (" +
                    split.parent_type + ")" + (split.reason.empty() ? "" : ", " + split.reason));
    for (const std::string& note : split.notes) lines.push_back("  " + note);
    for (const ElementSplit::Child& child : split.children) {
      std::ostringstream line;
      line << "  element " << child.id << " (" << child.type << "): nodes";
      for (long id : child.node_ids) line << " " << id;
      lines.push_back(line.str());
    }
  }
  for (const CreatedNode& node : nodes)
    lines.push_back("  node " + std::to_string(node.id) + " created at " +
                    coordinates_text(node.position, dimension));
  return lines;
}

void MeshRefiner::save_journal(StateWriter& out) const {
  out(journal_, static_cast<std::int64_t>(model_.num_nodes()), limit_passed_);
}

void MeshRefiner::replay_journal(StateReader& in, StructureState& state) {
  std::vector<std::vector<RefinementRecord>> journal;
  std::int64_t nodes = 0;
  bool limit_passed = false;
  in(journal, nodes, limit_passed);
  for (const auto& round : journal) {  // the mesh grows as it did
    std::vector<PendingNode> pending;
    std::vector<std::pair<std::size_t, Refinement>> refinements;
    for (const RefinementRecord& record : round) {
      const int e = model_.element_index(record.element_id);
      if (e < 0)
        in.fail("subdivided element " + std::to_string(record.element_id) + " is not in the model");
      Element& parent = *model_.elements()[static_cast<std::size_t>(e)].element;
      StateReader element_state(record.parent_state,
                                "state of element " + std::to_string(record.element_id));
      parent.load_state(element_state);
      element_state.expect_end();
      ReplayRefinementContext context(model_, record.node_values, record.mode_values, pending,
                                      record.element_id);
      Refinement r = parent.refine(context);
      if (r.elements.empty())
        in.fail("the subdivision of element " + std::to_string(record.element_id) +
                " does not happen again from its saved state");
      refinements.emplace_back(static_cast<std::size_t>(e), std::move(r));
    }
    apply(pending, refinements, state);
  }
  journal_ = std::move(journal);
  limit_passed_ = limit_passed;
  if (nodes != model_.num_nodes())
    in.fail("the mesh has " + std::to_string(model_.num_nodes()) +
            " nodes after the replayed subdivisions, the checkpoint " + std::to_string(nodes));
}

}  // namespace chord
