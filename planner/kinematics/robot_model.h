#pragma once
// The robot's immutable kinematic/inertial/collision model, loaded once from the URDF twin
// (models/mhi_humanoid.urdf) and shared by const reference (the Model half of the Model/Data
// split; per-query scratch lives in KinematicsData and friends).

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "planner/path/robot_layout.h"

namespace hmp::planner {

enum class JointType { kFixed, kRevolute };

enum class GeometryType { kBox, kSphere, kCylinder, kCapsule };

// One collision primitive in its link's frame. Sizes: box = full lengths (x, y, z); sphere =
// (radius); cylinder and capsule = (radius, length of the axis segment), axis along local z,
// centred on the pose origin (as in URDF and FCL).
struct CollisionGeometry {
  std::string name;  // URDF <collision name>; reassembled capsules carry the MJCF geom name
  int link = -1;
  GeometryType type = GeometryType::kSphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the link frame
};

// One link and the joint that connects it to its parent (the root link has none).
struct LinkInfo {
  std::string name;
  int parent = -1;  // index in RobotModel::links(), always < own index (topological order)
  std::string joint_name;
  JointType joint_type = JointType::kFixed;
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();  // child joint frame in parent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                 // unit, in the joint frame
  double lower = 0.0, upper = 0.0;                                 // rad
  double velocity = 0.0;                                           // rad/s
  double effort = 0.0;                                             // N m
  int actuated_index = -1;  // 0..29 in robot_layout.h order, -1 for fixed joints / the root
  double mass = 0.0;        // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, link-frame axes
  std::vector<int> geometries;                        // indices into RobotModel::geometries()
};

// The chain of one limb, root to tip, with the constants of its S-R-S structure.
struct LimbChain {
  std::array<int, kJointsPerLimb> links{};         // link index of the child of each limb joint
  int sole_link = -1;                              // the fixed-joint frame "<limb>_sole"
  int hook_link = -1;                              // the fixed-joint frame "<limb>_hook"
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  // hip/shoulder centre in the torso frame
  double upper_length = 0.0;                       // hip centre to knee axis (m)
  double lower_length = 0.0;                       // knee axis to ankle centre (m)
  Eigen::Vector3d sole_offset = Eigen::Vector3d::Zero();  // sole frame in the last link frame
  Eigen::Vector3d hook_offset = Eigen::Vector3d::Zero();  // hook frame in the last link frame
};

class RobotModel {
 public:
  // Parses a URDF with urdfdom. Throws std::runtime_error naming the file (and the element) when
  // the file cannot be parsed, a robot_layout.h joint is missing, or a limb is not the expected
  // S-R-S chain (yaw z, roll x, pitch y | pitch y | pitch y, roll x, yaw z).
  static RobotModel LoadUrdf(const std::string& path);

  const std::vector<LinkInfo>& links() const { return links_; }
  const std::vector<CollisionGeometry>& geometries() const { return geometries_; }
  int num_links() const { return static_cast<int>(links_.size()); }
  // Link index by name, -1 if absent.
  int LinkIndex(const std::string& name) const;
  // Link index of the child of actuated joint i (robot_layout.h order: 28 limb joints, 2 head).
  int ActuatedLink(int actuated_index) const { return actuated_links_[actuated_index]; }
  const LimbChain& limb(Limb l) const { return limbs_[LimbIndex(l)]; }
  double total_mass() const { return total_mass_; }
  const std::string& source_path() const { return source_path_; }

  // Joint limits of actuated joint i (rad).
  double lower(int actuated_index) const { return links_[ActuatedLink(actuated_index)].lower; }
  double upper(int actuated_index) const { return links_[ActuatedLink(actuated_index)].upper; }

 private:
  void BuildActuatedMap();
  void BuildLimbChains();

  std::string source_path_;
  std::vector<LinkInfo> links_;
  std::vector<CollisionGeometry> geometries_;
  std::array<int, kNumActuatedJoints> actuated_links_{};
  std::array<LimbChain, kNumLimbs> limbs_{};
  double total_mass_ = 0.0;
};

// Name of actuated joint i in robot_layout.h order (28 limb joints, then the 2 head joints).
std::string ActuatedJointName(int actuated_index);

}  // namespace hmp::planner
