#pragma once
/// \file element_ordering.hpp
/// Automatic element ordering for the frontal method (thesis 7.3.2.1): repeatedly assemble
/// the unassembled element of lowest rank.
///
/// Ranks of a two-node element: 1 both nodes active; 2 one active and both nodes can be
/// eliminated after it; 3 one active and one can be eliminated; 4 one active and none;
/// 5 both inactive. One-node elements: 1 node active, 2 node inactive (and elements with
/// more nodes are ranked by how many of their nodes are active / become eliminable).
/// Ties in ranks 2–4 go to the element whose active node entered the front first; ties in
/// ranks 4–5 to the element with the fewest unassembled elements on its inactive nodes.
///
/// As implemented, for an element of k distinct nodes of which a are active and c "can be
/// eliminated" (the element is the node's last unassembled one):
///   rank 1: a == k;  rank 2: 0 < a < k and c == k;  rank 3: 0 < a < k and 0 < c < k;
///   rank 4: 0 < a < k and c == 0;  rank 5: a == 0.
/// For k == 2 this is the thesis table. For k == 1 the node-active case is rank 1; an
/// element on an inactive node gets rank 5 (it opens a front), not the one-node table's
/// rank 2: taken literally on the common scale, rank 2 would assemble every lumped mass
/// first and put all its nodes in the front at once.
/// Order among equal ranks: earliest entry time of the element's active nodes (ranks 1–4),
/// then fewest unassembled elements on its inactive nodes, then the lower element index.
/// Rank 5 occurs only when the front is empty (the start of each connected part); the
/// start is the element whose nodes have the fewest elements altogether (e.g. a column
/// standing on a corner support). Elements without nodes are put last.
/// Repeated nodes within an element count once. Cost: O(E log E) for a bounded number of
/// nodes per element (the candidates are kept in a heap, re-ranked only when a node enters
/// the front or is left with one unassembled element).

#include <cstddef>
#include <vector>

namespace chord {

struct ElementOrder {
  std::vector<std::size_t> order;  ///< element indices in assembly order
  int max_front = 0;               ///< maximum number of nodes in the front
};

/// element_nodes[e] lists the model node indices of element e (freedom-carrying nodes
/// only). num_nodes bounds the node indices. Throws std::invalid_argument for a node
/// index outside [0, num_nodes).
ElementOrder automatic_order(const std::vector<std::vector<int>>& element_nodes, int num_nodes);

/// Maximum nodal front width of a given assembly order (a node enters the front with its
/// first element and leaves after its last; the count is taken after each element's
/// assembly, before elimination). `order` must be a permutation of the elements
/// (std::invalid_argument otherwise).
int max_front(const std::vector<std::vector<int>>& element_nodes, int num_nodes,
              const std::vector<std::size_t>& order);

}  // namespace chord
