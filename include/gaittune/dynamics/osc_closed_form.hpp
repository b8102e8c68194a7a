// Closed-form ("numeric") operational-space quantities, the reference for the recursive algorithms:
// open chain Eqs. 10-15 and 27, contact-constrained (pinned point feet) Eqs. 17-26. O(n^3 + m^3).
//
// Two implementations:
//   oscOpenClosedForm / oscClosedClosedForm  the fastest honest form: CRBA, Cholesky of H, triangular solves,
//                                             no explicit inverse, workspace preallocated
//   oscOpenDirect / oscClosedDirect           the paper's direct method as written: explicit H^-1, N_c^T and
//                                             dynamic-size temporaries (the baseline of the paper's 13x)
// The task may be any body (taskBody, default the floating base): J_t is then that body's 6 x n Jacobian in
// its own coordinates, and the results are comparable with the recursive algorithm on the re-rooted tree.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "gaittune/dynamics/operational_space.hpp"
#include "gaittune/dynamics/workspace.hpp"

namespace gaittune {

struct ClosedFormWorkspace {
  ClosedFormWorkspace(const Model& model, int maxContacts);
  DynamicsWorkspace dyn;
  Eigen::LLT<Eigen::MatrixXd> llt, lltC;
  Eigen::MatrixXd Jc, HinvJcT, LambdaCInv, LcJtYT;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jt, JtY, P;
  Eigen::Matrix<double, Eigen::Dynamic, 6> HinvJtT;
  Eigen::VectorXd CG, JcdotNu, rhs;
};

void oscOpenClosedForm(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out,
                       int taskBody = 0);
// Contact points: frame origin + ContactSet offset (a material point of the frame's body at this instant).
void oscClosedClosedForm(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out,
                         int taskBody = 0);
void oscClosedClosedForm(const Model& model, ClosedFormWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                         OperationalSpace& out, int taskBody = 0);

void oscOpenDirect(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out);
void oscClosedDirect(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out);
void oscClosedDirect(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                     OperationalSpace& out);

}  // namespace gaittune
