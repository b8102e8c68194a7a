// gaittune replay: re-simulate a tuned best.yaml, check that it reproduces the stored metrics exactly, and
// write trajectory.csv, summary.json (simulate's keys), the gait plots and report.html (the browser report).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "cycle_scorer.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/command.hpp"
#include "gaittune/io/number_format.hpp"
#include "gaittune/tune/results.hpp"
#include "report_hook.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string best, out, commands;
  double duration = -1, speed = NAN;
  long long perturbSeed = -1;
  int run = 0, stage = -1, threads = 0;
  bool plots = true, report = true;
};

int run(const Options& o) {
  requireInputFile(o.best, "best", "a best.yaml written by gaittune tune");
  const tune::BestFile best = tune::loadBest(o.best);
  tune::ReplayOptions ro;
  ro.stage = o.stage;
  ro.overrides.duration = o.duration;
  ro.overrides.speed = o.speed;
  ro.overrides.seed = o.perturbSeed;
  std::optional<CommandSchedule> course;
  if (!o.commands.empty()) {
    if (!std::isnan(o.speed))
      throw InputError("", "--speed", "either --speed or --commands (its steps give the speeds)");
    requireYamlFile(o.commands, "--commands", "a command schedule (problems/courses/README.md)");
    course = CommandSchedule::load(o.commands);
    ro.overrides.commands = &*course;
    ro.overrides.speed = course->forwardSpeed();  // (the stage of a gain schedule)
    if (o.duration <= 0 && std::isfinite(course->duration())) ro.overrides.duration = course->duration();
  }
  ro.run = o.run;
  ro.threads = o.threads;
  ro.plots = o.plots;
  ro.outDir = o.out;
  if (ro.outDir.empty()) {
    std::string name = "replay";
    if (course) name += "_" + std::filesystem::path(o.commands).stem().string();
    if (o.perturbSeed >= 0) name += "_seed" + std::to_string(o.perturbSeed);
    ro.outDir = (std::filesystem::path(o.best).parent_path() / name).string();
  }
  requireOutputFolder(ro.outDir, "--out");
  const tune::Problem problem = tune::parseProblem(best.problemText, best.problemFile);
  ro.cycle = cycleScorerFor(problem);
  const tune::ReplayResult r = tune::replayBest(best, problem, o.best, ro);
  std::cout << r.report << "\n";
  if (course) {
    const auto& s = r.recorded.summary;
    auto v = [](double x) { return io::significant(x); };
    std::cout << "replay course: tracking rms vx/vy " << v(s.trackVxRms) << "/" << v(s.trackVyRms) << " m/s, wz "
              << v(s.trackWzRms) << " rad/s; heading error " << v(s.headingErrEndDeg) << " deg at the end (max "
              << v(s.headingErrMaxDeg) << "), " << v(s.pathDeviationEnd) << " m from the commanded path\n";
  }
  std::cout << "-> " << ro.outDir << "\n";
  if (o.report) {
    const std::filesystem::path folder = std::filesystem::path(o.best).parent_path();
    writeReportOrWarn(folder.empty() ? "." : folder.string(), ro.outDir);
  }
  if (r.checked && !r.reproduced) {
    std::cerr << "gaittune: error: the replay does not reproduce the stored metrics\n";
    return 1;
  }
  return 0;
}

const Registrar reg(
    "replay", "Re-simulate a tuned best.yaml (reproduces its metrics; trajectory, summary, plots)", [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("best", o->best, "outputs/<problem>/best.yaml")->required();
      app.add_option("--duration", o->duration, "simulated time of the recorded run (s)");
      app.add_option("--speed", o->speed, "commanded speed (m/s; picks the nearest schedule stage)");
      app.add_option("--commands", o->commands, "drive a course instead (problems/courses/*.yaml; course.png)");
      app.add_option("--perturb-seed", o->perturbSeed,
                     "perturb the initial joint angles and velocities with this seed (0: none)");
      app.add_option("--run", o->run, "which run (scenario x seed) of the stage to record")->capture_default_str();
      app.add_option("--stage", o->stage, "gain-schedule stage (default: by --speed, else 0)");
      app.add_option("--threads", o->threads, "threads (0: all cores, at most 1024)");
      app.add_option("--out", o->out, "output folder (default: beside best.yaml, replay*/)");
      app.add_flag("!--no-plots", o->plots, "skip the plots");
      app.add_flag("!--no-report", o->report, "skip report.html (the replay in 3D with the tuning's plots)");
      return [o, &app]() {
        const Options& v = *o;
        checkNumbers(app, {{"--duration", v.duration, v.duration > 0 && v.duration <= 1e6, "a duration in (0, 1e6] s"},
                           {"--speed", v.speed, std::abs(v.speed) <= 20, "a speed in [-20, 20] m/s"},
                           {"--perturb-seed", double(v.perturbSeed), v.perturbSeed >= 0, "a seed >= 0 (0: none)"},
                           {"--run", double(v.run), v.run >= 0, "a run index >= 0"},
                           {"--stage", double(v.stage), v.stage >= 0, "a stage index >= 0"},
                           threadsRule(v.threads)});
        return run(v);
      };
    });

}  // namespace

}  // namespace gaittune::cli
