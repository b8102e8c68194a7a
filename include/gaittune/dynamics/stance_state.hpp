// States with feet pinned to the ground, for the closed-chain algorithm (Table 2) and its checks: the closed
// chain assumes the contact points are at rest, so the stance legs' joint rates must follow the base.
#pragma once

#include <random>
#include <span>

#include "gaittune/dynamics/workspace.hpp"
#include "gaittune/model/state.hpp"

namespace gaittune {

// Sets the joint rates of the joints on the paths to the contact frames (the stance legs) so that every
// contact point is at rest (least squares on those columns; the base twist and other joints are kept).
void pinContacts(const Model& model, DynamicsWorkspace& ws, RobotState& state, std::span<const int> contactFrames);

// Largest world-frame speed of a contact point (after pinContacts it is ~1e-12).
double maxContactSpeed(const Model& model, DynamicsWorkspace& ws, const RobotState& state,
                       std::span<const int> contactFrames);

// Smallest over the stance legs of sigma_min/sigma_max of the leg's own foot Jacobian (a leg singularity
// makes the big-ground-inertia error grow without bound: docs/dynamics.md).
double stanceLegConditioning(const Model& model, DynamicsWorkspace& ws, const RobotState& state,
                             std::span<const int> contactFrames);

// A random trot stance: joints uniform in [lower, upper] (nj each), base roll/pitch within +-maxTilt, forward
// speed in [0, maxSpeed], small other base rates, swing joint rates up to 5 rad/s; contacts pinned.
RobotState sampleTrotStance(const Model& model, DynamicsWorkspace& ws, std::span<const int> contactFrames,
                            const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, std::mt19937& rng,
                            double maxTilt = 0.1, double maxSpeed = 4.0);

}  // namespace gaittune
