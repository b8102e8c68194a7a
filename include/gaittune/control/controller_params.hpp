// ControllerParams: every gain, weight, nominal value and threshold of the trot controller (paper Sec. 5,
// Fig. 6) as one named parameter set, read from YAML (problems/params/README.md documents units and defaults).
//
// Names are "group.key" (gait, phase, step, swing, stance, hip); the YAML file nests them by group:
//   stance:
//     w_wx: 10
// Every parameter has bounds [lo, hi]: a file value outside them, an unknown group or key, or a value that is not
// a number is an InputError(file, "group.key", what was expected). The tuner reads and writes parameters by name
// (get/set/names/spec), so a new tunable only needs a row in the table in controller_params.cpp.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace gaittune {

// A command a gain schedule's stage is tuned at (control/gain_schedule.hpp).
struct CommandPoint {
  double vx = 0;  // m/s, forward
  double vy = 0;  // m/s, lateral
  double wz = 0;  // rad/s, yaw rate
  bool operator==(const CommandPoint&) const = default;
};

struct ControllerParams {
  // gait: command shaping and nominal timing
  double accel = 1.0;          // gait.accel, m/s^2: ramp of the commanded forward and lateral speeds
  double yawAccel = 2.0;       // gait.yaw_accel, rad/s^2: ramp of the commanded yaw rate
  double kHeading = 2.0;       // gait.k_heading, 1/s: heading mode, yaw-rate command per heading error
  double yawRateMax = 1.0;     // gait.yaw_rate_max, rad/s: heading mode, largest yaw-rate command
  double heightTof = 0.62;     // gait.height_tof, m: desired top-of-flight base height h_d
  double stanceTime = 0.2901;  // gait.stance_time, s: nominal expected stance duration T_st
  // phase: contact debouncing and foothold detection
  double debounce = 0.003;      // phase.debounce, s: a contact flag change must persist this long
  double firmSlipSpeed = 0.05;  // phase.firm_slip_speed, m/s: feet slower than this hold firmly
  double firmTime = 0.005;      // phase.firm_time, s: for this long
  double firmMaxTime = 0.06;    // phase.firm_max_time, s: torso control engages at the latest after this
  double minStance = 0.04;      // phase.min_stance, s: no compression / liftoff detection before this
  // step: Raibert-style step controller at TOF
  double neutralGain = 1.152;  // step.neutral_gain, 1: neutral point = gain * v * T_st / 2
  double kVx = 0.08613;        // step.k_vx, m/(m/s): fore-aft placement per forward speed error
  // step.ki_vx, m/(m/s)/step: integral on the error of the mean forward speed since the previous touchdown (per
  // step; a trot's speed dips and recovers within a step, so regulating the touchdown sample leaves the mean off
  // the command).
  double kiVx = 0.05073;
  double iVxMax = 1.2;  // step.i_vx_max, m: clamp of the integral term
  // step.lateral_neutral_gain, 1: the nominal lateral placement of a steering command, this times the commanded
  // lateral speed of the hip (v_y + omega_z x_hip) times T_st / 2; the lateral law is proportional about it.
  double lateralNeutralGain = 0.45;
  double kCentripetal = 0.8;   // step.k_centripetal, 1: feet toward a turn's centre, this h_tof v_x omega_z / g
  double kVy = 0.08;           // step.k_vy, m/(m/s): lateral placement per lateral speed error
  double kYaw = 0.03;          // step.k_yaw, m/(rad/s): lateral scissoring fore vs hind per yaw-rate error
  double legLengthTd = 0.575;  // step.leg_length_td, m: hip-to-foot-centre length at touchdown
  // step.td_length_split, m: the hind legs land d/2 longer and the fore legs d/2 shorter than leg_length_td, so
  // that a pair lands together when the torso comes down with its fore hips lower (docs/control.md, "Where the
  // roll error comes from").
  double tdLengthSplit = 0;
  double maxTdAngle = 0.6;      // step.max_td_angle, rad: clamp of the touchdown leg angles
  double thrustEnergy = 15.49;  // step.thrust_energy, J: nominal knee thrust energy E per stance pair
  double kHeight = 505.7;       // step.k_height, J/m: thrust change per TOF height error
  double thrustMax = 80;        // step.thrust_max, J
  double thrustRate = 8;        // step.thrust_rate, J/step: largest change of E from one step to the next
  double tdPreload = 0.3313;    // step.td_preload, rad: knee spring set-point below its touchdown angle (preload)
  double pitchNominal = 0;      // step.pitch_nominal, rad: pitch setpoint beta_d chosen at TOF (on flat ground)
  // swing: PD servos in leg angle / leg length
  double retract = 0.1075;        // swing.retract, m: leg shortening during swing (ground clearance)
  double retractTime = 0.06;      // swing.retract_time, s
  double extendTime = 0.0365;     // swing.extend_time, s: extension to the touchdown length, from top of flight
  double extendLead = 0.05;       // swing.extend_lead, s: without flight, extend T_st + this after the touchdown
  double swingFraction = 0.8849;  // swing.swing_fraction, 1: leg angle reaches its target after this part of T_st
  // swing.retraction, 1: in the last swing.retraction_time s before the expected touchdown the swing leg sweeps
  // back at this fraction of the torso's forward speed (1: the foot lands at rest on the ground), held that far
  // ahead before. Why: a foot that lands sliding skids and sticks, and that stick-slip makes the stride map wander.
  double retraction = 1;
  double retractionTime = 0.03;      // swing.retraction_time, s
  double kpHip = 400, kdHip = 15;    // swing.kp_hip N*m/rad, swing.kd_hip N*m*s/rad
  double kpAbad = 300, kdAbad = 12;  // swing.kp_abad, swing.kd_abad
  double kpKnee = 0, kdKnee = 0;     // swing.kp_knee, swing.kd_knee: direct knee torque added to the spring
  // stance: operational-space torso control (Eqs. 51-55)
  double wWx = 10, wWy = 10, wWz = 1, wVx = 1, wVy = 1, wVz = 1;  // stance.w_*: task weights W (Eq. 54)
  double kRoll = 1149, kdRoll = 52.79;                            // stance.k_roll 1/s^2, stance.kd_roll 1/s (Eq. 51)
  double kPitch = 1056, kdPitch = 75;                             // stance.k_pitch, stance.kd_pitch (Eq. 52)
  double kYawRate = 20;      // stance.k_yaw_rate, 1/s: yaw-rate damping added to the passive yaw
  bool yawPassive = true;    // stance.yaw_passive: the passive yaw acceleration kept in the task (Eq. 53)
  double sigmaCut = 0.01;    // stance.sigma_cut, 1: singular values below sigma_cut*sigma_max dropped
  double groundMass = 0;     // stance.ground_mass, kg: big ground mass; 0 = Eq. 58 heuristic
  double pitchCentre = 1.0;  // stance.pitch_centre, 1: pitch spline end = beta_d - c (beta0 - beta_d)
  double splineMin = 0.05;   // stance.spline_min, s: shortest roll/pitch spline
  double tdDamping = 5;      // stance.td_damping, N*m*s/rad: stance ab/ad+hip damping before foothold
  // hip: the hip-torque baseline (Eqs. 56-57), per stance leg
  double hipKRoll = 600, hipKdRoll = 40;      // hip.k_roll N*m/rad, hip.kd_roll N*m*s/rad
  double hipKPitch = 1500, hipKdPitch = 100;  // hip.k_pitch, hip.kd_pitch
  double hipKYaw = 30;                        // hip.k_yaw, N*m/(rad/s): fore/hind ab/ad yaw damping

  // One parameter: a number (field) or an on/off switch (flag: true/false in YAML, 1/0 through get and set).
  struct Spec {
    const char* name;
    double ControllerParams::*field;
    double lo, hi;
    const char* unit;
    const char* what;
    bool ControllerParams::*flag = nullptr;
    bool isFlag() const { return flag != nullptr; }
  };
  static std::span<const Spec> specs();
  static std::vector<std::string> names();
  static const Spec& spec(const std::string& name);  // InputError("", name, "a parameter name") if unknown

  double value(const Spec& s) const;                // a flag as 1 or 0
  std::string yamlValue(const Spec& s) const;       // as a parameter file writes it: a number, or true / false
  double get(const std::string& name) const;        // a flag as 1 or 0
  void set(const std::string& name, double value);  // InputError when out of [lo, hi] or unknown (a flag: 0 or 1)
  // Task weights (Eq. 54) in task order [wx wy wz vx vy vz].
  void taskWeights(double w[6]) const;

  // Defaults overlaid with the file's values; throws InputError(path, "group.key", expected) on bad input.
  // A best.yaml written by `gaittune tune` is accepted too (its stage's `params:`, every parameter): the one stage,
  // or for a gain schedule the stage whose speed is nearest to `speed` (InputError without a finite speed).
  static ControllerParams load(const std::string& path, double speed = NAN);
  static ControllerParams fromYamlString(const std::string& text, const std::string& sourceName, double speed = NAN);
  // A gain schedule's file (a tune result's best.yaml, or an export: ROS 2 YAML, JSON), from one parse (an
  // envelope's best.yaml holds every run's summary: megabytes). commands: the stages' (lateral_m_s, yaw_rate_rad_s:
  // 0 where absent) where a stage names one, else none; speeds: the stages' forward speeds where there are no
  // commands (one or none for a file of one speed, none for a parameter file); stages: a tune result's parameters,
  // stage by stage (none for an export, whose speeds ControllerParams::load reads one by one). File order throughout.
  struct ScheduleFile {
    std::vector<CommandPoint> commands;
    std::vector<double> speeds;
    std::vector<ControllerParams> stages;
  };
  static ScheduleFile scheduleOf(const std::string& text, const std::string& sourceName);
  // The controller a tune result (best.yaml) or an export (ROS 2 YAML, JSON) names; "" for a parameter file.
  static std::string controllerOf(const std::string& text);
  std::string toYaml() const;  // all parameters, grouped, round-trips through fromYamlString

  // Dimensional scaling to another robot (problems/README.md "Scaling"): every parameter by its unit, with mass
  // ratio m / m_ref, length ratio l / l_ref (leg reach) and time ratio sqrt(l / l_ref); gait.height_tof by the stand
  // height ratio. Clamped to the parameters' own bounds.
  static double unitScale(const std::string& unit, double massRatio, double lengthRatio);
  static double scaleOf(const std::string& name, double massRatio, double lengthRatio, double heightRatio);
  ControllerParams scaledTo(double massRatio, double lengthRatio, double heightRatio) const;
};

}  // namespace gaittune
