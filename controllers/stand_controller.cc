#include "controllers/stand_controller.h"

#include <algorithm>
#include <cmath>

#include "controllers/config_schema.h"

namespace hmp::controllers {
namespace {

constexpr int kHipRoll = 1, kHipPitch = 2, kAnklePitch = 4, kAnkleRoll = 5;

}  // namespace

StandConfig StandConfig::FromYamlFile(const std::string& path) {
  return LoadConfigFile(path).stand;
}

void StandController::SetNominal(const JointVector& nominal) {
  nominal_ = nominal;
  has_nominal_ = true;
}

void StandController::Tick(RobotInterface& robot) {
  const RobotState& s = robot.State();
  if (!has_nominal_) SetNominal(s.q);
  if (!has_reference_) {
    reference_ = s.torso_orientation;
    has_reference_ = true;
  }
  // Where the torso axis that was vertical in the reference posture points now, in the
  // reference's heading frame: forward lean is positive pitch, a lean to the right (top towards
  // -y) positive roll.
  const Eigen::Vector3d ref_forward = reference_ * Eigen::Vector3d::UnitX();
  const double heading = std::atan2(ref_forward.y(), ref_forward.x());
  const Eigen::Vector3d up = Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()) *
                             (s.torso_orientation * (reference_.conjugate() * Eigen::Vector3d::UnitZ()));
  const double pitch = std::atan2(up.x(), up.z());
  const double roll = std::atan2(-up.y(), up.z());
  const double pitch_rate = s.torso_angular_velocity.y();
  const double roll_rate = s.torso_angular_velocity.x();
  auto clamp = [&](double v) { return std::clamp(v, -config_.max_correction, config_.max_correction); };
  const double ankle_pitch = clamp(config_.ankle_kp * pitch + config_.ankle_kd * pitch_rate);
  const double ankle_roll = clamp(config_.ankle_kp * roll + config_.ankle_kd * roll_rate);
  const double hip_pitch = clamp(config_.hip_kp * pitch + config_.hip_kd * pitch_rate);
  const double hip_roll = clamp(config_.hip_kp * roll + config_.hip_kd * roll_rate);

  JointVector target = nominal_;
  for (Limb leg : {Limb::kLeftLeg, Limb::kRightLeg}) {
    const int base = LimbIndex(leg) * kJointsPerLimb;
    target[base + kAnklePitch] += ankle_pitch;
    target[base + kAnkleRoll] += ankle_roll;
    target[base + kHipPitch] += hip_pitch;
    target[base + kHipRoll] += hip_roll;
  }
  robot.CommandJointPositions(target);
}

}  // namespace hmp::controllers
