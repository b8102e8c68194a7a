// The trot's stride map P: from the robot + controller state at top of flight (TOF), one step (stance of
// one diagonal pair and the flight after it) in the Bullet simulation with the trot controller, to the next TOF,
// mirrored left <-> right so that consecutive steps compare (the trot's half-period symmetry). A trot without
// flight (a walking trot: the pairs' stances overlap or meet) is cut instead at the torso's apex after each
// touchdown, v_z crossing zero downward in the landed pair's stance; "TOF" below then means that apex.
//
// Coordinates of x (names() spells them out):
//   robot   z, roll, pitch of the torso; omega (torso coordinates); forward and lateral velocity in the heading
//           frame; 12 joint angles, 12 joint rates; the 4 knee-spring actuator positions delta (simulated state).
//           Removed: x, y and yaw (cyclic: the dynamics and the controller do not depend on them) and the vertical
//           velocity (the section: TOF is v_z = 0, with v_z set to -1 um/s so the controller sees the crossing).
//   memory  the trot controller's continuous state that outlives a TOF (TrotController::memoryNames()): speed
//           integral, thrust energy, swing start points, its model of delta, phase clocks as ages. Without it P
//           would not be a function of x (the controller remembers), so its multipliers belong to the closed loop.
// The discrete state (which pair lands next, debounced flags) is fixed by the section: every stride must come back
// to the reference snapshot's mode, else the stride fails ("mode changed").
// Mirror: y -> -y; roll, omega_x, omega_z, lateral velocity, ab/ad angles change sign; lf <-> rf, lh <-> rh.
// Terrain must be flat (the section height is above z = 0).
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/control/trot_controller.hpp"
#include "gaittune/cycle/stride_map.hpp"
#include "gaittune/model/model.hpp"
#include "gaittune/model/robot_io.hpp"
#include "gaittune/sim/simulation.hpp"

namespace gaittune::cycle {

// No stable trot to take a section of (a fall or no flight phase during the settling run).
class NoCycle : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrotCycleOptions {
  // A steering command held through the cycle (rate mode, control/command.hpp): a lateral trot or a steady turn is
  // not its own mirror image, so with either nonzero one application of P is a whole stride (both pairs' steps,
  // no mirroring) and its fixed point a steady turn or sideways trot in the heading frame.
  double lateralSpeed = 0, yawRate = 0;  // m/s, rad/s
  double settleTime = 10;                // s of trot from the start before the reference section is taken
  double maxStrideTime = 1.0;            // s without the next TOF: the stride failed
  double fallAngle = 30 * M_PI / 180;
  double fallHeightFraction = 0.5;  // of the reference TOF height
  sim::SimOptions sim;
};

// One recorded control step of a stride (orbit fits, plots).
struct StrideSample {
  double t = 0;
  RobotState state;
  std::array<bool, 4> contact{};
  std::array<double, 4> slip{};  // foot contact-point slip speed (m/s)
  Eigen::VectorXd kneeDelta;     // knee actuator positions (RobotConfig::knees order)
};

class TrotStrideMap final : public StrideMap {
 public:
  // Runs the settling trot; throws NoCycle when it falls or finds no section.
  TrotStrideMap(const Model& model, const RobotConfig& config, const ControllerParams& params, StanceMode mode,
                double speed, const TrotCycleOptions& options = {});
  ~TrotStrideMap() override;

  int dimension() const override { return nRobot_ + nMemory_; }
  std::vector<std::string> names() const override { return names_; }
  Eigen::VectorXd scale() const override { return scale_; }
  StrideStep apply(const Eigen::VectorXd& x) const override { return apply(x, nullptr); }
  bool concurrentApply() const override { return true; }  // each call simulates in a world of its own
  // The same, recording every control step (world frame of the stride's start: x = y = yaw = 0).
  StrideStep apply(const Eigen::VectorXd& x, std::vector<StrideSample>* record) const;

  // A continuous run of `duration` s from x (no mirroring, no stop at the section), every control step recorded;
  // returns false (and stops) if the robot falls.
  bool run(const Eigen::VectorXd& x, double duration, std::vector<StrideSample>& record) const;

  const Eigen::VectorXd& reference() const { return reference_; }  // the settled TOF point
  int robotDimension() const { return nRobot_; }
  double settledSpeed() const { return settledSpeed_; }  // mean heading-frame forward speed, last settling second
  bool wholeStride() const { return wholeStride_; }      // a steering command: P spans both steps, unmirrored
  bool stanceSection() const { return stanceSection_; }  // a trot without flight: cut at the apex in stance

  // Full robot state (and delta, feet order) of a point's robot part, and back.
  RobotState robotState(const Eigen::VectorXd& x) const;
  Eigen::VectorXd mirror(const Eigen::VectorXd& x) const;  // robot part and memory

 private:
  // The settling run: trot from the start state, then stop at the first TOF after settleTime (keepReference).
  void settle(TrotController& ctrl);
  // The settled TOF point: the state and memory a of the way from the last step's start (time tPrev, the state
  // prev) to the present, seen from the pair that lands next as from pair 0.
  void keepReference(const TrotController& ctrl, double tPrev, double a, const Eigen::VectorXd& memPrev,
                     const RobotState& prev, const Eigen::VectorXd& deltaPrev);
  Eigen::VectorXd reduce(const RobotState& s, const Eigen::VectorXd& kneeDelta) const;
  // Sets the simulation to x (time tRef_) and returns the reference controller carrying x's memory.
  TrotController startAt(const Eigen::VectorXd& x, sim::Simulation& sim) const;
  // Why the simulation's current state is a fall (body contact, tilt, height below the fraction of `height`).
  const char* fallReason(const sim::Simulation& sim, double height) const;
  void mirrorRobot(Eigen::Ref<Eigen::VectorXd> r) const;
  const Model& model_;
  const RobotConfig& config_;
  TrotCycleOptions options_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<TrotController> refCtrl_;
  double tRef_ = 0, zRef_ = 0, settledSpeed_ = 0;
  bool wholeStride_ = false, stanceSection_ = false;
  int nj_ = 0, nRobot_ = 0, nMemory_ = 0;
  std::array<int, 4> kneeSlot_{};   // feet order -> RobotConfig::knees slot
  int nDelta_ = 4;                  // knee spring set-points in the robot part of the state (0: direct drive)
  std::vector<int> mirrorJoint_;    // joint j -> joint on the other side
  std::vector<double> mirrorSign_;  // its sign
  std::vector<std::string> names_;
  Eigen::VectorXd scale_, reference_;
};

}  // namespace gaittune::cycle
