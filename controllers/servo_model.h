#pragma once
// The robot's actuation as the controllers model it, in one place: the position-servo gains of
// models/mhi_humanoid.xml and the mass of one limb. Walking, crawling and the joint-trajectory
// controller compute their servo-sag feedforward (q_cmd = q + tau / kp) from these; a config file
// sets the gains once, as `servo.kp` (controllers/config_schema.h), for all of them.

#include <array>

namespace hmp::controllers {

// N m/rad per limb joint (hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll, ankle yaw):
// the MJCF's <position kp>, the same for the four limbs.
constexpr std::array<double, 7> kModelServoKp = {2000, 2500, 2500, 2500, 1500, 1500, 600};

// kg, one limb (models/mhi_humanoid.xml; models/README.md): the weight a swinging leg takes off
// the stance sole.
constexpr double kLimbMass = 21.0;

}  // namespace hmp::controllers
