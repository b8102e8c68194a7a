// The Bullet world of one robot (btMultiBody, Featherstone's articulated-body method, double precision) built
// from our Model: stepping, exact set-state, contact readings, knee series spring, terrain.
//
// Frames (see docs/simulation.md): our body frame i has its origin at joint i; Bullet's link frame C_i sits at
// body i's centre of mass with the principal axes of its inertia, R_ic = iR_C. The base too: Bullet's base
// position is the torso COM. state() converts back to the project convention (q = [p, quat w,x,y,z, joints],
// nu = [omega, v of the torso-frame ORIGIN, both in torso coordinates, joint rates]).
//
// Contact: penalty-like soft contact (contact stiffness/damping on the ground collider) or rigid, friction per
// foot switched between static and kinetic coefficients on the foot's slip speed (Bullet multiplies the two
// colliders' coefficients: the ground carries 1.0, the foot the wanted value).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_io.hpp"
#include "gaittune/model/state.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace gaittune::sim {

// Ground shape. Heights are z of the surface at (x, y).
struct Terrain {
  enum class Kind { Flat, Slope, Steps, Noise };
  Kind kind = Kind::Flat;
  double slope = 0;         // rad, surface rising along +x (Slope)
  double height = 0.02;     // m, largest step / noise amplitude (Steps, Noise)
  double cellSize = 0.3;    // m, side of a square step cell or noise grid spacing
  double extent = 40.0;     // m, half-size of the terrain field around the origin
  double flatRadius = 1.0;  // m, flat pad around the origin so the robot starts on level ground
  std::uint64_t seed = 1;
  // "flat", "slope:RAD", "steps:HEIGHT[:CELL[:SEED]]", "noise:HEIGHT[:CELL[:SEED]]". InputError otherwise.
  static Terrain parse(const std::string& spec);
  std::string describe() const;
  double heightAt(double x, double y) const;  // surface height (m)
};

struct SimOptions {
  double dt = 1e-3;    // s, one Bullet step (docs/simulation.md: chosen by measurement)
  bool ground = true;  // false: free floating (tests)
  Terrain terrain;
  double frictionStatic = 0.75;  // paper Sec. 5
  double frictionKinetic = 0.6;
  double slipSpeedThreshold = 0.01;  // m/s: a foot slipping faster than this gets the kinetic coefficient
  // > 0: instead of that switch, a foot in contact gets mu_k + (mu_s - mu_k) exp(-(v / v_t)^2) at its last slip
  // speed v (a Stribeck-like blend, m/s). Why: the switch is a jump in the force law at a threshold, so whether a
  // slipping foot's step falls on one side or the other makes the stride map jump, and a trot whose strides
  // contract wanders in a band instead of converging (problems/README.md).
  double frictionTransitionSpeed = 0;
  double contactStiffness = 3e5;  // N/m; <= 0: rigid contact
  double contactDamping = 5e3;    // N*s/m
  int solverIterations = 30;
  double residualThreshold = 1e-9;  // solver early exit (least-squares residual)
  bool warmStarting = true;
  // Friction rows per contact point: two fixed tangent directions clamped to Bullet's implicit friction cone, the
  // same two clamped each to its own box, or one row along the sliding velocity (Bullet's default).
  enum class Friction { TwoDirectionsCone, TwoDirectionsBox, OneDirection };
  Friction friction = Friction::TwoDirectionsCone;
  // > 0: every contact manifold's breaking distance (m); 0: Bullet's, 2 % of the smaller shape's motion radius
  double contactBreakingThreshold = 0;
  // Contact points of the robot farther from the ground than this (m) are kept in their manifold but not solved.
  double contactProcessingThreshold = 1e18;
  // false: only the base and the links that carry a foot collide (the others pass through the ground, and a fall on
  // them is detected by tilt or height instead of body contact)
  bool allLinksCollide = true;
  double linkRadius = 0.02;            // m, capsules derived for links that carry no URDF collision
  double maxCoordinateVelocity = 1e3;  // rad/s or m/s, Bullet's clamp (default 100 would cut a fast swing)
  // Skip Bullet's narrow phase for a robot link against a ground plane while no point of the link can be within
  // contact distance of it and the pair holds no contact point: the step then does exactly what it would have
  // done (trajectories bit-identical, tests/sim/simulation_test.cpp), at a fraction of the collision cost.
  bool cullDistantPlanePairs = true;

  // Two named settings (docs/simulation.md, "Fast and accurate settings"), each for a controller called once a
  // step (control rate 1 / dt): accurate() 1 ms steps with the solver's early exit at a residual of 1e-9, fast()
  // 2 ms steps with it at 1e-6. A trot tuned with either runs with the other (tests/sim/settings_transfer_test.cpp).
  static SimOptions accurate();
  static SimOptions fast();
};

class Simulation {
 public:
  Simulation(const Model& model, const RobotConfig& config, const SimOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Sets the full state exactly (q normalised quaternion expected) and forgets cached contacts, so stepping
  // from a set state depends on that state only. Throws InputError on a NaN / wrong size.
  void setState(const RobotState& state);
  // Knee actuator positions delta (RobotConfig::knees order); they are part of the simulated state.
  void setKneeDelta(const Eigen::Ref<const Eigen::VectorXd>& delta);
  void setTime(double t) { time_ = t; }

  // One step of dt: actuator delta moves toward cmd.kneeDelta, motor torques faded at the velocity limits, torques
  // (spring added on knees) clipped to the effort limits, Bullet stepped, then state and contacts read back.
  void step(const Commands& cmd);

  const RobotState& state() const { return state_; }
  const ContactReadings& contacts() const { return contacts_; }
  const Eigen::VectorXd& appliedTorques() const { return tauApplied_; }  // nv - 6, last step, after clipping
  // Whether a motor torque was cut by its joint's velocity limit in the last step (URDF <limit velocity>: the motor
  // part of a joint's torque fades to zero in the direction of motion over the top 10 % of the limit).
  bool velocityLimited() const { return velocityLimited_; }
  const Eigen::VectorXd& kneeDelta() const { return delta_; }
  double time() const { return time_; }
  double dt() const { return options_.dt; }
  const Model& model() const { return model_; }
  const RobotConfig& config() const { return config_; }
  const SimOptions& options() const { return options_; }
  // Foot penetration into the ground (m, >= 0), largest over feet, of the current state.
  double maxFootPenetration() const;
  // Foot k's centre (RobotConfig::feet order) in the world, of the current state: the kinematics of state() that
  // the step computed already, so a caller need not compute them again.
  Vec3 footPositionWorld(int k) const;
  // Terrain height under a world point (0 without ground on flat).
  double groundHeight(double x, double y) const;

  // For tests and diagnostics only: the Bullet objects.
  btMultiBody* multiBody();
  btMultiBodyDynamicsWorld* world();

 private:
  struct Impl;
  void readState();
  void readContacts();
  Model model_;  // a copy: the simulation owns what it was built from
  RobotConfig config_;
  SimOptions options_;
  std::unique_ptr<Impl> impl_;
  RobotState state_;
  ContactReadings contacts_;
  Eigen::VectorXd tauApplied_, delta_;
  double time_ = 0;
  bool velocityLimited_ = false;
};

}  // namespace gaittune::sim
