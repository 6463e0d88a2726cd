#pragma once
// Helpers for the accident tests (issue 20): chord under a file-size limit (a disk that fills),
// several chord processes at once, a config copied with its output settings changed.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "run_chord.hpp"

namespace chord_test {

/// The chord under test: CHORD_EXECUTABLE, or $CHORD_UNDER_TEST when set (to check that a
/// test fails with an older chord: CHORD_UNDER_TEST=/path/to/old/chord).
inline const char* chord_under_test() {
  const char* other = std::getenv("CHORD_UNDER_TEST");
  return other && *other ? other : CHORD_EXECUTABLE;
}

/// Start chord with `args` (not quoted: one element per argument), stdout and stderr to
/// `capture`; with `file_size_limit` > 0 every file it writes is limited to that many bytes
/// (RLIMIT_FSIZE, SIGXFSZ ignored: a write past the limit fails with EFBIG, as on a full disk).
inline pid_t start_chord(const std::vector<std::string>& args, const std::string& capture,
                         long file_size_limit = 0, const std::string& cwd = "",
                         long data_limit = 0) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int fd = ::open(capture.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    if (file_size_limit > 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{static_cast<rlim_t>(file_size_limit),
                         static_cast<rlim_t>(file_size_limit)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (data_limit > 0) {  // heap and private mappings (Linux >= 4.7): a memory budget
      const rlimit limit{static_cast<rlim_t>(data_limit), static_cast<rlim_t>(data_limit)};
      ::setrlimit(RLIMIT_DATA, &limit);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(chord_under_test()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(chord_under_test(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Exit code of a started chord (-signal when killed by a signal).
inline int wait_chord(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// Run chord to its end (see start_chord); the exit code and its output.
inline RunResult run_chord_args(const std::vector<std::string>& args, long file_size_limit = 0,
                                const std::string& cwd = "", long data_limit = 0) {
  static int counter = 0;
  std::filesystem::create_directories(CHORD_TEST_OUTPUT);
  const std::string capture = output_path("accident_capture_" + std::to_string(::getpid()) + "_" +
                                          std::to_string(++counter) + ".txt");
  RunResult r;
  r.exit_code = wait_chord(start_chord(args, capture, file_size_limit, cwd, data_limit));
  r.output = read_text(capture);
  return r;
}

/// `text` with the first `from` replaced by `to` (the test fails when `from` is absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

/// A configs/ run file, copied into the test output folder with `output:` replaced by
/// `output` (a YAML block starting "output:"), curve files made absolute.
inline std::string config_copy(const std::string& config, const std::string& name,
                               const std::string& output) {
  std::string text = read_text(source_path(config));
  const auto at = text.find("\noutput:");
  if (at != std::string::npos) {
    auto end = text.find("\n", at + 1);
    while (end != std::string::npos && end + 1 < text.size() &&
           (text[end + 1] == ' ' || text[end + 1] == '#'))
      end = text.find("\n", end + 1);
    text.erase(at + 1, end == std::string::npos ? std::string::npos : end - at);
  }
  if (!text.empty() && text.back() != '\n') text += '\n';
  return write_file(name, text + output + "\n");
}

}  // namespace chord_test

namespace chord_test {

inline long line_count(const std::string& file) {
  std::ifstream in(file);
  long n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

/// Wait until `ready()` (true) or the process `pid` ended (false, its exit code in
/// `ended`, as wait_chord gives it); gives up after 120 s.
template <class Ready>
bool wait_until(pid_t pid, Ready ready, int* ended = nullptr) {
  for (int i = 0; i < 240000; ++i) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      if (ended) *ended = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
      return false;
    }
    if (ready()) return true;
    ::usleep(500);
  }
  return false;
}

/// The tip-mass cantilever made long (10^6 steps: minutes), to be killed by the test.
inline std::string long_run_file(const std::string& name) {
  std::string text = read_text(source_path("configs/dynamic/cantilever_tip_mass.yaml"));
  text = replaced(text, "- {end: 9.0, steps: 1000}", "- {end: 9000.0, steps: 1000000}");
  text = text.substr(0, text.find("\noutput:") + 1) +
         "output:\n  vtk: false\n  plots: false\n  report: false\n  track:\n"
         "    - {node: 2, dof: uy}\n";
  return write_file(name, text);
}

}  // namespace chord_test
