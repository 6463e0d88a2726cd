// The plugin index file (plugin_index.hpp): written and read back, and refused as soon as a
// library of the folder differs from what it describes (size, time, a library added).

#include <gtest/gtest.h>

#include <chord/app/plugin_index.hpp>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("chord_index_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(PluginIndexFile, WrittenBesideTheLibrariesAndReadBackWhileTheyAreUnchanged) {
  const fs::path dir = fresh_folder("roundtrip");
  std::ofstream(dir / "liba.so") << "not really a library";
  std::ofstream(dir / "libb.so") << "b";
  std::ofstream(dir / "notes.txt") << "ignored";
  std::vector<chord::IndexedLibrary> now = chord::folder_libraries(dir);
  ASSERT_EQ(now.size(), 2u);
  EXPECT_EQ(now[0].path, fs::canonical(dir / "liba.so").string());
  chord::PluginIndex index{fs::canonical(dir).string(), now};
  index.libraries[0].names.push_back({chord::PluginKind::material, "", "steel_a", false});
  index.libraries[1].names.push_back({chord::PluginKind::object, "joint_curve", "gap", false});
  index.libraries[1].names.push_back({chord::PluginKind::integrator, "", "scheme_b", true});
  ASSERT_TRUE(chord::write_plugin_index(index));
  EXPECT_TRUE(fs::exists(dir / ".chord-plugin-index"));

  const auto back = chord::read_plugin_index(dir, chord::folder_libraries(dir));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->libraries, index.libraries);

  // A library changed (another size and time): the index no longer describes the folder.
  std::ofstream(dir / "libb.so", std::ios::app) << "more";
  EXPECT_FALSE(chord::read_plugin_index(dir, chord::folder_libraries(dir)).has_value());
}

TEST(PluginIndexFile, ALibraryAddedOrANameThatCannotBeWrittenIsNoIndex) {
  const fs::path dir = fresh_folder("added");
  std::ofstream(dir / "liba.so") << "a";
  chord::PluginIndex index{fs::canonical(dir).string(), chord::folder_libraries(dir)};
  ASSERT_TRUE(chord::write_plugin_index(index));
  std::ofstream(dir / "libc.so") << "c";
  EXPECT_FALSE(chord::read_plugin_index(dir, chord::folder_libraries(dir)).has_value());

  chord::PluginIndex odd{fs::canonical(dir).string(), chord::folder_libraries(dir)};
  odd.libraries[0].names.push_back({chord::PluginKind::element, "", "tab\tname", false});
  EXPECT_FALSE(chord::write_plugin_index(odd));
}

}  // namespace
