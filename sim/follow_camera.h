#pragma once
// A camera that keeps the robot in view in every frame of a run (the `follow` camera of
// `hmp execute --camera follow`, the demo and the Table I videos).
//
// Each frame it looks at the robot's centre of mass from behind and to the side of where the
// robot is going: the direction of the path ahead (the route point about `lookahead` metres on
// from the closest point of the path to the robot), or the torso's heading without a path. It
// keeps its distance and angles when the line of sight is free and otherwise searches, nearest
// first, other azimuths and elevations and then shorter distances, until the torso, the head and
// the centre of mass are all visible: sight lines are cast with mj_ray against the world's geoms
// (the robot's own geoms are passed through). The preferred direction is smoothed over time
// (`smoothing` s), the occlusion search is not: a blocked view is left at once.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "planner/path/hybrid_path.h"

namespace hmp::sim {

struct FollowCameraOptions {
  double distance = 3.5;          // m from the robot's COM (the preferred view)
  double min_distance = 0.8;      // m, closest the camera is pulled in
  double elevation_deg = -22.0;   // preferred; negative looks down
  double side_deg = 40.0;         // preferred azimuth: this far round from straight behind
  double lookahead = 1.5;         // m along the path ahead that sets the direction of travel
  double smoothing = 1.5;         // s, time constant of the preferred azimuth
  double clearance = 0.15;        // m kept between the camera and a blocking geom
};

// The camera pose of a frame (MuJoCo free-camera terms), and what the search had to do.
struct FollowView {
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();
  double distance = 0, azimuth_deg = 0, elevation_deg = 0;
  bool moved = false;    // not the preferred direction (a geom blocked it)
  bool pulled = false;   // closer than the preferred distance
  bool visible = true;   // false only if no candidate saw the robot (then: the closest one)
};

class FollowCamera {
 public:
  // `model` must outlive the camera. `path` (optional) gives the direction of travel.
  FollowCamera(const mjModel* model, std::shared_ptr<const planner::HybridPath> path = nullptr,
               const FollowCameraOptions& options = {});

  // The view for the state in `data` (positions up to date). Call once per frame in time order;
  // the smoothing uses data->time.
  FollowView Update(const mjData* data);
  // The same view as a MuJoCo free camera.
  mjvCamera Camera(const FollowView& view) const;

  // Whether the segment between `from` and `to` crosses no world geom (robot geoms ignored),
  // keeping `clearance` short of `to`.
  bool LineOfSight(const mjData* data, const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

 private:
  double TravelAzimuth(const mjData* data, const Eigen::Vector3d& com);  // deg, MuJoCo convention
  bool Sees(const mjData* data, const Eigen::Vector3d& eye,
            const std::vector<Eigen::Vector3d>& targets) const;

  const mjModel* model_;
  std::shared_ptr<const planner::HybridPath> path_;
  FollowCameraOptions options_;
  std::vector<Eigen::Vector3d> route_;  // the path's route points (footstep midpoints, roots, ...)
  std::vector<char> robot_geom_;        // geom id -> part of the robot
  int root_body_ = -1, head_body_ = -1;
  bool has_azimuth_ = false;
  double azimuth_ = 0.0;    // smoothed preferred azimuth, deg
  double last_time_ = 0.0;
  size_t route_index_ = 0;  // progress along the route (never goes back)
};

}  // namespace hmp::sim
