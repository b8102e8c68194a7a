// Forward kinematics and body velocities (RBDA Sec. 4.1; paper Table 1, outward pass). O(N_B).
//
// Frames: X0[i] maps world motion vectors to body i coordinates; the world pose of body i is
// R_W_i = X0[i].rotation(), p_W_i = X0[i].translation(). Velocities v[i] are in body coordinates.
#pragma once

#include <Eigen/Core>

#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

// Joint transform of body i's joint at q (jX_joint-frame, i.e. XJ): rotation about / translation along the axis.
Transform jointTransform(const Body& body, const Eigen::Ref<const Eigen::VectorXd>& q);
// The floating base's world transform 1X_0 from q.
Transform baseTransform(const Eigen::Ref<const Eigen::VectorXd>& q);

void forwardKinematics(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q);
// Also fills v[i] and zeta[i].
void forwardKinematics(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& nu);

// After forwardKinematics: world position and rotation of a frame, and (with velocities) its world-frame
// linear velocity.
Vec3 framePositionWorld(const Model& model, const DynamicsWorkspace& ws, int frame);
Mat3 frameRotationWorld(const Model& model, const DynamicsWorkspace& ws, int frame);
Vec3 frameVelocityWorld(const Model& model, const DynamicsWorkspace& ws, int frame);

// Kinetic energy 1/2 sum v_i^T I_i v_i (after forwardKinematics with velocities).
double kineticEnergy(const Model& model, const DynamicsWorkspace& ws);
// Gravitational potential energy sum m_i g^T p_com,i (after forwardKinematics).
double potentialEnergy(const Model& model, const DynamicsWorkspace& ws);
// World-frame centre of mass (after forwardKinematics).
Vec3 centerOfMassWorld(const Model& model, const DynamicsWorkspace& ws);

}  // namespace gaittune
