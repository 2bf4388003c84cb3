#include "sim/follow_camera.h"

#include <algorithm>
#include <cmath>

namespace hmp::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

double WrapDeg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

// MuJoCo's free camera: the eye sits at lookat - distance * forward, with forward from azimuth
// (about +z from +x) and elevation (negative looks down).
Eigen::Vector3d EyeOf(const Eigen::Vector3d& lookat, double distance, double azimuth_deg,
                      double elevation_deg) {
  const double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  return lookat - distance * forward;
}

std::vector<Eigen::Vector3d> RoutePoints(const planner::HybridPath& path) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& seg : path.segments) {
    if (seg.Holds<planner::FootstepWaypoint>()) {
      for (const auto& w : seg.As<planner::FootstepWaypoint>()) {
        pts.emplace_back(0.5 * (w.left.x + w.right.x), 0.5 * (w.left.y + w.right.y),
                         0.5 * (w.left.z + w.right.z));
      }
    } else if (seg.Holds<planner::CrawlPose>()) {
      for (const auto& w : seg.As<planner::CrawlPose>()) pts.emplace_back(w.x, w.y, w.z);
    } else if (seg.Holds<planner::FullBodyWaypoint>()) {
      for (const auto& w : seg.As<planner::FullBodyWaypoint>()) pts.push_back(w.root.Position());
    } else if (seg.Holds<planner::LadderGrasp>()) {
      for (const auto& w : seg.As<planner::LadderGrasp>()) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (const auto& t : w.targets) c += t.position;
        pts.push_back(w.torso ? w.torso->Position() : Eigen::Vector3d(c / 4.0));
      }
    }
  }
  return pts;
}

}  // namespace

FollowCamera::FollowCamera(const mjModel* model, std::shared_ptr<const planner::HybridPath> path,
                           const FollowCameraOptions& options)
    : model_(model), path_(std::move(path)), options_(options) {
  root_body_ = mj_name2id(model_, mjOBJ_BODY, "torso");
  if (root_body_ < 0) root_body_ = model_->nbody > 1 ? 1 : 0;
  head_body_ = mj_name2id(model_, mjOBJ_BODY, "head_pitch_link");
  robot_geom_.assign(model_->ngeom, 0);
  for (int g = 0; g < model_->ngeom; ++g) {
    const int b = model_->geom_bodyid[g];
    robot_geom_[g] = b > 0 && model_->body_rootid[b] == model_->body_rootid[root_body_];
  }
  if (path_) route_ = RoutePoints(*path_);
}

bool FollowCamera::LineOfSight(const mjData* data, const Eigen::Vector3d& from,
                               const Eigen::Vector3d& to) const {
  Eigen::Vector3d dir = to - from;
  const double length = dir.norm();
  if (length < 1e-9) return true;
  dir /= length;
  // Cast from the camera towards the target; a robot geom in between is passed through (the robot
  // hiding a part of itself is fine), a world geom before the target blocks the view.
  Eigen::Vector3d p = from;
  double travelled = 0.0;
  for (int pass = 0; pass < 16; ++pass) {
    int geom = -1;
    const mjtNum d = mj_ray(model_, data, p.data(), dir.data(), nullptr, 1, -1, &geom);
    if (geom < 0 || d < 0) return true;
    if (travelled + d >= length) return true;
    if (!robot_geom_[geom]) return false;
    travelled += d + 1e-3;
    p = from + travelled * dir;
  }
  return true;
}

bool FollowCamera::Sees(const mjData* data, const Eigen::Vector3d& eye,
                        const std::vector<Eigen::Vector3d>& targets) const {
  for (const auto& t : targets) {
    if (!LineOfSight(data, eye, t)) return false;
  }
  return true;
}

double FollowCamera::TravelAzimuth(const mjData* data, const Eigen::Vector3d& com) {
  const mjtNum* R = data->xmat + 9 * root_body_;
  // The torso's forward axis (x) projected on the floor; when it points up or down (crawling,
  // climbing) its z axis gives the heading instead.
  Eigen::Vector2d heading(R[0], R[3]);
  if (heading.norm() < 0.3) heading = Eigen::Vector2d(R[2], R[5]);
  double az = std::atan2(heading.y(), heading.x()) / kDeg;
  if (route_.size() >= 2) {
    // Closest route point ahead of the progress so far (a path never runs backwards in time).
    size_t best = route_index_;
    double best_d = 1e18;
    const size_t end = std::min(route_.size(), route_index_ + 40);
    for (size_t i = route_index_; i < end; ++i) {
      const double dd = (route_[i] - com).head<2>().norm() + 0.3 * std::abs(route_[i].z() - com.z());
      if (dd < best_d) best_d = dd, best = i;
    }
    route_index_ = best;
    double along = 0.0;
    size_t ahead = best;
    while (ahead + 1 < route_.size() && along < options_.lookahead) {
      along += (route_[ahead + 1] - route_[ahead]).head<2>().norm();
      ++ahead;
    }
    const Eigen::Vector2d d = (route_[ahead] - com).head<2>();
    if (d.norm() > 0.2) az = std::atan2(d.y(), d.x()) / kDeg;
  }
  return az;
}

FollowView FollowCamera::Update(const mjData* data) {
  const mjtNum* c = data->subtree_com + 3 * root_body_;
  const Eigen::Vector3d com(c[0], c[1], c[2]);
  const Eigen::Vector3d torso(data->xpos[3 * root_body_], data->xpos[3 * root_body_ + 1],
                              data->xpos[3 * root_body_ + 2]);
  std::vector<Eigen::Vector3d> targets = {com, torso};
  if (head_body_ >= 0) {
    targets.emplace_back(data->xpos[3 * head_body_], data->xpos[3 * head_body_ + 1],
                         data->xpos[3 * head_body_ + 2]);
  }
  // MuJoCo's azimuth is the direction the camera looks; looking along the travel direction from
  // behind and `side_deg` round.
  const double wanted = WrapDeg(TravelAzimuth(data, com) + options_.side_deg);
  if (!has_azimuth_) {
    azimuth_ = wanted;
    has_azimuth_ = true;
  } else {
    const double dt = std::max(0.0, data->time - last_time_);
    const double alpha = options_.smoothing > 0 ? 1.0 - std::exp(-dt / options_.smoothing) : 1.0;
    azimuth_ = WrapDeg(azimuth_ + alpha * WrapDeg(wanted - azimuth_));
  }
  last_time_ = data->time;

  FollowView view;
  view.lookat = com;
  // Candidates nearest the preferred view first: azimuth offsets, then elevations, each at the
  // full distance; failing all, the free distance of each and the longest is taken.
  static const double kAzOffsets[] = {0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180};
  const double pref_el = options_.elevation_deg;
  const double elevations[] = {pref_el, pref_el - 18, pref_el + 14, -60.0, -5.0};
  for (const double el : elevations) {
    for (const double off : kAzOffsets) {
      const double az = WrapDeg(azimuth_ + off);
      const Eigen::Vector3d eye = EyeOf(com, options_.distance, az, el);
      if (Sees(data, eye, targets) && LineOfSight(data, com, eye)) {
        view.distance = options_.distance;
        view.azimuth_deg = az;
        view.elevation_deg = el;
        view.moved = off != 0 || el != pref_el;
        return view;
      }
    }
  }
  // Pulled in: along each candidate direction, the camera stops `clearance` short of the first
  // world geom between the robot and it; the direction with the most room that sees the robot.
  double best = -1.0;
  for (const double el : elevations) {
    for (const double off : kAzOffsets) {
      const double az = WrapDeg(azimuth_ + off);
      const Eigen::Vector3d far_eye = EyeOf(com, options_.distance, az, el);
      Eigen::Vector3d dir = far_eye - com;
      dir.normalize();
      // Free length from the COM outwards (robot geoms passed through).
      double free_len = options_.distance;
      Eigen::Vector3d p = com;
      double travelled = 0.0;
      for (int pass = 0; pass < 16; ++pass) {
        int geom = -1;
        const mjtNum d = mj_ray(model_, data, p.data(), dir.data(), nullptr, 1, -1, &geom);
        if (geom < 0 || d < 0 || travelled + d >= options_.distance) break;
        if (!robot_geom_[geom]) {
          free_len = travelled + d;
          break;
        }
        travelled += d + 1e-3;
        p = com + travelled * dir;
      }
      const double dist = std::max(options_.min_distance, free_len - options_.clearance);
      if (dist <= best) continue;
      const Eigen::Vector3d eye = com + dist * dir;
      if (!Sees(data, eye, targets)) continue;
      best = dist;
      view.distance = dist;
      view.azimuth_deg = az;
      view.elevation_deg = el;
    }
  }
  view.moved = true;
  view.pulled = true;
  if (best < 0) {  // nothing sees the torso, head and COM: the closest view of the preferred side
    view.visible = false;
    view.distance = options_.min_distance;
    view.azimuth_deg = azimuth_;
    view.elevation_deg = pref_el;
  }
  return view;
}

mjvCamera FollowCamera::Camera(const FollowView& view) const {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = view.lookat[i];
  cam.distance = view.distance;
  cam.azimuth = view.azimuth_deg;
  cam.elevation = view.elevation_deg;
  return cam;
}

}  // namespace hmp::sim
