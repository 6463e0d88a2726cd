#pragma once
/// \file run_report.hpp
/// report.md in the results folder, written at the end of `chord run`: the summary, the
/// elements at the start and at the end (subdivision), the plots and ParaView files, the
/// warnings and events of progress.log, and the run file itself.

#include <chord/app/results.hpp>
#include <filesystem>
#include <map>
#include <string>

namespace chord {

struct ReportInputs {
  std::filesystem::path run_file;
  std::string analysis_type;
  std::map<std::string, int> elements_at_start;
  std::string plots_note;  ///< how the plots went (when none were drawn: why)
};

/// Write `directory`/report.md; returns its path. Never throws for missing optional files.
std::filesystem::path write_run_report(const std::filesystem::path& directory,
                                       const RunSummary& summary, const ReportInputs& inputs);

}  // namespace chord
