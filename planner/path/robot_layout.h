#pragma once
// Names and ordering of the MHI humanoid's limbs and joints, shared by every module.
// The MJCF (models/mhi_humanoid.xml) and URDF (models/mhi_humanoid.urdf) use exactly these names.

#include <array>
#include <string>

namespace hmp {

inline constexpr int kNumLimbs = 4;
inline constexpr int kJointsPerLimb = 7;
inline constexpr int kNumLimbJoints = kNumLimbs * kJointsPerLimb;  // 28, the planned joints
inline constexpr int kNumHeadJoints = 2;
inline constexpr int kNumActuatedJoints = kNumLimbJoints + kNumHeadJoints;  // 30
inline constexpr int kNumPlannedDims = 6 + kNumLimbJoints;                // 34, as in the paper

enum class Limb { kLeftLeg = 0, kRightLeg = 1, kLeftArm = 2, kRightArm = 3 };

inline constexpr std::array<const char*, kNumLimbs> kLimbNames = {"left_leg", "right_leg",
                                                                  "left_arm", "right_arm"};

// Joint suffixes in chain order, root to tip. Legs and arms are the same mechanism; only the
// names differ (hip/knee/ankle vs shoulder/elbow/wrist). Full joint name: "<limb>_<suffix>".
inline constexpr std::array<const char*, kJointsPerLimb> kLegJointSuffixes = {
    "hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll", "ankle_yaw"};
inline constexpr std::array<const char*, kJointsPerLimb> kArmJointSuffixes = {
    "shoulder_yaw", "shoulder_roll", "shoulder_pitch", "elbow",
    "wrist_pitch",  "wrist_roll",    "wrist_yaw"};
inline constexpr std::array<const char*, kNumHeadJoints> kHeadJointNames = {"head_yaw",
                                                                            "head_pitch"};

inline constexpr const char* kRootBodyName = "torso";
inline constexpr const char* kRootJointName = "root";

inline bool IsLeg(Limb limb) { return limb == Limb::kLeftLeg || limb == Limb::kRightLeg; }
inline int LimbIndex(Limb limb) { return static_cast<int>(limb); }

inline std::string LimbJointName(Limb limb, int joint_in_limb) {
  const auto& suffixes = IsLeg(limb) ? kLegJointSuffixes : kArmJointSuffixes;
  return std::string(kLimbNames[LimbIndex(limb)]) + "_" + suffixes[joint_in_limb];
}
// Index 0..27 in the planned joint vector: limb-major, chain order within a limb.
inline std::string LimbJointName(int planned_joint_index) {
  return LimbJointName(static_cast<Limb>(planned_joint_index / kJointsPerLimb),
                       planned_joint_index % kJointsPerLimb);
}
inline std::string SoleSiteName(Limb limb) { return std::string(kLimbNames[LimbIndex(limb)]) + "_sole"; }
inline std::string HookSiteName(Limb limb) { return std::string(kLimbNames[LimbIndex(limb)]) + "_hook"; }

}  // namespace hmp
