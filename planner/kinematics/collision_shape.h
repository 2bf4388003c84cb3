#pragma once
// A world obstacle primitive as the collision checker sees it. Sizes follow the MJCF convention
// (half sizes), since worlds come from MJCF; a thin adapter maps planner/world shapes onto this.

#include <Eigen/Geometry>
#include <string>

namespace hmp::planner {

struct CollisionShape {
  enum class Type { kBox, kSphere, kCylinder, kCapsule, kHalfspace };
  Type type = Type::kBox;
  // World pose of the shape frame. Cylinder and capsule axes are the local z axis, centred on the
  // origin. A halfspace is the solid below the local z = 0 plane (normal = local +z), like an
  // MJCF plane with infinite extent.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box (m)
  double radius = 0.0;                                     // sphere, cylinder, capsule (m)
  double half_length = 0.0;  // cylinder, capsule: half the axis segment (m), MJCF size[1]
  std::string name;          // echoed in collision reports
  int id = -1;               // caller's id (e.g. a world-model index), echoed in reports

  static CollisionShape Box(std::string name, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& half_extents) {
    CollisionShape s;
    s.type = Type::kBox, s.name = std::move(name), s.pose = pose, s.half_extents = half_extents;
    return s;
  }
  static CollisionShape Sphere(std::string name, const Eigen::Vector3d& center, double radius) {
    CollisionShape s;
    s.type = Type::kSphere, s.name = std::move(name), s.radius = radius;
    s.pose.translation() = center;
    return s;
  }
  static CollisionShape Cylinder(std::string name, const Eigen::Isometry3d& pose, double radius,
                                 double half_length) {
    CollisionShape s;
    s.type = Type::kCylinder, s.name = std::move(name), s.pose = pose, s.radius = radius;
    s.half_length = half_length;
    return s;
  }
  static CollisionShape Capsule(std::string name, const Eigen::Isometry3d& pose, double radius,
                                double half_length) {
    CollisionShape s = Cylinder(std::move(name), pose, radius, half_length);
    s.type = Type::kCapsule;
    return s;
  }
  // The floor: z <= height in the world frame.
  static CollisionShape Floor(std::string name = "floor", double height = 0.0) {
    CollisionShape s;
    s.type = Type::kHalfspace, s.name = std::move(name);
    s.pose.translation().z() = height;
    return s;
  }
};

}  // namespace hmp::planner
