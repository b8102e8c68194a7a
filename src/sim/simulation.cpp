// Bullet world built from our Model. Conventions and measurements: docs/simulation.md.
#include "gaittune/sim/simulation.hpp"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/dynamics/workspace.hpp"

namespace gaittune::sim {

namespace {

constexpr int kGroundGroup = 1;
constexpr int kRobotGroup = 2;

template <class D>
btVector3 btv(const Eigen::MatrixBase<D>& e) {
  const Vec3 v = e;
  return btVector3(v.x(), v.y(), v.z());
}
Vec3 eig(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
template <class D>
btMatrix3x3 btm(const Eigen::MatrixBase<D>& e) {
  const Mat3 m = e;
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
Mat3 eig(const btMatrix3x3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
btQuaternion btQuat(const Mat3& R) {
  btQuaternion q;
  btm(R).getRotation(q);
  return q;
}
Mat3 eigRot(const btQuaternion& q) { return eig(btMatrix3x3(q)); }

// Pools sized for one robot on one ground: Bullet's default (4096 manifolds and algorithms) is zeroed page by
// page when a world is built, which cost more than a second of trotting (tuning builds a world per run). A pool
// that runs out falls back to the heap, so the size bounds cost, not behaviour; 512 is 30 times what a
// quadruped on the step field uses (measured: 17 manifolds on flat ground).
btDefaultCollisionConstructionInfo poolSizes() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 512;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 512;
  return info;
}

// Bullet's broad phase cannot prune a pair with a plane (its box is infinite), so every link meets the ground's
// narrow phase every step: a compound traversal and a support-point query per child shape, for 13 links of which
// one or two touch. This callback skips such a pair when the link's broad-phase box (Bullet's bounds of the
// shape, widened by gContactBreakingThreshold on every axis) lies wholly above the plane, so every point of the
// shape is farther than the widening from it, hence farther than any of the pair's manifolds' breaking distance,
// and those manifolds are empty. Bullet would then add no point and remove none (btConvexPlaneCollisionAlgorithm
// adds one only closer than the breaking distance; perturbation is off in the default configuration; the
// compound refreshes only manifolds that hold points), so skipping leaves the step bit for bit unchanged. Only
// pairs processed once already (an algorithm exists) are skipped: the first pass creates every child algorithm
// and its manifold in Bullet's own order.
struct CullingDispatcher : btCollisionDispatcher {
  explicit CullingDispatcher(btCollisionConfiguration* config) : btCollisionDispatcher(config) {
    manifolds.reserve(64);  // a pair's manifolds, one per child shape: no heap call while stepping
  }
  // SimOptions::contactBreakingThreshold: Bullet sets a manifold's breaking distance when it makes it.
  btPersistentManifold* getNewManifold(const btCollisionObject* b0, const btCollisionObject* b1) override {
    btPersistentManifold* m = btCollisionDispatcher::getNewManifold(b0, b1);
    if (breakingThreshold > 0) m->setContactBreakingThreshold(breakingThreshold);
    return m;
  }
  btManifoldArray manifolds;
  double breakingThreshold = 0;
};

void cullingNearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
  if (pair.m_algorithm) {
    const auto* o0 = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
    const auto* o1 = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
    const bool plane0 = o0->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE;
    const bool plane1 = o1->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE;
    if (plane0 != plane1) {
      const btCollisionObject* planeObj = plane0 ? o0 : o1;
      const btBroadphaseProxy* other = plane0 ? pair.m_pProxy1 : pair.m_pProxy0;
      const auto* plane = static_cast<const btStaticPlaneShape*>(planeObj->getCollisionShape());
      const btTransform& T = planeObj->getWorldTransform();
      const btVector3 n = T.getBasis() * plane->getPlaneNormal();
      const btScalar c = plane->getPlaneConstant() + n.dot(T.getOrigin());
      // Lowest corner of the box along n.
      btScalar lowest = -c;
      for (int a = 0; a < 3; ++a) lowest += n[a] * (n[a] > 0 ? other->m_aabbMin[a] : other->m_aabbMax[a]);
      const btScalar clearance = lowest + gContactBreakingThreshold * (btFabs(n[0]) + btFabs(n[1]) + btFabs(n[2]));
      if (lowest > 0) {
        btManifoldArray& manifolds = static_cast<CullingDispatcher&>(dispatcher).manifolds;
        manifolds.resize(0);
        pair.m_algorithm->getAllContactManifolds(manifolds);
        bool skip = true;
        for (int k = 0; k < manifolds.size() && skip; ++k)
          skip = manifolds[k]->getNumContacts() == 0 && manifolds[k]->getContactBreakingThreshold() < clearance;
        if (skip) return;
      }
    }
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

// A splitmix64 hash: the terrain cell heights are a pure function of (seed, cell), independent of the order
// of queries, so heightAt() and the Bullet shape agree and a seed names one terrain.
double cellNoise(std::uint64_t seed, long long i, long long j) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(i) * 0xBF58476D1CE4E5B9ull +
                    static_cast<std::uint64_t>(j) * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0;  // [-1, 1)
}

// Principal axes of the rotational inertia about the COM: I_cm = R diag(d) R^T, det R = +1.
void principalAxes(const Inertia& I, Mat3& R, Vec3& d) {
  const Mat3 Ic = I.inertiaAtCom();
  Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (Ic + Ic.transpose()));
  R = es.eigenvectors();
  d = es.eigenvalues();
  // Keep the body axes where the inertia is already diagonal (the common case): avoids a needless rotation.
  const Mat3 off = Ic - Mat3(Ic.diagonal().asDiagonal());
  if (off.norm() <= 1e-12 * Ic.norm()) {
    R.setIdentity();
    d = Ic.diagonal();
  }
  if (R.determinant() < 0) R.col(2) = -R.col(2);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------- terrain

Terrain Terrain::parse(const std::string& spec) {
  Terrain t;
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  auto num = [&](size_t k, double def) {
    if (parts.size() <= k) return def;
    try {
      size_t pos = 0;
      const double v = std::stod(parts[k], &pos);
      if (pos != parts[k].size() || !std::isfinite(v)) throw std::invalid_argument("x");
      return v;
    } catch (const std::exception&) {
      throw InputError("", "--terrain", "a number in '" + spec + "' (got '" + parts[k] + "')");
    }
  };
  const std::string kind = parts.empty() ? "flat" : parts[0];
  if (kind == "flat") {
    t.kind = Kind::Flat;
  } else if (kind == "slope") {
    t.kind = Kind::Slope;
    t.slope = num(1, 0.05);
    if (std::abs(t.slope) > 0.6) throw InputError("", "--terrain", "a slope within +-0.6 rad");
  } else if (kind == "steps" || kind == "noise") {
    t.kind = kind == "steps" ? Kind::Steps : Kind::Noise;
    t.height = num(1, 0.02);
    t.cellSize = num(2, 0.3);
    t.seed = static_cast<std::uint64_t>(num(3, 1));
    if (!(t.height >= 0 && t.height <= 0.2)) throw InputError("", "--terrain", "a height in [0, 0.2] m");
    if (!(t.cellSize >= 0.05)) throw InputError("", "--terrain", "a cell size >= 0.05 m");
  } else {
    throw InputError(
        "", "--terrain",
        "one of flat, slope:RAD, steps:HEIGHT[:CELL[:SEED]], noise:HEIGHT[:CELL[:SEED]] (got '" + spec + "')");
  }
  return t;
}

std::string Terrain::describe() const {
  std::ostringstream o;
  switch (kind) {
    case Kind::Flat:
      o << "flat";
      break;
    case Kind::Slope:
      o << "slope:" << slope;
      break;
    case Kind::Steps:
      o << "steps:" << height << ":" << cellSize << ":" << seed;
      break;
    case Kind::Noise:
      o << "noise:" << height << ":" << cellSize << ":" << seed;
      break;
  }
  return o.str();
}

double Terrain::heightAt(double x, double y) const {
  switch (kind) {
    case Kind::Flat:
      return 0;
    case Kind::Slope:
      return std::tan(slope) * x;
    case Kind::Steps: {
      if (std::hypot(x, y) < flatRadius) return 0;
      const long long i = static_cast<long long>(std::floor(x / cellSize));
      const long long j = static_cast<long long>(std::floor(y / cellSize));
      return height * cellNoise(seed, i, j);
    }
    case Kind::Noise: {
      // Grid vertex heights, interpolated over Bullet's two triangles per cell.
      const double gx = x / cellSize, gy = y / cellSize;
      const long long i = static_cast<long long>(std::floor(gx)), j = static_cast<long long>(std::floor(gy));
      const double fx = gx - i, fy = gy - j;
      auto h = [&](long long a, long long b) {
        return std::hypot(a * cellSize, b * cellSize) < flatRadius ? 0.0 : height * cellNoise(seed, a, b);
      };
      const double h00 = h(i, j), h10 = h(i + 1, j), h01 = h(i, j + 1), h11 = h(i + 1, j + 1);
      return fx + fy <= 1 ? h00 + fx * (h10 - h00) + fy * (h01 - h00)
                          : h11 + (1 - fx) * (h01 - h11) + (1 - fy) * (h10 - h11);
    }
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------------- options

SimOptions SimOptions::accurate() {
  SimOptions o;
  o.dt = 1e-3;
  o.residualThreshold = 1e-9;
  return o;
}

SimOptions SimOptions::fast() {
  SimOptions o;
  o.dt = 2e-3;
  o.residualThreshold = 1e-6;
  return o;
}

// ---------------------------------------------------------------------------------------------------- impl

struct Simulation::Impl {
  btDefaultCollisionConfiguration collisionConfig{poolSizes()};
  CullingDispatcher dispatcher{&collisionConfig};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  btMultiBody* mb = nullptr;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // [0] base, [i] body i
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<int> limitJoint;     // joint index of each limit constraint
  std::vector<bool> limitInWorld;  // added to the world this step
  std::vector<std::unique_ptr<btCollisionObject>> groundObjects;
  std::vector<double> heightData;
  btAlignedObjectArray<btQuaternion> scratchQ;
  btAlignedObjectArray<btVector3> scratchM;

  // Per body: COM c_i (body coords) and principal axes Rc = iR_C.
  std::vector<Vec3> com;
  std::vector<Mat3> Rc;
  // Per foot: body, centre in C coordinates, collider friction in use.
  std::vector<int> footBody;
  std::vector<Vec3> footCenterC;
  std::vector<double> footFriction;  // per foot, for the next step (SimOptions: static, kinetic or blended)
  std::vector<double> effort;        // per joint
  std::vector<int> kneeJoint;        // joint index (body - 1) of each knee

  DynamicsWorkspace ws;
  explicit Impl(const Model& m) : ws(m) {}
  void makeWorld(const Model& m, const SimOptions& o);
  void makeMultiBody(const Model& m, const SimOptions& o);
  void findFeetAndKnees(const Model& m, const RobotConfig& cfg, const SimOptions& o);
  void addCollider(const Model& m, const RobotConfig& cfg, const SimOptions& o, int i);
  void addJointLimits(const Model& m);
  void addGround(const SimOptions& o);
  ~Impl() {
    if (world) {
      for (size_t k = 0; k < limits.size(); ++k)
        if (limitInWorld[k]) world->removeMultiBodyConstraint(limits[k].get());
      for (auto& c : colliders)
        if (c) world->removeCollisionObject(c.get());
      for (auto& g : groundObjects) world->removeCollisionObject(g.get());
      if (mb) world->removeMultiBody(mb);
    }
    delete mb;
  }
};

// The world and its solver (Bullet's settings from SimOptions).
void Simulation::Impl::makeWorld(const Model& m, const SimOptions& o) {
  world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &collisionConfig);
  if (o.cullDistantPlanePairs) dispatcher.setNearCallback(cullingNearCallback);
  world->setGravity(btv(m.gravity));
  btContactSolverInfo& si = world->getSolverInfo();
  si.m_numIterations = o.solverIterations;
  si.m_leastSquaresResidualThreshold = o.residualThreshold;
  si.m_restitution = 0;
  // Two friction directions: with one, Bullet's multibody contact puts it along an arbitrary tangent (planeSpace)
  // and the feet slide freely along the other (measured: 125 mm of drift standing). Fixed tangents, not
  // velocity-dependent ones, keep friction isotropic and the run deterministic.
  using F = SimOptions::Friction;
  si.m_solverMode = SOLVER_SIMD | (o.warmStarting ? SOLVER_USE_WARMSTARTING : 0);
  if (o.friction != F::OneDirection)
    si.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
  if (o.friction == F::TwoDirectionsBox) si.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
  dispatcher.breakingThreshold = o.contactBreakingThreshold;
  si.m_timeStep = o.dt;
}

// The multibody in Bullet's COM / principal-axes link frames.
void Simulation::Impl::makeMultiBody(const Model& m, const SimOptions& o) {
  const int nb = m.numBodies();
  // Mass properties in Bullet's COM / principal-axes link frames.
  com.resize(nb);
  Rc.resize(nb);
  std::vector<Vec3> diag(nb);
  for (int i = 0; i < nb; ++i) {
    com[i] = m.bodies[i].inertia.com();
    principalAxes(m.bodies[i].inertia, Rc[i], diag[i]);
  }

  mb = new btMultiBody(nb - 1, m.bodies[0].inertia.m, btv(diag[0]), false, false);
  for (int i = 1; i < nb; ++i) {
    const Body& b = m.bodies[i];
    const int p = b.parent;
    const Mat3 R_Ci_Cp = Rc[i].transpose() * b.Xtree.E * Rc[p];
    const Vec3 parentComToPivot = Rc[p].transpose() * (b.Xtree.r - com[p]);
    const Vec3 pivotToCom = Rc[i].transpose() * com[i];
    const Vec3 axisC = Rc[i].transpose() * b.axis;
    if (b.jointType == JointType::Revolute)
      mb->setupRevolute(i - 1, b.inertia.m, btv(diag[i]), p - 1, btQuat(R_Ci_Cp), btv(axisC), btv(parentComToPivot),
                        btv(pivotToCom), true);
    else
      mb->setupPrismatic(i - 1, b.inertia.m, btv(diag[i]), p - 1, btQuat(R_Ci_Cp), btv(axisC), btv(parentComToPivot),
                         btv(pivotToCom), true);
  }
  mb->finalizeMultiDof();
  mb->setHasSelfCollision(false);
  mb->setLinearDamping(0);
  mb->setAngularDamping(0);
  mb->setMaxCoordinateVelocity(o.maxCoordinateVelocity);
  mb->setUseGyroTerm(true);
  mb->setCanSleep(false);
  mb->setMaxAppliedImpulse(1e6);
  world->addMultiBody(mb, kRobotGroup, kGroundGroup);
}

// Feet, knees and effort limits, by joint and body index.
void Simulation::Impl::findFeetAndKnees(const Model& m, const RobotConfig& cfg, const SimOptions& o) {
  const int nb = m.numBodies();
  // Feet.
  for (int f : cfg.feet) {
    if (f < 0 || f >= static_cast<int>(m.frames.size()))
      throw InputError(cfg.sourceFile, "feet", "frames of the model");
    const int b = m.frames[f].body;
    footBody.push_back(b);
    footCenterC.push_back(Rc[b].transpose() * (m.frames[f].position() - com[b]));
    footFriction.push_back(o.frictionStatic);
  }
  for (int k : cfg.knees) {
    if (k < 1 || k >= nb) throw InputError(cfg.sourceFile, "knee_spring.joints", "moving joints of the model");
    kneeJoint.push_back(k - 1);
  }
  effort.resize(m.numJoints());
  for (int j = 0; j < m.numJoints(); ++j) effort[j] = m.bodies[j + 1].limits.effort;
}

// Body i's collider: a compound in its C frame.
void Simulation::Impl::addCollider(const Model& m, const RobotConfig& cfg, const SimOptions& o, int i) {
  const int nb = m.numBodies();
  const double footFriction = o.frictionStatic;
  // A link that does not collide still needs a collider: Bullet puts a multibody constraint (a joint limit) into
  // the simulation island of its links' colliders, and without one the limit is never solved (measured: the hip
  // of a free-floating robot spun to 7.4 rad past its 2.2 rad stop). Its collider is a point that pairs with nothing.
  const bool collides = o.allLinksCollide || i == 0 || std::find(footBody.begin(), footBody.end(), i) != footBody.end();
  auto compound = std::make_unique<btCompoundShape>(false, 4);
  auto addShape = [&](std::unique_ptr<btCollisionShape> s, const Mat3& R_i_s, const Vec3& p_i) {
    btTransform T;
    T.setBasis(btm(Rc[i].transpose() * R_i_s));
    T.setOrigin(btv(Rc[i].transpose() * (p_i - com[i])));
    compound->addChildShape(T, s.get());
    shapes.push_back(std::move(s));
  };
  auto addCapsule = [&](const Vec3& a, const Vec3& b2, double r) {
    const Vec3 d = b2 - a;
    const double len = d.norm();
    if (len < 1e-6) {
      addShape(std::make_unique<btSphereShape>(r), Mat3::Identity(), a);
      return;
    }
    const Mat3 R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / len).toRotationMatrix();
    addShape(std::make_unique<btCapsuleShapeZ>(r, len), R, 0.5 * (a + b2));
  };
  const Body& body = m.bodies[i];
  if (!collides) {
    addShape(std::make_unique<btSphereShape>(0), Mat3::Identity(), com[i]);
  } else if (!body.collisions.empty()) {
    for (const Collision& c : body.collisions) {
      const Mat3 R = c.X_body.rotation();
      const Vec3 p = c.X_body.translation();
      // A URDF foot sphere is replaced by the configured foot sphere added below.
      bool isFoot = false;
      for (size_t k = 0; k < cfg.feet.size(); ++k)
        isFoot |= c.shape == Collision::Shape::Sphere && footBody[k] == i &&
                  (p - m.frames[cfg.feet[k]].position()).norm() < 1e-9;
      if (isFoot) continue;
      switch (c.shape) {
        case Collision::Shape::Box:
          addShape(std::make_unique<btBoxShape>(btv(0.5 * c.size)), R, p);
          break;
        case Collision::Shape::Sphere:
          addShape(std::make_unique<btSphereShape>(c.radius), R, p);
          break;
        case Collision::Shape::Cylinder:
          addShape(std::make_unique<btCylinderShapeZ>(btVector3(c.radius, c.radius, 0.5 * c.length)), R, p);
          break;
        case Collision::Shape::Capsule:
          addShape(std::make_unique<btCapsuleShapeZ>(c.radius, c.length), R, p);
          break;
      }
    }
  } else {
    std::vector<Vec3> ends;
    for (int j = i + 1; j < nb; ++j)
      if (m.bodies[j].parent == i) ends.push_back(m.bodies[j].Xtree.r);
    for (size_t k = 0; k < cfg.feet.size(); ++k)
      if (footBody[k] == i) ends.push_back(m.frames[cfg.feet[k]].position());
    if (i == 0) {
      Vec3 half = Vec3::Constant(o.linkRadius);
      for (const Vec3& e : ends) half = half.cwiseMax(e.cwiseAbs());
      half.z() = std::max(half.z(), 2 * o.linkRadius);
      addShape(std::make_unique<btBoxShape>(btv(half)), Mat3::Identity(), Vec3::Zero());
    } else {
      if (ends.empty()) ends.push_back(2 * com[i]);
      for (const Vec3& e : ends) addCapsule(Vec3::Zero(), e, o.linkRadius);
    }
  }
  for (size_t k = 0; k < cfg.feet.size(); ++k)
    if (footBody[k] == i)
      addShape(std::make_unique<btSphereShape>(cfg.footRadius), Mat3::Identity(), m.frames[cfg.feet[k]].position());
  auto col = std::make_unique<btMultiBodyLinkCollider>(mb, i - 1);
  col->setCollisionShape(compound.get());
  shapes.push_back(std::move(compound));
  col->setFriction(footFriction);
  col->setRestitution(0);
  col->setRollingFriction(0);
  col->setSpinningFriction(0);
  col->setContactProcessingThreshold(o.contactProcessingThreshold);
  world->addCollisionObject(col.get(), kRobotGroup, collides ? kGroundGroup : 0);
  if (i == 0)
    mb->setBaseCollider(col.get());
  else
    mb->getLink(i - 1).m_collider = col.get();
  colliders[i] = std::move(col);
}

// Joint limits as Bullet constraints (unilateral, only active at the stops).
void Simulation::Impl::addJointLimits(const Model& m) {
  const int nb = m.numBodies();
  for (int i = 1; i < nb; ++i) {
    const JointLimits& L = m.bodies[i].limits;
    if (L.lower > -1e299 && L.upper < 1e299 && L.lower < L.upper) {
      auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, i - 1, L.lower, L.upper);
      c->setMaxAppliedImpulse(1e6);
      limits.push_back(std::move(c));
      limitJoint.push_back(i - 1);
      limitInWorld.push_back(false);
    }
  }
}

// Ground: friction 1.0 on the ground side, so the pair's product is the foot's coefficient.
void Simulation::Impl::addGround(const SimOptions& o) {
  auto add = [&](std::unique_ptr<btCollisionShape> s, const btTransform& T) {
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(s.get());
    obj->setWorldTransform(T);
    obj->setFriction(1.0);
    obj->setRestitution(0);
    if (o.contactStiffness > 0) obj->setContactStiffnessAndDamping(o.contactStiffness, o.contactDamping);
    world->addCollisionObject(obj.get(), kGroundGroup, kRobotGroup);
    shapes.push_back(std::move(s));
    groundObjects.push_back(std::move(obj));
  };
  const Terrain& t = o.terrain;
  btTransform T;
  T.setIdentity();
  if (t.kind == Terrain::Kind::Flat || t.kind == Terrain::Kind::Slope) {
    const Vec3 n(-std::sin(t.slope), 0, std::cos(t.slope));
    add(std::make_unique<btStaticPlaneShape>(btv(n), 0), T);
  } else if (t.kind == Terrain::Kind::Steps) {
    // Boxes per cell over the field, from z = -1 to the cell's height; a plane far below catches the rest.
    auto comp = std::make_unique<btCompoundShape>(true, 0);
    const long long n = static_cast<long long>(std::ceil(t.extent / t.cellSize));
    const long long ny = static_cast<long long>(std::ceil(std::min(t.extent, 4.0) / t.cellSize));
    for (long long i = -n / 8; i < n; ++i)
      for (long long j = -ny; j < ny; ++j) {
        const double x = (i + 0.5) * t.cellSize, y = (j + 0.5) * t.cellSize;
        const double h = t.heightAt(x, y);
        auto box = std::make_unique<btBoxShape>(btVector3(0.5 * t.cellSize, 0.5 * t.cellSize, 0.5 * (1 + h)));
        btTransform C;
        C.setIdentity();
        C.setOrigin(btVector3(x, y, 0.5 * (h - 1)));
        comp->addChildShape(C, box.get());
        shapes.push_back(std::move(box));
      }
    add(std::move(comp), T);
    T.setOrigin(btVector3(0, 0, -t.height - 0.01));
    add(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), T);
  } else {
    const long long n = static_cast<long long>(std::ceil(t.extent / t.cellSize));
    const int w = static_cast<int>(2 * n + 1);
    heightData.resize(static_cast<size_t>(w) * w);
    for (int j = 0; j < w; ++j)
      for (int i = 0; i < w; ++i) heightData[j * w + i] = t.heightAt((i - n) * t.cellSize, (j - n) * t.cellSize);
    auto hf = std::make_unique<btHeightfieldTerrainShape>(w, w, heightData.data(), -t.height, t.height, 2, false);
    hf->setLocalScaling(btVector3(t.cellSize, t.cellSize, 1));
    add(std::move(hf), T);  // centred on the origin: its height range is symmetric
  }
}

Simulation::Simulation(const Model& model, const RobotConfig& config, const SimOptions& options)
    : model_(model), config_(config), options_(options), impl_(std::make_unique<Impl>(model_)) {
  const Model& m = model_;
  Impl& I = *impl_;
  if (!(options_.dt > 0 && options_.dt <= 0.01)) throw InputError("", "dt", "a time step in (0, 0.01] s");
  if (options_.solverIterations < 1) throw InputError("", "solver iterations", "at least 1");
  const int nb = m.numBodies();
  if (config_.standPose.size() != 0 && config_.standPose.size() != m.numJoints())
    throw InputError(config_.sourceFile, "stand_pose", "one value per joint");

  I.makeWorld(m, options_);
  I.makeMultiBody(m, options_);
  I.findFeetAndKnees(m, config_, options_);
  // Colliders: a compound per body in its C frame. URDF collisions when the model has them, otherwise capsules
  // along the link from its joint to each child joint and foot (a box for the base).
  I.colliders.resize(nb);
  for (int i = 0; i < nb; ++i) I.addCollider(m, config_, options_, i);
  I.addJointLimits(m);
  if (options_.ground) I.addGround(options_);

  state_ = RobotState::neutral(m);
  contacts_.feet.assign(config_.feet.size(), ContactReading{});
  tauApplied_ = Eigen::VectorXd::Zero(m.numJoints());
  delta_ = Eigen::VectorXd::Zero(config_.numKneeActuators());
  if (config_.standPose.size() == m.numJoints()) state_.q.tail(m.numJoints()) = config_.standPose;
  setState(state_);
}

Simulation::~Simulation() = default;

btMultiBody* Simulation::multiBody() { return impl_->mb; }
btMultiBodyDynamicsWorld* Simulation::world() { return impl_->world.get(); }

double Simulation::groundHeight(double x, double y) const {
  return options_.ground ? options_.terrain.heightAt(x, y) : -1e300;
}

void Simulation::setKneeDelta(const Eigen::Ref<const Eigen::VectorXd>& delta) {
  if (delta.size() != delta_.size()) throw InputError("", "knee delta", "one value per knee");
  if (!delta.allFinite()) throw InputError("", "knee delta", "finite values (got NaN or inf)");
  for (int k = 0; k < delta.size(); ++k)
    delta_[k] = std::clamp(delta[k], config_.spring.deltaMin, config_.spring.deltaMax);
}

void Simulation::setState(const RobotState& s) {
  const Model& m = model_;
  Impl& I = *impl_;
  if (s.q.size() != m.nq || s.nu.size() != m.nv)
    throw InputError("", "state", "q of size " + std::to_string(m.nq) + " and nu of size " + std::to_string(m.nv));
  if (!s.allFinite()) throw InputError("", "state", "finite q and nu (got NaN or inf)");
  const double qn = s.q.segment<4>(3).norm();
  if (!(qn > 0.5 && qn < 2)) throw InputError("", "state quaternion", "a unit quaternion (w, x, y, z)");
  state_ = s;
  state_.q.segment<4>(3) /= qn;
  const Mat3 R_W0 = state_.baseOrientation().toRotationMatrix();
  const Mat3 R_WC = R_W0 * I.Rc[0];
  const Vec3 p0 = state_.q.head<3>();
  const Vec3 pC = p0 + R_W0 * I.com[0];
  const Vec3 w_W = R_W0 * state_.nu.head<3>();
  const Vec3 v0_W = R_W0 * state_.nu.segment<3>(3);
  const Vec3 vC_W = v0_W + w_W.cross(R_W0 * I.com[0]);
  I.mb->setBasePos(btv(pC));
  I.mb->setWorldToBaseRot(btQuat(R_WC.transpose()));
  I.mb->setBaseOmega(btv(w_W));
  I.mb->setBaseVel(btv(vC_W));
  for (int j = 0; j < m.numJoints(); ++j) {
    I.mb->setJointPos(j, state_.q[7 + j]);
    I.mb->setJointVel(j, state_.nu[6 + j]);
  }
  I.mb->clearForcesAndTorques();
  I.mb->clearConstraintForces();
  I.mb->updateCollisionObjectWorldTransforms(I.scratchQ, I.scratchM);
  // Forget cached contact manifolds (and their warm-start impulses): the next step depends on this state only.
  for (auto& c : I.colliders)
    if (c && c->getBroadphaseHandle())
      I.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(c->getBroadphaseHandle(), &I.dispatcher);
  for (double& mu : I.footFriction) mu = options_.frictionStatic;
  for (auto& c : contacts_.feet) c = ContactReading{};
  contacts_.bodyContact = false;
  forwardKinematics(m, I.ws, state_.q, state_.nu);
}

void Simulation::step(const Commands& cmd) {
  const Model& m = model_;
  Impl& I = *impl_;
  const int nj = m.numJoints();
  const double dt = options_.dt;
  // Friction per foot, set by the last contact reading: kinetic while the foot slips, static otherwise, or the
  // blend of SimOptions::frictionTransitionSpeed (pair coefficient = foot x ground 1.0).
  for (size_t k = 0; k < I.footBody.size(); ++k) I.colliders[I.footBody[k]]->setFriction(I.footFriction[k]);
  // Knee actuators: delta follows its command at the speed limit.
  const double maxStep = config_.spring.deltaRateMax * dt;
  for (int k = 0; k < delta_.size(); ++k) {
    const double target = cmd.kneeDelta.size() == delta_.size() ? cmd.kneeDelta[k] : delta_[k];
    const double d = std::clamp(target - delta_[k], -maxStep, maxStep);
    delta_[k] = std::clamp(delta_[k] + d, config_.spring.deltaMin, config_.spring.deltaMax);
  }
  // Motors: no torque in the direction of motion at the URDF's velocity limit, fading in over its top tenth (a
  // motor's torque-speed bound; a hard cut would make the stride map jump).
  velocityLimited_ = false;
  for (int j = 0; j < nj; ++j) {
    double t = cmd.tau.size() == nj ? cmd.tau[j] : 0.0;
    const double vmax = m.bodies[j + 1].limits.velocity, qd = state_.nu[6 + j];
    if (vmax < 1e299 && t * qd > 0 && std::abs(qd) > 0.9 * vmax) {
      t *= std::max(0.0, (vmax - std::abs(qd)) / (0.1 * vmax));
      velocityLimited_ = true;
    }
    tauApplied_[j] = t;
  }
  for (int k = 0; k < delta_.size(); ++k) {
    const int j = I.kneeJoint[k];
    tauApplied_[j] += config_.kneeSpringTorque(k, state_.q[7 + j], state_.nu[6 + j], delta_[k]);
  }
  for (int j = 0; j < nj; ++j) {
    tauApplied_[j] = std::clamp(tauApplied_[j], -I.effort[j], I.effort[j]);
    I.mb->addJointTorque(j, tauApplied_[j]);
  }
  // Joint limits take part in the solve only near a stop: each active limit adds two solver rows, each with
  // an O(n) acceleration-delta computation, which cost about a third of the step when all 12 were always in
  // (docs/simulation.md). Near = within 0.05 rad plus four steps of travel.
  for (size_t k = 0; k < I.limits.size(); ++k) {
    const int j = I.limitJoint[k];
    const JointLimits& L = m.bodies[j + 1].limits;
    const double qj = state_.q[7 + j], margin = 0.05 + 4 * dt * std::abs(state_.nu[6 + j]);
    const bool near = qj < L.lower + margin || qj > L.upper - margin;
    if (near != I.limitInWorld[k]) {
      if (near)
        I.world->addMultiBodyConstraint(I.limits[k].get());
      else
        I.world->removeMultiBodyConstraint(I.limits[k].get());
      I.limitInWorld[k] = near;
    }
  }
  I.world->stepSimulation(dt, 0, dt);
  time_ += dt;
  readState();
  readContacts();
}

void Simulation::readState() {
  const Model& m = model_;
  Impl& I = *impl_;
  const Vec3 pC = eig(I.mb->getBasePos());
  const Mat3 R_WC = eigRot(I.mb->getWorldToBaseRot()).transpose();
  const Mat3 R_W0 = R_WC * I.Rc[0].transpose();
  const Vec3 c_W = R_W0 * I.com[0];
  const Vec3 w_W = eig(I.mb->getBaseOmega());
  const Vec3 v0_W = eig(I.mb->getBaseVel()) - w_W.cross(c_W);
  state_.q.head<3>() = pC - c_W;
  Quat qt(R_W0);
  qt.normalize();
  if (qt.w() < 0) qt.coeffs() = -qt.coeffs();  // a canonical sign keeps q continuous for the CSV
  state_.setBaseOrientation(qt);
  state_.nu.head<3>() = R_W0.transpose() * w_W;
  state_.nu.segment<3>(3) = R_W0.transpose() * v0_W;
  for (int j = 0; j < m.numJoints(); ++j) {
    state_.q[7 + j] = I.mb->getJointPos(j);
    state_.nu[6 + j] = I.mb->getJointVel(j);
  }
  forwardKinematics(m, I.ws, state_.q, state_.nu);
}

void Simulation::readContacts() {
  const Model& m = model_;
  Impl& I = *impl_;
  const double invDt = 1.0 / options_.dt;
  const size_t nf = I.footBody.size();
  for (auto& c : contacts_.feet) {
    c.inContact = false;
    c.force_W.setZero();
  }
  contacts_.bodyContact = false;
  contacts_.touchBody = -1;
  std::array<double, 16> weight{};
  std::array<Vec3, 16> pointSum;
  std::array<Vec3, 16> normal;
  for (size_t k = 0; k < std::min<size_t>(nf, 16); ++k) {
    pointSum[k].setZero();
    normal[k] = Vec3::UnitZ();
  }
  // Foot centres in the world from the colliders' poses (Bullet's own kinematics after the step).
  std::array<Vec3, 16> centre;
  for (size_t k = 0; k < std::min<size_t>(nf, 16); ++k) {
    const btTransform& T = I.colliders[I.footBody[k]]->getWorldTransform();
    centre[k] = eig(T * btv(I.footCenterC[k]));
  }
  const int nm = I.dispatcher.getNumManifolds();
  for (int mi = 0; mi < nm; ++mi) {
    const btPersistentManifold* man = I.dispatcher.getManifoldByIndexInternal(mi);
    const auto* c0 = btMultiBodyLinkCollider::upcast(man->getBody0());
    const auto* c1 = btMultiBodyLinkCollider::upcast(man->getBody1());
    const bool robotIsA = c0 && c0->m_multiBody == I.mb;
    const btMultiBodyLinkCollider* rc = robotIsA ? c0 : c1;
    if (!rc || rc->m_multiBody != I.mb) continue;
    const int body = rc->m_link + 1;
    for (int pi = 0; pi < man->getNumContacts(); ++pi) {
      const btManifoldPoint& pt = man->getContactPoint(pi);
      const bool touching = pt.getAppliedImpulse() > 0 || pt.getDistance() <= 0;
      if (!touching) continue;
      const Vec3 nB = eig(pt.m_normalWorldOnB);  // from B toward A
      const double sign = robotIsA ? 1.0 : -1.0;
      const Vec3 impulse =
          sign * (nB * pt.getAppliedImpulse() + eig(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                  eig(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2);
      const Vec3 pRobot = eig(robotIsA ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      const Vec3 pGround = eig(robotIsA ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      int foot = -1;
      for (size_t k = 0; k < std::min<size_t>(nf, 16); ++k)
        if (I.footBody[k] == body && (pRobot - centre[k]).norm() <= config_.footRadius + 0.01)
          foot = static_cast<int>(k);
      if (foot < 0) {
        contacts_.bodyContact = true;
        if (contacts_.touchBody < 0) contacts_.touchBody = body;
        continue;
      }
      ContactReading& c = contacts_.feet[foot];
      c.inContact = true;
      c.force_W += impulse * invDt;
      const double w = std::max(pt.getAppliedImpulse(), 1e-12);
      weight[foot] += w;
      pointSum[foot] += w * pGround;
      normal[foot] = sign * nB;  // ground normal pointing toward the robot
    }
  }
  for (size_t k = 0; k < nf && k < 16; ++k) {
    ContactReading& c = contacts_.feet[k];
    const Vec3 v = frameVelocityWorld(m, I.ws, config_.feet[k]);
    const Vec3 n = normal[k];
    // The contact point moves with the rolling sphere: v_point = v_centre + w x (p - centre); the sphere's
    // rotation is the foot body's.
    const Mat3 R_Wb = I.ws.X0[I.footBody[k]].rotation();
    const Vec3 w_W = R_Wb * I.ws.v[I.footBody[k]].head<3>();
    const Vec3 vp = v + w_W.cross(-config_.footRadius * n);
    c.slipSpeed = (vp - vp.dot(n) * n).norm();
    c.point_W = weight[k] > 0 ? Vec3(pointSum[k] / weight[k]) : centre[k];
    c.normal_W = n;
    if (!c.inContact) c.slipSpeed = 0;
    const double muS = options_.frictionStatic, muK = options_.frictionKinetic, vt = options_.frictionTransitionSpeed;
    if (!c.inContact)
      I.footFriction[k] = muS;
    else if (vt > 0)
      I.footFriction[k] = muK + (muS - muK) * std::exp(-(c.slipSpeed / vt) * (c.slipSpeed / vt));
    else
      I.footFriction[k] = c.slipSpeed > options_.slipSpeedThreshold ? muK : muS;
  }
}

Vec3 Simulation::footPositionWorld(int k) const { return framePositionWorld(model_, impl_->ws, config_.feet[k]); }

double Simulation::maxFootPenetration() const {
  double pen = 0;
  for (size_t k = 0; k < config_.feet.size(); ++k) {
    const Vec3 p = framePositionWorld(model_, impl_->ws, config_.feet[k]);
    const double h = groundHeight(p.x(), p.y());
    // Distance along the surface normal (exact for flat and slope, vertical approximation on steps/noise).
    const Terrain& t = options_.terrain;
    const double cosS = t.kind == Terrain::Kind::Slope ? std::cos(t.slope) : 1.0;
    pen = std::max(pen, config_.footRadius - (p.z() - h) * cosS);
  }
  return pen;
}

}  // namespace gaittune::sim
