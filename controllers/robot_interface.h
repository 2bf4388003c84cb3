#pragma once
// What a controller may read from the robot and command to it; nothing else.
//
// Controllers never see MuJoCo: sim/ implements this on mjModel/mjData (sim_robot_interface.h),
// tests implement it with fakes. A controller is ticked at the control rate; each tick it reads
// the measured state and writes commands that hold until the next tick.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "planner/path/robot_layout.h"

namespace hmp::controllers {

using JointVector = Eigen::Matrix<double, kNumActuatedJoints, 1>;  // robot_layout.h order

struct EffectorContact {
  bool in_contact = false;
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // N, on the robot, summed over contacts
};

struct RobotState {
  double time = 0.0;  // s since reset
  JointVector q = JointVector::Zero();   // rad
  JointVector qd = JointVector::Zero();  // rad/s
  // IMU-like estimate of the torso (floating base) frame.
  Eigen::Vector3d torso_position = Eigen::Vector3d::Zero();  // m, world
  Eigen::Quaterniond torso_orientation = Eigen::Quaterniond::Identity();  // torso -> world
  Eigen::Vector3d torso_linear_velocity = Eigen::Vector3d::Zero();   // m/s, world frame
  Eigen::Vector3d torso_angular_velocity = Eigen::Vector3d::Zero();  // rad/s, torso frame
  std::array<EffectorContact, kNumLimbs> contacts{};  // per limb, sole and hook together
  std::array<bool, kNumLimbs> latched{};             // hook latch engaged
};

struct JointLimits {
  JointVector lower = JointVector::Constant(-1e9);
  JointVector upper = JointVector::Constant(1e9);
  JointVector velocity = JointVector::Constant(1e9);  // rad/s
  JointVector effort = JointVector::Constant(1e9);    // N m
};

// kTooFar: the hook site is not within the latch radius of a bar; kTooFast: it is, but moving
// faster than the hook can close on a bar (sim/hook_latch.h). Both: not latched, retry.
enum class LatchResult { kLatched, kAlreadyLatched, kTooFar, kTooFast };

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  virtual const RobotState& State() const = 0;
  virtual const JointLimits& Limits() const = 0;
  virtual double ControlPeriod() const = 0;  // s between controller ticks

  // Position targets for the joint servos; clamped to the joint limits.
  virtual void CommandJointPositions(const JointVector& q_target) = 0;

  // Engages the hook of `limb` only if its hook site is within the latch radius (2 cm) of a rung
  // or handrail axis and slower than the hook's approach speed limit; the mechanism releases it
  // later above its rated load or when the load pulls the bar out of the hook's opening.
  virtual LatchResult RequestLatch(Limb limb) = 0;
  virtual void RequestRelease(Limb limb) = 0;
};

}  // namespace hmp::controllers
