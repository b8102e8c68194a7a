// Jacobians: world-frame point Jacobians J_c of frame origins (or of any point fixed on a body) and their bias
// Jdot_c nu; body Jacobians.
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
// The same for the material point p_b_B fixed on body b (p given in b's coordinates).
void bodyPointJacobianWorld(const Model& model, const DynamicsWorkspace& ws, int body, const Vec3& p_b_B,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J);
Vec3 bodyPointBiasAccelerationWorld(const Model& model, const DynamicsWorkspace& ws, int body, const Vec3& p_b_B);
// The point offset_W (world coordinates) away from the frame's origin, as a point of the frame's body in that body's
// coordinates: fixed on the body at this instant (a foot sphere's lowest point, -r n, is the point it rolls on now).
Vec3 framePointOnBody(const Model& model, const DynamicsWorkspace& ws, int frame, const Vec3& offset_W);

// 6 x nv body Jacobian in body coordinates: v_body = J nu (the task Jacobian J_t of a task body).
void bodyJacobian(const Model& model, const DynamicsWorkspace& ws, int body,
                  Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);
// Jdot_t nu for the task coordinates xdd_t = [omegadot; pdd] of a body, in body coordinates (Eq. 39):
// the spatial bias acceleration plus [0; omega x v].
Vec6 bodyTaskBiasAcceleration(const Model& model, const DynamicsWorkspace& ws, int body);

}  // namespace gaittune
