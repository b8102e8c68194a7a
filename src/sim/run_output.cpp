#include "gaittune/sim/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaittune/io/files.hpp"
#include "gaittune/io/plot.hpp"
#include "gaittune/model/robot.hpp"

namespace gaittune::sim {

nlohmann::ordered_json summaryJson(const SimulateSummary& s, double commandedSpeed) {
  nlohmann::ordered_json j;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
  j["fell"] = s.fell;
  j["fall_reason"] = s.fallReason;
  j["fall_cause"] = s.fallCause;
  j["survived_s"] = s.survivedSeconds;
  j["control_steps"] = s.controlSteps;
  j["real_time_factor"] = s.realTimeFactor;
  j["wall_s"] = s.wallSeconds;
  j["bullet_us_per_step"] = s.controlSteps ? 1e6 * s.bulletSeconds / s.controlSteps : 0.0;
  j["controller_us_per_step"] = s.controlSteps ? 1e6 * s.controllerSeconds / s.controlSteps : 0.0;
  j["foot_drift_max_m"] = s.footDriftMax;
  j["grf_z_over_mg"] = s.grfZOverMg;
  j["max_foot_penetration_m"] = s.maxPenetration;
  j["base_height_min_m"] = s.minBodyHeight;
  j["base_height_max_m"] = s.maxBodyHeight;
  // Gait scores: means / RMS / maxima over [scored_from_s, end] only (start-up transient not scored).
  j["scored_from_s"] = s.scoreFrom;
  // The note's words stay as they are (the touchdown fields below are of the scored window too): `replay` compares
  // every stored key, so a changed note would make every earlier best.yaml fail to reproduce.
  char note[256];
  std::snprintf(note, sizeof note,
                "means, RMS and maxima of speeds, TOF heights, stance roll/pitch, slips, cost of transport and "
                "torque saturation are taken after scored_from_s (the first %g s are not scored)",
                s.scoreFrom);
  j["scoring_note"] = note;
  j["commanded_speed_m_s"] = commandedSpeed;
  j["steps"] = s.steps;
  j["no_flight_steps"] = s.noFlightSteps;
  j["mean_speed_x"] = num(s.meanSpeedX);
  j["mean_speed_error"] = num(s.speedErrMean);
  j["speed_error_rms"] = num(s.speedErrRms);
  j["mean_speed_y"] = num(s.meanSpeedY);
  j["speed_y_rms"] = num(s.rmsSpeedY);
  j["mean_yaw_rate"] = num(s.meanYawRate);
  j["yaw_rate_rms"] = num(s.rmsYawRate);
  j["tof_count"] = s.tofCount;
  j["tof_height_mean_m"] = num(s.tofHeightMean);
  j["tof_height_min_m"] = num(s.tofHeightMin);
  j["tof_height_max_m"] = num(s.tofHeightMax);
  j["stance_roll_err_rms_deg"] = num(s.stanceRollErrRmsDeg);
  j["stance_roll_err_max_deg"] = num(s.stanceRollErrMaxDeg);
  j["stance_pitch_err_rms_deg"] = num(s.stancePitchErrRmsDeg);
  j["stance_pitch_err_max_deg"] = num(s.stancePitchErrMaxDeg);
  j["stance_roll_rms_deg"] = num(s.stanceRollRmsDeg);
  j["stance_roll_max_deg"] = num(s.stanceRollMaxDeg);
  j["stance_pitch_rms_deg"] = num(s.stancePitchRmsDeg);
  j["stance_pitch_max_deg"] = num(s.stancePitchMaxDeg);
  j["peak_grf_n"] = s.peakGrf;
  j["peak_grf_z_n"] = s.peakGrfZ;
  j["friction_slip_steps"] = s.frictionSlipSteps;
  j["friction_slip_fraction"] = num(s.frictionSlipFraction);
  j["friction_cone_violations"] = s.frictionConeViolations;
  j["cost_of_transport"] = num(s.costOfTransport);
  j["torque_saturation_fraction"] = num(s.torqueSaturationFraction);
  j["velocity_limit_fraction"] = num(s.velocityLimitFraction);
  j["torque_saturation_fraction_run"] = num(s.torqueSaturationFractionRun);
  j["velocity_limit_fraction_run"] = num(s.velocityLimitFractionRun);
  j["distance_x_m"] = num(s.distanceX);
  j["track_vx_mean_m_s"] = num(s.trackVxMean);
  j["track_vx_rms_m_s"] = num(s.trackVxRms);
  j["track_vy_rms_m_s"] = num(s.trackVyRms);
  j["track_wz_rms_rad_s"] = num(s.trackWzRms);
  j["heading_error_max_deg"] = num(s.headingErrMaxDeg);
  j["heading_error_end_deg"] = num(s.headingErrEndDeg);
  j["path_deviation_max_m"] = num(s.pathDeviationMax);
  j["path_deviation_end_m"] = num(s.pathDeviationEnd);
  j["touchdown_groups"] = s.touchdownGroups;
  j["touchdown_spread_mean_ms"] = num(s.touchdownSpreadMeanMs);
  j["touchdown_spread_max_ms"] = num(s.touchdownSpreadMaxMs);
  j["touchdown_fore_lead_mean_ms"] = num(s.touchdownForeLeadMeanMs);
  return j;
}

nlohmann::ordered_json simulateSummaryJson(const SimulateRunInfo& run, const SimulateSummary& summary) {
  nlohmann::ordered_json j;
  j["controller"] = run.controller;
  j["model"] = run.model;
  j["terrain"] = run.sim.terrain.describe();
  j["duration_s"] = run.duration;
  j["perturb_seed"] = run.perturbSeed;
  j["dt_s"] = run.sim.dt;
  j["control_rate_hz"] = run.controlRate;
  j["solver_iterations"] = run.sim.solverIterations;
  j["contact_stiffness_n_m"] = run.sim.contactStiffness;
  j["contact_damping_n_s_m"] = run.sim.contactDamping;
  const nlohmann::ordered_json metrics = summaryJson(summary, run.speed);
  for (const auto& [key, value] : metrics.items()) j[key] = value;
  if (!run.params.empty()) j["params"] = run.params;
  return j;
}

bool writeGaitPlots(const std::string& dir, const Trajectory& t, double commandedSpeed, double zoomSeconds) {
  const int cT = t.column("time_s"), cVx = t.column("world_vx_m_s"), cVy = t.column("world_vy_m_s"),
            cZ = t.column("base_z_m"), cR = t.column("roll_deg"), cP = t.column("pitch_deg"),
            cRd = t.column("roll_des_rad"), cPd = t.column("pitch_des_rad"), cTorso = t.column("torso_control"),
            cCmd = t.column("speed_cmd_m_s"), cPair = t.column("pair0_phase");
  if (cT < 0 || cVx < 0 || cZ < 0 || cR < 0 || cP < 0 || t.rows() == 0) return false;
  // The LF+RH ground reaction forces, for Fig. 11: a quadruped's feet are named by their legs' corners in the
  // trajectory (footLabel), so no robot is needed to find them; a robot without them has no Fig. 11.
  std::vector<int> cGrf;
  for (const int corner : kPairZeroCorners)
    for (const char* axis : {"x", "y", "z"})
      cGrf.push_back(t.column(quadrupedFootLabel(corner) + "_grf_" + axis + "_n"));
  const bool haveGrf = std::find(cGrf.begin(), cGrf.end(), -1) == cGrf.end();
  const std::string csv = dir + "/gait.csv";
  {
    std::vector<std::string> header = {"time_s",   "vx_m_s",       "vx_cmd_m_s", "vy_m_s",        "height_m",
                                       "roll_deg", "roll_des_deg", "pitch_deg",  "pitch_des_deg", "torso_control"};
    if (haveGrf)
      for (const char* c : {"lf_grf_x_n", "lf_grf_y_n", "lf_grf_z_n", "rh_grf_x_n", "rh_grf_y_n", "rh_grf_z_n"})
        header.push_back(c);
    io::CsvWriter w(csv, header);
    std::vector<double> row;
    for (int r = 0; r < t.rows(); ++r) {
      // Set-points only while the torso controller acts (stance); elsewhere NaN leaves a gap in the plot.
      const bool on = cTorso >= 0 && t.at(r, cTorso) > 0.5;
      const double rd = on && cRd >= 0 ? t.at(r, cRd) * 180 / M_PI : NAN;
      const double pd = on && cPd >= 0 ? t.at(r, cPd) * 180 / M_PI : NAN;
      row = {t.at(r, cT),
             t.at(r, cVx),
             cCmd >= 0 ? t.at(r, cCmd) : commandedSpeed,
             cVy >= 0 ? t.at(r, cVy) : NAN,
             t.at(r, cZ),
             t.at(r, cR),
             rd,
             t.at(r, cP),
             pd,
             on ? 1.0 : 0.0};
      if (haveGrf)
        for (const int c : cGrf) row.push_back(t.at(r, c));
      w.row(row);
    }
    w.close();
  }
  auto series = [&](const char* y, const char* title, const char* extra = "") {
    io::PlotSeries x;
    x.csvPath = csv;
    x.xColumn = "time_s";
    x.yColumn = y;
    x.title = title;
    x.extra = extra;
    return x;
  };
  auto panel = [](const std::string& title, const std::string& ylabel, std::vector<io::PlotSeries> s,
                  const std::string& range) {
    io::PlotPanel p;
    p.title = title;
    p.xlabel = "time (s)";
    p.ylabel = ylabel;
    p.series = std::move(s);
    p.xrange = range;
    return p;
  };
  auto panels = [&](const std::string& range, const std::string& what) {
    return std::vector<io::PlotPanel>{
        panel("forward velocity" + what, "v_x (m/s)",
              {series("vx_m_s", "world v_x"), series("vx_cmd_m_s", "command", "dt 2")}, range),
        panel("lateral velocity", "v_y (m/s)", {series("vy_m_s", "world v_y")}, range),
        panel("base height", "z (m)", {series("height_m", "z")}, range),
        panel("roll", "roll (deg)", {series("roll_deg", "roll"), series("roll_des_deg", "desired (stance)", "lw 2")},
              range),
        panel("pitch", "pitch (deg)",
              {series("pitch_deg", "pitch"), series("pitch_des_deg", "desired (stance)", "lw 2")}, range)};
  };
  char range[96];
  const TimeWindow w9 = fig9Window(t, zoomSeconds);
  std::snprintf(range, sizeof range, "[%.6f:%.6f]", w9.t0, w9.t1);
  bool ok = io::renderPlot(dir + "/gait.png", panels("", " (whole run)"), 1000, 1100, 1);
  ok = io::renderPlot(dir + "/fig9.png", panels(range, " (last 2.5 steps, cf. paper Fig. 9)"), 1000, 1100, 1) && ok;
  // Fig. 11: the GRFs of the last complete stance of pair 0 (LF+RH: touchdown phase 2 entered, then swing 0).
  if (!haveGrf || cPair < 0) return ok;
  const TimeWindow w11 = fig11Window(t);
  if (!w11.valid) return ok;
  std::snprintf(range, sizeof range, "[%.4f:%.4f]", w11.t0 - 0.01, w11.t1 + 0.01);
  std::vector<io::PlotPanel> fig11;
  for (const std::string a : {"x", "y", "z"}) {
    const std::string lf = "lf_grf_" + a + "_n", rh = "rh_grf_" + a + "_n";
    fig11.push_back(panel("GRF " + a + " over one stance of LF+RH (cf. paper Fig. 11)", "F_" + a + " (N)",
                          {series(lf.c_str(), "LF"), series(rh.c_str(), "RH", "dt 2")}, range));
  }
  return io::renderPlot(dir + "/fig11.png", fig11, 900, 900) && ok;
}

bool writeCoursePlots(const std::string& dir, const Trajectory& t) {
  const int cT = t.column("time_s"), cX = t.column("base_x_m"), cY = t.column("base_y_m"), cPsi = t.column("yaw_deg"),
            cVx = t.column("world_vx_m_s"), cVy = t.column("world_vy_m_s"), cWz = t.column("base_wz_rad_s"),
            cVxc = t.column("speed_cmd_m_s"), cVyc = t.column("lateral_cmd_m_s"), cWzc = t.column("yaw_rate_cmd_rad_s"),
            cHc = t.column("heading_cmd_rad");
  if (std::min({cT, cX, cY, cPsi, cVx, cVy, cWz, cVxc, cVyc, cWzc, cHc}) < 0 || t.rows() < 2) return false;
  const std::string csv = dir + "/course.csv";
  {
    io::CsvWriter w(csv, {"time_s", "x_m", "y_m", "x_cmd_m", "y_cmd_m", "heading_deg", "heading_cmd_deg", "vx_m_s",
                          "vx_cmd_m_s", "vy_m_s", "vy_cmd_m_s", "wz_rad_s", "wz_cmd_rad_s"});
    CommandedPath path;
    for (int r = 0; r < t.rows(); ++r) {
      const double psi = t.at(r, cPsi) * M_PI / 180, c = std::cos(psi), s = std::sin(psi);
      const double dt = r > 0 ? t.at(r, cT) - t.at(r - 1, cT) : 0;
      path.step(t.at(r, cVxc), t.at(r, cVyc), t.at(r, cWzc), t.at(r, cHc), dt, psi, Vec3(t.at(r, cX), t.at(r, cY), 0));
      const double vx = t.at(r, cVx), vy = t.at(r, cVy);
      w.row({t.at(r, cT), t.at(r, cX), t.at(r, cY), path.position.x(), path.position.y(), t.at(r, cPsi),
             path.heading * 180 / M_PI, c * vx + s * vy, t.at(r, cVxc), -s * vx + c * vy, t.at(r, cVyc), t.at(r, cWz),
             t.at(r, cWzc)});
    }
    w.close();
  }
  auto series = [&](const char* x, const char* y, const char* title, const char* extra = "") {
    return io::PlotSeries{csv, x, y, title, "lines", extra};
  };
  auto panel = [](const std::string& title, const std::string& xl, const std::string& yl, std::vector<io::PlotSeries> s,
                  const std::string& raw = "") {
    io::PlotPanel p;
    p.title = title, p.xlabel = xl, p.ylabel = yl, p.series = std::move(s), p.raw = raw;
    return p;
  };
  const std::vector<io::PlotPanel> panels = {
      panel("path seen from above", "x (m)", "y (m)",
            {series("x_m", "y_m", "actual"), series("x_cmd_m", "y_cmd_m", "commanded", "dt 2")}, "set size ratio -1"),
      panel("forward speed (heading frame)", "time (s)", "v_x (m/s)",
            {series("time_s", "vx_m_s", "actual"), series("time_s", "vx_cmd_m_s", "command", "dt 2")}),
      panel("lateral speed (heading frame)", "time (s)", "v_y (m/s)",
            {series("time_s", "vy_m_s", "actual"), series("time_s", "vy_cmd_m_s", "command", "dt 2")}),
      panel("yaw rate", "time (s)", "omega_z (rad/s)",
            {series("time_s", "wz_rad_s", "actual (torso z)"), series("time_s", "wz_cmd_rad_s", "command", "dt 2")}),
      panel("heading", "time (s)", "heading (deg)",
            {series("time_s", "heading_deg", "actual"), series("time_s", "heading_cmd_deg", "commanded", "dt 2")})};
  return io::renderPlot(dir + "/course.png", panels, 900, 1500);
}

TimeWindow fig9Window(const Trajectory& t, double zoomSeconds) {
  TimeWindow w;
  const int cT = t.column("time_s"), cSteps = t.column("steps");
  if (cT < 0 || t.rows() == 0) return w;
  const double tEnd = t.at(t.rows() - 1, cT), tStart = t.at(0, cT);
  double window = zoomSeconds;
  if (cSteps >= 0) {
    std::vector<double> td;
    for (int r = 1; r < t.rows(); ++r)
      if (t.at(r, cSteps) > t.at(r - 1, cSteps)) td.push_back(t.at(r, cT));
    if (td.size() >= 4) window = 2.5 * (td.back() - td[td.size() - 4]) / 3;
  }
  w.t0 = std::max(tStart, tEnd - window);
  w.t1 = tEnd;
  w.valid = true;
  return w;
}

TimeWindow fig11Window(const Trajectory& t) {
  TimeWindow w;
  const int cT = t.column("time_s"), cPair = t.column("pair0_phase");
  if (cT < 0 || cPair < 0) return w;
  double t0 = -1, t1 = -1;
  for (int r = t.rows() - 1; r > 0 && t0 < 0; --r) {
    const double ph = t.at(r, cPair), prev = t.at(r - 1, cPair);
    if (t1 < 0 && ph == 0 && prev >= 2) t1 = t.at(r, cT);
    if (t1 > 0 && ph == 2 && prev < 2) t0 = t.at(r, cT);
  }
  if (t0 < 0) return w;
  w.t0 = t0;
  w.t1 = t1;
  w.valid = true;
  return w;
}

}  // namespace gaittune::sim
