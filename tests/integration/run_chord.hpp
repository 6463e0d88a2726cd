#pragma once
// Helpers for end-to-end tests: run `chord`, read its result files.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace chord_test {

struct RunResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

inline std::string source_path(const std::string& relative) {
  return std::string(CHORD_SOURCE_DIR) + "/" + relative;
}

inline std::string output_path(const std::string& name) {
  return std::string(CHORD_TEST_OUTPUT) + "/" + name;
}

/// Run chord with the given arguments (already quoted as needed).
inline RunResult run_chord(const std::string& arguments, const std::string& environment = "") {
  std::filesystem::create_directories(CHORD_TEST_OUTPUT);
  static int counter = 0;
  const std::string capture =
      output_path("capture_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + ".txt");
  const std::string command = environment + (environment.empty() ? "" : " ") + "'" +
                              CHORD_EXECUTABLE + "' " + arguments + " > '" + capture + "' 2>&1";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(capture);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

/// Write a run file into the test output folder and return its path.
inline std::string write_file(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(CHORD_TEST_OUTPUT);
  const std::string path = output_path(name);
  std::ofstream(path) << text;
  return path;
}

/// history.csv as columns.
inline std::map<std::string, std::vector<double>> read_history(const std::string& directory) {
  std::ifstream in(directory + "/history.csv");
  if (!in) throw std::runtime_error("no history.csv in " + directory);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string name;
    while (std::getline(ss, name, ',')) names.push_back(name);
  }
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(ss, cell, ','); ++i)
      columns[names[i]].push_back(cell.empty() ? 0.0 : std::stod(cell));
  }
  return columns;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A number or string field of summary.json (flat keys only).
inline std::string summary_field(const std::string& directory, const std::string& key) {
  const std::string text = read_text(directory + "/summary.json");
  const std::string tag = "\"" + key + "\": ";
  const auto at = text.find(tag);
  if (at == std::string::npos) return {};
  auto begin = at + tag.size();
  if (text[begin] == '"') {
    const auto end = text.find('"', begin + 1);
    return text.substr(begin + 1, end - begin - 1);
  }
  const auto end = text.find_first_of(",\n}", begin);
  return text.substr(begin, end - begin);
}

}  // namespace chord_test
