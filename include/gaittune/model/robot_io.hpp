// What a controller sees and returns each control step (contact readings in, joint torques and knee spring
// set-points out), and the robot's actuation layout (feet, knee series springs, stand pose). No Bullet here:
// the simulator fills these types, the controller reads them, neither sees the other.
//
// Legend:
//   feet[k]          frame index of foot k (a point foot, sphere centre); ContactReadings are in this order
//   knees[k]         body index of knee k (its joint carries the series spring); Commands::kneeDelta in this order
//   KneeSpring       in knee flexion coordinates f = sign (theta - straight) (model/robot_description.hpp):
//                    tau_f = k (f0 + delta - f) - c fdot, delta moved by the actuator at |d delta/dt| <= deltaRateMax
//                    toward its command; the joint sees tau = sign tau_f
//   KneeActuation    Spring: the simulation applies the series spring (delta is a simulated actuator state);
//                    Direct: rigid knees driven by their motors; the controller emulates the same spring (a virtual
//                    leg spring in its torque command) and its stance OSC solves for the knees too
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_description.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune {

// One foot's contact this step. Forces are world-frame forces of the ground ON the robot (N), summed over the
// foot's contact points; the force is the solver's impulse over the step divided by dt. A foot sphere of radius r
// touches the ground at its centre - r normal_W.
struct ContactReading {
  bool inContact = false;
  Vec3 force_W = Vec3::Zero();    // ground reaction force on the robot, world frame (N)
  Vec3 point_W = Vec3::Zero();    // contact point (on the ground side), world frame (m); the foot centre if none
  Vec3 normal_W = Vec3::UnitZ();  // unit ground normal at the contact, toward the robot (world z if none)
  double slipSpeed = 0;           // tangential speed of the foot's contact point relative to the ground (m/s)
};

struct ContactReadings {
  std::vector<ContactReading> feet;  // one per RobotConfig::feet, same order
  bool bodyContact = false;          // any non-foot collider touches the ground (a fall)
  int touchBody = -1;                // then the first such body this step (body index), else -1
  Vec3 totalForce_W() const {
    Vec3 f = Vec3::Zero();
    for (const auto& c : feet) f += c.force_W;
    return f;
  }
};

struct KneeSpring {
  double stiffness = 0;     // k, N*m/rad
  double damping = 0;       // c, N*m*s/rad
  double restAngle = 0;     // f0, rad: knee flexion at zero spring torque, delta = 0 (per knee: RobotConfig::kneeRest)
  double deltaRateMax = 0;  // actuator speed limit on delta, rad/s
  double deltaMin = -1e300, deltaMax = 1e300;  // actuator travel, rad
  double torque(double theta, double thetaDot, double delta) const {
    return stiffness * (restAngle + delta - theta) - damping * thetaDot;
  }
  // Elastic energy stored in the spring (J).
  double energy(double theta, double delta) const {
    const double e = restAngle + delta - theta;
    return 0.5 * stiffness * e * e;
  }
};

enum class KneeActuation { Spring, Direct };

// The robot's description beyond its URDF, loaded from the robot YAML (io/robot_file.hpp): feet, legs, stand
// pose, knee actuation. Knee vectors are in the order of `knees` (the legs' order lf, rf, lh, rh on a quadruped).
struct RobotConfig {
  std::string sourceFile;
  std::string urdfFile;    // the URDF it describes (resolved path; empty when given separately)
  std::vector<int> feet;   // frame indices (lf, rf, lh, rh on a quadruped)
  std::vector<int> knees;  // body indices of the knee joints with a (series or virtual) spring
  KneeActuation kneeActuation = KneeActuation::Spring;
  KneeSpring spring;                                     // stiffness, damping, actuator limits: the same on every knee
  std::vector<double> kneeRest, kneeSign, kneeStraight;  // per knee: f0, sign, straight (flexion coordinates)
  Eigen::VectorXd standPose;                             // joint positions (nv - 6, body order) of the standing posture
  double footRadius = 0.025;                             // m, sphere collider at each foot frame
  double standHeight = 0;              // m, torso frame above flat ground standing in standPose (0: not given)
  double standKp = 300, standKd = 10;  // the stand controller's joint PD (N*m/rad, N*m*s/rad): stand_gains
  std::vector<LegDescription> legs;    // the four legs when the robot is a quadruped (describeLegs), else empty
  std::string legsError;               // why legs is empty (the InputError's text), for the trot controller
  // A series spring in the simulation.
  bool hasSpring() const { return kneeActuation == KneeActuation::Spring && !knees.empty() && spring.stiffness > 0; }
  // A spring model for the controller: series or emulated by direct-drive knees.
  bool hasKneeModel() const { return !knees.empty() && spring.stiffness > 0; }
  int numKneeActuators() const { return hasSpring() ? static_cast<int>(knees.size()) : 0; }
  double kneeFlexion(int k, double theta) const { return kneeSign[k] * (theta - kneeStraight[k]); }
  // Joint torque of knee k's spring at joint angle theta, rate thetaDot and set-point delta.
  double kneeSpringTorque(int k, double theta, double thetaDot, double delta) const {
    const double s = kneeSign[k];
    return s *
           (spring.stiffness * (kneeRest[k] + delta - s * (theta - kneeStraight[k])) - spring.damping * (s * thetaDot));
  }
  double kneeSpringEnergy(int k, double theta, double delta) const {
    const double e = kneeRest[k] + delta - kneeFlexion(k, theta);
    return 0.5 * spring.stiffness * e * e;
  }
};

// What the controller returns. tau: one torque per joint (body order, nv - 6 entries; N*m or N). On a knee
// the spring torque is added to tau's entry (the paper's controllers leave that entry at 0, the knee then
// being driven through its spring only). kneeDelta: the commanded spring set-point delta per knee
// (RobotConfig::knees order; empty for direct-drive knees); the actuator follows it at its speed limit.
struct Commands {
  Eigen::VectorXd tau;
  Eigen::VectorXd kneeDelta;
  void resize(const Model& model, const RobotConfig& config) {
    tau = Eigen::VectorXd::Zero(model.numJoints());
    kneeDelta = Eigen::VectorXd::Zero(config.numKneeActuators());
  }
};

// A controller called at a fixed rate (default 1 kHz). It must not allocate in compute() and must be
// deterministic: the same sequence of inputs after reset() gives the same outputs.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Called once before the first step of a run, with the initial state.
  virtual void reset(const RobotState& initial, double time) = 0;
  // state: q, nu in the project convention; contacts: this step's readings; out: pre-sized by the caller.
  virtual void compute(double time, const RobotState& state, const ContactReadings& contacts, Commands& out) = 0;
  // Optional diagnostics of the last compute(), recorded as extra trajectory columns (units in the names; the
  // names are fixed once the controller is built). simulate() scores some by name: phase, torso_control,
  // roll_des_rad, pitch_des_rad, tof, steps, no_flight_steps, speed_cmd_m_s.
  virtual std::span<const std::string> telemetryNames() const { return {}; }
  virtual std::span<const double> telemetry() const { return {}; }
};

}  // namespace gaittune
