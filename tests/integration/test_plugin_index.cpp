// The plugin index (plugin_index.hpp, issue 23): a run loads only the plugin libraries whose
// names it uses; a plugin folder a user adds is found, and its index follows the folder when
// a library is replaced, added or removed. `chord plugins` still lists everything.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_chord.hpp"

using namespace chord_test;
namespace fs = std::filesystem;

namespace {

const std::string index_plugins = CHORD_INDEX_PLUGIN_DIR;

/// Lee's frame with its material replaced by `material: {type: TYPE, E: 720}`.
std::string lee_frame_with(const std::string& type, const std::string& name) {
  std::string text = read_text(source_path("configs/lee_frame_5.yaml"));
  const std::string elastic = "{type: elastic, E: 720, nu: 0.3}";
  text.replace(text.find(elastic), elastic.size(), "{type: " + type + ", E: 720}");
  return write_file(name, text);
}

/// A user's plugin folder holding version `version` of the test plugin as libuser.so, in a
/// fresh copy (a new file: another inode, size and time).
void put_plugin(const std::string& folder, int version, const std::string& as = "libuser.so") {
  fs::remove(folder + "/" + as);
  fs::copy_file(index_plugins + "/libchord_index_plugin_" + std::to_string(version) + ".so",
                folder + "/" + as);
}

}  // namespace

TEST(PluginIndex, AUserFolderIsFoundAndItsIndexFollowsTheFolder) {
  const std::string folder = output_path("index_user_plugins");
  fs::remove_all(folder);
  fs::create_directories(folder);
  put_plugin(folder, 1);
  const std::string env =
      "CHORD_PLUGIN_PATH='" + folder + "' XDG_CACHE_HOME='" + output_path("index_cache") + "'";
  const std::string first = lee_frame_with("index_test_elastic", "index_first.yaml");
  const std::string second = lee_frame_with("index_test_stiffer", "index_second.yaml");

  // Added: found at once; the folder is indexed beside its libraries.
  RunResult r = run_chord("check '" + first + "'", env);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string index = folder + "/.chord-plugin-index";
  ASSERT_TRUE(fs::exists(index));
  EXPECT_NE(read_text(index).find("index_test_elastic"), std::string::npos);
  // Through the index: loaded because the run names its material, not otherwise.
  r = run_chord("check '" + first + "'", "LD_DEBUG=files " + env);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(folder + "/libuser.so"), std::string::npos) << r.output;
  r = run_chord("check '" + source_path("configs/lee_frame_5.yaml") + "'", "LD_DEBUG=files " + env);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find(folder + "/libuser.so"), std::string::npos) << r.output;
  // `chord plugins` and `chord describe` see every name.
  r = run_chord("plugins", env);
  EXPECT_NE(r.output.find("index_test_elastic\tmaterial\t" + folder + "/libuser.so"),
            std::string::npos)
      << r.output;
  r = run_chord("describe index_test_elastic", env);
  EXPECT_NE(r.output.find("version 1"), std::string::npos) << r.output;
  r = run_chord("check '" + second + "'", env);
  EXPECT_EQ(r.exit_code, 2) << r.output;  // not in version 1
  EXPECT_NE(r.output.find("index_test_stiffer"), std::string::npos) << r.output;

  // Replaced by version 2: the index no longer matches the folder and is made again.
  put_plugin(folder, 2);
  r = run_chord("check '" + second + "'", env);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_text(index).find("index_test_stiffer"), std::string::npos);
  r = run_chord("describe index_test_elastic", env);
  EXPECT_NE(r.output.find("version 2"), std::string::npos) << r.output;

  // Another library added: the folder is loaded whole again, which finds the clash.
  put_plugin(folder, 1, "libuser_copy.so");
  r = run_chord("check '" + first + "'", env);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("'index_test_elastic' is registered twice"), std::string::npos)
      << r.output;
  // Removed: its names are gone.
  fs::remove(folder + "/libuser_copy.so");
  fs::remove(folder + "/libuser.so");
  r = run_chord("check '" + first + "'", env);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("index_test_elastic"), std::string::npos) << r.output;
}

TEST(PluginIndex, AnIndexThatIsNotOneIsMadeAgain) {
  const std::string folder = output_path("index_garbled");
  fs::remove_all(folder);
  fs::create_directories(folder);
  put_plugin(folder, 2);
  const std::string env = "CHORD_PLUGIN_PATH='" + folder + "'";
  std::ofstream(folder + "/.chord-plugin-index") << "chord plugin index 1\nnot an index\n";
  const RunResult r =
      run_chord("check '" + lee_frame_with("index_test_stiffer", "index_garbled.yaml") + "'", env);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_text(folder + "/.chord-plugin-index").find("index_test_stiffer"),
            std::string::npos);
}

TEST(PluginIndex, ARunLoadsOnlyTheLibrariesItNames) {
  const std::string run = source_path("configs/lee_frame_5.yaml");
  run_chord("check '" + run + "'");  // indexes the built-in folder if it was not
  const RunResult r = run_chord("check '" + run + "'", "LD_DEBUG=files");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("libchord_quartic.so"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libchord_materials.so"), std::string::npos) << r.output;
  for (const char* unused :
       {"libchord_hht.so", "libchord_joint.so", "libchord_solvers.so", "libchord_quartic_hinge.so"})
    EXPECT_EQ(r.output.find(unused), std::string::npos) << unused;
  // Without the index (CHORD_PLUGIN_INDEX=off) every library is loaded, as before.
  const RunResult all = run_chord("check '" + run + "'", "LD_DEBUG=files CHORD_PLUGIN_INDEX=off");
  EXPECT_EQ(all.exit_code, 0) << all.output;
  EXPECT_NE(all.output.find("libchord_hht.so"), std::string::npos);
}
