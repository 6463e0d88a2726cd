// Accidents a user has (issue 20, docs/robustness.md "Accidents"): a disk that fills, a
// leftover folder, a second terminal, an edited record. A run either finishes with complete,
// consistent files or says clearly that it did not.

#include <gtest/gtest.h>

#include <filesystem>

#include "accident_helpers.hpp"

using namespace chord_test;
namespace fs = std::filesystem;

namespace {

const char* const no_pictures =
    "output:\n  vtk: false\n  plots: false\n  report: false\n  track:\n"
    "    - {node: 2, dof: uy}\n    - {velocity: {node: 2, dof: uy}}";

}  // namespace

// Defect 1: 1000 steps of history.csv need about 60 kB; a 20 kB file-size limit fills the
// "disk" half-way. Before the fix: exit 0, "status: completed", history.csv cut mid-line.
TEST(Accidents, FullDiskEndsTheRunNamingTheFileNeverCompleted) {
  const std::string file =
      config_copy("configs/dynamic/cantilever_tip_mass.yaml", "accident_full.yaml", no_pictures);
  const std::string out = output_path("accident_full");
  fs::remove_all(out);
  const RunResult r = run_chord_args({"run", file, "--out", out}, 20000);
  EXPECT_EQ(r.exit_code, 5) << r.output;
  // history.csv or progress.log, whichever reaches the limit first.
  EXPECT_NE(r.output.find("error: cannot write '" + out + "/"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("': File too large — the results are incomplete"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("status: completed"), std::string::npos) << r.output;
  // The summary (small, written after the failure) says failed and why.
  EXPECT_EQ(summary_field(out, "status"), "failed");
  EXPECT_NE(summary_field(out, "message").find("cannot write '" + out), std::string::npos);
}

TEST(Accidents, FullDiskWithParaViewFilesIsNotAnInternalError) {
  const std::string file =
      config_copy("configs/dynamic/cantilever_tip_mass.yaml", "accident_full_vtk.yaml",
                  "output:\n  vtk: true\n  plots: false\n  report: false");
  const std::string out = output_path("accident_full_vtk");
  fs::remove_all(out);
  const RunResult r = run_chord_args({"run", file, "--out", out}, 3000);
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + out), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST(Accidents, UnusableOutputFolderIsBadInputWithThePath) {
  const std::string file =
      config_copy("configs/dynamic/cantilever_tip_mass.yaml", "accident_folder.yaml", no_pictures);
  const std::string plain = write_file("accident_a_file.txt", "not a folder\n");
  for (const std::string& out : {plain + "/results", std::string("/proc/chord_results")}) {
    const RunResult r = run_chord_args({"run", file, "--out", out});
    EXPECT_EQ(r.exit_code, 2) << out << "\n" << r.output;
    EXPECT_NE(r.output.find("'" + out + "'"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
}

// Defect 2: a killed checkpointed run leaves checkpoint.bin; another analysis into the same
// folder without checkpoints must make it unusable. Before the fix, `chord resume` spliced
// the old checkpoint onto the new history (exit 0, rows of two runs mixed).
TEST(Accidents, NewRunIntoAFolderDiscardsAnEarlierCheckpoint) {
  const std::string out = output_path("accident_leftover");
  fs::remove_all(out);
  const pid_t first = start_chord({"run", long_run_file("accident_leftover_long.yaml"), "--out",
                                   out, "--quiet", "--checkpoint-every", "50"},
                                  output_path("accident_leftover_first.txt"));
  ASSERT_TRUE(wait_until(first, [&] { return fs::exists(out + "/checkpoint.bin"); }));
  ::kill(first, SIGKILL);
  wait_chord(first);
  ASSERT_TRUE(fs::exists(out + "/checkpoint.bin"));

  const std::string other = config_copy("configs/dynamic/cantilever_tip_mass.yaml",
                                        "accident_leftover.yaml", no_pictures);
  const RunResult second = run_chord_args({"run", other, "--out", out, "--quiet"});
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_FALSE(fs::exists(out + "/checkpoint.bin"));
  const std::string history = read_text(out + "/history.csv");

  const RunResult resumed = run_chord_args({"resume", out, "--quiet"});
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_NE(resumed.output.find("no checkpoint in '" + out + "'"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(read_text(out + "/history.csv"), history);  // untouched
  EXPECT_EQ(line_count(out + "/history.csv"), 1001);    // the header and the 1000 steps
}

// Defect 3: two processes on one results folder. Before the fix both ran, their rows
// interleaved in one history.csv. Now the second stops at once, naming the folder and the
// first process; the lock dies with the first process (SIGKILL included).
TEST(Accidents, SecondProcessOnAResultsFolderStopsAtOnce) {
  const std::string out = output_path("accident_two");
  fs::remove_all(out);
  const std::string long_file = long_run_file("accident_two_long.yaml");
  const pid_t first =
      start_chord({"run", long_file, "--out", out, "--quiet", "--checkpoint-every", "50"},
                  output_path("accident_two_first.txt"));
  ASSERT_TRUE(wait_until(first, [&] {
    return fs::exists(out + "/checkpoint.bin") && line_count(out + "/history.csv") > 100;
  }));
  const std::string busy = "the results folder '" + out + "' is in use by another chord process";
  const std::string other =
      config_copy("configs/dynamic/cantilever_tip_mass.yaml", "accident_two.yaml", no_pictures);
  const RunResult run = run_chord_args({"run", other, "--out", out, "--quiet"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(busy + " (pid " + std::to_string(first) + ")"), std::string::npos)
      << run.output;
  const RunResult resume = run_chord_args({"resume", out, "--quiet"});
  EXPECT_EQ(resume.exit_code, 2) << resume.output;
  EXPECT_NE(resume.output.find(busy), std::string::npos) << resume.output;
  const long rows = line_count(out + "/history.csv");
  EXPECT_GT(rows, 100);  // the first run's file was not truncated by the second
  ::kill(first, SIGKILL);
  wait_chord(first);
  // Killed: the lock is gone, a resume continues (and is stopped here after some steps).
  const pid_t resumed =
      start_chord({"resume", out, "--quiet"}, output_path("accident_two_resume.txt"));
  EXPECT_TRUE(wait_until(resumed, [&] { return line_count(out + "/history.csv") > rows + 10; }))
      << read_text(output_path("accident_two_resume.txt"));
  const RunResult third = run_chord_args({"run", other, "--out", out, "--quiet"});
  EXPECT_EQ(third.exit_code, 2) << third.output;
  ::kill(resumed, SIGKILL);
  wait_chord(resumed);
}

namespace {

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

/// An empty folder to run chord in (files that an injected command would create land here).
std::string empty_folder(const std::string& name) {
  const std::string dir = output_path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

// Defect 4: text from the run file or a results folder reached the gnuplot script: a newline
// in output.directory ended the `set output '...'` command and the next line ran `system`.
TEST(Accidents, NoCommandReachesGnuplotThroughTheOutputFolder) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string cwd = empty_folder("accident_inject_cwd");
  const std::string injected = "out\nsystem(\"touch X\")\nx";
  std::string text = read_text(source_path("configs/linear/cantilever_2d.yaml"));
  text = text.substr(0, text.find("\noutput:") + 1) +
         "output:\n  directory: \"out\\nsystem(\\\"touch X\\\")\\nx\"\n";
  const std::string file = write_file("accident_inject.yaml", text);
  // In the run file: refused with the place (a path is one line of printable text).
  const RunResult r = run_chord_args({"run", file, "--quiet"}, 0, cwd);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("accident_inject.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("output.directory: control character 0x0a"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(cwd + "/X"));
  // On the command line (not a run file's value): the plots are drawn, nothing is run.
  const std::string plain =
      config_copy("configs/linear/cantilever_2d.yaml", "accident_inject2.yaml",
                  "output:\n  plot_formats: [svg, png]\n  track:\n    - {node: 2, dof: uy}");
  const RunResult cli = run_chord_args({"run", plain, "--quiet", "--out", injected}, 0, cwd);
  EXPECT_EQ(cli.exit_code, 0) << cli.output;
  EXPECT_FALSE(fs::exists(cwd + "/X"));
  EXPECT_TRUE(fs::exists(cwd + "/" + injected + "/plots/node2.uy.png"));
  EXPECT_TRUE(fs::exists(cwd + "/" + injected + "/plots/node2.uy.svg"));
}

// A results folder is data too: a history.csv column named with backquotes (gnuplot runs
// `...` inside double-quoted strings) or a newline must not run anything under `chord plot`.
TEST(Accidents, NoCommandReachesGnuplotThroughAResultsFolder) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string cwd = empty_folder("accident_plot_cwd");
  const std::string dir = cwd + "/results";
  fs::create_directories(dir);
  std::ofstream(dir + "/history.csv")
      << "step,phase,time,load_factor,level,iterations,norm,`touch Y`,a\"\nsystem('touch Z')\n"
      << "1,1,1,0.5,0,2,1e-9,0.1\n2,1,2,1.0,0,2,1e-9,0.2\n";
  const RunResult r = run_chord_args({"plot", dir}, 0, cwd);
  EXPECT_FALSE(fs::exists(cwd + "/Y")) << r.output;
  EXPECT_FALSE(fs::exists(cwd + "/Z")) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/plots/Y")) << r.output;
}

// Defect 7: the YAML tree was built before values were counted, at about 90 bytes per byte
// of file: a 6 MB run file of 200 000 nodes took about 590 MB. Built from parser events it
// takes about 230 MB, so `chord check` fits in a 420 MB heap budget (RLIMIT_DATA) where it
// ran out of memory before (std::bad_alloc, exit 4).
TEST(Accidents, ReadingARunFileNeedsMemoryInProportionToTheModel) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's shadow memory and allocator reserve far more than any data limit:
  // under it the limit would measure the sanitizer, not the reader (the Release suite runs it).
  GTEST_SKIP() << "a data-size limit cannot be measured under AddressSanitizer";
#endif
  std::string text =
      "dimension: 2\nsections:\n  bar: {type: elastic, E: 200000.0, A: 100.0, "
      "I: 1000.0}\nnodes:\n";
  for (int n = 1; n <= 200000; ++n)
    text += "  " + std::to_string(n) + ": [" + std::to_string(n) + ".125, 0.0625]\n";
  text +=
      "elements:\n  - {id: 1, type: elastic_beam, section: bar, nodes: [1, 2]}\n"
      "restraints:\n  - {node: 1, dofs: all}\nloads:\n  reference:\n"
      "    - {node: 2, dof: uy, force: -1.0}\nanalysis:\n  type: static\n  phases:\n"
      "    - {control: load, increment: 1.0, steps: 1}\n";
  const std::string file = write_file("accident_big.yaml", text);
  ASSERT_GT(fs::file_size(file), 5'900'000u);
  const RunResult r = run_chord_args({"check", file}, 0, "", 420'000'000L);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ok — 200000 nodes"), std::string::npos) << r.output;
}

// Defect 6: a record edited after the kill was spliced into the resumed run (exit 0).
TEST(Accidents, ResumeRefusesWhenARecordChanged) {
  const std::string record = write_file("accident_record.txt", "0 0\n9000 1\n");
  std::string text = read_text(long_run_file("accident_record_long.yaml"));
  text = replaced(text, "harmonic: {sine: {omega: 10.0}}",
                  "harmonic: {file: accident_record.txt, format: two_column}");
  const std::string file = write_file("accident_record_run.yaml", text);
  const std::string out = output_path("accident_record");
  fs::remove_all(out);
  const pid_t first =
      start_chord({"run", file, "--out", out, "--quiet", "--checkpoint-every", "50"},
                  output_path("accident_record_first.txt"));
  ASSERT_TRUE(wait_until(first, [&] { return fs::exists(out + "/checkpoint.bin"); }))
      << read_text(output_path("accident_record_first.txt"));
  ::kill(first, SIGKILL);
  wait_chord(first);
  write_file("accident_record.txt", "0 0\n9000 2\n");  // the record edited
  const std::string capture = output_path("accident_record_resume.txt");
  const pid_t resumed = start_chord({"resume", out, "--quiet"}, capture);
  const long rows = line_count(out + "/history.csv");
  int code = -1;
  if (wait_until(
          resumed, [&] { return line_count(out + "/history.csv") > rows + 200; }, &code)) {
    ::kill(resumed, SIGKILL);
    wait_chord(resumed);
    FAIL() << "the resume continued with the edited record";
  }
  const std::string said = read_text(capture);
  EXPECT_EQ(code, 2) << said;
  std::string expected = fs::absolute(record).lexically_normal().string();
  expected += "' changed";
  EXPECT_NE(said.find(expected), std::string::npos) << said;
  // The unchanged record resumes.
  write_file("accident_record.txt", "0 0\n9000 1\n");
  const pid_t again = start_chord({"resume", out, "--quiet"}, capture);
  EXPECT_TRUE(wait_until(again, [&] { return line_count(out + "/history.csv") > rows + 200; }))
      << read_text(capture);
  ::kill(again, SIGKILL);
  wait_chord(again);
}

// Defect 6, batch: a base run file changed between two batches into one folder mixed two
// models in one results.csv; now the second batch refuses, naming the file.
TEST(Accidents, BatchRefusesToMixRunsOfAChangedBaseFile) {
  const std::string base =
      config_copy("configs/linear/cantilever_2d.yaml", "accident_batch_base.yaml",
                  "output:\n  plot_formats: [svg, png]\n  track:\n    - {node: 2, dof: uy}");
  const std::string base_text = read_text(base);
  const std::string plan = write_file(
      "accident_batch_plan.yaml",
      "base: accident_batch_base.yaml\nparameters:\n  loads.reference.0.force: [-1.0, -2.0]\n"
      "outputs:\n  - {name: tip, track: node2.uy, of: max_abs}\n");
  const std::string out = output_path("accident_batch");
  fs::remove_all(out);
  const RunResult first = run_chord_args({"batch", plan, "--out", out, "--quiet"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const RunResult same = run_chord_args({"batch", plan, "--out", out, "--quiet"});
  EXPECT_EQ(same.exit_code, 0) << same.output;  // nothing changed: the runs are reused
  write_file("accident_batch_base.yaml", replaced(base_text, "E: 200000", "E: 210000"));
  const RunResult changed = run_chord_args({"batch", plan, "--out", out, "--quiet"});
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  EXPECT_NE(changed.output.find("accident_batch_base.yaml' changed since the earlier batch"),
            std::string::npos)
      << changed.output;
}

// Defect 8: 10^6 steps wrote two 105 MB SVG files. A curve is drawn from at most about
// kMaxPlotPoints (4000) points keeping the extremes; history.csv stays complete.
TEST(Accidents, LongRunsArePlottedFromThinnedCurves) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  std::string text = read_text(source_path("configs/dynamic/cantilever_tip_mass.yaml"));
  text = replaced(text, "- {end: 9.0, steps: 1000}", "- {end: 9.0, steps: 40000}");
  text = text.substr(0, text.find("\noutput:") + 1) +
         "output:\n  vtk: false\n  report: false\n  plot_formats: [svg, png]\n  track:\n"
         "    - {node: 2, dof: uy}\n";
  const std::string file = write_file("accident_thin.yaml", text);
  const std::string out = output_path("accident_thin");
  fs::remove_all(out);
  const RunResult r = run_chord_args({"run", file, "--out", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto history = read_history(out);
  ASSERT_EQ(history.at("node2.uy").size(), 40000u);  // complete
  const std::string points = out + "/plots/node2.uy_points.csv";
  ASSERT_TRUE(fs::exists(points));
  const long kept = line_count(points);
  EXPECT_LE(kept, 4002);
  EXPECT_GE(kept, 1000);
  // The extremes are kept exactly (12 digits, as in history.csv).
  double lo = 1e300, hi = -1e300, thin_lo = 1e300, thin_hi = -1e300;
  for (double u : history.at("node2.uy")) lo = std::min(lo, u), hi = std::max(hi, u);
  std::ifstream in(points);
  std::string line;
  while (std::getline(in, line)) {
    const double u = std::stod(line.substr(line.find(',') + 1));
    thin_lo = std::min(thin_lo, u);
    thin_hi = std::max(thin_hi, u);
  }
  EXPECT_DOUBLE_EQ(thin_lo, lo);
  EXPECT_DOUBLE_EQ(thin_hi, hi);
  // chord's SVG is drawn from the same thinned points (a move and a line to each).
  const std::string svg = read_text(out + "/plots/node2.uy.svg");
  const std::string curve = svg.substr(svg.rfind("<path d=\"M"));
  EXPECT_EQ(std::count(curve.begin(), curve.begin() + curve.find('"', 9), 'L'), kept - 1);
  EXPECT_LT(fs::file_size(out + "/plots/node2.uy.svg"), 1'000'000u);
}

namespace {

/// The worker processes of `parent` (Linux /proc).
std::vector<pid_t> children_of(pid_t parent) {
  std::ifstream in("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) +
                   "/children");
  std::vector<pid_t> out;
  for (long pid = 0; in >> pid;) out.push_back(static_cast<pid_t>(pid));
  return out;
}

/// Whether `pid` still runs (not gone, not a zombie).
bool running(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text)) return false;
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

}  // namespace

// Issue 20, smaller mistakes: a batch whose runs were killed exited 0 as if complete, and
// killing the batch left its workers running.
TEST(Accidents, InterruptedBatchSaysWhatIsMissingAndItsWorkersDieWithIt) {
  long_run_file("accident_batch_long.yaml");
  const std::string plan = write_file("accident_batch_long_plan.yaml",
                                      "base: accident_batch_long.yaml\nparameters:\n"
                                      "  loads.varying.0.force: [1000.0, 2000.0]\n"
                                      "outputs:\n  - {name: tip, track: node2.uy, of: max_abs}\n");
  const std::string out = output_path("accident_batch_long");
  fs::remove_all(out);
  const std::string capture = output_path("accident_batch_long.txt");
  const pid_t batch = start_chord({"batch", plan, "--out", out, "--jobs", "2", "--quiet"}, capture);
  ASSERT_TRUE(wait_until(batch, [&] { return children_of(batch).size() == 2; }));
  for (pid_t worker : children_of(batch)) ::kill(worker, SIGKILL);
  EXPECT_EQ(wait_chord(batch), 1) << read_text(capture);
  EXPECT_NE(read_text(capture).find("batch: 2 of 2 runs are missing (interrupted)"),
            std::string::npos)
      << read_text(capture);

  const pid_t again = start_chord({"batch", plan, "--out", out, "--jobs", "2", "--quiet"}, capture);
  ASSERT_TRUE(wait_until(again, [&] { return children_of(again).size() == 2; }));
  const std::vector<pid_t> workers = children_of(again);
  ::kill(again, SIGKILL);
  wait_chord(again);
  for (pid_t worker : workers) {
    for (int i = 0; i < 20000 && running(worker); ++i) ::usleep(500);
    EXPECT_FALSE(running(worker)) << "worker " << worker << " outlived the batch";
  }
}

// Issue 20, smaller mistakes: after a resume, progress.log printed the initial mesh's
// assembly order as the run's own; it now says which mesh it is and what the checkpoint
// restored.
TEST(Accidents, ResumedProgressLogSaysWhichMeshItDescribes) {
  std::string text = read_text(long_run_file("accident_resume_log.yaml"));
  text = replaced(text, "- {end: 9000.0, steps: 1000000}", "- {end: 60.0, steps: 6000}");
  const std::string file = write_file("accident_resume_log.yaml", text);
  const std::string out = output_path("accident_resume_log");
  fs::remove_all(out);
  const pid_t first =
      start_chord({"run", file, "--out", out, "--quiet", "--checkpoint-every", "50"},
                  output_path("accident_resume_log.txt"));
  if (!wait_until(first, [&] {
        return fs::exists(out + "/checkpoint.bin") && line_count(out + "/history.csv") > 200;
      }))
    GTEST_SKIP() << "the run ended before it could be killed";
  ::kill(first, SIGKILL);
  wait_chord(first);
  const RunResult r = run_chord_args({"resume", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = read_text(out + "/progress.log");
  EXPECT_NE(log.find("resumed run: the initial mesh's element assembly order"), std::string::npos)
      << log;
  EXPECT_NE(log.find("nodes after its subdivisions)"), std::string::npos) << log;
  EXPECT_EQ(line_count(out + "/history.csv"), 6001);
}

namespace {

const std::string bad_plugins = CHORD_BAD_PLUGIN_DIR;

/// A correct static run file (configs/linear/cantilever_2d.yaml) with `plugins`.
std::string with_plugins(const std::string& name, const std::string& plugins) {
  return config_copy("configs/linear/cantilever_2d.yaml", name,
                     "output:\n  vtk: false\n  plots: false\n  report: false\nplugins: " + plugins);
}

}  // namespace

// Issue 20, smaller mistakes: `chord check` loaded (and so ran the code of) every plugin a
// run file names; now it loads none unless asked.
TEST(Accidents, CheckLoadsNoRunFilePluginUnlessAsked) {
  const std::string mark = output_path("accident_constructor_ran");
  fs::remove(mark);
  ::setenv("CHORD_TEST_CONSTRUCTOR_MARK", mark.c_str(), 1);
  const std::string file = with_plugins("accident_check_plugins.yaml",
                                        "['" + bad_plugins + "/libchord_bad_plugin_4.so']");
  const RunResult r = run_chord_args({"check", file});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("chord check does not load a run file's plugin libraries"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("accident_check_plugins.yaml:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(mark)) << "the library's code ran under chord check";
  // Asked: loaded as `chord run` does (and refused: not a plugin).
  const RunResult allowed = run_chord_args({"check", "--allow-run-file-plugins", file});
  EXPECT_EQ(allowed.exit_code, 3) << allowed.output;
  EXPECT_NE(allowed.output.find("is not a chord plugin"), std::string::npos) << allowed.output;
  ::unsetenv("CHORD_TEST_CONSTRUCTOR_MARK");
}

// A plugin folder holding a library that is not a plugin: refused from the symbol tables
// before any library of the folder is loaded (none of their code runs).
TEST(Accidents, PluginFolderWithANonPluginIsRefusedBeforeLoadingAny) {
  const std::string folder = output_path("accident_plugin_folder");
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::copy_file(bad_plugins + "/libchord_bad_plugin_3.so", folder + "/libchord_bad_plugin_3.so");
  fs::copy_file(bad_plugins + "/libchord_bad_plugin_4.so", folder + "/libzz_not_a_plugin.so");
  const std::string mark = output_path("accident_constructor_ran_2");
  fs::remove(mark);
  ::setenv("CHORD_TEST_CONSTRUCTOR_MARK", mark.c_str(), 1);
  const std::string file = with_plugins("accident_plugin_folder.yaml", "['" + folder + "']");
  const RunResult r =
      run_chord_args({"run", file, "--quiet", "--out", output_path("accident_plugin_folder_out")});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("holds 'libzz_not_a_plugin.so', which is not a chord plugin"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(mark)) << "a library of the folder was loaded";
  ::unsetenv("CHORD_TEST_CONSTRUCTOR_MARK");
}

// Issue 20, smaller mistakes: a plugin crashing inside an element ended chord with signal
// 11 or 6, no message and no summary.json.
TEST(Accidents, CrashingPluginIsReportedWithElementAndPlugin) {
  const std::string plugin = bad_plugins + "/libchord_bad_plugin_3.so";
  for (const std::string fault : {"segfault", "abort"}) {
    SCOPED_TRACE(fault);
    const std::string file = write_file(
        "accident_crash_" + fault + ".yaml",
        "dimension: 2\nsections:\n  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}\n"
        "nodes:\n  1: [0, 0]\n  2: [100, 0]\n  3: [100, 50]\nelements:\n"
        "  - {id: 1, type: elastic_beam, section: bar, nodes: [1, 2]}\n"
        "  - {id: 2, type: faulty_spring, nodes: [2, 3], stiffness: 1.0, fault: " +
            fault +
            ", at_step: 3}\nrestraints:\n  - {nodes: [1, 3], dofs: all}\nloads:\n  reference:\n"
            "    - {node: 2, dof: uy, force: -1.0}\nanalysis:\n  type: static\n  phases:\n"
            "    - {control: load, increment: 1.0, steps: 5}\n"
            "output: {vtk: false, plots: false, report: false}\nplugins: ['" +
            plugin + "']\n");
    const std::string out = output_path("accident_crash_" + fault);
    fs::remove_all(out);
    const RunResult r = run_chord_args({"run", file, "--quiet", "--out", out});
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("plugin error: element 2 (faulty_spring) of plugin '"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(summary_field(out, "status"), "failed");
    const std::string message = summary_field(out, "message");
    EXPECT_NE(message.find("element 2 (faulty_spring) of plugin '"), std::string::npos) << message;
    EXPECT_NE(message.find("libchord_bad_plugin_3.so' crashed (signal "), std::string::npos)
        << message;
    EXPECT_EQ(read_history(out).at("step").size(), 2u);  // steps 1 and 2 converged
  }
}
