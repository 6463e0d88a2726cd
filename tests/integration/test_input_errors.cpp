// Bad input exits 2 with one message naming file:line:column and the entity
// (config-format.md, "Command line"; issue 2 acceptance).

#include "run_chord.hpp"

#include <gtest/gtest.h>

using namespace chord_test;

namespace {

// A correct cantilever; each test breaks one thing in it.
const char* const good = R"(title: cantilever
dimension: 2
materials:
  steel: {type: elastic, E: 200000.0}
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
  reference:
    - {node: 2, dof: uy, force: -1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

RunResult check(const std::string& name, const std::string& text) {
  const std::string path = write_file(name, text);
  return run_chord("check '" + path + "'");
}

}  // namespace

TEST(InputErrors, GoodFilePasses) {
  const RunResult r = check("good.yaml", good);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(InputErrors, MisspeltKeyNamesPlaceAndNearestName) {
  const RunResult r = check("misspelt.yaml", replace(good, "section: bar, nodes", "sectoin: bar, nodes"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("misspelt.yaml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("element 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'section'"), std::string::npos) << r.output;
}

TEST(InputErrors, MisspeltTopLevelKey) {
  const RunResult r = check("misspelt_top.yaml", replace(good, "restraints:", "restrains:"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("misspelt_top.yaml:12:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'restraints'"), std::string::npos) << r.output;
}

TEST(InputErrors, MissingSection) {
  const RunResult r = check("missing_section.yaml", replace(good, "section: bar", "section: tube"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing_section.yaml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("element 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("section 'tube' is not defined"), std::string::npos) << r.output;
}

TEST(InputErrors, NodeThatDoesNotExist) {
  const RunResult r = check("missing_node.yaml", replace(good, "nodes: [1, 2]", "nodes: [1, 7]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing_node.yaml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("node 7 does not exist"), std::string::npos) << r.output;
}

TEST(InputErrors, LoadOnRestrainedFreedom) {
  const RunResult r =
      check("restrained_load.yaml", replace(good, "{node: 2, dof: uy, force", "{node: 1, dof: uy, force"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("restrained_load.yaml:16:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("node 1 uy"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("restrained freedom"), std::string::npos) << r.output;
}

TEST(InputErrors, UnknownElementTypeSuggestsRegisteredName) {
  const RunResult r = check("unknown_type.yaml", replace(good, "type: elastic_beam", "type: elastic_bean"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown_type.yaml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'elastic_beam'"), std::string::npos) << r.output;
}

TEST(InputErrors, YamlSyntaxErrorHasPlace) {
  const RunResult r = check("syntax.yaml", replace(good, "  2: [100, 0]", "  2: [100, 0"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("syntax.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("YAML syntax"), std::string::npos) << r.output;
}

TEST(InputErrors, NegativeModulusRejected) {
  const RunResult r = check("negative.yaml", replace(good, "A: 100.0", "A: -100.0"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("negative.yaml:6:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("section 'bar'"), std::string::npos) << r.output;
}

TEST(InputErrors, MissingFileIsBadInput) {
  const RunResult r = run_chord("check /nonexistent/run.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot open"), std::string::npos) << r.output;
}

TEST(InputErrors, MissingPluginIsPluginProblem) {
  const RunResult r = check("no_plugin.yaml", std::string(good) + "plugins: [no_such_plugin.so]\n");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("no_such_plugin.so"), std::string::npos) << r.output;
}

TEST(InputErrors, NotAPluginIsPluginProblem) {
  // Any shared library that is not a chord plugin: the C library will do.
  const RunResult r = check("not_plugin.yaml", std::string(good) + "plugins: [/lib/x86_64-linux-gnu/libm.so.6]\n");
  // A file not ending in .so is still loaded by name when given as a file.
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("not a chord plugin"), std::string::npos) << r.output;
}

TEST(InputErrors, PluginForAnotherAbiIsRefused) {
  const std::string lib = std::string(CHORD_BAD_PLUGIN_DIR) + "/libchord_bad_plugin_1.so";
  const RunResult r = check("abi.yaml", std::string(good) + "plugins: ['" + lib + "']\n");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("built for another chord ABI"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rebuild the plugin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("abi.yaml:"), std::string::npos) << r.output;
}

TEST(InputErrors, NameRegisteredTwiceIsRefused) {
  const std::string lib = std::string(CHORD_BAD_PLUGIN_DIR) + "/libchord_bad_plugin_2.so";
  const RunResult r = check("twice.yaml", std::string(good) + "plugins: ['" + lib + "']\n");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("material name 'elastic' is registered twice"), std::string::npos)
      << r.output;
}

TEST(InputErrors, DuplicateKeyNamesBothPlaces) {
  const RunResult r = check("duplicate.yaml", replace(good, "  2: [100, 0]", "  2: [100, 0]\n  2: [50, 0]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("duplicate.yaml:10:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key '2' is given twice (first at line 9)"), std::string::npos) << r.output;
}
