// Automatic element ordering for the frontal method (thesis 7.3.2.1).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <chord/core/element_ordering.hpp>

namespace {

using chord::automatic_order;
using chord::max_front;
using Elements = std::vector<std::vector<int>>;
using Order = std::vector<std::size_t>;

// Plane frame of `bays` bays and `storeys` storeys: node(level, line) = level*(bays+1)+line,
// level 0 the supports. Elements are listed storey by storey from the bottom, columns of the
// storey first, then its beams: that listing is the storey-by-storey assembly order.
struct RegularFrame {
  int num_nodes = 0;
  Elements elements;
};

RegularFrame regular_frame(int bays, int storeys) {
  RegularFrame f;
  const int lines = bays + 1;
  f.num_nodes = lines * (storeys + 1);
  for (int s = 1; s <= storeys; ++s) {
    for (int j = 0; j < lines; ++j) f.elements.push_back({(s - 1) * lines + j, s * lines + j});
    for (int j = 0; j < bays; ++j) f.elements.push_back({s * lines + j, s * lines + j + 1});
  }
  return f;
}

Order identity(std::size_t n) {
  Order o(n);
  for (std::size_t i = 0; i < n; ++i) o[i] = i;
  return o;
}

// Fisher-Yates with the raw mt19937 stream (portable, unlike std::shuffle's distribution).
Order random_permutation(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Order p = identity(n);
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[rng() % i]);
  return p;
}

// The element list in shuffled positions (new element i is old element perm[i]), node order
// within an element reversed at random; `order` (old indices) is mapped to the new ones.
Elements shuffle_elements(const Elements& elements, std::uint32_t seed, Order* order) {
  const Order perm = random_permutation(elements.size(), seed);
  std::mt19937 rng(seed + 1);
  Elements shuffled(elements.size());
  Order new_index(elements.size());
  for (std::size_t i = 0; i < perm.size(); ++i) {
    shuffled[i] = elements[perm[i]];
    if (rng() % 2 == 1) std::reverse(shuffled[i].begin(), shuffled[i].end());
    new_index[perm[i]] = i;
  }
  for (auto& e : *order) e = new_index[e];
  return shuffled;
}

bool is_permutation_of_elements(const Order& order, std::size_t num_elements) {
  if (order.size() != num_elements) return false;
  std::vector<bool> seen(num_elements, false);
  for (const std::size_t e : order) {
    if (e >= num_elements || seen[e]) return false;
    seen[e] = true;
  }
  return true;
}

// Figure 7.6 of the thesis: the OCR keeps only the captions ("configuration (1): maximum
// front = 4 nodes", "configuration (2): maximum front = 8 nodes") and fragments of the
// assembly keys; the frame itself is not recoverable. Used instead: a two-storey, two-bay
// frame, nodes 0-2 the supports, 3-5 the first floor, 6-8 the roof; elements numbered in
// the storey-by-storey order, which is taken as configuration 1.
//
//    6 --8-- 7 --9-- 8
//    |5      |6      |7
//    3 --3-- 4 --4-- 5
//    |0      |1      |2
//    0       1       2
const Elements kTwoStoreyFrame = {{0, 3}, {1, 4}, {2, 5}, {3, 4}, {4, 5},
                                  {3, 6}, {4, 7}, {5, 8}, {6, 7}, {7, 8}};

TEST(ElementOrdering, TwoStoreyFrameConfiguration1HasFrontOfFourNodes) {
  const Order configuration1 = identity(kTwoStoreyFrame.size());
  EXPECT_EQ(max_front(kTwoStoreyFrame, 9, configuration1), 4);

  // A poor order (roof columns first, then the ground storey, beams last) keeps both floors
  // in the front: 7 nodes. (This frame cannot reach the thesis' "4 nodes worse": a support
  // enters and leaves with its only element, so at most 6 + 1 nodes are ever active.)
  const Order poor = {5, 6, 7, 0, 1, 2, 3, 4, 8, 9};
  EXPECT_EQ(max_front(kTwoStoreyFrame, 9, poor), 7);

  // Automatic ordering, traced by hand with the 7.3.2.1 rules: start at the corner column
  // 0 (rank 5, fewest elements on its nodes: 1 + 3); from node 3, column 5 beats beam 3
  // (rank 4 tie, node 6 has fewer elements than node 4); beam 3 (rank 3, node 3 eliminable,
  // entered before node 6) beats beam 8; then beam 8 (node 6 entered before node 4),
  // column 6 (rank 1), column 1 (rank 3, node 4 older than node 7), beam 4, beam 9,
  // column 7 (rank 1) and column 2 (rank 2). Front: 3 nodes.
  const chord::ElementOrder automatic = automatic_order(kTwoStoreyFrame, 9);
  EXPECT_EQ(automatic.order, (Order{0, 5, 3, 8, 6, 1, 4, 9, 7, 2}));
  EXPECT_EQ(automatic.max_front, 3);
  EXPECT_LE(automatic.max_front, max_front(kTwoStoreyFrame, 9, configuration1));
  EXPECT_EQ(max_front(kTwoStoreyFrame, 9, automatic.order), automatic.max_front);
}

struct FrameSize {
  int bays;
  int storeys;
};

TEST(ElementOrdering, RegularFramesNoWiderThanStoreyByStoreyPlusOne) {
  const FrameSize sizes[] = {{1, 1}, {2, 2}, {3, 4}, {5, 10}, {10, 20}, {20, 3}, {4, 30}};
  std::uint32_t seed = 7;
  for (const FrameSize& size : sizes) {
    SCOPED_TRACE(testing::Message() << size.bays << " bays x " << size.storeys << " storeys");
    const RegularFrame frame = regular_frame(size.bays, size.storeys);
    Order storey_order = identity(frame.elements.size());
    const Elements elements = shuffle_elements(frame.elements, seed++, &storey_order);
    const int storey_front = max_front(elements, frame.num_nodes, storey_order);
    // Storey by storey the front is one floor plus the floor above filling in (and a
    // support while the ground columns go in): bays + 2 nodes.
    EXPECT_EQ(storey_front, size.bays + 2);

    const chord::ElementOrder automatic = automatic_order(elements, frame.num_nodes);
    ASSERT_TRUE(is_permutation_of_elements(automatic.order, elements.size()));
    EXPECT_EQ(max_front(elements, frame.num_nodes, automatic.order), automatic.max_front);
    EXPECT_LE(automatic.max_front, storey_front + 1);
  }
}

TEST(ElementOrdering, HundredThousandElementsInOnePass) {
  // 50 bays x 1000 storeys: 101 000 elements. An element-by-element rescan per step would
  // need ~10^10 rank evaluations; the incremental ranking takes well under a second.
  const RegularFrame frame = regular_frame(50, 1000);
  ASSERT_EQ(frame.elements.size(), 101000u);
  Order storey_order = identity(frame.elements.size());
  const Elements elements = shuffle_elements(frame.elements, 2024, &storey_order);
  const chord::ElementOrder automatic = automatic_order(elements, frame.num_nodes);
  ASSERT_TRUE(is_permutation_of_elements(automatic.order, elements.size()));
  EXPECT_EQ(max_front(elements, frame.num_nodes, automatic.order), automatic.max_front);
  EXPECT_LE(automatic.max_front, max_front(elements, frame.num_nodes, storey_order) + 1);
}

TEST(ElementOrdering, DisconnectedPartsAreOrderedOneAfterAnother) {
  // Part A: 2x2 frame on nodes 0-8; part B: 4x3 frame on nodes 100-119; an isolated node
  // 50 with a one-node element (a spring to ground).
  const RegularFrame a = regular_frame(2, 2);
  const RegularFrame b = regular_frame(4, 3);
  Elements elements = a.elements;
  for (auto nodes : b.elements) {
    for (int& v : nodes) v += 100;
    elements.push_back(nodes);
  }
  elements.push_back({50});
  const std::size_t num_a = a.elements.size();
  const std::size_t spring = elements.size() - 1;

  const chord::ElementOrder automatic = automatic_order(elements, 120);
  ASSERT_TRUE(is_permutation_of_elements(automatic.order, elements.size()));
  EXPECT_EQ(max_front(elements, 120, automatic.order), automatic.max_front);
  EXPECT_EQ(automatic.max_front, std::max(automatic_order(a.elements, a.num_nodes).max_front,
                                          automatic_order(b.elements, b.num_nodes).max_front));

  // Each part is finished before the next is started; the lone spring (one element on its
  // node) is the cheapest start of all.
  EXPECT_EQ(automatic.order.front(), spring);
  std::vector<int> part;
  for (const std::size_t e : automatic.order) {
    const int p = e == spring ? 0 : (e < num_a ? 1 : 2);
    if (part.empty() || part.back() != p) part.push_back(p);
  }
  EXPECT_EQ(part.size(), 3u);
}

TEST(ElementOrdering, LumpedMassesDoNotWidenTheFront) {
  // One-node elements (lumped masses) on every node, listed first: each is taken once its
  // node is in the front (rank 1), never to open a node early.
  const RegularFrame frame = regular_frame(5, 10);
  Elements elements;
  for (int v = 0; v < frame.num_nodes; ++v) elements.push_back({v});
  const std::size_t num_masses = elements.size();
  elements.insert(elements.end(), frame.elements.begin(), frame.elements.end());

  const chord::ElementOrder bare = automatic_order(frame.elements, frame.num_nodes);
  const chord::ElementOrder automatic = automatic_order(elements, frame.num_nodes);
  ASSERT_TRUE(is_permutation_of_elements(automatic.order, elements.size()));
  EXPECT_EQ(max_front(elements, frame.num_nodes, automatic.order), automatic.max_front);
  EXPECT_LE(automatic.max_front, bare.max_front + 1);

  // Only the very first element may be a mass on a node not yet in the front.
  std::vector<bool> in_front(static_cast<std::size_t>(frame.num_nodes), false);
  int masses_opening_a_node = 0;
  for (const std::size_t e : automatic.order) {
    if (e < num_masses && !in_front[static_cast<std::size_t>(elements[e][0])]) {
      ++masses_opening_a_node;
    }
    for (const int v : elements[e]) in_front[static_cast<std::size_t>(v)] = true;
  }
  EXPECT_LE(masses_opening_a_node, 1);
}

TEST(ElementOrdering, ThreeNodeElementsOnAStrip) {
  // Triangles on a strip of 2 x 41 nodes (bottom i, top 41 + i): 80 elements.
  const int n = 41;
  Elements elements;
  for (int i = 0; i + 1 < n; ++i) {
    elements.push_back({i, i + 1, n + i});
    elements.push_back({i + 1, n + i + 1, n + i});
  }
  Order sweep = identity(elements.size());
  const Elements shuffled = shuffle_elements(elements, 99, &sweep);
  const int sweep_front = max_front(shuffled, 2 * n, sweep);
  EXPECT_EQ(sweep_front, 3);
  const chord::ElementOrder automatic = automatic_order(shuffled, 2 * n);
  ASSERT_TRUE(is_permutation_of_elements(automatic.order, shuffled.size()));
  EXPECT_EQ(max_front(shuffled, 2 * n, automatic.order), automatic.max_front);
  EXPECT_LE(automatic.max_front, sweep_front);
}

TEST(ElementOrdering, RepeatedNodesAndElementsWithoutNodes) {
  // Element 1 lists node 1 twice (counted once); element 3 has no nodes (assembled last).
  const Elements elements = {{0, 1}, {1, 1, 2}, {2, 3}, {}};
  EXPECT_EQ(max_front(elements, 4, {0, 1, 2, 3}), 2);
  EXPECT_EQ(max_front(elements, 4, {3, 0, 2, 1}), 3);
  const chord::ElementOrder automatic = automatic_order(elements, 4);
  ASSERT_TRUE(is_permutation_of_elements(automatic.order, elements.size()));
  EXPECT_EQ(automatic.order.back(), 3u);
  EXPECT_EQ(automatic.max_front, 2);
}

TEST(ElementOrdering, EmptyModel) {
  const chord::ElementOrder automatic = automatic_order({}, 0);
  EXPECT_TRUE(automatic.order.empty());
  EXPECT_EQ(automatic.max_front, 0);
  EXPECT_EQ(max_front({}, 5, {}), 0);
}

TEST(ElementOrdering, InvalidInputThrows) {
  EXPECT_THROW(automatic_order({{0, 3}}, 3), std::invalid_argument);
  EXPECT_THROW(automatic_order({{-1, 0}}, 3), std::invalid_argument);
  EXPECT_THROW(max_front({{0, 1}, {1, 2}}, 3, {0}), std::invalid_argument);
  EXPECT_THROW(max_front({{0, 1}, {1, 2}}, 3, {0, 0}), std::invalid_argument);
  EXPECT_THROW(max_front({{0, 1}, {1, 2}}, 3, {0, 2}), std::invalid_argument);
}

}  // namespace
