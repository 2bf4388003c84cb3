#pragma once
// Standing balance: holds the posture the robot starts in and keeps the torso upright with
// ankle and hip corrections driven by the IMU tilt (ankle strategy plus hip strategy).
//
// Closed loop on the measured torso orientation and rate every tick; the joint servos do the
// rest. Works for two-legged standing; on all fours the same feedback acts through all limbs.

#include <string>

#include "controllers/robot_interface.h"

namespace hmp::controllers {

struct StandConfig {
  double ankle_kp = 0.8;    // rad of ankle correction per rad of torso tilt
  double ankle_kd = 0.08;   // rad per rad/s
  double hip_kp = 0.4;      // rad of hip correction per rad of torso tilt
  double hip_kd = 0.04;
  double max_correction = 0.25;  // rad, clamp on each joint's correction

  // The `stand` section of a config file (controllers/config_schema.h, LoadConfigFile).
  static StandConfig FromYamlFile(const std::string& path);
};

class StandController {
 public:
  explicit StandController(StandConfig config = {}) : config_(config) {}

  // Holds `nominal` (rad, robot_layout order) as the posture; without it, the first tick's
  // measured joint positions are used.
  void SetNominal(const JointVector& nominal);
  void Tick(RobotInterface& robot);

 private:
  StandConfig config_;
  bool has_nominal_ = false;
  bool has_reference_ = false;
  JointVector nominal_ = JointVector::Zero();
  Eigen::Quaterniond reference_ = Eigen::Quaterniond::Identity();
};

}  // namespace hmp::controllers
