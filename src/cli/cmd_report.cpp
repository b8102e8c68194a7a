// gaittune report: the browser report of a tuning folder (report/report.hpp): one self-contained report.html
// with the replayed trot in 3D and the tuning's plots. tune and replay write one at their end too
// (writeReportOrWarn): there a missing three.js costs a warning, not the run.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "gaittune/report/report.hpp"
#include "report_hook.hpp"

namespace gaittune::cli {

std::string describeReport(const report::ReportResult& r) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2f MB", r.bytes / 1e6);
  std::string s = "report: " + r.path + " (" + b + ", " + std::to_string(r.frames) + " frames of the replay)";
  for (const auto& n : r.notes) s += "\n  " + n;
  return s;
}

void writeReportOrWarn(const std::string& dir, const std::string& replayDir) {
  try {
    report::ReportOptions o;
    o.dir = dir;
    o.replayDir = replayDir;
    std::cout << describeReport(report::writeReport(o)) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "gaittune: warning: no report.html: " << e.what() << "\n";
  }
}

namespace {

struct Options {
  std::string dir, replay, out;
  double fps = 30;
};

const Registrar reg(
    "report", "Write report.html: the replayed trot in 3D and the tuning's plots (opens offline in a browser)",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("dir", o->dir, "outputs/<problem> (the folder gaittune tune wrote)")->required();
      app.add_option("--replay", o->replay, "replay folder to animate (default: <dir>/best_replay*, stage 0)");
      app.add_option("--out", o->out, "the HTML file (default: report.html in the replay folder given, else in dir)");
      app.add_option("--fps", o->fps, "animation samples per simulated second")->capture_default_str();
      return [o, &app]() {
        checkNumbers(app, {{"--fps", o->fps, o->fps > 0 && o->fps <= 240, "a sample rate in (0, 240] per second"}});
        if (!o->out.empty()) requireOutputFile(o->out, "--out");
        report::ReportOptions ro;
        ro.dir = o->dir;
        ro.replayDir = o->replay;
        ro.out = o->out;
        ro.fps = o->fps;
        std::cout << describeReport(report::writeReport(ro)) << "\n";
        return 0;
      };
    });

}  // namespace

}  // namespace gaittune::cli
