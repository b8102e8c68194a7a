// gaittune figures: the paper's Fig. 10 and Fig. 11 comparisons re-run on a trot, as tables and plots.
//   Fig. 10: the same trot with the task weights [w_wx w_wy w_wz w_vx w_vy w_vz] = [10, 10, 1, 1, 1, 1] (Fig. 9)
//            and [2, 2, 1, 1, 3, 1] (Fig. 10): peak-to-peak lateral velocity and roll, stance tracking errors.
//   Fig. 11: the ground reaction forces over one stance of the closed-chain OSC without force sensing
//            (osc-closed) beside the open-chain OSC with sensed forces (osc-open), same parameters.
// The paper reports, for Fig. 10 against Fig. 9, 60 % less peak-to-peak v_y and over 120 % larger roll
// oscillation; for Fig. 11, x and z forces nearly indistinguishable and a faster lateral force response of the
// closed chain. This command measures the same quantities here; docs/control.md discusses where they differ.
// Exit 0: every run trotted to the end; 3: a run fell (its row says when); 2: bad input (nothing written).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "gaittune/common/error.hpp"
#include "gaittune/control/controller_factory.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/io/files.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/model/robot.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulate.hpp"
#include "gaittune/tune/problem.hpp"
#include "gaittune/tune/results.hpp"

namespace gaittune::cli {

namespace {

struct Options {
  std::string best, params, model, out;
  double speed = NAN, duration = 20, scoreAfter = 10;
  int stage = -1;
  bool plots = true;
};

struct Run {
  std::string name, controller;
  ControllerParams params;
  sim::Trajectory trajectory;
  sim::SimulateSummary summary;
};

void simulateRun(const Robot& robot, double speed, const Options& o, Run& run) {
  ControllerContext ctx{robot.model, robot.config, 1000, "", speed};
  std::unique_ptr<Controller> controller = makeController(run.controller, ctx, run.params);
  sim::Simulation sim(robot.model, robot.config, sim::SimOptions{});
  sim::startRun(sim, *controller, sim::startState(sim, {}));
  sim::SimulateOptions opt;
  opt.duration = o.duration;
  opt.commandedSpeed = speed;
  opt.scoreAfter = o.scoreAfter;
  run.summary = sim::simulate(sim, *controller, opt, &run.trajectory);
}

// max - min of a column over rows with time >= from (NaN if none).
double peakToPeak(const sim::Trajectory& t, const std::string& column, double from) {
  const int cT = t.column("time_s"), c = t.column(column);
  double lo = INFINITY, hi = -INFINITY;
  for (int r = 0; r < t.rows(); ++r)
    if (t.at(r, cT) >= from) {
      lo = std::min(lo, t.at(r, c));
      hi = std::max(hi, t.at(r, c));
    }
  return hi >= lo ? hi - lo : NAN;
}

// Rows [first, last] of the last complete stance of pair 0 (LF+RH: phase 2 entered, then back to swing 0),
// or {-1, -1}.
std::pair<int, int> lastStanceRows(const sim::Trajectory& t) {
  const int cPair = t.column("pair0_phase");
  if (cPair < 0) return {-1, -1};
  int last = -1;
  for (int r = t.rows() - 1; r > 0; --r) {
    const double ph = t.at(r, cPair), prev = t.at(r - 1, cPair);
    if (last < 0 && ph == 0 && prev >= 2) last = r - 1;
    if (last > 0 && ph == 2 && prev < 2) return {r, last};
  }
  return {-1, -1};
}

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string fellNote(const Run& r) {
  return r.summary.fell ? "fell at " + fmt(r.summary.survivedSeconds) + " s (" + r.summary.fallReason + ")"
                        : "trots " + fmt(r.summary.survivedSeconds) + " s";
}

nlohmann::ordered_json orNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

// One weighting's row of the Fig. 10 table and its JSON entry; returns its v_y and roll peak-to-peak (NaN if it
// fell: a fall's swings are not the gait's).
std::pair<double, double> fig10Row(const Run& r, double from, std::ostringstream& md, nlohmann::ordered_json& json) {
  const double vy = r.summary.fell ? NAN : peakToPeak(r.trajectory, "world_vy_m_s", from);
  const double roll = r.summary.fell ? NAN : peakToPeak(r.trajectory, "roll_deg", from);
  md << "| " << r.name << " | " << fellNote(r) << " | " << fmt(vy) << " | " << fmt(roll) << " | "
     << fmt(r.summary.stanceRollErrMaxDeg) << " | " << fmt(r.summary.stancePitchErrMaxDeg) << " | "
     << fmt(r.summary.stanceRollErrRmsDeg) << " |\n";
  json["fig10"].push_back({{"weights", r.name},
                           {"fell", r.summary.fell},
                           {"survived_s", r.summary.survivedSeconds},
                           {"vy_peak_to_peak_m_s", orNull(vy)},
                           {"roll_peak_to_peak_deg", orNull(roll)},
                           {"stance_roll_err_max_deg", orNull(r.summary.stanceRollErrMaxDeg)},
                           {"stance_pitch_err_max_deg", orNull(r.summary.stancePitchErrMaxDeg)},
                           {"stance_roll_err_rms_deg", orNull(r.summary.stanceRollErrRmsDeg)}});
  return {vy, roll};
}

// The last 2.5 strides of each run (the paper's window), time relative to the window's start.
void writeFig10Csv(const std::vector<Run>& runs, const std::string& csv) {
  io::CsvWriter w(csv, {"t_s", "vy_fig9_m_s", "roll_fig9_deg", "pitch_fig9_deg", "vy_fig10_m_s", "roll_fig10_deg",
                        "pitch_fig10_deg"});
  const double window = 1.25;  // s, about 2.5 strides of a 0.5 s trot stride
  std::vector<int> start(2);
  for (size_t i = 0; i < 2; ++i) {
    const sim::Trajectory& t = runs[i].trajectory;
    const double tEnd = t.at(t.rows() - 1, t.column("time_s"));
    int r = t.rows() - 1;
    while (r > 0 && t.at(r, t.column("time_s")) > tEnd - window) --r;
    start[i] = r;
  }
  const int n = std::min(runs[0].trajectory.rows() - start[0], runs[1].trajectory.rows() - start[1]);
  for (int k = 0; k < n; ++k) {
    std::vector<double> row{runs[0].trajectory.at(start[0] + k, runs[0].trajectory.column("time_s")) -
                            runs[0].trajectory.at(start[0], runs[0].trajectory.column("time_s"))};
    for (size_t i = 0; i < 2; ++i)
      for (const char* c : {"world_vy_m_s", "roll_deg", "pitch_deg"})
        row.push_back(runs[i].trajectory.at(start[i] + k, runs[i].trajectory.column(c)));
    w.row(row);
  }
  w.close();
}

void plotFig10(const std::vector<Run>& runs, const std::string& csv, const std::string& png) {
  auto s = [&](const char* y, const std::string& title, const char* extra = "") {
    io::PlotSeries x;
    x.csvPath = csv;
    x.xColumn = "t_s";
    x.yColumn = y;
    x.title = title;
    x.extra = extra;
    return x;
  };
  auto p = [](const std::string& title, const std::string& ylabel, std::vector<io::PlotSeries> series) {
    io::PlotPanel panel;
    panel.title = title;
    panel.xlabel = "time in the last 1.25 s (s)";
    panel.ylabel = ylabel;
    panel.series = std::move(series);
    return panel;
  };
  io::renderPlot(
      png,
      {p("lateral velocity", "v_y (m/s)", {s("vy_fig9_m_s", runs[0].name), s("vy_fig10_m_s", runs[1].name, "dt 2")}),
       p("roll", "roll (deg)", {s("roll_fig9_deg", runs[0].name), s("roll_fig10_deg", runs[1].name, "dt 2")}),
       p("pitch", "pitch (deg)", {s("pitch_fig9_deg", runs[0].name), s("pitch_fig10_deg", runs[1].name, "dt 2")})},
      900, 900);
}

// Fig. 10: both weightings; returns the Markdown section and writes fig10.csv / fig10.png.
std::string figure10(const std::vector<Run>& runs, const Options& o, const std::string& dir,
                     nlohmann::ordered_json& json) {
  const double from = o.scoreAfter;
  std::ostringstream md;
  md << "## Fig. 10: task weights (scored after " << fmt(from) << " s of " << fmt(o.duration) << " s)\n\n"
     << "| weights [wx wy wz vx vy vz] | run | v_y peak-to-peak (m/s) | roll peak-to-peak (deg) | "
        "stance roll err max (deg) | stance pitch err max (deg) | stance roll err RMS (deg) |\n"
     << "|---|---|---|---|---|---|---|\n";
  const auto [vy0, roll0] = fig10Row(runs[0], from, md, json);
  const auto [vy1, roll1] = fig10Row(runs[1], from, md, json);
  md << "\nLateral weights against the paper's Fig. 9 weights: v_y peak-to-peak "
     << (std::isfinite(vy0 * vy1) ? fmt(100 * (vy1 / vy0 - 1), 3) + " %" : std::string("not measured"))
     << ", roll peak-to-peak "
     << (std::isfinite(roll0 * roll1) ? fmt(100 * (roll1 / roll0 - 1), 3) + " %" : std::string("not measured"))
     << " (paper: -60 % and more than +120 %).\n";
  writeFig10Csv(runs, dir + "/fig10.csv");
  if (o.plots) plotFig10(runs, dir + "/fig10.csv", dir + "/fig10.png");
  return md.str();
}

const char* const kAxes[3] = {"x", "y", "z"};

// The columns of a foot's ground reaction force (x, y, z), or an empty list when the trajectory lacks one.
std::vector<int> grfColumns(const sim::Trajectory& t, const std::string& foot) {
  std::vector<int> c;
  for (const char* axis : kAxes) c.push_back(t.column(foot + "_grf_" + axis + "_n"));
  if (std::find(c.begin(), c.end(), -1) != c.end()) c.clear();
  return c;
}

// Fig. 11's comparison of the two runs' forces over the stance both completed, aligned at touchdown.
struct Fig11Stats {
  int n = 0;
  double diffSq[3] = {0, 0, 0}, peak[3] = {0, 0, 0};
};

// Writes the aligned stances' forces (fig11.csv) and returns their differences and peaks.
Fig11Stats writeFig11Csv(const std::vector<Run>& runs, const std::pair<int, int> (&st)[2],
                         const std::vector<int> (&grf)[2], const std::string& csv) {
  Fig11Stats s;
  s.n = std::min(st[0].second - st[0].first, st[1].second - st[1].first) + 1;
  io::CsvWriter w(csv, {"t_s", "closed_x_n", "closed_y_n", "closed_z_n", "open_x_n", "open_y_n", "open_z_n",
                        "closed_torso_control"});
  const sim::Trajectory& a = runs[0].trajectory;
  const int cTorso = a.column("torso_control");
  for (int k = 0; k < s.n; ++k) {
    std::vector<double> row{a.at(st[0].first + k, a.column("time_s")) - a.at(st[0].first, a.column("time_s"))};
    double f[2][3];
    for (size_t i = 0; i < 2; ++i)
      for (int ax = 0; ax < 3; ++ax) {
        f[i][ax] = runs[i].trajectory.at(st[i].first + k, grf[i][ax]);
        row.push_back(f[i][ax]);
      }
    for (int ax = 0; ax < 3; ++ax) {
      s.diffSq[ax] += (f[0][ax] - f[1][ax]) * (f[0][ax] - f[1][ax]);
      s.peak[ax] = std::max({s.peak[ax], std::abs(f[0][ax]), std::abs(f[1][ax])});
    }
    row.push_back(cTorso >= 0 ? a.at(st[0].first + k, cTorso) : NAN);
    w.row(row);
  }
  w.close();
  return s;
}

void plotFig11(const std::string& csv, const std::string& png) {
  std::vector<io::PlotPanel> panels;
  for (int ax = 0; ax < 3; ++ax) {
    io::PlotPanel p;
    p.title = std::string("LF ground reaction force ") + kAxes[ax] + " over one stance (cf. paper Fig. 11)";
    p.xlabel = "time from touchdown (s)";
    p.ylabel = std::string("F_") + kAxes[ax] + " (N)";
    for (int i = 0; i < 2; ++i) {
      io::PlotSeries s;
      s.csvPath = csv;
      s.xColumn = "t_s";
      s.yColumn = std::string(i == 0 ? "closed_" : "open_") + kAxes[ax] + "_n";
      s.title = i == 0 ? "closed chain, no force sensing (osc-closed)" : "open chain, sensed forces (osc-open)";
      s.extra = i == 0 ? "" : "dt 2";
      p.series.push_back(s);
    }
    panels.push_back(p);
  }
  io::renderPlot(png, panels, 900, 900);
}

// Fig. 11: the LF foot's GRF (its columns named `foot`) over the last complete LF+RH stance of both controllers,
// aligned at touchdown.
std::string figure11(const std::vector<Run>& runs, const Options& o, const std::string& dir, const std::string& foot,
                     nlohmann::ordered_json& json) {
  std::ostringstream md;
  md << "## Fig. 11: ground reaction forces over one stance (LF foot), closed chain without force sensing "
        "against open chain with sensed forces\n\n";
  std::pair<int, int> st[2];
  for (size_t i = 0; i < 2; ++i)
    st[i] = runs[i].trajectory.rows() ? lastStanceRows(runs[i].trajectory) : std::pair{-1, -1};
  if (st[0].first < 0 || st[1].first < 0 || runs[0].summary.fell || runs[1].summary.fell) {
    md << "not measured: " << runs[0].name << " " << fellNote(runs[0]) << ", " << runs[1].name << " "
       << fellNote(runs[1]) << " (a complete stance of both is needed)\n";
    return md.str();
  }
  const std::vector<int> grf[2] = {grfColumns(runs[0].trajectory, foot), grfColumns(runs[1].trajectory, foot)};
  if (foot.empty() || grf[0].empty() || grf[1].empty()) {
    md << "not measured: the runs recorded no ground reaction forces of the LF foot"
       << (foot.empty() ? std::string(" (the robot is not a quadruped)") : " (" + foot + "_grf_x_n ...)") << "\n";
    return md.str();
  }
  const std::string csv = dir + "/fig11.csv";
  const Fig11Stats s = writeFig11Csv(runs, st, grf, csv);
  md << "| axis | peak magnitude (N) | RMS difference closed - open (N) | relative to peak |\n|---|---|---|---|\n";
  for (int ax = 0; ax < 3; ++ax) {
    const double rms = std::sqrt(s.diffSq[ax] / s.n);
    json["fig11"][kAxes[ax]] = {{"peak_n", s.peak[ax]}, {"rms_difference_n", rms}};
    md << "| " << kAxes[ax] << " | " << fmt(s.peak[ax]) << " | " << fmt(rms) << " | " << fmt(100 * rms / s.peak[ax], 3)
       << " % |\n";
  }
  json["fig11"]["stance_steps"] = s.n;
  md << "\nStance of " << s.n << " control steps (" << fmt(s.n * 1e-3) << " s) compared from touchdown.\n";
  if (o.plots) plotFig11(csv, dir + "/fig11.png");
  return md.str();
}

int run(const Options& o) {
  ControllerParams params;
  std::string modelPath, robotConfig, outDir = o.out;
  double speed = o.speed;
  if (!o.best.empty()) {
    if (!o.params.empty()) throw InputError("", "--params", "either a best.yaml or --params, not both");
    requireInputFile(o.best, "best", "a best.yaml written by gaittune tune");
    const tune::BestFile best = tune::loadBest(o.best);
    const tune::Problem problem = tune::parseProblem(best.problemText, best.problemFile);
    const int stage = tune::chooseStage(best, o.stage, o.speed, o.best);
    params = best.stages[stage].params;
    // A one-speed best.yaml has no stage speed (null): the speed its problem's first scenario commands.
    if (!std::isfinite(speed)) speed = best.stages[stage].speed;
    if (!std::isfinite(speed)) speed = problem.stageScenarios(std::min(stage, problem.stageCount() - 1)).at(0).speed;
    modelPath = problem.model;
    robotConfig = problem.robotConfig;
    if (outDir.empty()) outDir = (std::filesystem::path(o.best).parent_path() / "figures").string();
  } else {
    if (o.params.empty()) throw InputError("", "best", "a best.yaml, or --params FILE with --speed");
    if (!std::isfinite(speed)) throw InputError("", "--speed", "a commanded speed with --params");
    if (outDir.empty()) throw InputError("", "--out", "an output folder with --params");
    requireYamlFile(o.params, "--params", "a controller parameter file (problems/params/README.md)");
    if (!o.model.empty()) requireInputFile(o.model, "--model", "a URDF file");
    params = ControllerParams::load(o.params);
    modelPath = o.model.empty() ? defaultModelPath() : o.model;
  }
  requireOutputFolder(outDir, "--out");
  const Robot robot = io::loadRobot(modelPath, robotConfig);

  std::vector<Run> runs(4);
  runs[0] = {"[10, 10, 1, 1, 1, 1] (Fig. 9)", "osc-closed", params, {}, {}};
  runs[1] = {"[2, 2, 1, 1, 3, 1] (Fig. 10)", "osc-closed", params, {}, {}};
  runs[0].params.wWx = runs[0].params.wWy = 10;
  runs[0].params.wWz = runs[0].params.wVx = runs[0].params.wVy = runs[0].params.wVz = 1;
  runs[1].params.wWx = runs[1].params.wWy = 2;
  runs[1].params.wWz = runs[1].params.wVx = runs[1].params.wVz = 1;
  runs[1].params.wVy = 3;
  runs[2] = {"osc-closed", "osc-closed", params, {}, {}};
  runs[3] = {"osc-open", "osc-open", params, {}, {}};
  std::cerr << "figures: 4 runs of " << fmt(o.duration) << " s at " << fmt(speed) << " m/s\n";
  for (Run& r : runs) {
    simulateRun(robot, speed, o, r);
    std::cerr << "figures: " << r.controller << " " << r.name << ": " << fellNote(r) << "\n";
  }
  // Fig. 11's foot: the LF leg of the trot's pair 0, by its role whatever the URDF calls the frame.
  const std::string lfFoot =
      robot.config.legs.size() == 4 ? footLabel(robot.model, robot.config, kPairZeroCorners[0]) : std::string();
  nlohmann::ordered_json json;
  json["speed_m_s"] = speed;
  json["duration_s"] = o.duration;
  json["score_after_s"] = o.scoreAfter;
  std::ostringstream md;
  md << "# Paper figures re-run at " << fmt(speed) << " m/s\n\n"
     << "Parameters: " << (o.best.empty() ? o.params : o.best) << "\n\n"
     << figure10({runs[0], runs[1]}, o, outDir, json) << "\n"
     << figure11({runs[2], runs[3]}, o, outDir, lfFoot, json);
  io::writeFileAtomic(outDir + "/figures.md", md.str());
  io::writeFileAtomic(outDir + "/figures.json", json.dump(2) + "\n");
  std::cout << md.str() << "\n-> " << outDir << "\n";
  for (const Run& r : runs)
    if (r.summary.fell) return 3;
  return 0;
}

const Registrar reg(
    "figures", "The paper's Fig. 10 (task weights) and Fig. 11 (GRFs, closed vs open chain) re-run on a trot",
    [](CLI::App& app) {
      auto o = std::make_shared<Options>();
      app.add_option("best", o->best, "outputs/<problem>/best.yaml (or use --params)");
      app.add_option("--params", o->params, "a controller parameter file instead of a best.yaml");
      app.add_option("--model", o->model, "with --params: the URDF (default the built-in quadruped)");
      app.add_option("--speed", o->speed, "commanded speed (m/s; required with --params, else the tuned one)");
      app.add_option("--stage", o->stage, "gain-schedule stage (default: by --speed, else 0)");
      app.add_option("--duration", o->duration, "simulated time per run (s)")->capture_default_str();
      app.add_option("--score-after", o->scoreAfter, "s not scored at the start")->capture_default_str();
      app.add_option("--out", o->out, "output folder (default: beside best.yaml, figures/)");
      app.add_flag("!--no-plots", o->plots, "skip fig10.png / fig11.png");
      return [o, &app]() {
        const Options& v = *o;
        checkNumbers(app, {{"--speed", v.speed, std::abs(v.speed) <= 20, "a speed in [-20, 20] m/s"},
                           {"--stage", double(v.stage), v.stage >= 0, "a stage index >= 0"},
                           {"--duration", v.duration, v.duration > 2 && v.duration <= 1e4, "a duration in (2, 1e4] s"},
                           {"--score-after", v.scoreAfter, v.scoreAfter >= 0 && v.scoreAfter < v.duration - 1,
                            "a time in [0, duration - 1) s"}});
        return run(v);
      };
    });

}  // namespace

}  // namespace gaittune::cli
