#include "gaittune/dynamics/osc_recursive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gaittune/dynamics/kinematics.hpp"

namespace gaittune {

double groundMassHeuristic(const Model& model) {
  return model.minBodyMass(true) / std::sqrt(std::numeric_limits<double>::epsilon());
}

namespace {

// 1R_i = 1R_p(i) (iR_p(i))^T for a revolute joint about +-e_k behind a translation-only Xtree: iR_p is a plane
// rotation of the other two axes, so only two columns of the parent's rotation mix (12 flops instead of 45).
void childRotation(const Body& b, double qi, const Mat3& Rp, Mat3& R) {
  const int k = b.coordinateAxis, i = (k + 1) % 3, j = (k + 2) % 3;
  const double c = std::cos(qi), s = b.axisSign * std::sin(qi);
  R.col(k) = Rp.col(k);
  R.col(i) = c * Rp.col(i) + s * Rp.col(j);
  R.col(j) = c * Rp.col(j) - s * Rp.col(i);
}

// I_i^A = I_i and beta_i^A = v_i x* I_i v_i for body i, whose frame has rotation R = 1R_i and origin p in frame 1:
// with h_R = R h, the parallel-axis shift of R Ibar R^T to frame 1's origin,
//   Ibar_1 = R Ibar R^T + (m |p|^2 + 2 p.h_R) 1 - h_1 p^T - p h_R^T,   h_1 = h_R + m p,
// written column by column straight into the 6 x 6 (no Inertia or 3 x 3 temporaries stored and read back).
void rigidBody(const Inertia& I, const Mat3& R, const Vec3& p, const Vec6& v, Mat6& IA, Vec6& pA) {
  const Vec3 hR = R * I.h;
  const Vec3 h = hR + I.m * p;
  // R Ibar, whose products with R's rows are R Ibar R^T's columns; 9 flops instead of 45 where Ibar is diagonal (a
  // URDF inertia in its link's axes with the COM on one of them, as on the built-in quadruped)
  Mat3 RI;
  const Mat3& Ib = I.Ibar;
  if (Ib(0, 1) == 0 && Ib(0, 2) == 0 && Ib(1, 2) == 0)
    RI = R * Ib.diagonal().asDiagonal();
  else
    RI.noalias() = R * Ib;
  const double d = I.m * p.squaredNorm() + 2 * p.dot(hR);
  const Vec3 w = v.head<3>(), vl = v.tail<3>();
  Vec3 n = h.cross(vl) + d * w;  // Ibar_1 w + h x v, summed over the columns below
  for (int c = 0; c < 3; ++c) {
    const Vec3 col = RI * R.row(c).transpose() - h * p[c] - p * hR[c];  // without d on the diagonal
    IA.col(c).head<3>() = col;
    IA(c, c) += d;
    n += col * w[c];
  }
  // S(h) in the top right, S(h)^T below it, m 1 in the bottom right
  IA(0, 3) = 0, IA(1, 3) = h.z(), IA(2, 3) = -h.y();
  IA(0, 4) = -h.z(), IA(1, 4) = 0, IA(2, 4) = h.x();
  IA(0, 5) = h.y(), IA(1, 5) = -h.x(), IA(2, 5) = 0;
  IA.bottomLeftCorner<3, 3>() = IA.topRightCorner<3, 3>().transpose();
  IA.bottomRightCorner<3, 3>() = I.m * Mat3::Identity();
  const Vec3 f = I.m * vl - h.cross(w);
  pA.head<3>() = w.cross(n) + vl.cross(f);
  pA.tail<3>() = w.cross(f);
}

}  // namespace

void taskFrameKinematics(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& nu) {
  ws.R_W1 = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  ws.R1[0].setIdentity();
  ws.p1[0].setZero();
  ws.v1[0] = nu.head<6>();
  ws.c1[0].setZero();
  for (int i = 1; i < model.numBodies(); ++i) {
    const Body& b = model.bodies[i];
    const int p = b.parent;
    const Mat3& Rp = ws.R1[p];
    // 3-vector locals, each result stored once and not read back: a store read back at once in another width (a
    // 6-vector written in halves, then loaded whole) stalls the load.
    Vec3 a, pos;  // the joint axis and body i's origin in frame 1
    if (b.jointType == JointType::Revolute && b.coordinateAxis >= 0 && b.treeRotationIdentity) {
      childRotation(b, q[b.qIndex], Rp, ws.R1[i]);
      a = b.axisSign * Rp.col(b.coordinateAxis);  // the rotation keeps its own axis
      pos = ws.p1[p] + Rp * b.Xtree.r;
    } else {
      const Transform X = jointTransform(b, q) * b.Xtree;  // iX_p(i)
      ws.R1[i].noalias() = Rp * X.E.transpose();
      a.noalias() = ws.R1[i] * b.axis;
      pos = ws.p1[p] + Rp * X.r;
    }
    ws.p1[i] = pos;
    // Phi in frame 1: [a; p1 x a] (a rotation about the axis through p1 moves frame 1's origin by p1 x a), or [0; a]
    const bool revolute = b.jointType == JointType::Revolute;
    const Vec3 Sw = revolute ? a : Vec3::Zero();
    const Vec3 Sv = revolute ? Vec3(pos.cross(a)) : a;
    ws.S1[i].head<3>() = Sw;
    ws.S1[i].tail<3>() = Sv;
    // v_i = v_p + Phi qd,  zeta_i = v_i x Phi qd
    const double qd = nu[b.vIndex];
    const Vec3 wJ = Sw * qd, vJ = Sv * qd;
    const Vec3 w = ws.v1[p].head<3>() + wJ, v = ws.v1[p].tail<3>() + vJ;
    ws.v1[i].head<3>() = w;
    ws.v1[i].tail<3>() = v;
    ws.c1[i].head<3>() = w.cross(wJ);
    ws.c1[i].tail<3>() = w.cross(vJ) + v.cross(wJ);
  }
}

namespace {

// A motion vector about frame 1's origin taken about the point o: [w; v - o x w] (written by halves, as it is read).
void motionAbout(const Vec6& m, const Vec3& o, Vec6& out) {
  const Vec3 w = m.head<3>();
  out.head<3>() = w;
  out.tail<3>() = m.tail<3>() - o.cross(w);
}

// A force f about the point a, stored as taken about the point a - r: [n + r x f; f].
template <class D>
void storeShifted(const Vec6& f, const Vec3& r, Eigen::MatrixBase<D>&& out) {
  const Vec3 n = f.head<3>(), fl = f.tail<3>();
  out.template head<3>() = n + r.cross(fl);
  out.template tail<3>() = fl;
}

// N = I^A - U D U^T taken about the point a, added to M taken about a - r: M += F N F^T with F = [1 S(r); 0 1] (the
// force shift), in 3 x 3 blocks of N = [A B; B^T C]: [A + S B^T - B' S, B'; B'^T, C] with B' = B + S C. S(r) times
// a column is r x the column.
void addShifted(Mat6& M, const Mat6& IA, const Vec6& U, const Vec6& Ud, const Vec3& r) {
  const Vec3 ua = U.head<3>(), ul = U.tail<3>(), da = Ud.head<3>(), dl = Ud.tail<3>();
  Mat3 Bp, SBt;  // B' and S B^T, column by column
  for (int j = 0; j < 3; ++j) {
    const Vec3 cC = IA.col(3 + j).tail<3>() - dl * ul[j];
    const Vec3 cB = IA.col(3 + j).head<3>() - da * ul[j];
    const Vec3 cBt = IA.col(j).tail<3>() - dl * ua[j];  // column j of B^T
    Bp.col(j) = cB + r.cross(cC);
    SBt.col(j) = r.cross(cBt);
    M.col(3 + j).tail<3>() += cC;
  }
  // B' S, column j: B' (r x e_j)
  const Mat3 BpS = Bp * skew(r);
  for (int j = 0; j < 3; ++j) {
    M.col(j).head<3>() += IA.col(j).head<3>() - da * ua[j] + SBt.col(j) - BpS.col(j);
    M.col(3 + j).head<3>() += Bp.col(j);
    M.col(j).tail<3>() += Bp.row(j).transpose();
  }
}

// Inward pass of Table 1 (Eqs. 33-37 and the updates after Eq. 37) in frame 1's axes, where pX_i is at most a
// translation: with U = I^A Phi and D = (Phi^T U)^-1, the parent gains L^T I^A = I^A - U D U^T and
// L^T (beta^A + I^A zeta), and the couplings B_p(i)k = L^T B_ik, B_p(i)i = -U D, by plain addition where parent and
// child are taken about the same point (o1), else shifted to the parent's. No 6 x 6 temporary is formed on the way.
void inwardPass(const Model& model, DynamicsWorkspace& ws) {
  for (int i = model.numBodies() - 1; i > 0; --i) {
    const Body& b = model.bodies[i];
    const int p = b.parent;
    const bool pinned = ws.pinned[i];
    const Vec6& S = pinned ? ws.Sp[i] : ws.S1[i];
    const Vec6& zeta = pinned ? ws.cp[i] : ws.c1[i];
    const Mat6& IA = ws.IA[i];
    Vec6 U = IA.col(0) * S[0], y = ws.pA[i] + IA.col(0) * zeta[0];  // I^A Phi and beta^A + I^A zeta, one pass
    for (int c = 1; c < 6; ++c) {
      U += IA.col(c) * S[c];
      y += IA.col(c) * zeta[c];
    }
    const Vec6 Ud = U / S.dot(U);                         // U D
    const int c0 = b.vIndex + 1, nc = b.subtreeSize - 1;  // the subtree's columns after i's own
    if (pinned == static_cast<bool>(ws.pinned[p])) {
      ws.pA[p] += y - Ud * S.dot(y);
      for (int c = 0; c < 6; ++c) ws.IA[p].col(c) += IA.col(c) - Ud * U[c];
      for (int c = c0; c < c0 + nc; ++c) ws.B[p].col(c) = ws.B[i].col(c) - Ud * S.dot(ws.B[i].col(c));
      ws.B[p].col(b.vIndex) = -Ud;
    } else {                     // the root of a pinned leg: from its contact point to frame 1's origin
      const Vec3& r = ws.o1[i];  // the parent, the base, is about frame 1's origin
      Vec6 f;
      storeShifted(Vec6(y - Ud * S.dot(y)), r, f.head<6>());
      ws.pA[p] += f;
      addShifted(ws.IA[p], IA, U, Ud, r);
      for (int c = c0; c < c0 + nc; ++c)
        storeShifted(Vec6(ws.B[i].col(c) - Ud * S.dot(ws.B[i].col(c))), r, ws.B[p].col(c));
      storeShifted(Vec6(-Ud), r, ws.B[p].col(b.vIndex));
    }
  }
}

void outputs(const Model& model, DynamicsWorkspace& ws, const Mat3& R10, OperationalSpace& out) {
  out.Lambda = ws.IA[0];
  out.JbarT.leftCols<6>().setIdentity();
  out.JbarT.rightCols(model.nv - 6) = ws.B[0].rightCols(model.nv - 6);
  // Eq. 41: b_t = beta_1^A - I_1^A (1X_0 0a_g + [0; w x v])
  Vec6 corr = Vec6::Zero();
  corr.tail<3>() = R10 * model.gravity + ws.v1[0].head<3>().cross(ws.v1[0].tail<3>());
  out.b = ws.pA[0] - ws.IA[0] * corr;
}

// A contact point in frame 1 (about frame 1's origin): its frame's origin plus the world offset.
Vec3 contactPoint(const Model& model, const DynamicsWorkspace& ws, const Mat3& R10, const ContactSet& contacts,
                  size_t k) {
  const Frame& fr = model.frames[contacts.frames[k]];
  return ws.p1[fr.body] + ws.R1[fr.body] * fr.X_body.r + R10 * contacts.offset(k);
}

// I^A = I and beta^A = v x* I v of every body about its point o1 (the outward pass's last line in Table 1).
void rigidBodies(const Model& model, DynamicsWorkspace& ws) {
  for (int i = 0; i < model.numBodies(); ++i) {
    if (ws.pinned[i])
      rigidBody(model.bodies[i].inertia, ws.R1[i], ws.p1[i] - ws.o1[i], ws.vp[i], ws.IA[i], ws.pA[i]);
    else
      rigidBody(model.bodies[i].inertia, ws.R1[i], ws.p1[i], ws.v1[i], ws.IA[i], ws.pA[i]);
  }
}

// Table 2's points o1: each pinned leg (the subtree of a child of the base that holds a contact) about its contact
// point, where the ground's point mass M has no rotational inertia; the rest about frame 1's origin. Why: M's
// terms cancel within the leg's three joints, and about frame 1's origin they were M |c|^2 with |c| the foot's
// distance from the torso's origin instead of from the leg's joints: Lambda~ and b~ lost 1.6x in accuracy and two
// of 500 stances' b~ minima fell below Eq. 59 (docs/dynamics.md).
void contactOrigins(const Model& model, DynamicsWorkspace& ws, const Mat3& R10, const ContactSet& contacts) {
  std::fill(ws.pinned.begin(), ws.pinned.end(), 0);
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    int root = model.frames[contacts.frames[k]].body;
    if (root == 0) continue;
    while (model.bodies[root].parent != 0) root = model.bodies[root].parent;
    if (ws.pinned[root]) continue;  // the first contact of a leg wins
    const Vec3 c = contactPoint(model, ws, R10, contacts, k);
    for (int j = root; j < root + model.bodies[root].subtreeSize; ++j) {
      ws.pinned[j] = 1;
      ws.o1[j] = c;
      motionAbout(ws.S1[j], c, ws.Sp[j]);
      motionAbout(ws.c1[j], c, ws.cp[j]);
      motionAbout(ws.v1[j], c, ws.vp[j]);
    }
  }
}

}  // namespace

void oscOpenRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, OperationalSpace& out) {
  taskFrameKinematics(model, ws, q, nu);
  oscOpenRecursive(model, ws, contacts, out);
}

void oscOpenRecursive(const Model& model, DynamicsWorkspace& ws, const ContactSet& contacts, OperationalSpace& out) {
  std::fill(ws.pinned.begin(), ws.pinned.end(), 0);
  rigidBodies(model, ws);
  const Mat3 R10 = ws.R_W1.transpose();
  // beta_i = v x* I v - f_i^e with f_i^e = +^{c_i}X_i^T f^e_{c_i} (sign corrected, see header), here in frame 1
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    const int body = model.frames[contacts.frames[k]].body;
    const Vec3 c = contactPoint(model, ws, R10, contacts, k);
    const Vec3 f1 = R10 * contacts.forcesWorld[k];
    ws.pA[body].head<3>() -= c.cross(f1);
    ws.pA[body].tail<3>() -= f1;
  }
  inwardPass(model, ws);
  outputs(model, ws, R10, out);
}

void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& nu, const ContactSet& contacts, double groundMass,
                        OperationalSpace& out) {
  taskFrameKinematics(model, ws, q, nu);
  oscClosedRecursive(model, ws, contacts, groundMass, out);
}

void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const ContactSet& contacts, double groundMass,
                        OperationalSpace& out) {
  const Mat3 R10 = ws.R_W1.transpose();
  contactOrigins(model, ws, R10, contacts);
  rigidBodies(model, ws);
  // Table 2 (Eqs. 46-47): with I_c = M 1 and the spherical contact joint, ^cX_i^T L_c^T I_c ^cX_i is exactly a
  // point mass M at the contact point; forming it directly avoids the spurious M*eps rotational inertia that
  // 1 - I_c K_c leaves in floating point.
  const Vec3 Mg = groundMass * (R10 * model.gravity);
  for (size_t k = 0; k < contacts.frames.size(); ++k) {
    const int body = model.frames[contacts.frames[k]].body;
    const Vec3 c = contactPoint(model, ws, R10, contacts, k) - (ws.pinned[body] ? ws.o1[body] : Vec3::Zero());
    ws.IA[body] += pointMassInertia(groundMass, c);
    ws.pA[body].head<3>() += c.cross(Mg);
    ws.pA[body].tail<3>() += Mg;
  }
  inwardPass(model, ws);
  outputs(model, ws, R10, out);
}

void oscClosedRecursive(const Model& model, DynamicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& nu, std::span<const int> contactFrames,
                        double groundMass, OperationalSpace& out) {
  oscClosedRecursive(model, ws, q, nu, ContactSet{contactFrames, {}, {}}, groundMass, out);
}

}  // namespace gaittune
