// Jacobians: world-frame point Jacobians J_c of frame origins and their bias Jdot_c nu; body Jacobians.
// O(n d) each. All after forwardKinematics(q, nu) (bias terms) or forwardKinematics(q) (Jacobians).
#pragma once

#include <Eigen/Core>

#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

// 3 x nv: world-frame linear velocity of the frame's origin = J nu.
void pointJacobianWorld(const Model& model, const DynamicsWorkspace& ws, int frame,
                        Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J);
// Jdot nu: the frame origin's world-frame classical acceleration when nudot = 0 (gravity excluded).
Vec3 pointBiasAccelerationWorld(const Model& model, const DynamicsWorkspace& ws, int frame);

// 6 x nv body Jacobian in body coordinates: v_body = J nu (the task Jacobian J_t of a task body).
void bodyJacobian(const Model& model, const DynamicsWorkspace& ws, int body,
                  Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);
// Jdot_t nu for the task coordinates xdd_t = [omegadot; pdd] of a body, in body coordinates (Eq. 39):
// the spatial bias acceleration plus [0; omega x v].
Vec6 bodyTaskBiasAcceleration(const Model& model, const DynamicsWorkspace& ws, int body);

}  // namespace gaittune
