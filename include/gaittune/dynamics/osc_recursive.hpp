// Recursive operational-space dynamics of a floating-base tree, O(n d): paper Table 1 (open chain, measured
// contact forces) and Table 2 (closed chain, feet pinned by the big-ground-inertia approximation).
//
// Legend: IA articulated inertia (ends as Lambda_t), betaA articulated bias force (ends in b_t via Eq. 41),
// B[i] the torque-force couplings B_ik of Eq. 32 (the last row of B[0] is J-bar^T's joint columns),
// D_i = (Phi^T IA Phi)^-1, K_i = Phi D Phi^T, L_i^T = 1 - IA K (Eq. 37), zeta_i = v_i x Phi_i qd_i.
// Both run in the task body's coordinates (frame 1, workspace.hpp): every body's pose, motion subspace, velocity
// and inertia are expressed there on the way out, so that on the way in a child's articulated quantities join its
// parent's by plain addition instead of a Plucker congruence, and Lambda_t, J-bar_t^T, b_t come out in frame 1.
// They neither need nor fill forwardKinematics' world transforms X0 and body velocities v.
// Correction to the printed paper (docs/dynamics.md): the contact force enters as f_i^e = +^{c_i}X_i^T f^e_{c_i};
// the printed minus makes b_t wrong by O(1) (tests/dynamics/operational_space_test.cpp checks it).
#pragma once

#include "gaittune/dynamics/operational_space.hpp"
#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

// The kinematics of Tables 1-2's outward pass in frame 1: R_W1, R1, p1, S1, v1, c1 (workspace.hpp). A controller
// that needs the bodies' poses for more than the tables computes them once a step with this and calls the tables'
// overloads without q and nu, which take them from ws.
void taskFrameKinematics(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& nu);

// Table 1: Lambda_t, J-bar_t^T, b_t given the measured contact forces in contacts.forcesWorld, each acting at its
// contact point (frame origin + offset: the moment rho x F about the frame origin included).
void oscOpenRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out);
// The same from the kinematics taskFrameKinematics left in ws.
void oscOpenRecursive(const Model& model, DynamicsWorkspace& ws, const ContactSet& contacts, OperationalSpace& out);

// Tables 1+2: Lambda~_t, J~_t^T, b~_t with each contact point (frame origin + offset, forces unused) pinned through
// a ground point mass groundMass.
void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, double groundMass,
                        OperationalSpace& out);
// The same from the kinematics taskFrameKinematics left in ws.
void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const ContactSet& contacts, double groundMass,
                        OperationalSpace& out);
// The same with the contact points at the frames' origins.
void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                        double groundMass, OperationalSpace& out);

}  // namespace gaittune
