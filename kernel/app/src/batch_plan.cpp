#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <chord/app/batch_plan.hpp>
#include <chord/app/model_builder.hpp>
#include <chord/app/record_files.hpp>
#include <chord/app/response_spectrum.hpp>
#include <chord/app/run_analysis.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/app/yaml_reader.hpp>
#include <chord/params.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <optional>

namespace chord {
namespace fs = std::filesystem;

double SampleStream::uniform() {
  // 53 random bits, shifted half a unit so that 0 and 1 never occur.
  return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
}

double SampleStream::normal() {
  // Box–Muller, one variate per pair of uniforms (no cached second variate: simpler state).
  const double u1 = uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Value with_value_at(const Value& node, const std::vector<std::string>& path, const Value& leaf,
                    const SourceMark& where) {
  std::string joined;
  for (const std::string& p : path) joined += (joined.empty() ? "" : ".") + p;
  const std::function<Value(const Value&, std::size_t)> replace = [&](const Value& v,
                                                                      std::size_t i) -> Value {
    if (i == path.size()) return leaf;
    const std::string& key = path[i];
    if (v.is_map()) {
      std::vector<std::pair<std::string, Value>> entries = v.entries();
      std::vector<SourceMark> marks;
      bool found = false;
      for (auto& [k, child] : entries) {
        marks.push_back(v.key_mark(k));
        if (k == key) {
          child = replace(child, i + 1);
          found = true;
        }
      }
      if (!found) {
        if (i + 1 != path.size())
          throw InputError(where, "parameter '" + joined + "'",
                           "the base run file has no '" + key + "' there");
        entries.emplace_back(key, leaf);
        marks.push_back(where);
      }
      return Value::map(std::move(entries), v.mark(), std::move(marks));
    }
    if (v.is_sequence()) {
      char* end = nullptr;
      const long index = std::strtol(key.c_str(), &end, 10);
      if (key.empty() || *end != '\0' || index < 0 ||
          static_cast<std::size_t>(index) >= v.items().size())
        throw InputError(where, "parameter '" + joined + "'",
                         "'" + key + "' is not an index of the list at " + v.mark().str() +
                             " (0 to " + std::to_string(v.items().size()) + " - 1)");
      std::vector<Value> items = v.items();
      items[static_cast<std::size_t>(index)] =
          replace(items[static_cast<std::size_t>(index)], i + 1);
      return Value::sequence(std::move(items), v.mark());
    }
    throw InputError(
        where, "parameter '" + joined + "'",
        "the base run file has a single value, not a map or list, before '" + key + "'");
  };
  return replace(node, 0);
}

Value run_file_of(const BatchPlan& plan, const PlannedRun& run) {
  Value root = plan.base;
  for (const Override& o : run.overrides)
    root = with_value_at(root, o.path, o.value, o.value.mark());
  return root;
}

namespace {

std::string format_number(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", x);
  return buffer;
}

std::vector<std::string> split_path(const std::string& text, const SourceMark& mark) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text + ".") {
    if (c != '.') {
      part += c;
      continue;
    }
    if (part.empty())
      throw InputError(mark, "parameter '" + text + "'", "a path is names separated by dots");
    parts.push_back(part);
    part.clear();
  }
  return parts;
}

/// File-name-safe label text.
std::string safe(const std::string& text) {
  std::string out;
  for (char c : text)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
            c == '=')
               ? c
               : '_';
  return out;
}

const ParamSchema& plan_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.required("base", ParamType::string, "the base run file, relative to the plan");
    p.optional("title", ParamType::string, "", "a title for the batch");
    p.optional_no_default(
        "out", ParamType::string,
        "results folder, relative to the working directory (default results/<plan "
        "stem>; --out overrides)");
    p.optional_no_default("ground_motions", ParamType::any,
                          "{curve, files | glob}: the records a curve of the base file takes");
    p.optional_no_default("intensity", ParamType::any,
                          "{measure: scale | pga, levels}: the intensity ladder of each record");
    p.optional_no_default("parameters", ParamType::any,
                          "run-file path -> list of values (a grid of every combination)");
    p.optional_no_default("samples", ParamType::any,
                          "{count, seed, parameters: path -> {distribution, ...}}");
    p.optional_no_default("outputs", ParamType::any, "the quantities kept from each run");
    p.optional_no_default("stop", ParamType::any,
                          "{on_status, output, above}: stop a record's ladder at collapse");
    return p;
  }();
  return s;
}

const ParamSchema& ground_motion_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.required("curve", ParamType::string, "the curve of analysis.curves the records replace");
    p.optional_no_default("files", ParamType::any, "list of record files, relative to the plan");
    p.optional_no_default("glob", ParamType::string,
                          "a folder and file pattern relative to the plan, e.g. gm/*.AT2");
    return p;
  }();
  return s;
}

const ParamSchema& intensity_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.optional("measure", ParamType::string, "scale",
               "scale (levels are factors on the record), pga (target peak ground "
               "accelerations) or sa (target 5 %-damped pseudo-spectral accelerations Sa(T)), "
               "both in the record's units (g for AT2 records)")
        .allowed({"scale", "pga", "sa"});
    p.required("levels", ParamType::reals, "the intensity levels, in increasing order");
    p.optional_no_default("period", ParamType::real, "sa: the period T (e.g. the first mode's)")
        .positive();
    p.optional("damping", ParamType::real, "0.05", "sa: the damping ratio").range(0.0, 1.0);
    p.optional_no_default("up_to", ParamType::real,
                          "measure the record over its first up_to seconds only (a run "
                          "truncated at that time)")
        .positive();
    return p;
  }();
  return s;
}

const ParamSchema& samples_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.required("count", ParamType::integer, "number of samples").positive();
    p.optional("seed", ParamType::integer, "1", "seed of the random numbers");
    p.required("parameters", ParamType::any, "run-file path -> {distribution, ...}");
    return p;
  }();
  return s;
}

const ParamSchema& distribution_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.required("distribution", ParamType::string, "normal, lognormal or uniform")
        .allowed({"normal", "lognormal", "uniform"});
    p.optional_no_default("mean", ParamType::real, "normal: mean");
    p.optional_no_default("std", ParamType::real, "normal: standard deviation");
    p.optional_no_default("median", ParamType::real, "lognormal: median");
    p.optional_no_default("dispersion", ParamType::real,
                          "lognormal: standard deviation of the logarithm");
    p.optional_no_default("low", ParamType::real, "uniform: lower bound");
    p.optional_no_default("high", ParamType::real, "uniform: upper bound");
    return p;
  }();
  return s;
}

const ParamSchema& kept_output_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.required("name", ParamType::string, "column name in results.csv");
    p.required("track", ParamType::string, "a tracked column of the base run (history.csv)");
    p.optional_no_default("minus", ParamType::string, "another tracked column subtracted first");
    p.optional("divide_by", ParamType::real, "1.0", "divisor (e.g. a storey height)").positive();
    p.optional("of", ParamType::string, "max_abs", "max_abs, max, min or final")
        .allowed({"max_abs", "max", "min", "final"});
    return p;
  }();
  return s;
}

const ParamSchema& stop_schema() {
  static const ParamSchema s = [] {
    ParamSchema p;
    p.optional_no_default("on_status", ParamType::any,
                          "run statuses that count as collapse (default [stopped])");
    p.optional_no_default("output", ParamType::string, "a kept output with a collapse limit");
    p.optional_no_default("above", ParamType::real, "collapse when that output exceeds this");
    return p;
  }();
  return s;
}

struct Record {
  std::string label;
  std::string path;      // absolute
  double measure = 0.0;  // the record's intensity measure (scale 1)
  SourceMark mark;
};

std::vector<Record> read_records(const ParamSet& g, const fs::path& plan_dir) {
  std::vector<Record> records;
  if (g.has("files") == g.has("glob")) g.fail("", "give one of 'files' or 'glob'");
  if (g.has("files")) {
    const Value& files = g.value("files");
    if (!files.is_sequence() || files.items().empty())
      g.fail("files", "expected a list of record files");
    for (const Value& f : files.items()) {
      fs::path p = f.as_string("ground_motions");
      if (p.is_relative()) p = plan_dir / p;
      if (!fs::is_regular_file(p))
        throw InputError(f.mark(), "ground_motions", "no such file: " + p.string());
      records.push_back(
          {p.stem().string(), fs::absolute(p).lexically_normal().string(), 0.0, f.mark()});
    }
    return records;
  }
  fs::path pattern = g.string("glob");
  if (pattern.is_relative()) pattern = plan_dir / pattern;
  const fs::path folder = pattern.parent_path().empty() ? fs::path(".") : pattern.parent_path();
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() &&
        fnmatch(pattern.filename().c_str(), entry.path().filename().c_str(), 0) == 0)
      found.push_back(entry.path());
  if (ec) g.fail("glob", "cannot read the folder " + folder.string() + ": " + ec.message());
  if (found.empty()) g.fail("glob", "no file matches " + pattern.string());
  std::sort(found.begin(), found.end());
  for (const fs::path& p : found)
    records.push_back(
        {p.stem().string(), fs::absolute(p).lexically_normal().string(), 0.0, g.mark("glob")});
  return records;
}

/// A dimension of the plan: per value, the overrides, the table columns and the id label.
struct Level {
  std::vector<Override> overrides;
  std::vector<std::string> columns;
  std::string label;
  double intensity = 0.0;
};
using Dimension = std::vector<Level>;

}  // namespace

BatchPlan read_batch_plan(const std::string& path, PluginLibraries& libraries, Registry& registry) {
  BatchPlan plan;
  plan.file = path;
  const Value root = read_yaml_file(path);
  const ParamSet p = validate(plan_schema(), "batch plan", root);
  const fs::path plan_dir = fs::path(path).parent_path();
  plan.title = p.string("title");
  if (p.has("out")) plan.out = p.string("out");  // like output.directory: from the working dir
  fs::path base = p.string("base");
  if (base.is_relative()) base = plan_dir / base;
  plan.base_file = base.string();
  try {
    plan.base = read_yaml_file(plan.base_file);
  } catch (const InputError& e) {
    if (e.mark().line == 0) p.fail("base", "cannot read the base run file " + plan.base_file);
    throw;
  }
  load_run_file_plugins(plan.base, plan.base_file, libraries, registry);
  std::vector<std::string> track_names;
  {
    const Model model = build_model(plan.base, registry);
    const RunSettings settings = read_run_settings(plan.base, model, registry);
    for (const Track& t : settings.output.track) track_names.push_back(t.name);
  }

  std::vector<Dimension> dimensions;  // outer to inner
  std::vector<std::string> dimension_names;

  // Ground motions: each record replaces the file of one curve of the base run file.
  std::string curve;
  double base_scale = 1.0;
  std::vector<Record> records;
  if (p.has("ground_motions")) {
    const ParamSet g =
        validate(ground_motion_schema(), "ground_motions", p.value("ground_motions"));
    curve = g.string("curve");
    const Value* curves = plan.base.find("analysis");
    curves = curves ? curves->find("curves") : nullptr;
    const Value* c = curves ? curves->find(curve) : nullptr;
    if (!c || !c->is_map())
      g.fail("curve", "the base run file has no curve '" + curve + "' in analysis.curves");
    const Value* scale = c->find("scale");
    if (scale) base_scale = scale->as_real("curve '" + curve + "'");
    const Value* format = c->find("format");
    const bool at2 = !format || format->as_string("curve") == "peer_at2";
    records = read_records(g, plan_dir);
    std::optional<ParamSet> in;
    if (p.has("intensity")) in = validate(intensity_schema(), "intensity", p.value("intensity"));
    Dimension d;
    for (Record& r : records) {
      if (in && in->string("measure") != "scale") {
        const Curve record = at2 ? read_peer_at2(r.path, 1.0) : read_two_column(r.path, 1.0);
        const double until = in->has("up_to") ? in->real("up_to") : 0.0;
        if (in->string("measure") == "pga") r.measure = peak_ground_acceleration(record, until);
        if (in->string("measure") == "sa") {
          if (!in->has("period")) in->fail("period", "measure sa needs the period");
          const std::unique_ptr<TimeIntegrator> integrator =
              default_integrator(registry, in->mark("measure"), "intensity");
          r.measure = spectral_acceleration(record, in->real("period"), in->real("damping"),
                                            *integrator, until);
        }
        if (!(r.measure > 0.0))
          throw InputError(r.mark, "ground_motions",
                           "the record " + r.path + " has a zero " + in->string("measure"));
      }
      Level level;
      level.overrides.push_back(
          {{"analysis", "curves", curve, "file"}, Value::scalar(r.path, r.mark)});
      level.columns.push_back(r.label);
      level.label = r.label;
      d.push_back(std::move(level));
    }
    dimensions.push_back(std::move(d));
    plan.columns.push_back("record");
    dimension_names.push_back("record");
  }

  // Run-file parameters by path: every combination of the lists, in plan order.
  if (p.has("parameters")) {
    const Value& params = p.value("parameters");
    if (!params.is_map()) p.fail("parameters", "expected a map of run-file path -> values");
    for (const auto& [key, values] : params.entries()) {
      const SourceMark mark = params.key_mark(key);
      const std::vector<std::string> parts = split_path(key, mark);
      std::vector<Value> items = values.is_sequence() ? values.items() : std::vector<Value>{values};
      if (items.empty()) throw InputError(mark, "parameter '" + key + "'", "no values");
      Dimension d;
      for (const Value& item : items) {
        if (!item.is_scalar())
          throw InputError(item.mark(), "parameter '" + key + "'", "expected single values");
        with_value_at(plan.base, parts, item, item.mark());  // the path exists
        d.push_back({{{parts, item}}, {item.text()}, safe(key + "=" + item.text()), 0.0});
      }
      dimensions.push_back(std::move(d));
      plan.columns.push_back(key);
    }
  }

  // Random samples: drawn in order sample by sample, parameter by parameter, from one seed.
  if (p.has("samples")) {
    const ParamSet s = validate(samples_schema(), "samples", p.value("samples"));
    const Value& params = s.value("parameters");
    if (!params.is_map() || params.entries().empty())
      s.fail("parameters", "expected a map of run-file path -> {distribution, ...}");
    struct Sampled {
      std::vector<std::string> path;
      std::string kind;
      double a = 0.0, b = 0.0;
      SourceMark mark;
    };
    std::vector<Sampled> sampled;
    plan.columns.push_back("sample");
    for (const auto& [key, spec] : params.entries()) {
      const SourceMark mark = params.key_mark(key);
      const ParamSet d = validate(distribution_schema(), "sampled parameter '" + key + "'", spec);
      Sampled x{split_path(key, mark), d.string("distribution"), 0.0, 0.0, mark};
      auto need = [&](const char* a, const char* b) {
        if (!d.has(a) || !d.has(b)) d.fail("", x.kind + " needs '" + a + "' and '" + b + "'");
        x.a = d.real(a);
        x.b = d.real(b);
      };
      if (x.kind == "normal") need("mean", "std");
      if (x.kind == "lognormal") need("median", "dispersion");
      if (x.kind == "uniform") need("low", "high");
      if (x.kind == "lognormal" && x.a <= 0.0) d.fail("median", "must be > 0");
      if (x.kind != "uniform" && x.b < 0.0) d.fail("", "the spread must be >= 0");
      if (x.kind == "uniform" && x.b < x.a) d.fail("high", "must not be below 'low'");
      with_value_at(plan.base, x.path, Value::scalar("0", mark), mark);  // the path exists
      sampled.push_back(std::move(x));
      plan.columns.push_back(key);
    }
    SampleStream stream(static_cast<unsigned long long>(s.integer("seed")));
    Dimension d;
    for (long i = 1; i <= s.integer("count"); ++i) {
      Level level;
      level.columns.push_back(std::to_string(i));
      level.label = "sample=" + std::to_string(i);
      for (const Sampled& x : sampled) {
        double value = 0.0;
        if (x.kind == "normal") value = x.a + x.b * stream.normal();
        if (x.kind == "lognormal") value = x.a * std::exp(x.b * stream.normal());
        if (x.kind == "uniform") value = x.a + (x.b - x.a) * stream.uniform();
        const std::string text = format_number(value);
        level.overrides.push_back({x.path, Value::scalar(text, x.mark)});
        level.columns.push_back(text);
      }
      d.push_back(std::move(level));
    }
    dimensions.push_back(std::move(d));
  }

  // The intensity ladder (innermost, so a record's levels are consecutive runs).
  if (p.has("intensity")) {
    const ParamSet in = validate(intensity_schema(), "intensity", p.value("intensity"));
    if (records.empty()) in.fail("", "an intensity ladder needs ground_motions");
    plan.has_intensity = true;
    plan.intensity_measure = in.string("measure");
    const std::vector<double> levels = in.reals("levels");
    const Value& texts = in.value("levels");
    for (std::size_t i = 0; i < levels.size(); ++i) {
      if (levels[i] <= 0.0) in.fail("levels", "levels must be > 0");
      if (i && levels[i] <= levels[i - 1]) in.fail("levels", "levels must increase");
    }
    plan.columns.push_back("intensity");
    plan.columns.push_back("scale");
    // The scale depends on the record, so this dimension is expanded per record below.
    Dimension d;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const std::string text = texts.is_sequence() ? texts.items()[i].text() : texts.text();
      d.push_back({{}, {text}, safe(plan.intensity_measure + "=" + text), levels[i]});
    }
    dimensions.push_back(std::move(d));
  }

  // Kept outputs.
  if (p.has("outputs")) {
    const Value& outs = p.value("outputs");
    if (!outs.is_sequence()) p.fail("outputs", "expected a list of {name, track, ...}");
    for (const Value& o : outs.items()) {
      const ParamSet q = validate(kept_output_schema(), "output", o);
      KeptOutput k{q.string("name"),    q.string("track"), q.has("minus") ? q.string("minus") : "",
                   q.real("divide_by"), q.string("of"),    o.mark()};
      for (const std::string* t : {&k.track, &k.minus})
        if (!t->empty() &&
            std::find(track_names.begin(), track_names.end(), *t) == track_names.end()) {
          const std::string near = nearest_name(*t, track_names);
          q.fail(t == &k.track ? "track" : "minus",
                 "the base run tracks no column '" + *t + "'" +
                     (near.empty() ? "" : " (did you mean '" + near + "'?)"));
        }
      for (const KeptOutput& other : plan.outputs)
        if (other.name == k.name) q.fail("name", "output '" + k.name + "' is given twice");
      plan.outputs.push_back(std::move(k));
    }
  }

  // Stopping rule.
  if (p.has("stop")) {
    const ParamSet s = validate(stop_schema(), "stop", p.value("stop"));
    if (!plan.has_intensity) s.fail("", "a stopping rule needs an intensity ladder");
    plan.stop.active = true;
    plan.stop.on_status = {"stopped"};
    if (s.has("on_status")) {
      plan.stop.on_status.clear();
      const Value& v = s.value("on_status");
      for (const Value& item : v.is_sequence() ? v.items() : std::vector<Value>{v}) {
        const std::string& st = item.as_string("stop");
        if (st != "stopped" && st != "failed")
          throw InputError(item.mark(), "stop", "on_status takes stopped and failed");
        plan.stop.on_status.push_back(st);
      }
    }
    if (s.has("output") != s.has("above")) s.fail("", "give 'output' and 'above' together");
    if (s.has("output")) {
      for (std::size_t i = 0; i < plan.outputs.size(); ++i)
        if (plan.outputs[i].name == s.string("output")) plan.stop.output = static_cast<int>(i);
      if (plan.stop.output < 0)
        s.fail("output", "no kept output is named '" + s.string("output") + "'");
      plan.stop.above = s.real("above");
    }
  }

  // Expand: the cartesian product, outer dimension first.
  std::vector<std::size_t> index(dimensions.size(), 0);
  std::map<std::string, std::size_t> ids;
  std::map<std::string, int> chain_of;
  const std::size_t ladder = plan.has_intensity ? dimensions.size() - 1 : dimensions.size();
  for (bool more = true; more;) {
    PlannedRun run;
    std::string chain_label;
    for (std::size_t k = 0; k < dimensions.size(); ++k) {
      const Level& level = dimensions[k][index[k]];
      run.overrides.insert(run.overrides.end(), level.overrides.begin(), level.overrides.end());
      run.columns.insert(run.columns.end(), level.columns.begin(), level.columns.end());
      run.id += (run.id.empty() ? "" : "_") + level.label;
      if (k < ladder) chain_label += (chain_label.empty() ? "" : "_") + level.label;
      if (plan.has_intensity && k == ladder) {
        const Record& r = records[index[0]];
        const double factor =
            plan.intensity_measure == "scale" ? level.intensity : level.intensity / r.measure;
        run.intensity = level.intensity;
        run.columns.push_back(format_number(factor));
        run.overrides.push_back({{"analysis", "curves", curve, "scale"},
                                 Value::scalar(format_number(base_scale * factor), r.mark)});
      }
    }
    if (run.id.empty()) run.id = "base";
    if (const auto [at, fresh] = ids.emplace(run.id, plan.runs.size()); !fresh)
      throw InputError(SourceMark{path, 0, 0}, "batch plan",
                       "two runs would have the same id '" + run.id + "' (runs " +
                           std::to_string(at->second + 1) + " and " +
                           std::to_string(plan.runs.size() + 1) + ")");
    const std::string key = plan.has_intensity ? chain_label : run.id;
    const auto [c, fresh_chain] = chain_of.emplace(key, static_cast<int>(plan.chains.size()));
    if (fresh_chain) {
      plan.chains.emplace_back();
      plan.chain_labels.push_back(chain_label.empty() ? run.id : chain_label);
    }
    run.chain = c->second;
    plan.chains[static_cast<std::size_t>(run.chain)].push_back(static_cast<int>(plan.runs.size()));
    plan.runs.push_back(std::move(run));
    more = false;
    for (std::size_t k = dimensions.size(); k-- > 0;) {
      if (++index[k] < dimensions[k].size()) {
        more = true;
        break;
      }
      index[k] = 0;
    }
  }
  return plan;
}

}  // namespace chord
