// The terrain options: the ground Bullet collides with is the surface Terrain::heightAt describes (vertical ray
// casts against the collision world at random points), seeds are reproducible, and the robot starts resting on
// the terrain under its feet.
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gaittune/common/error.hpp"
#include "gaittune/dynamics/kinematics.hpp"
#include "gaittune/io/robot_file.hpp"
#include "gaittune/sim/run_setup.hpp"
#include "gaittune/sim/simulation.hpp"

namespace {

using namespace gaittune;

Robot quadruped() { return io::loadRobot(std::string(GAITTUNE_SOURCE_DIR) + "/models/quadruped.urdf"); }

class TerrainGeometry : public ::testing::TestWithParam<std::string> {};

TEST_P(TerrainGeometry, BulletGroundIsTheDescribedSurface) {
  const Robot q = quadruped();
  sim::SimOptions opt;
  opt.terrain = sim::Terrain::parse(GetParam());
  sim::Simulation s(q.model, q.config, opt);
  s.world()->updateAabbs();
  std::mt19937 rng(11);
  // inside the built field (the steps are a corridor x in [-extent/8, extent], |y| <= 4 m)
  std::uniform_real_distribution<double> ux(-4.5, 6), uy(-4, 4);
  int checked = 0;
  while (checked < 200) {
    const double x = ux(rng), y = uy(rng);
    if (std::abs(x) < 1.2 && std::abs(y) < 0.8) continue;  // the robot stands there
    const double cell = opt.terrain.cellSize;
    const double fx = x / cell - std::floor(x / cell), fy = y / cell - std::floor(y / cell);
    if (opt.terrain.kind == sim::Terrain::Kind::Steps && (std::min(fx, 1 - fx) < 1e-3 || std::min(fy, 1 - fy) < 1e-3))
      continue;  // a step's vertical wall
    const btVector3 from(x, y, 5), to(x, y, -5);
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    hit.m_collisionFilterGroup = hit.m_collisionFilterMask = -1;  // whatever groups the colliders use
    s.world()->rayTest(from, to, hit);
    ASSERT_TRUE(hit.hasHit()) << GetParam() << " at " << x << ", " << y;
    EXPECT_NEAR(hit.m_hitPointWorld.z(), opt.terrain.heightAt(x, y), 1e-5) << GetParam() << " at " << x << ", " << y;
    ++checked;
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, TerrainGeometry,
                         ::testing::Values("flat", "slope:0.1", "steps:0.03:0.3:7", "noise:0.02:0.4:3"));

TEST(Terrain, SeedsAreReproducibleAndDistinct) {
  const sim::Terrain a = sim::Terrain::parse("steps:0.03:0.3:7"), b = sim::Terrain::parse("steps:0.03:0.3:7"),
                     c = sim::Terrain::parse("steps:0.03:0.3:8");
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    const double x = 2 + 0.37 * k, y = -3 + 0.11 * k;
    EXPECT_EQ(a.heightAt(x, y), b.heightAt(x, y));
    differ += a.heightAt(x, y) != c.heightAt(x, y);
    EXPECT_LE(std::abs(a.heightAt(x, y)), 0.03 + 1e-12);
  }
  EXPECT_GT(differ, 50);
  EXPECT_THROW(sim::Terrain::parse("slope:abc"), InputError);
  EXPECT_THROW(sim::Terrain::parse("lava"), InputError);
}

// On a slope the start state stands every foot on the surface beneath it (each leg lengthened or shortened, the
// torso level, the legs vertical): with the level stand pose the feet at one end hung 2 x tan(slope) above it (6 cm
// here) and the trot's first stance pair stood on one foot (docs/robustness.md).
TEST(Terrain, StartStateStandsEveryFootOnTheSlope) {
  const Robot q = quadruped();
  for (const char* spec : {"slope:0.1", "slope:-0.1"}) {
    sim::SimOptions opt;
    opt.terrain = sim::Terrain::parse(spec);
    sim::Simulation s(q.model, q.config, opt);
    const RobotState x0 = sim::startState(s);
    DynamicsWorkspace ws(q.model);
    forwardKinematics(q.model, ws, x0.q);
    for (const int f : q.config.feet) {
      const Vec3 p = framePositionWorld(q.model, ws, f);
      // The sphere's gap to the plane along its normal (the sphere touches the plane there).
      const double gap =
          (p.z() - opt.terrain.heightAt(p.x(), p.y())) * std::cos(opt.terrain.slope) - q.config.footRadius;
      EXPECT_NEAR(gap, 0.0, 2e-3) << spec << " foot frame " << f;
    }
    EXPECT_TRUE(x0.q.segment<4>(3).isApprox(Eigen::Vector4d(1, 0, 0, 0))) << "the torso starts level";
  }
}

}  // namespace
