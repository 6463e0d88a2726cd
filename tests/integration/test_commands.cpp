// The command line: plugins, describe, usage and exit codes.

#include "run_chord.hpp"

#include <gtest/gtest.h>

using namespace chord_test;

TEST(Commands, PluginsListsEveryBuiltInNameWithItsKind) {
  const RunResult r = run_chord("plugins");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"elastic_beam\telement", "spring\telement", "quartic\telement",
                           "cubic_elastic\telement", "elastic\tmaterial", "elastic\tsection",
                           "rectangular\tsection", "circular_hollow\tsection", "i_section\tsection"})
    EXPECT_NE(r.output.find(line), std::string::npos) << "missing: " << line << "\n" << r.output;
  EXPECT_NE(r.output.find("lib/chord/plugins/"), std::string::npos) << r.output;
}

TEST(Commands, DescribeElasticBeamPrintsItsParameters) {
  const RunResult r = run_chord("describe elastic_beam");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("elastic_beam (element)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("section"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("required"), std::string::npos) << r.output;
}

TEST(Commands, DescribeKernelBlocks) {
  const RunResult r = run_chord("describe solution");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reformations"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step_reduction"), std::string::npos) << r.output;
}

TEST(Commands, DescribeUnknownNameIsBadInput) {
  const RunResult r = run_chord("describe no_such_thing");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(Commands, UnknownCommandIsBadInput) {
  const RunResult r = run_chord("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("usage"), std::string::npos) << r.output;
}

TEST(Commands, PluginPathEnvironmentLoadsMore) {
  // A folder without plugins is accepted; a missing one is a plugin problem.
  const RunResult missing = run_chord("plugins", "CHORD_PLUGIN_PATH=/nonexistent/folder");
  EXPECT_EQ(missing.exit_code, 3) << missing.output;
}
