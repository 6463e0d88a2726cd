#pragma once
/// \file hinge_suppression.hpp
/// Which element ends take part in the alternating suppression of adjacent plastic hinges
/// (thesis 3.2.4.3): at a node where exactly two plastic-hinge elements meet and nothing
/// else is connected, the two hinges would form together and leave the node without
/// rotational stiffness; one of them is held rigid for a load step, alternating.

#include <chord/context.hpp>

#include <array>
#include <string>

namespace chord::quartic_hinge {

/// Per end of the element being built: −1 no suppression; 0 suppressed in even steps (the
/// element of lower id at the node), 1 in odd steps (the other one). `type` is the element
/// type name of plastic-hinge elements.
std::array<int, 2> suppression_pattern(const ElementContext& ctx, const std::string& type);

}  // namespace chord::quartic_hinge
