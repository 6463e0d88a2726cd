// The progress display: a bar redrawn in place on a terminal (a pseudo-terminal through
// util-linux `script`), plain lines without control characters in a pipe, nothing with
// --quiet.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "run_chord.hpp"

using namespace chord_test;

TEST(Progress, BarUpdatesInPlaceOnATerminal) {
  if (std::system("command -v script > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "util-linux `script` is not installed: no pseudo-terminal";
  const std::string dir = output_path("progress_tty");
  const std::string capture = output_path("progress_tty.txt");
  std::filesystem::remove_all(dir);
  // A wide pseudo-terminal: the bar is cut to the terminal's width.
  const std::string command = "stty cols 250 2>/dev/null; " + std::string(CHORD_EXECUTABLE) +
                              " run " + source_path("configs/lee_frame_5.yaml") + " --out " + dir;
  const int status = std::system(
      ("script -qec '" + command + "' /dev/null > '" + capture + "' 2>&1 < /dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_text(capture);
  const std::string out = read_text(capture);
  // A bar is drawn from the start of the line and erases what is left of the old one; one
  // bar replacing another without a line feed is an update in place.
  EXPECT_NE(out.find("\r[#"), std::string::npos) << out;
  EXPECT_NE(out.find("\033[K\r["), std::string::npos) << out;
  EXPECT_NE(out.find("] 100%"), std::string::npos) << out;  // the finished run's last state
  for (const char* field :
       {"step 87", "load factor", "iterations", "reductions", "new elements 0", "elapsed"})
    EXPECT_NE(out.find(field), std::string::npos) << field;
  EXPECT_EQ(out.find("progress: "), std::string::npos);  // no plain lines on a terminal
}

TEST(Progress, PipedOutputHasPlainLinesWithoutControlCharacters) {
  const std::string dir = output_path("progress_pipe");
  std::filesystem::remove_all(dir);
  const RunResult r =
      run_chord("run '" + source_path("configs/lee_frame_5.yaml") + "' --out '" + dir + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("progress: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("progress: 100%, "), std::string::npos) << r.output;
  // The last step's load factor (4.544 after the snap-back) follows the automatic steps'
  // round-off: the line's form is what is asked.
  EXPECT_NE(r.output.find(" elapsed, step 87, load factor 4.54"), std::string::npos) << r.output;
  for (char c : r.output)
    EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20)
        << "control character " << int(c);
}

TEST(Progress, QuietPrintsNothing) {
  const std::string dir = output_path("progress_quiet");
  std::filesystem::remove_all(dir);
  const RunResult r = run_chord("run '" + source_path("configs/lee_frame_5.yaml") + "' --out '" +
                                dir + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
}
