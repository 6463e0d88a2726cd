#include <chord_dynamic_elements/dynamic_elements.hpp>

namespace chord::dynamics {

int freedoms_per_node(int dimension) { return dimension == 2 ? 3 : 6; }

Eigen::Vector3d node_translation(const Eigen::Ref<const Vector>& u, int n, int dimension) {
  const Eigen::Index k = static_cast<Eigen::Index>(n * freedoms_per_node(dimension));
  return dimension == 2 ? Eigen::Vector3d(u[k], u[k + 1], 0.0) : Eigen::Vector3d(u.segment<3>(k));
}

ParamSchema lumped_mass_schema() {
  ParamSchema s;
  s.required("mass", ParamType::real,
             "translational mass M on each translational freedom (eq. 6.7), >= 0")
      .non_negative()
      .optional("rotary_inertia", ParamType::any, "0",
                "rotary inertia on the rotational freedoms (global axes): one value for every "
                "rotation, or a list [Jrz] in 2D, [Jrx, Jry, Jrz] in 3D; each >= 0 (the "
                "thesis's lumped mass has none)");
  return s;
}

ParamSchema dashpot_schema() {
  ParamSchema s;
  s.required("c", ParamType::reals,
             "viscous damping constants on the node's global freedoms (eq. 6.15): [cx, cy, "
             "crz] in 2D, [cx, cy, cz, crx, cry, crz] in 3D; the translational ones alone "
             "([cx, cy] or [cx, cy, cz]) leave the rotations undamped; each >= 0")
      .non_negative();
  return s;
}

ParamSchema cubic_mass_schema() {
  ParamSchema s;
  s.required("mass_per_length", ParamType::real,
             "mass m per unit length on the centroidal line; total mass m L over the initial "
             "length L (eq. 6.12.b)")
      .non_negative();
  return s;
}

ParamSchema rayleigh_schema() {
  ParamSchema s;
  s.optional_no_default("section", ParamType::section_ref,
                        "section giving E, A, Iz (2D) and also Iy, G, J (3D) for the elastic "
                        "member stiffness K (eq. 6.17); needed when a2 > 0")
      .optional("mass_per_length", ParamType::real, "0",
                "mass m per unit length for the cubic mass matrix M (eq. 6.14); needed when "
                "a1 > 0")
      .non_negative()
      .optional("a1", ParamType::real, "0",
                "mass-proportional Rayleigh constant a1 in C = a1 M + a2 K (eq. 6.16), 1/time; "
                "xi = a1/(2 omega) + a2 omega/2 (eq. 6.19)")
      .non_negative()
      .optional("a2", ParamType::real, "0",
                "stiffness-proportional Rayleigh constant a2 in C = a1 M + a2 K (eq. 6.16), "
                "time")
      .non_negative()
      .optional_no_default("damping", ParamType::any,
                           "target damping instead of a1/a2 (eq. 6.19): {ratio: xi, omega: w, "
                           "proportional: mass|stiffness} at one circular frequency, or "
                           "{ratios: [xi1, xi2], omegas: [w1, w2]} met at two")
      .optional_no_default("orientation", ParamType::reals,
                           "3D only: vector [vx, vy, vz] in the local x-y plane (default: "
                           "global Z, or global X for a member parallel to Z), as elastic_beam")
      .optional_no_default("orient_node", ParamType::node_ref,
                           "3D only: node whose position relative to node 1 gives the "
                           "orientation vector (instead of `orientation`)");
  return s;
}

std::unique_ptr<Element> make_lumped_mass(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  if (ctx.nodes().size() != 1) p.fail("", "a lumped_mass takes one node");
  const double mass = p.real("mass");
  const std::size_t rotations = dim == 2 ? 1 : 3;
  std::vector<double> J;
  const Value& rv = p.value("rotary_inertia");
  if (rv.is_sequence()) {
    J = rv.as_reals(p.entity());
    if (J.size() != rotations)
      p.fail("rotary_inertia", "needs " + std::to_string(rotations) + " value(s) in " +
                                   std::to_string(dim) + "D (one per rotation), found " +
                                   std::to_string(J.size()));
  } else {
    J.assign(rotations, rv.as_real(p.entity()));
  }
  for (double j : J)
    if (!(j >= 0.0)) p.fail("rotary_inertia", "rotary inertias must be >= 0");
  const int m = freedoms_per_node(dim);
  const int translations = m - static_cast<int>(rotations);
  Vector diagonal(m);
  for (int k = 0; k < translations; ++k) diagonal[k] = mass;
  for (std::size_t k = 0; k < rotations; ++k)
    diagonal[translations + static_cast<Eigen::Index>(k)] = J[k];
  return std::make_unique<LumpedMass>(ctx.nodes(), dim, diagonal);
}

std::unique_ptr<Element> make_dashpot(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  if (ctx.nodes().size() != 1) p.fail("", "a dashpot takes one node");
  const std::vector<double> c = p.reals("c");
  const std::size_t m = static_cast<std::size_t>(freedoms_per_node(dim));
  const std::size_t translations = dim == 2 ? 2 : 3;
  if (c.size() != m && c.size() != translations)
    p.fail("c", "needs " + std::to_string(m) + " values (one per freedom) or the " +
                    std::to_string(translations) + " translational ones in " + std::to_string(dim) +
                    "D, found " + std::to_string(c.size()));
  Vector constants = Vector::Zero(static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!(c[k] >= 0.0)) p.fail("c", "damping constants must be >= 0");
    constants[static_cast<Eigen::Index>(k)] = c[k];
  }
  return std::make_unique<Dashpot>(ctx.nodes(), dim, constants);
}

std::unique_ptr<Element> make_cubic_mass(const ElementContext& ctx, const ParamSet& p) {
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) p.fail("", "a cubic_mass needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]), x2 = ctx.coordinates(nodes[1]);
  if (!((x2 - x1).norm() > 0.0)) p.fail("", "the two nodes coincide (zero length)");
  return std::make_unique<CubicMass>(nodes, ctx.dimension(), x1, x2, p.real("mass_per_length"));
}

std::unique_ptr<Element> make_rayleigh(const ElementContext& ctx, const ParamSet& p) {
  const int dim = ctx.dimension();
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) p.fail("", "a rayleigh element needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]), x2 = ctx.coordinates(nodes[1]);
  const double L = (x2 - x1).norm();
  if (!(L > 0.0)) p.fail("", "the two nodes coincide (zero length)");
  double a1 = p.real("a1"), a2 = p.real("a2");
  const double m = p.real("mass_per_length");
  if (p.has("damping")) {
    // Target ratios → constants (eq. 6.19).
    if (a1 > 0.0 || a2 > 0.0) p.fail("damping", "give either 'damping' or a1/a2, not both");
    const Value& d = p.value("damping");
    const std::string entity = p.entity();
    if (!d.is_map()) p.fail("damping", "expected {ratio, omega, proportional} or {ratios, omegas}");
    try {
      RayleighConstants c;
      if (const Value* ratios = d.find("ratios")) {
        const Value* omegas = d.find("omegas");
        if (!omegas) p.fail("damping", "'ratios' needs 'omegas'");
        const std::vector<double> xi = ratios->as_reals(entity), w = omegas->as_reals(entity);
        if (xi.size() != 2 || w.size() != 2) p.fail("damping", "two ratios at two omegas");
        c = rayleigh_constants(xi[0], w[0], xi[1], w[1]);
      } else {
        const Value* ratio = d.find("ratio");
        const Value* omega = d.find("omega");
        const Value* kind = d.find("proportional");
        if (!ratio || !omega || !kind)
          p.fail("damping", "expected {ratio, omega, proportional: mass|stiffness}");
        const std::string& k = kind->as_string(entity);
        if (k != "mass" && k != "stiffness")
          p.fail("damping", "'proportional' is mass or stiffness, found '" + k + "'");
        c = rayleigh_constants(
            ratio->as_real(entity), omega->as_real(entity),
            k == "mass" ? RayleighProportion::mass : RayleighProportion::stiffness);
      }
      a1 = c.a1;
      a2 = c.a2;
    } catch (const std::invalid_argument& e) {
      p.fail("damping", e.what());
    }
  }
  if (a1 > 0.0 && !(m > 0.0))
    p.fail("mass_per_length", "a mass-proportional constant a1 > 0 needs mass_per_length > 0");
  if (a2 > 0.0 && !p.has("section"))
    p.fail("section", "a stiffness-proportional constant a2 > 0 needs the member's section");

  const int n = 2 * freedoms_per_node(dim);
  Matrix c_local = Matrix::Zero(n, n);
  if (dim == 2)
    c_local += a1 * Matrix(cubic_mass_local_2d(m * L, L));
  else
    c_local += a1 * Matrix(cubic_mass_local_3d(m * L, L));
  if (a2 > 0.0) {
    const std::string& name = p.string("section");
    const ElasticResultants r = ctx.section(name).elastic();
    const std::string where = "section '" + name + "' ";
    if (!(r.E > 0.0)) p.fail("section", where + "has no positive Young's modulus E");
    if (!(r.A > 0.0)) p.fail("section", where + "has no positive area A");
    if (!(r.Iz > 0.0)) p.fail("section", where + "has no positive I (Iz)");
    if (dim == 2) {
      c_local += a2 * Matrix(linear::local_stiffness_2d(r.E, r.A, r.Iz, L));
    } else {
      if (!(r.Iy > 0.0)) p.fail("section", where + "has no positive Iy (needed in 3D)");
      if (!(r.G >= 0.0) || !(r.J >= 0.0)) p.fail("section", where + "has a negative G or J");
      c_local += a2 * Matrix(linear::local_stiffness_3d(r.E, r.G, r.A, r.Iy, r.Iz, r.J, L));
    }
  }

  const Eigen::Matrix3d R = linear::member_axes(ctx, p, x1, x2);
  return std::make_unique<Rayleigh>(nodes, dim, x1, x2, std::move(c_local), R);
}

}  // namespace chord::dynamics
