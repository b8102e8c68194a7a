#include "gaittune/sim/run_output.hpp"

#include <cmath>
#include <cstdio>

#include "gaittune/io/files.hpp"
#include "gaittune/io/plot.hpp"

namespace gaittune::sim {

nlohmann::ordered_json summaryJson(const SimulateSummary& s, double commandedSpeed) {
  nlohmann::ordered_json j;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
  j["fell"] = s.fell;
  j["fall_reason"] = s.fallReason;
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
  j["distance_x_m"] = num(s.distanceX);
  return j;
}

bool writeGaitPlots(const std::string& dir, const Trajectory& t, double commandedSpeed, double zoomSeconds) {
  const int cT = t.column("time_s"), cVx = t.column("world_vx_m_s"), cZ = t.column("base_z_m"),
            cR = t.column("roll_deg"), cP = t.column("pitch_deg"), cRd = t.column("roll_des_rad"),
            cPd = t.column("pitch_des_rad"), cTorso = t.column("torso_control"), cCmd = t.column("speed_cmd_m_s");
  if (cT < 0 || cVx < 0 || cZ < 0 || cR < 0 || cP < 0 || t.rows() == 0) return false;
  const std::string csv = dir + "/gait.csv";
  {
    io::CsvWriter w(csv, {"time_s", "vx_m_s", "vx_cmd_m_s", "height_m", "roll_deg", "roll_des_deg", "pitch_deg",
                          "pitch_des_deg", "torso_control"});
    for (int r = 0; r < t.rows(); ++r) {
      // Set-points only while the torso controller acts (stance); elsewhere NaN leaves a gap in the plot.
      const bool on = cTorso >= 0 && t.at(r, cTorso) > 0.5;
      const double rd = on && cRd >= 0 ? t.at(r, cRd) * 180 / M_PI : NAN;
      const double pd = on && cPd >= 0 ? t.at(r, cPd) * 180 / M_PI : NAN;
      w.row({t.at(r, cT), t.at(r, cVx), cCmd >= 0 ? t.at(r, cCmd) : commandedSpeed, t.at(r, cZ), t.at(r, cR), rd,
             t.at(r, cP), pd, on ? 1.0 : 0.0});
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
  auto panel = [](const std::string& title, const char* ylabel, std::vector<io::PlotSeries> s,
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
        panel("forward velocity" + what, "m/s",
              {series("vx_m_s", "world v_x"), series("vx_cmd_m_s", "command", "dt 2")}, range),
        panel("base height", "m", {series("height_m", "z")}, range),
        panel("roll", "deg", {series("roll_deg", "roll"), series("roll_des_deg", "desired (stance)", "lw 2")}, range),
        panel("pitch", "deg", {series("pitch_deg", "pitch"), series("pitch_des_deg", "desired (stance)", "lw 2")},
              range)};
  };
  const double tEnd = t.at(t.rows() - 1, cT), tStart = t.at(0, cT);
  char range[96];
  std::snprintf(range, sizeof range, "[%.6f:%.6f]", std::max(tStart, tEnd - zoomSeconds), tEnd);
  bool ok = io::renderPlot(dir + "/gait.png", panels("", " (whole run)"), 1000, 900, 1);
  ok = io::renderPlot(dir + "/fig9.png", panels(range, " (last strides, cf. paper Fig. 9)"), 1000, 900, 1) && ok;
  return ok;
}

}  // namespace gaittune::sim
