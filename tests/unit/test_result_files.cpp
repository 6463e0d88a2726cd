// Reading a results file back whole (file_text.hpp) and writing at an offset
// (OutputFile::write_at, output_file.hpp): what the plots, the report and the ParaView
// collection use.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chord/app/file_text.hpp>
#include <chord/app/output_file.hpp>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("chord_result_files_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string read_back(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FileText, ReadsTheWholeFileAndNothingWhenAbsent) {
  const auto p = scratch("text.csv");
  std::string big;
  for (int i = 0; i < 20000; ++i) big += "step," + std::to_string(i) + "\n";  // > 100 KB
  { std::ofstream(p, std::ios::binary) << big; }
  const auto text = chord::file_text(p);
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(*text, big);
  { std::ofstream(p, std::ios::binary | std::ios::trunc); }
  ASSERT_TRUE(chord::file_text(p).has_value());
  EXPECT_TRUE(chord::file_text(p)->empty());
  EXPECT_FALSE(chord::file_text(scratch("no_such_file")).has_value());
  EXPECT_FALSE(chord::file_text(p.parent_path()).has_value());  // a folder: read fails
  std::filesystem::remove_all(p.parent_path());
}

TEST(OutputFile, WriteAtOverwritesInPlaceAndLeavesThePositionAlone) {
  const auto p = scratch("collection.pvd");
  {
    chord::OutputFile f(p, chord::OutputFile::Mode::truncate);
    f.write_at(0, "<head>\n</tail>\n");
    f.write_at(7, "<entry 1/>\n</tail>\n");  // over the closing line, which follows again
    EXPECT_EQ(read_back(p), "<head>\n<entry 1/>\n</tail>\n");
    f.write(std::string("X"));  // the file position is still at the start
    EXPECT_EQ(read_back(p), "Xhead>\n<entry 1/>\n</tail>\n");
  }
  chord::OutputFile closed;
  EXPECT_THROW(closed.write_at(0, "x"), chord::OutputError);
  std::filesystem::remove_all(p.parent_path());
}

}  // namespace
