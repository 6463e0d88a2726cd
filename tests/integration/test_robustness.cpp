// Robustness (issue 11, docs/robustness.md): every kind of broken input gives exit 2 and one
// message with file:line:column and the entity; numerical failure and plugin faults during
// the analysis stop the run cleanly (status `stopped`, the reason in summary.json, every
// converged step kept in history.csv).

#include <gtest/gtest.h>

#include <fstream>

#include "run_chord.hpp"

using namespace chord_test;

namespace {

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// A correct 2D cantilever (static); each case breaks one thing.
const char* const cantilever = R"(title: cantilever
dimension: 2
sections:
  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}
nodes:
  1: [0, 0]
  2: [100, 0]
  3: [200, 0]
elements:
  - {id: 1, type: elastic_beam, section: bar, nodes: [1, 2]}
  - {id: 2, type: elastic_beam, section: bar, nodes: [2, 3]}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 3, dof: uy, force: -1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 2}
  solution: {tolerance: 1.0e-6, iterations: 10}
)";

// A correct 3D member, for orientation vectors.
const char* const member_3d = R"(dimension: 3
sections:
  bar: {type: elastic, E: 200000.0, G: 80000.0, A: 100.0, Iy: 1000.0, Iz: 1000.0, J: 500.0}
nodes:
  1: [0, 0, 0]
  2: [100, 0, 0]
elements:
  - {id: 1, type: elastic_beam, section: bar, nodes: [1, 2], orientation: [0, 1, 0]}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 2, dof: uy, force: -1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
)";

// A correct time-history run with a curve.
const char* const time_history = R"(dimension: 2
sections:
  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}
nodes:
  1: [0, 0]
  2: [100, 0]
elements:
  - {id: 1, type: elastic_beam, section: bar, nodes: [1, 2]}
restraints:
  - {node: 1, dofs: all}
loads:
  varying:
    - {node: 2, dof: uy, force: -1.0, curve: ramp}
analysis:
  type: time_history
  curves:
    ramp: {points: [[0, 0], [1, 1], [2, 0.5]]}
  stages:
    - {end: 2.0, steps: 4}
)";

struct Broken {
  const char* name;   ///< file name (and test label)
  std::string text;   ///< the run file
  const char* place;  ///< expected "line:column" (after the file name)
  const char* words;  ///< expected part of the message (the entity or the fault)
};

std::vector<Broken> broken_run_files() {
  const std::string c = cantilever;
  return {
      {"zero_steps", replace(c, "steps: 2", "steps: 0"), ":20:", "'steps' must be >= 1"},
      {"absurd_steps", replace(c, "steps: 2", "steps: 1000000000"),
       ":20:", "'steps' must be <= 1e+07"},
      {"overflowing_steps", replace(c, "steps: 2", "steps: 99999999999999"),
       ":20:", "'steps' must be <="},
      {"negative_tolerance", replace(c, "tolerance: 1.0e-6", "tolerance: -1.0e-6"),
       ":21:", "'tolerance' must be > 0"},
      {"zero_iterations", replace(c, "iterations: 10", "iterations: 0"),
       ":21:", "'iterations' must be >= 1"},
      {"absurd_iterations", replace(c, "iterations: 10", "iterations: 1000000000"),
       ":21:", "'iterations' must be <= 10000"},
      {"zero_modulus", replace(c, "E: 200000.0", "E: 0"), ":4:", "section 'bar'"},
      {"zero_length", replace(c, "  3: [200, 0]", "  3: [100, 0]"),
       ":11:", "element 2 (elastic_beam): zero length: nodes 2 and 3 coincide"},
      {"same_node_twice", replace(c, "nodes: [2, 3]", "nodes: [2, 2]"),
       ":11:", "the same node is given twice"},
      {"duplicate_element_id", replace(c, "{id: 2, type", "{id: 1, type"),
       ":11:", "element 1: element id given twice"},
      {"duplicate_node_id", replace(c, "  3: [200, 0]", "  2: [200, 0]"), ":8:3",
       "key '2' is given twice"},
      {"missing_node", replace(c, "nodes: [2, 3]", "nodes: [2, 4]"),
       ":11:", "node 4 does not exist"},
      {"missing_section", replace(c, "section: bar, nodes: [2", "section: rod, nodes: [2"),
       ":11:", "section 'rod' is not defined"},
      {"restraint_on_missing_node", replace(c, "{node: 1, dofs: all}", "{node: 9, dofs: all}"),
       ":13:", "node 9 does not exist"},
      {"load_on_restrained_freedom", replace(c, "{node: 3, dof: uy", "{node: 1, dof: uy"),
       ":16:", "reference load on node 1 uy"},
      {"unknown_freedom", replace(c, "dof: uy", "dof: uw"), ":16:", "unknown freedom 'uw'"},
      {"wrong_coordinate_count", replace(c, "  3: [200, 0]", "  3: [200, 0, 0]"), ":8:6",
       "node 3: expected 2 coordinates"},
      {"not_a_number", replace(c, "A: 100.0", "A: lots"), ":4:", "section 'bar'"},
      {"zero_increment", replace(c, "increment: 1.0", "increment: 0"), ":20:", "must not be zero"},
      {"displacement_control_on_restrained",
       replace(c, "{control: load, increment: 1.0, steps: 2}",
               "{control: displacement, node: 1, dof: uy, increment: 1.0, steps: 2}"),
       ":20:", "the controlled freedom is restrained"},
      {"yaml_alias_bomb",
       replace(c, "title: cantilever",
               "title: &a [x, x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, "
               "*a, *a]\nc: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, "
               "*c, *c, *c, *c, *c, *c]\ne: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: &f "
               "[*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\ng: &g [*f, *f, *f, *f, *f, *f, *f, *f, "
               "*f, *f]\nh: [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g]"),
       ":", "more than 20000000 values"},
      {"absurd_modes",
       replace(replace(c, "loads:\n  reference:\n    - {node: 3, dof: uy, force: -1.0}\n", ""),
               "  type: static\n  phases:\n    - {control: load, increment: 1.0, steps: 2}",
               "  type: eigen\n  modes: 1000000000"),
       ":16:", "'modes' must be between 1 and 10000"},
      {"orientation_parallel",
       replace(member_3d, "orientation: [0, 1, 0]", "orientation: [2, 0, 0]"),
       ":8:", "element 1 (elastic_beam)"},
      {"orientation_zero", replace(member_3d, "orientation: [0, 1, 0]", "orientation: [0, 0, 0]"),
       ":8:", "element 1 (elastic_beam)"},
      {"curve_time_goes_back", replace(time_history, "[2, 0.5]", "[0.5, 0.5]"),
       ":17:", "time goes back"},
      {"curve_missing", replace(time_history, "curve: ramp}", "curve: rump}"),
       ":13:", "did you mean 'ramp'"},
      {"stage_end_goes_back",
       replace(time_history, "- {end: 2.0, steps: 4}",
               "- {end: 2.0, steps: 4}\n    - {end: 1.0, steps: 4}"),
       ":20:", "stage 2"},
      {"stage_zero_steps", replace(time_history, "steps: 4", "steps: 0"), ":19:", "stage 1"},
      {"stage_absurd_steps", replace(time_history, "steps: 4", "steps: 1000000000"),
       ":19:", "'steps' must be <= 1e+07"},
      {"unknown_solver",
       replace(c, "  solution: {tolerance: 1.0e-6, iterations: 10}\n",
               "  solution: {tolerance: 1.0e-6, iterations: 10}\n  solver: {type: sprase}\n"),
       ":22:18", "unknown solver 'sprase' (did you mean 'sparse'?)"},
      {"zero_threads", replace(c, "iterations: 10}", "iterations: 10, threads: 0}"), ":21:58",
       "'threads' must be >= 1"},
      {"absurd_threads", replace(c, "iterations: 10}", "iterations: 10, threads: 100000}"),
       ":21:58", "'threads' must be <= 256"},
      {"negative_max_norm", replace(c, "iterations: 10}", "iterations: 10, max_norm: -1}"),
       ":21:59", "'max_norm' must be > 0"},
      {"unknown_element_parameter", replace(c, "nodes: [1, 2]}", "nodes: [1, 2], colour: red}"),
       ":10:62", "element 1 (elastic_beam): unknown key 'colour'"},
      {"negative_area", replace(c, "A: 100.0", "A: -100.0"), ":4:40",
       "section 'bar': 'A' must be > 0"},
      {"unknown_control", replace(c, "control: load", "control: lode"), ":20:17",
       "did you mean 'load'?"},
      {"negative_steps", replace(c, "steps: 2", "steps: -3"), ":20:46",
       "phase 1: 'steps' must be >= 1"},
      {"bad_dimension", replace(c, "dimension: 2", "dimension: 4"), ":2:12",
       "must be 2 (plane) or 3 (space)"},
      {"element_without_nodes", replace(c, "section: bar, nodes: [2, 3]}", "section: bar}"),
       ":11:5", "element 2 (elastic_beam): 'nodes' is required"},
      {"unknown_restraint_freedom", replace(c, "dofs: all", "dofs: alll"), ":13:21",
       "unknown freedom 'alll'"},
      {"node_id_not_a_number", replace(c, "nodes: [2, 3]", "nodes: [2, x]"), ":11:58",
       "expected an integer, found 'x'"},
      {"unknown_load_key", replace(c, "force: -1.0}", "force: -1.0, torque: 2}"), ":16:39",
       "reference load: unknown key 'torque'"},
      {"unknown_analysis_type", replace(c, "type: static", "type: statik"), ":18:9",
       "unknown analysis type 'statik'"},
      // Issue 20.
      {"duplicate_node_leading_zero", replace(c, "  3: [200, 0]", "  3: [200, 0]\n  03: [300, 0]"),
       ":9:7", "node 3: node id given twice: '03' here and at "},
      {"duplicate_node_plus_sign", replace(c, "  3: [200, 0]", "  3: [200, 0]\n  +2: [300, 0]"),
       ":9:7", "node id given twice: '+2' here and at "},
      {"element_id_overflow",
       replace(c, "  - {id: 2, type: elastic_beam, section: bar, nodes: [2, 3]}",
               "  - {id: 9223372036854775807, type: elastic_beam, section: bar, nodes: [2, 3]}\n"
               "  - {type: elastic_beam, section: bar, connect: [[1, 3]]}"),
       ":11:10", "would take ids beyond 9223372036854775807"},
      {"control_character_in_title", replace(c, "title: cantilever", "title: \"canti\\nlever\""),
       ":1:8", "title: control character 0x0a at character 6"},
      {"control_character_in_directory",
       c + "output: {directory: \"out\\nsystem(\\\"touch X\\\")\\nx\"}\n", ":22:21",
       "output.directory: control character 0x0a"},
      {"two_documents", c + "---\ntitle: second\n", ":22:1", "a second YAML document"},
      {"merge_key",
       replace(c, "  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}",
               "  base: &base {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}\n"
               "  bar: {<<: *base, A: 200.0}"),
       ":5:9", "merge keys ('<<: *anchor') are not supported"},
      {"tiny_member", replace(c, "  3: [200, 0]", "  3: [100.000000001, 0]"),
       ":11:", "is less than 1e-8 of the model's size"},
      {"huge_coordinate", replace(c, "  3: [200, 0]", "  3: [1e308, 0]"), ":8:6",
       "node 3: coordinate 1e308 is beyond the limit of 1e12"},
      {"record_is_a_folder",
       replace(time_history, "ramp: {points: [[0, 0], [1, 1], [2, 0.5]]}",
               "ramp: {file: ., format: two_column}"),
       ":17:", "is a folder, not a record"},
      {"automatic_without_reference_load",
       replace(replace(c, "loads:\n  reference:\n    - {node: 3, dof: uy, force: -1.0}\n", ""),
               "{control: load, increment: 1.0, steps: 2}",
               "{control: automatic, stop: [{load_factor: {between: [-1, 1]}}]}"),
       ":17:", "automatic control follows the reference loads (loads.reference)"},
      {"eigen_without_mass",
       replace(replace(c, "loads:\n  reference:\n    - {node: 3, dof: uy, force: -1.0}\n", ""),
               "  type: static\n  phases:\n    - {control: load, increment: 1.0, steps: 2}",
               "  type: eigen\n  modes: 2"),
       ":15:9", "eigen analysis: no element gives mass at a free freedom"},
      {"latin1_title", replace(c, "title: cantilever", "title: poutre en b\xe9ton"), ":1:19",
       "not UTF-8 text (byte 0xE9)"},
  };
}

/// The run file with a ground-motion curve `ground` read from FILE (relative to the run file).
std::string ground_motion_run(const std::string& file, const std::string& format) {
  return replace(time_history, "ramp: {points: [[0, 0], [1, 1], [2, 0.5]]}",
                 "ramp: {file: " + file + ", format: " + format + "}");
}

struct BrokenRecord {
  const char* name;
  const char* format;
  std::string text;
  const char* place;  ///< in the record file
  const char* words;
};

std::vector<BrokenRecord> broken_records() {
  const std::string header = "title\nunits\n\nNPTS=    4, DT=   .01000 SEC\n";
  return {
      {"at2_no_header", "peer_at2", "title\nunits\n\nPOINTS 4 STEP .01\n0.1 0.2 0.3 0.4\n", ":4:1",
       "not a PEER AT2 record"},
      {"at2_too_few", "peer_at2", header + "0.1 0.2 0.3\n", ":5:1",
       "the header says NPTS = 4 but the file has 3 values"},
      {"at2_too_many", "peer_at2", header + "0.1 0.2 0.3 0.4\n0.5\n", ":6:1",
       "more values than NPTS = 4"},
      {"at2_not_a_number", "peer_at2", header + "0.1 0.2 x0.3 0.4\n", ":5:1",
       "'x0.3' is not a number"},
      {"at2_zero_dt", "peer_at2", "t\nu\n\nNPTS= 4, DT= 0.0\n0.1 0.2 0.3 0.4\n", ":4:1",
       "DT positive"},
      {"at2_absurd_count", "peer_at2", "t\nu\n\nNPTS= 1000000000, DT= 0.01\n0.1\n", ":4:1",
       "more than the limit of 10000000 points"},
      {"two_column_time_back", "two_column", "0 0\n0.1 1\n0.05 2\n", ":3:1", "time goes back"},
      {"two_column_one_number", "two_column", "0 0\n0.1\n", ":2:1", "expected two finite numbers"},
      {"two_column_one_point", "two_column", "# only\n0 0\n", ":2:1", "fewer than two points"},
      {"two_column_three_columns", "two_column", "0 0 5\n0.1 1 6\n", ":1:1",
       "a third column ('5')"},
  };
}

}  // namespace

TEST(Robustness, EveryBrokenRunFileIsBadInputWithPlaceAndEntity) {
  for (const char* good : {cantilever, member_3d, time_history}) {
    const RunResult r = run_chord("check '" + write_file("robust_good.yaml", good) + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;  // the unbroken files pass
  }
  const auto cases = broken_run_files();
  EXPECT_GE(cases.size(), 40u);  // issue 11: a corpus of at least 40
  for (const Broken& b : cases) {
    const std::string file = std::string("robust_") + b.name + ".yaml";
    const RunResult r = run_chord("check '" + write_file(file, b.text) + "'");
    EXPECT_EQ(r.exit_code, 2) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find(file + b.place), std::string::npos) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find(b.words), std::string::npos) << b.name << "\n" << r.output;
    // One message: a single "error:" line.
    EXPECT_EQ(r.output.find("error:"), r.output.rfind("error:")) << b.name << "\n" << r.output;
  }
}

TEST(Robustness, EveryBrokenGroundMotionIsBadInputWithPlace) {
  for (const BrokenRecord& b : broken_records()) {
    const std::string record = std::string("robust_") + b.name + ".txt";
    write_file(record, b.text);
    const std::string run = std::string("robust_gm_") + b.name + ".yaml";
    const RunResult r =
        run_chord("check '" + write_file(run, ground_motion_run(record, b.format)) + "'");
    EXPECT_EQ(r.exit_code, 2) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find(record + b.place), std::string::npos) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find("ground motion: "), std::string::npos) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find(b.words), std::string::npos) << b.name << "\n" << r.output;
  }
}

TEST(Robustness, MechanismNamesNodeAndFreedomAndStops) {
  // Pinned at node 1 only: the cantilever turns freely about it (a mechanism).
  const std::string text = replace(cantilever, "{node: 1, dofs: all}", "{node: 1, dofs: [ux, uy]}");
  const std::string out = output_path("robust_mechanism");
  const RunResult r = run_chord("run '" + write_file("robust_mechanism.yaml", text) +
                                "' --quiet --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "stopped");
  const std::string message = summary_field(out, "message");
  EXPECT_NE(message.find("singular tangent (a mechanism or a limit point) at node "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(" freedom "), std::string::npos) << message;
  // history.csv is there with its header; no step converged.
  EXPECT_EQ(read_text(out + "/history.csv").rfind("step,phase,time,load_factor", 0), 0u);
  EXPECT_TRUE(read_history(out).empty());
}

namespace {

const std::string faulty_plugin = std::string(CHORD_BAD_PLUGIN_DIR) + "/libchord_bad_plugin_3.so";

/// The cantilever with a faulty spring from its tip to a fixed node, 6 load steps.
std::string with_faulty_spring(const std::string& fault) {
  std::string text = replace(cantilever, "  3: [200, 0]", "  3: [200, 0]\n  4: [200, 50]");
  text = replace(text, "nodes: [2, 3]}",
                 "nodes: [2, 3]}\n  - {id: 3, type: faulty_spring, nodes: [3, 4], stiffness: 1.0, "
                 "fault: " +
                     fault + ", at_step: 4}");
  text = replace(text, "{node: 1, dofs: all}", "{nodes: [1, 4], dofs: all}");
  text = replace(text, "steps: 2", "steps: 6");
  return text + "plugins: ['" + faulty_plugin + "']\n";
}

void expect_clean_stop(const std::string& name, const std::string& text, const std::string& who,
                       const std::string& what) {
  const std::string out = output_path(name);
  const RunResult r =
      run_chord("run '" + write_file(name + ".yaml", text) + "' --quiet --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "stopped");
  const std::string message = summary_field(out, "message");
  EXPECT_NE(message.find(who), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
  // Steps 1-3 converged before the fault in step 4: their rows are kept.
  const auto history = read_history(out);
  ASSERT_EQ(history.count("step"), 1u);
  ASSERT_EQ(history.at("step").size(), 3u);
  EXPECT_DOUBLE_EQ(history.at("step").back(), 3.0);
  EXPECT_DOUBLE_EQ(history.at("load_factor").back(), 3.0);
}

}  // namespace

TEST(Robustness, PluginExceptionInElementStopsCleanlyNamingTheElement) {
  expect_clean_stop("robust_throwing_element", with_faulty_spring("throw"),
                    "element 3 (faulty_spring)", "deliberate fault in step 4");
}

TEST(Robustness, NanInElementForcesStopsCleanlyNamingTheElement) {
  expect_clean_stop("robust_nan_element", with_faulty_spring("nan"), "element 3 (faulty_spring)",
                    "NaN or Inf in the element forces");
}

TEST(Robustness, PluginExceptionInMaterialStopsCleanlyNamingElementAndMaterial) {
  std::string text = replace(cantilever, "  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}",
                             "  bar: {type: rectangular, material: weak, width: 10, depth: 10}");
  text = replace(text, "sections:",
                 "materials:\n  weak: {type: faulty_material, E: 200000.0, at_step: 4}\nsections:");
  text = replace(text, "type: elastic_beam, section: bar, nodes: [2, 3]",
                 "type: cubic, section: bar, nodes: [2, 3]");
  text = replace(text, "steps: 2", "steps: 6");
  expect_clean_stop("robust_throwing_material", text + "plugins: ['" + faulty_plugin + "']\n",
                    "element 2 (cubic)", "faulty_material: deliberate fault in step 4");
}

TEST(Robustness, OrdinaryYamlAliasesStillWork) {
  // The alias-expansion limit counts an alias as its anchor's size: normal use passes.
  std::string text = replace(cantilever, "  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}",
                             "  bar: &bar {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}\n"
                             "  rod: *bar");
  text = replace(text, "section: bar, nodes: [2", "section: rod, nodes: [2");
  const RunResult r = run_chord("check '" + write_file("robust_alias.yaml", text) + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
