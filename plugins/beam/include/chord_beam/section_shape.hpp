#pragma once
/// \file section_shape.hpp
/// What the plastic frame elements (quartic_hinge, quartic_spread) ask of a section and a
/// material beyond the SDK's Section and UniaxialMaterial: the section's shape, for fully
/// plastic resultants and first yield (thesis 3.2.1.1, 3.4.2), and the material's initial
/// yield stress. A section or material plugin provides them by implementing these
/// interfaces besides the SDK's; an element asks with outline_of() and yield_stress_of(),
/// which give "none" for objects that do not. The kernel knows neither idea.

#include <chord/material.hpp>
#include <chord/section.hpp>

#include <vector>

namespace chord {

/// The section's shape as rectangles and annuli in its centroidal (y, z) axes.
struct SectionOutline {
  struct Rectangle {
    double y0 = 0.0, y1 = 0.0, z0 = 0.0, z1 = 0.0;
  };
  /// A ring centred at the centroid (inner radius 0: a solid disc).
  struct Annulus {
    double outer_radius = 0.0, inner_radius = 0.0;
  };
  std::vector<Rectangle> rectangles;
  std::vector<Annulus> annuli;
  bool empty() const { return rectangles.empty() && annuli.empty(); }
};

/// A section with a shape (steel shapes, fibre sections).
class SectionShape {
 public:
  virtual ~SectionShape() = default;
  virtual SectionOutline outline() const = 0;
};

/// A material law with an initial yield stress σy of the virgin material.
class YieldingMaterial {
 public:
  virtual ~YieldingMaterial() = default;
  virtual double yield_stress() const = 0;
};

/// The shape of `section`; empty for a section without one (elastic resultants).
inline SectionOutline outline_of(const Section& section) {
  const auto* shape = dynamic_cast<const SectionShape*>(&section);
  return shape ? shape->outline() : SectionOutline{};
}

/// σy of `material`; 0 for a law without one (elastic, concrete).
inline double yield_stress_of(const UniaxialMaterial& material) {
  const auto* yielding = dynamic_cast<const YieldingMaterial*>(&material);
  return yielding ? yielding->yield_stress() : 0.0;
}

}  // namespace chord
