/// \file element_ordering.cpp
/// Automatic element ordering for the frontal method (thesis 7.3.2.1).
///
/// The ranking is evaluated incrementally. The rank of an unassembled element depends only
/// on which of its nodes are active, which of them have this element as their last
/// unassembled one, and (tie-breaks) the entry time of its active nodes and the element
/// counts of its inactive nodes. These change only when a node enters the front (all its
/// elements are re-ranked, once per node) or when a node is left with one unassembled
/// element (that element is re-ranked). The candidates of ranks 1-4 (at least one node
/// active) sit in a heap with lazy deletion; rank 5 (all nodes inactive) only arises when
/// the front is empty, i.e. at the start of each connected part, and an inactive node that
/// still has unassembled elements has never been touched, so the rank-5 tie-break (elements
/// on the inactive nodes) is the static sum of node degrees: those starts are sorted once.
/// Total work O(sum of node degrees x nodes per element + heap operations), i.e.
/// O(E log E) for elements with a bounded number of nodes.

#include <algorithm>
#include <chord/core/element_ordering.hpp>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

namespace chord {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

/// Element-node incidence with repeated nodes of an element dropped, and its transpose.
struct Incidence {
  std::vector<std::size_t> element_start;  // element e: element_node[start[e], start[e+1])
  std::vector<int> element_node;
  std::vector<std::size_t> node_start;  // node v: node_element[start[v], start[v+1])
  std::vector<std::size_t> node_element;

  std::size_t num_elements() const { return element_start.size() - 1; }
  std::size_t degree(int node) const {
    const auto v = static_cast<std::size_t>(node);
    return node_start[v + 1] - node_start[v];
  }
};

Incidence build_incidence(const std::vector<std::vector<int>>& element_nodes, int num_nodes) {
  if (num_nodes < 0) throw std::invalid_argument("element ordering: negative number of nodes");
  const std::size_t num_elements = element_nodes.size();
  const auto nn = static_cast<std::size_t>(num_nodes);
  Incidence inc;
  inc.element_start.assign(num_elements + 1, 0);
  inc.node_start.assign(nn + 1, 0);
  std::vector<std::size_t> seen(nn, kNone);  // last element that listed the node
  for (std::size_t e = 0; e < num_elements; ++e) {
    for (const int v : element_nodes[e]) {
      if (v < 0 || v >= num_nodes) {
        throw std::invalid_argument("element ordering: element " + std::to_string(e) +
                                    " refers to node " + std::to_string(v) + " outside [0, " +
                                    std::to_string(num_nodes) + ")");
      }
      const auto u = static_cast<std::size_t>(v);
      if (seen[u] == e) continue;
      seen[u] = e;
      inc.element_node.push_back(v);
      ++inc.node_start[u + 1];
    }
    inc.element_start[e + 1] = inc.element_node.size();
  }
  for (std::size_t v = 0; v < nn; ++v) inc.node_start[v + 1] += inc.node_start[v];
  inc.node_element.resize(inc.node_start[nn]);
  std::vector<std::size_t> fill(inc.node_start.begin(), inc.node_start.end() - 1);
  for (std::size_t e = 0; e < num_elements; ++e) {
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i) {
      const auto u = static_cast<std::size_t>(inc.element_node[i]);
      inc.node_element[fill[u]++] = e;
    }
  }
  return inc;
}

/// A ranked unassembled element (ranks 1-4). Smaller is assembled first.
struct Candidate {
  int rank = 0;
  int entry = 0;            // entry time of its earliest active node
  std::int64_t fewest = 0;  // unassembled elements on its inactive nodes
  std::size_t element = 0;
  std::uint32_t version = 0;  // stale when the element was re-ranked since

  bool after(const Candidate& other) const {  // heap order: true if *this comes later
    if (rank != other.rank) return rank > other.rank;
    if (entry != other.entry) return entry > other.entry;
    if (fewest != other.fewest) return fewest > other.fewest;
    return element > other.element;
  }
};

struct CandidateAfter {
  bool operator()(const Candidate& a, const Candidate& b) const { return a.after(b); }
};

enum class NodeState : unsigned char { untouched, active, eliminated };

}  // namespace

ElementOrder automatic_order(const std::vector<std::vector<int>>& element_nodes, int num_nodes) {
  const Incidence inc = build_incidence(element_nodes, num_nodes);
  const std::size_t num_elements = inc.num_elements();
  const auto nn = static_cast<std::size_t>(num_nodes);

  std::vector<NodeState> state(nn, NodeState::untouched);
  std::vector<int> entry_time(nn, 0);
  std::vector<std::size_t> remaining(nn);      // unassembled elements on the node
  std::vector<std::size_t> remaining_xor(nn);  // XOR of their indices: the last one, when 1
  for (std::size_t v = 0; v < nn; ++v) {
    remaining[v] = inc.degree(static_cast<int>(v));
    std::size_t x = 0;
    for (std::size_t i = inc.node_start[v]; i < inc.node_start[v + 1]; ++i)
      x ^= inc.node_element[i];
    remaining_xor[v] = x;
  }
  std::vector<bool> assembled(num_elements, false);
  std::vector<std::uint32_t> version(num_elements, 0);

  // Rank 5 starts: fewest elements on the (all inactive) nodes first (7.3.2.1 tie-break).
  std::vector<std::size_t> starts;
  std::vector<std::int64_t> start_key(num_elements, 0);
  for (std::size_t e = 0; e < num_elements; ++e) {
    if (inc.element_start[e] == inc.element_start[e + 1]) continue;  // no nodes: assembled last
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i)
      start_key[e] += static_cast<std::int64_t>(inc.degree(inc.element_node[i]));
    starts.push_back(e);
  }
  std::sort(starts.begin(), starts.end(), [&](std::size_t a, std::size_t b) {
    return start_key[a] != start_key[b] ? start_key[a] < start_key[b] : a < b;
  });

  std::priority_queue<Candidate, std::vector<Candidate>, CandidateAfter> heap;
  auto rerank = [&](std::size_t e) {
    Candidate c;
    c.element = e;
    c.version = ++version[e];
    int nodes = 0;
    int active = 0;
    int eliminable = 0;
    c.entry = std::numeric_limits<int>::max();
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i) {
      const auto v = static_cast<std::size_t>(inc.element_node[i]);
      ++nodes;
      if (state[v] == NodeState::active) {
        ++active;
        c.entry = std::min(c.entry, entry_time[v]);
      } else {
        c.fewest += static_cast<std::int64_t>(remaining[v]);
      }
      if (remaining[v] == 1) ++eliminable;  // this element is the node's last one
    }
    if (active == 0) return;  // rank 5: served from `starts`
    if (active == nodes) {
      c.rank = 1;
    } else if (eliminable == nodes) {
      c.rank = 2;
    } else if (eliminable > 0) {
      c.rank = 3;
    } else {
      c.rank = 4;
    }
    heap.push(c);
  };

  ElementOrder result;
  result.order.reserve(num_elements);
  std::size_t next_start = 0;
  int front = 0;
  int clock = 0;
  std::vector<int> entered;  // nodes made active by the current element
  for (std::size_t step = 0; step < starts.size(); ++step) {
    std::size_t e = kNone;
    while (!heap.empty()) {
      const Candidate top = heap.top();
      heap.pop();
      if (!assembled[top.element] && top.version == version[top.element]) {
        e = top.element;
        break;
      }
    }
    if (e == kNone) {  // front empty: start a new one (rank 5)
      while (assembled[starts[next_start]]) ++next_start;
      e = starts[next_start];
    }
    assembled[e] = true;
    ++version[e];
    result.order.push_back(e);

    entered.clear();
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i) {
      const int v = inc.element_node[i];
      const auto u = static_cast<std::size_t>(v);
      --remaining[u];
      remaining_xor[u] ^= e;
      if (state[u] == NodeState::untouched) {
        state[u] = NodeState::active;
        entry_time[u] = clock++;
        ++front;
        entered.push_back(v);
      }
    }
    result.max_front = std::max(result.max_front, front);
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i) {
      const auto u = static_cast<std::size_t>(inc.element_node[i]);
      if (remaining[u] == 0) {  // last element assembled: eliminate
        state[u] = NodeState::eliminated;
        --front;
      } else if (remaining[u] == 1 &&
                 std::find(entered.begin(), entered.end(), inc.element_node[i]) == entered.end()) {
        rerank(remaining_xor[u]);  // its last element may now eliminate it
      }
    }
    for (const int v : entered) {  // the new active node changes its elements' ranks
      const auto u = static_cast<std::size_t>(v);
      if (state[u] != NodeState::active) continue;
      for (std::size_t i = inc.node_start[u]; i < inc.node_start[u + 1]; ++i) {
        const std::size_t f = inc.node_element[i];
        if (!assembled[f]) rerank(f);
      }
    }
  }
  for (std::size_t e = 0; e < num_elements; ++e) {
    if (!assembled[e]) result.order.push_back(e);  // elements without nodes
  }
  return result;
}

int max_front(const std::vector<std::vector<int>>& element_nodes, int num_nodes,
              const std::vector<std::size_t>& order) {
  const Incidence inc = build_incidence(element_nodes, num_nodes);
  const std::size_t num_elements = inc.num_elements();
  if (order.size() != num_elements) {
    throw std::invalid_argument("max_front: the order lists " + std::to_string(order.size()) +
                                " elements, the model has " + std::to_string(num_elements));
  }
  std::vector<bool> listed(num_elements, false);
  const auto nn = static_cast<std::size_t>(num_nodes);
  std::vector<std::size_t> remaining(nn);
  for (std::size_t v = 0; v < nn; ++v) remaining[v] = inc.degree(static_cast<int>(v));
  std::vector<bool> touched(nn, false);
  int front = 0;
  int widest = 0;
  for (const std::size_t e : order) {
    if (e >= num_elements || listed[e]) {
      throw std::invalid_argument("max_front: the order is not a permutation of the elements");
    }
    listed[e] = true;
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i) {
      const auto u = static_cast<std::size_t>(inc.element_node[i]);
      if (!touched[u]) {
        touched[u] = true;
        ++front;
      }
    }
    widest = std::max(widest, front);
    for (std::size_t i = inc.element_start[e]; i < inc.element_start[e + 1]; ++i) {
      if (--remaining[static_cast<std::size_t>(inc.element_node[i])] == 0) --front;
    }
  }
  return widest;
}

}  // namespace chord
