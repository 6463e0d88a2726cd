#pragma once
/// \file spread_materials.hpp
/// What the cubic children of a quartic_spread element are made of and where it first yields,
/// shared by the 2D and 3D section data (SpreadSection, SpreadSection3d; thesis 3.4.2).

#include <chord/material.hpp>
#include <chord/section.hpp>
#include <chord_cubic/fibre_yield.hpp>
#include <memory>
#include <vector>

namespace chord::cubic {

struct SpreadMaterials {
  double yield_stress = 0.0;                         ///< f_y of the material (first yield)
  std::vector<MonitoringPoint> points;               ///< of one Gauss section of a cubic child
  std::shared_ptr<const UniaxialMaterial> material;  ///< prototype for the cubic children
  /// Sections of several materials (fibre, RC; fibre_yield.hpp): the points' material
  /// prototypes by MonitoringPoint::material, and the per-fibre first-yield check that
  /// replaces the extreme-fibre one. Empty: `material` everywhere, the extreme-fibre check.
  std::vector<std::shared_ptr<const UniaxialMaterial>> point_materials;
  FibreYieldCheck fibre_check;

  /// The cubic children's material prototypes, by MonitoringPoint::material.
  std::vector<const UniaxialMaterial*> prototypes() const {
    if (point_materials.empty()) return {material.get()};
    std::vector<const UniaxialMaterial*> out;
    for (const auto& m : point_materials) out.push_back(m.get());
    return out;
  }
};

}  // namespace chord::cubic
