#include <chord_beam/beam_factory.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/beam_params3d.hpp>
#include <utility>

namespace chord::beam {

ElementFactory dimension_dispatch(std::string type, ElementFactory make_2d,
                                  ElementFactory make_3d) {
  return [type = std::move(type), make_2d = std::move(make_2d), make_3d = std::move(make_3d)](
             const ElementContext& ctx, const ParamSet& params) {
    if (ctx.dimension() == 3) return make_3d(ctx, params);
    if (ctx.dimension() != 2) params.fail("", "the " + type + " element needs dimension 2 or 3");
    reject_orientation_in_2d(params, type);
    return make_2d(ctx, params);
  };
}

ParamSchema elastic_beam_schema() {
  ParamSchema schema;
  schema.required("section", ParamType::section_ref,
                  "cross-section (its elastic E, A and Iz are used; in 3D also Iy, J and G)");
  return schema;
}

QuarticShape2d quartic_imperfection_2d(const ParamSet& params, double L) {
  if (!params.has("imperfection")) return {};
  return quartic2d_imperfection(L, imperfection_offsets_2d(params, "imperfection"));
}

QuarticImperfection3d quartic_imperfection_3d(const ParamSet& params, double L) {
  if (!params.has("imperfection")) return {};
  const ImperfectionOffsets3d o = imperfection_offsets_3d(params, "imperfection");
  return quartic3d_imperfection(L, o.y, o.z);
}

}  // namespace chord::beam
