#include <chord_quartic_hinge/hinge_suppression.hpp>

namespace chord::quartic_hinge {

std::array<int, 2> suppression_pattern(const ElementContext& ctx, const std::string& type) {
  std::array<int, 2> pattern{-1, -1};
  const long self = ctx.element_id();
  for (int end = 0; end < 2; ++end) {
    const auto connections = ctx.connections(ctx.nodes().at(static_cast<std::size_t>(end)));
    if (connections.size() != 2) continue;
    bool both_hinges = true;
    long other = self;
    for (const auto& c : connections) {
      both_hinges = both_hinges && c.type == type;
      if (c.element_id != self) other = c.element_id;
    }
    if (!both_hinges || other == self) continue;
    pattern[static_cast<std::size_t>(end)] = self < other ? 0 : 1;
  }
  return pattern;
}

}  // namespace chord::quartic_hinge
