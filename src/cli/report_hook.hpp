// The report that tune and replay write at their end (cmd_report.cpp).
#pragma once

#include <string>

#include "gaittune/report/report.hpp"

namespace gaittune::cli {

// "report: PATH (1.23 MB, N frames of the replay)" and a line per note.
std::string describeReport(const report::ReportResult& result);
// Writes the report of a tuning folder (animating replayDir, or the folder's best replay when empty) and prints
// where; on any failure (three.js not installed, a file missing) prints a warning and returns: the run's own
// outputs are complete without it.
void writeReportOrWarn(const std::string& dir, const std::string& replayDir = "");

}  // namespace gaittune::cli
