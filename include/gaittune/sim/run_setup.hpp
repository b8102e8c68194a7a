// How a run starts and what disturbs it (shared by simulate, tune and replay): the stand pose resting on the
// terrain, seeded small perturbations of the initial joint angles and velocities, the knee actuators started
// where the controller first asks, and pushes (external forces on the torso) during the run.
//
// Legend: x0 the initial RobotState (project convention, model/state.hpp); a push is a constant world-frame
// force F_W applied at the torso's centre of mass over [time, time + duration).
#pragma once

#include <cstdint>
#include <vector>

#include "gaittune/model/robot_io.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune::sim {

// Half-widths of the uniform perturbation of the initial state (small random changes of the initial velocities and
// joint angles), for the reference robot: startState scales the rates by 1 / T and the velocities by l / T on
// another robot (model/robot.hpp thresholdScale; T = sqrt(l / l_ref)).
struct StartPerturbation {
  double jointAngle = 0.02;       // rad, each joint
  double jointRate = 0.1;         // rad/s, each joint
  double baseAngularRate = 0.05;  // rad/s, each component of omega (torso coordinates)
  double baseVelocity = 0.05;     // m/s, each component of v (torso coordinates)
};

struct StartOptions {
  double dropHeight = 0;          // m above the resting height
  double forwardSpeed = 0;        // m/s, initial torso velocity along its x axis
  std::uint64_t perturbSeed = 0;  // 0: no perturbation
  StartPerturbation perturbation;
};

// The Simulation's current state (the stand pose after construction) with joints (and velocities) perturbed
// when perturbSeed != 0, lifted so that the lowest foot sphere rests on the terrain, plus dropHeight. The
// perturbation is a portable function of the seed (splitmix64), identical on every platform and thread.
RobotState startState(const Simulation& sim, const StartOptions& options = {});

// Sets x0, resets the controller and starts the knee actuators where the controller's first command puts them
// (no start-up ramp of delta). Call right before simulate().
void startRun(Simulation& sim, Controller& controller, const RobotState& x0);

struct Push {
  double time = 0;              // s after the start of the run
  double duration = 0;          // s
  Vec3 force_W = Vec3::Zero();  // N
};

// Adds a force at the torso's centre of mass for the next simulation step only (Bullet clears external forces
// after each step). Call before every step the force should act on.
void applyBaseForce(Simulation& sim, const Vec3& force_W);

// The summed force of the pushes acting at time t (s after the start).
Vec3 pushForceAt(const std::vector<Push>& pushes, double t);

}  // namespace gaittune::sim
