#pragma once
/// \file xml_text.hpp
/// Text in the XML files chord writes (ParaView's VTU/PVD, the SVG plots).

#include <string>

namespace chord {

/// `s` as XML character data or attribute value: & < > " escaped, control characters (not
/// allowed in XML 1.0 text) replaced by '?'.
std::string xml_escaped(const std::string& s);

}  // namespace chord
