#include <algorithm>
#include <chord/app/model_builder.hpp>
#include <chord/app/record_files.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/app/text_checks.hpp>
#include <cmath>
#include <filesystem>

namespace chord {

const ParamSchema& phase_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.required("control", ParamType::string,
               "load: increment the load factor; displacement: increment a node freedom's "
               "displacement (node, dof) or the difference between an element's two ends "
               "(element, dof); automatic: the program chooses the controlled freedom "
               "(thesis 7.1.3)")
        .allowed({"load", "displacement", "automatic"});
    s.optional_no_default("increment", ParamType::real,
                          "load-factor or displacement increment per step (automatic: the "
                          "first increment; default from tangential continuity, eq. 7.8)");
    s.optional_no_default("steps", ParamType::integer,
                          "number of steps (automatic: the most steps the phase may take)")
        .range(1, max_steps);
    s.optional_no_default("sign", ParamType::string,
                          "load / unload: sign the increment to follow the loading or unloading "
                          "path; keep: as given (default: keep for load and displacement "
                          "control, load for automatic control)")
        .allowed({"load", "unload", "keep"});
    s.optional_no_default("node", ParamType::node_ref, "displacement control: controlled node");
    s.optional_no_default("element", ParamType::integer,
                          "displacement control: element whose end difference is controlled");
    s.optional_no_default("dof", ParamType::string, "displacement control: controlled freedom");
    s.optional("kind", ParamType::string, "translation",
               "automatic control: choose among translational or rotational freedoms")
        .allowed({"translation", "rotation"});
    s.optional("differential", ParamType::boolean, "false",
               "automatic control: control element end differences instead of nodal freedoms");
    s.optional_no_default("stop", ParamType::any,
                          "list of ranges: the phase ends as soon as a quantity leaves its "
                          "range: {load_factor: {between: [lo, hi]}} or "
                          "{node: n, dof: d, displacement: {between: [lo, hi]}}");
    return s;
  }();
  return schema;
}

const ParamSchema& solution_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.optional("iterations", ParamType::integer, "10", "maximum iterations per step")
        .range(1, max_iterations);
    s.optional_no_default("reformations", ParamType::integer,
                          "stiffness reformations at the first iterations of a step "
                          "(default = iterations: full Newton; 1: modified Newton)")
        .range(0, max_iterations);
    s.optional("step_reduction", ParamType::integer, "4",
               "n_R: a failed step is re-applied as n_R sub-steps, up to 3 levels (7.3.1.2)")
        .range(2, 1000);
    s.optional("divergence_check_after", ParamType::integer, "4",
               "iteration after which a growing norm terminates the step (eq. 7.22)")
        .range(1, max_iterations);
    s.optional("tolerance", ParamType::real, "1.0e-6", "convergence tolerance on the norm (7.21)")
        .positive();
    s.optional("norm", ParamType::string, "force",
               "force: out-of-balance forces; displacement: iterative displacements (eq. 7.20)")
        .allowed({"force", "displacement"});
    s.optional_no_default("reference", ParamType::any,
                          "reference values of the norm: {force, moment} or {translation, "
                          "rotation}; default: the largest nominal load (force norm) or 1");
    s.optional("max_norm", ParamType::real, "1.0e10",
               "a norm above this terminates the step at once (eq. 7.22)")
        .positive();
    s.optional("threads", ParamType::integer, "1",
               "threads for element state determination, assembly and the factorization's "
               "matrix products (1: a serial run); with refine_solves the results are the "
               "same, bit for bit, for any number (--threads N on the command line overrides)")
        .range(1, 256);
    s.optional("refine_solves", ParamType::boolean, "false",
               "refine every linear solve with double-double residuals from the element "
               "matrices (solution_refinement.hpp): the solution is then the same, bit for "
               "bit, whichever solver factorized the tangent and for any number of threads, "
               "at 25-45 % more time on frames (docs/performance.md); unrefined, solvers "
               "agree to the solves' round-off and path-dependent runs may part there");
    return s;
  }();
  return schema;
}

const ParamSchema& output_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.optional_no_default("directory", ParamType::string,
                          "results folder, relative to the working directory (curve files and "
                          "plugins are relative to the run file) (default results/<run file "
                          "stem>; --out overrides)");
    s.optional("every", ParamType::integer, "1", "write every n-th converged step")
        .range(1, max_steps);
    s.optional_no_default("track", ParamType::any,
                          "history.csv columns: {node, dof} displacements, "
                          "{reaction: {node, dof}} reactions, {element: id, quantity: name} a "
                          "quantity an element reports (chord forces, hinge state, yielded "
                          "fraction...), and in dynamic analysis {velocity: {node, dof}} and "
                          "{acceleration: {node, dof}}");
    s.optional("vtk", ParamType::boolean, "true",
               "ParaView files: steps.pvd (eigen: modes.pvd) in the results folder, one "
               "vtk/*.vtu per written state with displacements and element forces");
    s.optional_no_default(
         "vtk_every", ParamType::integer,
         "write exactly every n-th converged step to the ParaView files (1: "
         "every step). Default: 'every', thinned by a multiple of it (every "
         "2nd step at most) to about 20 files by the planned steps done when "
         "the number of steps is known (step reductions add none), as the run "
         "goes when not (the spacing doubles every 6 files); the steps with an element "
         "event or a subdivision, after a load factor turn, and the last of "
         "each phase are kept, in place of the due ones less than a spacing "
         "after them")
        .range(1, max_steps);
    s.optional("vtk_segments", ParamType::integer, "8",
               "segments of the polyline drawing each beam along its deflected shape")
        .range(1, 100);
    s.optional("plots", ParamType::boolean, "true",
               "plots of the tracked quantities (and modes, shapes) in plots/ at the end of "
               "the run, in plot_formats");
    s.optional_no_default("plot_formats", ParamType::any,
                          "formats of the plots, a list of svg (written by chord) and png "
                          "(drawn by gnuplot, when installed; 8-25 ms a picture) (default "
                          "[svg])");
    s.optional("report", ParamType::boolean, "true",
               "report.md at the end of the run: run file, summary, plots, warnings");
    return s;
  }();
  return schema;
}

const ParamSchema& stage_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.required("end", ParamType::real, "time at the end of the stage");
    s.required("steps", ParamType::integer, "number of equal time steps in the stage")
        .range(1, max_steps);
    return s;
  }();
  return schema;
}

const ParamSchema& curve_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.optional_no_default("points", ParamType::any,
                          "[[t, factor], ...] with increasing t; linear between points, the "
                          "end values outside");
    s.optional_no_default("file", ParamType::string,
                          "a ground-motion record, path relative to the run file");
    s.optional("format", ParamType::string, "peer_at2",
               "peer_at2 (PEER strong-motion AT2 record) or two_column (time value per line)")
        .allowed({"peer_at2", "two_column"});
    s.optional("scale", ParamType::real, "1.0",
               "factor on the curve's values (e.g. 9.81: g to m/s²)");
    s.optional_no_default(
        "sine", ParamType::any,
        "a harmonic curve {omega, phase (default 0)}: scale·sin(omega·t + phase)");
    return s;
  }();
  return schema;
}

namespace {

std::string freedom_label(const Model& model, int g) {
  const int n = g / model.freedoms_per_node();
  const int k = g % model.freedoms_per_node();
  return "node " + std::to_string(model.node(n).id) + " " +
         model.freedom_names()[static_cast<std::size_t>(k)];
}

std::pair<double, double> read_range(const Value& v, const std::string& entity) {
  if (!v.is_map()) throw InputError(v.mark(), entity, "expected {between: [lo, hi]}");
  const Value* between = v.find("between");
  if (!between || v.entries().size() != 1)
    throw InputError(v.mark(), entity, "expected {between: [lo, hi]}");
  const std::vector<double> r = between->as_reals(entity);
  if (r.size() != 2 || !(r[0] < r[1]))
    throw InputError(between->mark(), entity, "expected two numbers lo < hi");
  return {r[0], r[1]};
}

std::vector<StopCondition> read_stops(const Value& list, const Model& model,
                                      const std::string& entity) {
  std::vector<StopCondition> out;
  if (!list.is_sequence()) throw InputError(list.mark(), entity, "'stop' takes a list of ranges");
  for (const Value& item : list.items()) {
    StopCondition c;
    if (!item.is_map()) throw InputError(item.mark(), entity, "expected a stop range map");
    if (const Value* lf = item.find("load_factor")) {
      if (item.entries().size() != 1)
        throw InputError(item.mark(), entity, "a load-factor stop takes only 'load_factor'");
      c.quantity = StopCondition::Quantity::load_factor;
      std::tie(c.lower, c.upper) = read_range(*lf, entity);
      c.label = "load factor";
    } else if (const Value* d = item.find("displacement")) {
      for (const auto& [k, v] : item.entries())
        if (k != "node" && k != "dof" && k != "displacement")
          throw InputError(item.key_mark(k), entity,
                           "unknown key '" + k + "' in a displacement stop");
      c.quantity = StopCondition::Quantity::displacement;
      c.freedom = read_freedom(item, model, entity);
      std::tie(c.lower, c.upper) = read_range(*d, entity);
      c.label = freedom_label(model, c.freedom) + " displacement";
    } else {
      throw InputError(item.mark(), entity,
                       "a stop is {load_factor: {between: [lo, hi]}} or {node, dof, "
                       "displacement: {between: [lo, hi]}}");
    }
    out.push_back(c);
  }
  return out;
}

Phase read_phase(const Value& v, int number, const Model& model) {
  const std::string entity = "phase " + std::to_string(number);
  const ParamSet p = validate(phase_schema(), entity, v);
  Phase phase;
  phase.mark = v.mark();
  const std::string& control = p.string("control");
  // Automatic control follows the loading path unless told otherwise (thesis 7.1.3).
  const std::string sign = p.has("sign")            ? p.string("sign")
                           : control == "automatic" ? "load"
                                                    : "keep";
  phase.sign = sign == "load"     ? SignRule::load
               : sign == "unload" ? SignRule::unload
                                  : SignRule::keep;
  if (p.has("stop")) phase.stop = read_stops(p.value("stop"), model, entity);
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (p.has(k)) p.fail(k, std::string("not used by ") + control + " control");
  };
  auto need = [&](const char* k) {
    if (!p.has(k)) p.fail("", std::string("'") + k + "' is required for " + control + " control");
  };
  if (control == "load") {
    phase.control = Phase::Control::load;
    forbid({"node", "element", "dof"});
    need("increment");
    need("steps");
    phase.label = entity + " (load control)";
  } else if (control == "displacement") {
    need("increment");
    need("steps");
    need("dof");
    if (p.has("node") == p.has("element"))
      p.fail("", "displacement control needs either 'node' (nodal) or 'element' (differential)");
    if (p.has("node")) {
      phase.control = Phase::Control::displacement;
      phase.freedom = read_freedom(v, model, entity);
      phase.label = entity + " (displacement control, " + freedom_label(model, phase.freedom) + ")";
    } else {
      phase.control = Phase::Control::element_displacement;
      const long id = p.integer("element");
      const int e = model.element_index(id);
      if (e < 0) p.fail("element", "element " + std::to_string(id) + " does not exist");
      const auto& nodes = model.elements()[static_cast<std::size_t>(e)].element->nodes();
      if (nodes.size() < 2) p.fail("element", "element control needs an element with two ends");
      const int local = model.local_freedom(p.string("dof"));
      if (local < 0) p.fail("dof", "unknown freedom '" + p.string("dof") + "'");
      phase.freedom = model.freedom(nodes.front(), local);
      phase.freedom2 = model.freedom(nodes.back(), local);
      phase.label = entity + " (element displacement control, element " + std::to_string(id) + " " +
                    p.string("dof") + ")";
    }
    const std::size_t g = static_cast<std::size_t>(phase.freedom);
    if (model.restrained()[g] ||
        (phase.freedom2 >= 0 && model.restrained()[static_cast<std::size_t>(phase.freedom2)]))
      p.fail("dof", "the controlled freedom is restrained");
  } else {
    phase.control = Phase::Control::automatic;
    forbid({"node", "element", "dof"});
    if (sign == "keep") p.fail("sign", "automatic control follows 'load' or 'unload'");
    if (model.nominal_loads().force.isZero() && model.nominal_loads().displacement.isZero() &&
        !model.has_member_loads(Model::reference_load_source))
      p.fail("",
             "automatic control follows the reference loads (loads.reference), and the run "
             "file gives none");
    phase.rotation = p.string("kind") == "rotation";
    phase.element_control = p.boolean("differential");
    if (phase.stop.empty())
      p.fail("stop", "automatic control needs stop conditions (the range of interest)");
    phase.label = entity + " (automatic control)";
  }
  phase.increment = p.has("increment") ? p.real("increment") : 0.0;
  phase.steps = p.has("steps") ? static_cast<int>(p.integer("steps")) : 10000;
  phase.steps_given = p.has("steps");
  if (phase.control != Phase::Control::automatic && phase.increment == 0.0)
    p.fail("increment", "must not be zero");
  return phase;
}

SolutionSettings read_solution(const Value& v) {
  const ParamSet p = validate(solution_schema(), "solution", v);
  SolutionSettings s;
  s.iterations = static_cast<int>(p.integer("iterations"));
  s.reformations =
      p.has("reformations") ? static_cast<int>(p.integer("reformations")) : s.iterations;
  s.step_reduction = static_cast<int>(p.integer("step_reduction"));
  s.divergence_check_after = static_cast<int>(p.integer("divergence_check_after"));
  s.tolerance = p.real("tolerance");
  s.norm = p.string("norm") == "force" ? SolutionSettings::Norm::force
                                       : SolutionSettings::Norm::displacement;
  s.max_norm = p.real("max_norm");
  s.threads = static_cast<int>(p.integer("threads"));
  s.refine_solves = p.boolean("refine_solves");
  if (p.has("reference")) {
    const Value& r = p.value("reference");
    if (!r.is_map()) p.fail("reference", "expected {force, moment} or {translation, rotation}");
    for (const auto& [k, x] : r.entries()) {
      const double value = x.as_real("solution.reference");
      if (!(value > 0.0))
        throw InputError(x.mark(), "solution.reference", "'" + k + "' must be > 0");
      if (k == "force")
        s.reference_force = value;
      else if (k == "moment")
        s.reference_moment = value;
      else if (k == "translation")
        s.reference_translation = value;
      else if (k == "rotation")
        s.reference_rotation = value;
      else
        throw InputError(r.key_mark(k), "solution.reference", "unknown key '" + k + "'");
    }
  }
  return s;
}

/// output.plot_formats: svg, png or a list of them.
void read_plot_formats(const Value& v, OutputSettings& out) {
  const std::vector<Value> one{v};
  const std::vector<Value>& items = v.is_sequence() ? v.items() : one;
  if (items.empty() || (!v.is_sequence() && !v.is_scalar()))
    throw InputError(v.mark(), "output.plot_formats", "expected svg, png or a list of them");
  out.plot_svg = out.plot_png = false;
  for (const Value& item : items) {
    const std::string format = item.is_scalar() ? item.text() : std::string();
    if (format == "svg")
      out.plot_svg = true;
    else if (format == "png")
      out.plot_png = true;
    else
      throw InputError(item.mark(), "output.plot_formats",
                       "unknown plot format " + item.render() + " (expected svg or png)");
  }
}

OutputSettings read_output(const Value* v, const Model& model, const std::string& type) {
  OutputSettings out;
  if (!v || v->is_null()) return out;
  const ParamSet p = validate(output_schema(), "output", *v);
  if (p.has("directory")) {
    reject_control_characters(p.value("directory"), "output.directory");
    out.directory = p.string("directory");
  }
  out.every = static_cast<int>(p.integer("every"));
  out.vtk = p.boolean("vtk");
  out.vtk_every = p.has("vtk_every") ? static_cast<int>(p.integer("vtk_every")) : 0;
  out.vtk_segments = static_cast<int>(p.integer("vtk_segments"));
  out.plots = p.boolean("plots");
  if (p.has("plot_formats")) read_plot_formats(p.value("plot_formats"), out);
  out.report = p.boolean("report");
  if (p.has("track")) {
    const Value& list = p.value("track");
    if (!list.is_sequence()) p.fail("track", "expected a list");
    for (const Value& item : list.items()) {
      Track t;
      if (!item.is_map()) throw InputError(item.mark(), "output.track", "expected a map");
      if (const Value* element = item.find("element")) {
        // {element: id, quantity: name}: a quantity the element reports (committed state).
        for (const auto& [k2, x2] : item.entries())
          if (k2 != "element" && k2 != "quantity")
            throw InputError(item.key_mark(k2), "output.track",
                             "unknown key '" + k2 + "' (element, quantity)");
        const long id = element->as_integer("output.track");
        t.kind = Track::Kind::element;
        t.element = model.element_index(id);
        if (t.element < 0)
          throw InputError(element->mark(), "output.track",
                           "element " + std::to_string(id) + " does not exist");
        const Value* quantity = item.find("quantity");
        if (!quantity) throw InputError(item.mark(), "output.track", "'quantity' is required");
        t.quantity = quantity->as_string("output.track");
        const ElementReport report =
            model.elements()[static_cast<std::size_t>(t.element)].element->report();
        std::vector<std::string> names;
        for (const auto& [name, value] : report) names.push_back(name);
        if (std::find(names.begin(), names.end(), t.quantity) == names.end()) {
          std::string reported;
          for (const auto& n : names) reported += (reported.empty() ? "" : ", ") + n;
          const std::string hint = nearest_name(t.quantity, names);
          throw InputError(quantity->mark(), "output.track",
                           "element " + std::to_string(id) + " does not report '" + t.quantity +
                               "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                               "; it reports: " + (reported.empty() ? "nothing" : reported));
        }
        t.name = "element" + std::to_string(id) + "." + t.quantity;
        out.track.push_back(t);
        continue;
      }
      // {node, dof} or {reaction|velocity|acceleration: {node, dof}}
      const char* wrapped = nullptr;
      for (const char* key : {"reaction", "velocity", "acceleration"})
        if (item.find(key)) wrapped = key;
      const Value& where = wrapped ? *item.find(wrapped) : item;
      if (wrapped && item.entries().size() != 1)
        throw InputError(item.mark(), "output.track",
                         std::string("a ") + wrapped + " track takes only '" + wrapped + "'");
      if (!where.is_map()) throw InputError(where.mark(), "output.track", "expected {node, dof}");
      for (const auto& [k, x] : where.entries())
        if (k != "node" && k != "dof")
          throw InputError(where.key_mark(k), "output.track",
                           "unknown key '" + k + "' (node, dof)");
      const std::string prefix = wrapped ? std::string(wrapped) + "." : std::string();
      t.kind = !wrapped                ? Track::Kind::displacement
               : prefix == "reaction." ? Track::Kind::reaction
               : prefix == "velocity." ? Track::Kind::velocity
                                       : Track::Kind::acceleration;
      t.freedom = read_freedom(where, model, "output.track");
      const int n = t.freedom / model.freedoms_per_node();
      const int k = t.freedom % model.freedoms_per_node();
      t.name = prefix + "node" + std::to_string(model.node(n).id) + "." +
               model.freedom_names()[static_cast<std::size_t>(k)];
      if (t.kind == Track::Kind::reaction &&
          !model.restrained()[static_cast<std::size_t>(t.freedom)])
        throw InputError(where.mark(), "output.track",
                         "a reaction needs a restrained freedom: " + t.name.substr(9) + " is free");
      if ((t.kind == Track::Kind::velocity || t.kind == Track::Kind::acceleration) &&
          type != "dynamic")
        throw InputError(item.mark(), "output.track",
                         "velocities and accelerations are tracked in dynamic analysis only");
      out.track.push_back(t);
    }
  }
  return out;
}

Curve read_curve(const std::string& name, const Value& v, const std::string& run_file) {
  const std::string entity = "curve '" + name + "'";
  const ParamSet p = validate(curve_schema(), entity, v);
  if (p.has("points") + p.has("file") + p.has("sine") != 1)
    p.fail("", "give one of 'points', 'file' or 'sine'");
  const double scale = p.real("scale");
  if (p.has("sine")) {
    const Value& sine = p.value("sine");
    const Value* omega = sine.is_map() ? sine.find("omega") : nullptr;
    if (!omega) p.fail("sine", "expected {omega: ..., phase: ...}");
    for (const auto& [k, x] : sine.entries())
      if (k != "omega" && k != "phase")
        throw InputError(sine.key_mark(k), entity,
                         "unknown key '" + k + "' in 'sine' (omega, phase)");
    const Value* phase = sine.find("phase");
    return Curve::harmonic(scale, omega->as_real(entity), phase ? phase->as_real(entity) : 0.0);
  }
  if (p.has("points")) {
    const Value& points = p.value("points");
    if (!points.is_sequence() || points.items().empty())
      p.fail("points", "expected a list of [t, factor] pairs");
    std::vector<double> t, f;
    for (const Value& point : points.items()) {
      const std::vector<double> tf = point.as_reals(entity);
      if (tf.size() != 2) throw InputError(point.mark(), entity, "each point is [t, factor]");
      if (!t.empty() && !(tf[0] > t.back()))
        throw InputError(point.mark(), entity,
                         "time goes back: t = " + point.items()[0].text() + " after " +
                             std::to_string(t.back()));
      t.push_back(tf[0]);
      f.push_back(tf[1] * scale);
    }
    return Curve(std::move(t), std::move(f));
  }
  std::filesystem::path path = p.string("file");
  if (path.is_relative()) path = std::filesystem::path(run_file).parent_path() / path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    p.fail("file", "ground-motion file '" + path.string() + "' is a folder, not a record");
  if (!std::filesystem::is_regular_file(path, ec))
    p.fail("file", "ground-motion file '" + path.string() + "' does not exist");
  return p.string("format") == "peer_at2" ? read_peer_at2(path.string(), scale)
                                          : read_two_column(path.string(), scale);
}

void read_time_history(const Value& analysis, const Model& model, const Registry& registry,
                       RunSettings& s) {
  const bool dynamic = s.type == "dynamic";
  if (const Value* curves = analysis.find("curves")) {
    if (!curves->is_map())
      throw InputError(curves->mark(), "analysis", "'curves' is a map name -> curve");
    for (const auto& [name, v] : curves->entries())
      s.curves.emplace(name, read_curve(name, v, analysis.mark().file));
  }
  if (const Value* t = analysis.find("start_time"))
    s.start_time = t->as_real("analysis.start_time");
  const Value* stages = analysis.find("stages");
  if (!stages || !stages->is_sequence() || stages->items().empty())
    throw InputError(stages ? stages->mark() : analysis.mark(), "analysis",
                     "time-history analysis needs a non-empty list of 'stages' ({end, steps})");
  double previous = s.start_time;
  int number = 1;
  for (const Value& v : stages->items()) {
    const std::string entity = "stage " + std::to_string(number++);
    const ParamSet p = validate(stage_schema(), entity, v);
    Stage stage{p.real("end"), static_cast<int>(p.integer("steps")), v.mark()};
    if (!(stage.end > previous))
      p.fail("end", "must be later than the previous stage's end (or start_time), " +
                        std::to_string(previous));
    previous = stage.end;
    s.stages.push_back(stage);
  }
  for (const VaryingLoad& load : model.varying_loads()) {
    if (!s.curves.count(load.curve)) {
      std::vector<std::string> names;
      for (const auto& [n, c] : s.curves) names.push_back(n);
      const std::string hint = nearest_name(load.curve, names);
      throw InputError(load.mark, "varying load",
                       "curve '" + load.curve + "' is not defined in analysis.curves" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    if (!dynamic && load.kind == VaryingLoad::Kind::acceleration)
      throw InputError(load.mark, "varying load",
                       "support accelerations need analysis type dynamic (time_history is static)");
  }
  for (std::size_t k = 0; k < model.member_load_curves().size(); ++k) {
    const std::string& curve = model.member_load_curves()[k];
    if (s.curves.count(curve)) continue;
    std::vector<std::string> names;
    for (const auto& [n, c] : s.curves) names.push_back(n);
    const std::string hint = nearest_name(curve, names);
    throw InputError(model.member_load_curve_marks()[k], "varying member load",
                     "curve '" + curve + "' is not defined in analysis.curves" +
                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  if (dynamic) {
    const Value* integrator = analysis.find("integrator");
    // Without `integrator:` the integrator its plugin declared the default (newmark).
    const RegistryEntry* by_default = registry.default_of(PluginKind::integrator);
    if (!integrator && !by_default)
      throw InputError(analysis.mark(), "analysis",
                       "no 'integrator' given and no integrator plugin declares itself the "
                       "default: give analysis.integrator {type: ...}");
    const Value fallback = Value::map(
        {{"type", Value::scalar(by_default ? by_default->name : std::string(), analysis.mark())}},
        analysis.mark());
    const Value& spec = integrator ? *integrator : fallback;
    if (!spec.is_map())
      throw InputError(spec.mark(), "analysis.integrator", "expected {type: ...}");
    const Value* type = spec.find("type");
    if (!type) throw InputError(spec.mark(), "analysis.integrator", "'type' is required");
    const std::string& name = type->as_string("analysis.integrator");
    s.integrator.entry = registry.find(PluginKind::integrator, name);
    if (!s.integrator.entry) {
      const std::string hint = nearest_name(name, registry.names(PluginKind::integrator));
      throw InputError(type->mark(), "analysis.integrator",
                       "unknown integrator '" + name + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    s.integrator.params =
        validate(s.integrator.entry->schema(), "integrator '" + name + "'", spec, {"type"});
  } else if (const Value* integrator = analysis.find("integrator")) {
    throw InputError(integrator->mark(), "analysis",
                     "'integrator' is used by dynamic analysis only");
  }
}

/// analysis.solver: {type: <solver name>, ...}; absent: the declared default (the core's
/// `frontal`; with no registry entry at all the Newton iteration uses the frontal solver).
SolverChoice read_solver(const Value& analysis, const Registry& registry) {
  const Value* spec = analysis.find("solver");
  SolverChoice choice;
  if (!spec) {
    choice.entry = registry.default_of(PluginKind::solver);
    if (choice.entry)
      choice.params = validate(choice.entry->schema(), "solver '" + choice.entry->name + "'",
                               Value::map({}, analysis.mark()));
    return choice;
  }
  if (!spec->is_map()) throw InputError(spec->mark(), "analysis.solver", "expected {type: ...}");
  const Value* type = spec->find("type");
  if (!type) throw InputError(spec->mark(), "analysis.solver", "'type' is required");
  const std::string& name = type->as_string("analysis.solver");
  choice.entry = registry.find(PluginKind::solver, name);
  if (!choice.entry) {
    const std::string hint = nearest_name(name, registry.names(PluginKind::solver));
    throw InputError(
        type->mark(), "analysis.solver",
        "unknown solver '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  choice.params = validate(choice.entry->schema(), "solver '" + name + "'", *spec, {"type"});
  return choice;
}

}  // namespace

RunSettings read_run_settings(const Value& root, const Model& model, const Registry& registry) {
  RunSettings s;
  if (const Value* t = root.find("title")) {
    s.title = t->as_string("title");
    reject_control_characters(*t, "title");
  }
  const Value* analysis = root.find("analysis");
  if (!analysis || !analysis->is_map())
    throw InputError(analysis ? analysis->mark() : root.mark(), "analysis",
                     "an 'analysis' map with 'type' is required");
  static const std::vector<std::string> keys{"type",   "phases",     "solution", "integrator",
                                             "curves", "start_time", "stages",   "modes",
                                             "solver", "mass"};
  for (const auto& [k, v] : analysis->entries())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      const std::string hint = nearest_name(k, keys);
      throw InputError(
          analysis->key_mark(k), "analysis",
          "unknown key '" + k + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  const Value* type = analysis->find("type");
  if (!type) throw InputError(analysis->mark(), "analysis", "'type' is required");
  s.type = type->as_string("analysis");
  if (s.type != "static" && s.type != "time_history" && s.type != "dynamic" && s.type != "eigen")
    throw InputError(
        type->mark(), "analysis",
        "unknown analysis type '" + s.type + "' (static, time_history, dynamic, eigen)");
  auto only_for = [&](const char* key, std::initializer_list<const char*> types) {
    const Value* v = analysis->find(key);
    if (!v) return;
    for (const char* t : types)
      if (s.type == t) return;
    throw InputError(analysis->key_mark(key), "analysis",
                     std::string("'") + key + "' is not used by " + s.type + " analysis");
  };
  only_for("phases", {"static"});
  only_for("curves", {"time_history", "dynamic"});
  only_for("stages", {"time_history", "dynamic"});
  only_for("start_time", {"time_history", "dynamic"});
  only_for("integrator", {"dynamic"});
  only_for("modes", {"eigen"});
  only_for("mass", {"dynamic", "eigen"});  // read by the model builder (mass from density)
  const bool proportional = s.type == "static";
  const bool has_reference = model.nominal_loads().force.cwiseAbs().sum() > 0.0 ||
                             model.nominal_loads().displacement.cwiseAbs().sum() > 0.0 ||
                             model.has_member_loads(Model::reference_load_source);
  if (!proportional && has_reference)
    throw InputError(root.key_mark("loads"), "loads",
                     "'reference' loads belong to static proportional loading; in " + s.type +
                         " analysis use 'varying' loads with a curve (and 'initial' loads)");
  if (s.type != "time_history" && s.type != "dynamic" && !model.member_load_curves().empty())
    throw InputError(model.member_load_curve_marks().front(), "varying member load",
                     "varying loads belong to time_history and dynamic analysis");
  if (s.type != "time_history" && s.type != "dynamic" && !model.varying_loads().empty())
    throw InputError(model.varying_loads().front().mark, "varying load",
                     "varying loads need analysis type time_history or dynamic");
  if (proportional) {
    const Value* phases = analysis->find("phases");
    if (!phases || !phases->is_sequence() || phases->items().empty())
      throw InputError(phases ? phases->mark() : analysis->mark(), "analysis",
                       "static analysis needs a non-empty list of 'phases'");
    int number = 1;
    for (const Value& v : phases->items()) s.phases.push_back(read_phase(v, number++, model));
  } else if (s.type == "eigen") {
    const Value* modes = analysis->find("modes");
    const long count = modes ? modes->as_integer("analysis.modes") : 3;
    if (count < 1 || count > max_modes)
      throw InputError(modes->mark(), "analysis",
                       "'modes' must be between 1 and " + std::to_string(max_modes) + ", found " +
                           modes->text());
    s.modes = static_cast<int>(count);
  } else {
    read_time_history(*analysis, model, registry, s);
  }
  const Value* solution = analysis->find("solution");
  s.solution = read_solution(solution ? *solution : Value::map({}, analysis->mark()));
  s.solution.solver = read_solver(*analysis, registry);
  s.output = read_output(root.find("output"), model, s.type);
  return s;
}

}  // namespace chord
