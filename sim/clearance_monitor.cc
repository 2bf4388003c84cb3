#include "sim/clearance_monitor.h"

#include <fcl/fcl.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "planner/world/world_model.h"

namespace hmp::sim {
namespace {

Eigen::Map<const Eigen::Vector3d> GeomPosition(const mjData* d, int g) {
  return Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
}

Eigen::Matrix3d GeomRotation(const mjData* d, int g) {
  return Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
}

// Half extent of a geom along the unit direction u (its support function), m.
double HalfExtentAlong(const mjModel* m, const mjData* d, int g, const Eigen::Vector3d& u) {
  const Eigen::Vector3d local = GeomRotation(d, g).transpose() * u;  // u in the geom's frame
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return size[0];
    case mjGEOM_CAPSULE:
      return std::abs(local.z()) * size[1] + size[0];
    case mjGEOM_CYLINDER:
      return std::abs(local.z()) * size[1] + size[0] * local.head<2>().norm();
    case mjGEOM_BOX:
      return std::abs(local.x()) * size[0] + std::abs(local.y()) * size[1] +
             std::abs(local.z()) * size[2];
    default:
      return m->geom_rbound[g];  // meshes, ellipsoids: the bounding sphere
  }
}

// The FCL shape of a MuJoCo geom (MuJoCo sizes are half sizes); null for planes and others.
std::shared_ptr<fcl::CollisionGeometryd> FclShape(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return std::make_shared<fcl::Boxd>(2 * s[0], 2 * s[1], 2 * s[2]);
    case mjGEOM_CAPSULE:
      return std::make_shared<fcl::Capsuled>(s[0], 2 * s[1]);
    case mjGEOM_CYLINDER:
      return std::make_shared<fcl::Cylinderd>(s[0], 2 * s[1]);
    case mjGEOM_SPHERE:
      return std::make_shared<fcl::Sphered>(s[0]);
    default:
      return nullptr;
  }
}

bool Collidable(const mjModel* m, int g) {
  return m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
}

std::string GeomOrBodyName(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : (type == mjOBJ_GEOM ? "geom " : "body ") + std::to_string(id);
}

}  // namespace

struct ClearanceMonitor::Shapes {
  struct Geom {
    int id;
    std::shared_ptr<fcl::CollisionGeometryd> shape;  // null: plane (world) or unsupported
  };
  std::vector<Geom> robot, world;
  std::vector<bool> obstacle;  // by world entry
};

nlohmann::json Approach::ToJson() const {
  if (!found()) return nullptr;
  return {{"distance", distance},
          {"time", time},
          {"robot_body", robot_body},
          {"world_geom", world_geom}};
}

nlohmann::json Extent::ToJson() const {
  if (!sampled()) return nullptr;
  return {{"forward", forward}, {"back", back}, {"left", left}, {"right", right}};
}

nlohmann::json SweepExtent::ToJson() const {
  auto mode = [](const Extent& legs, const Extent& arms, const Extent& trunk) {
    return nlohmann::json{
        {"legs", legs.ToJson()}, {"arms", arms.ToJson()}, {"trunk", trunk.ToJson()}};
  };
  return {{"walking", mode(walking_legs, walking_arms, walking_trunk)},
          {"crawling", mode(crawling_legs, crawling_arms, crawling_trunk)}};
}

ClearanceMonitor::ClearanceMonitor(const mjModel* model, const RobotIndex& index, double range)
    : model_(model), index_(index), range_(range), shapes_(std::make_unique<Shapes>()) {
  const mjModel* m = model_;
  const int obstacle_code = planner::SemanticCode(planner::SemanticClass::kObstacle);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!Collidable(m, g)) continue;
    if (index_.is_robot_body[m->geom_bodyid[g]]) {
      if (auto shape = FclShape(m, g)) shapes_->robot.push_back({g, shape});
      continue;
    }
    auto shape = FclShape(m, g);
    if (!shape && m->geom_type[g] != mjGEOM_PLANE) continue;  // nothing the worlds use
    shapes_->world.push_back({g, shape});
    shapes_->obstacle.push_back(m->nuser_geom > 0 &&
                                std::lround(m->geom_user[g * m->nuser_geom]) == obstacle_code);
  }
  part_.assign(m->nbody, Part::kTrunk);
  for (int b = 0; b < m->nbody; ++b) {
    const std::string n = GeomOrBodyName(m, mjOBJ_BODY, b);
    auto starts = [&n](const char* prefix) { return n.rfind(prefix, 0) == 0; };
    if (starts("left_leg") || starts("right_leg")) part_[b] = Part::kLeg;
    if (starts("left_arm") || starts("right_arm")) part_[b] = Part::kArm;
  }
}

ClearanceMonitor::~ClearanceMonitor() = default;

void ClearanceMonitor::Sample(const mjData* d, planner::Representation mode) {
  const mjModel* m = model_;
  SampleSweep(d, mode);
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  for (const Shapes::Geom& r : shapes_->robot) {
    const Eigen::Vector3d rc = GeomPosition(d, r.id);
    const int body = m->geom_bodyid[r.id];
    const bool effector = EffectorLimbOfBody(index_, body) >= 0;
    fcl::Transform3d rx = fcl::Transform3d::Identity();
    rx.linear() = GeomRotation(d, r.id);
    rx.translation() = rc;
    for (size_t i = 0; i < shapes_->world.size(); ++i) {
      const bool obstacle = shapes_->obstacle[i];
      if (effector && !obstacle) continue;  // soles and hooks touch supports and bars by design
      const Shapes::Geom& w = shapes_->world[i];
      double dist;
      if (!w.shape) {  // plane: signed distance of the geom's lowest point along the normal
        const Eigen::Vector3d n = GeomRotation(d, w.id).col(2);
        dist = n.dot(rc - GeomPosition(d, w.id)) - HalfExtentAlong(m, d, r.id, n);
      } else {
        const Eigen::Vector3d wc = GeomPosition(d, w.id);
        if ((rc - wc).norm() - m->geom_rbound[r.id] - m->geom_rbound[w.id] > range_) continue;
        fcl::Transform3d wx = fcl::Transform3d::Identity();
        wx.linear() = GeomRotation(d, w.id);
        wx.translation() = wc;
        fcl::DistanceResultd result;
        fcl::distance(r.shape.get(), rx, w.shape.get(), wx, request, result);
        dist = result.min_distance;
      }
      auto note = [&](Approach* a) {
        if (dist >= a->distance) return;
        a->distance = dist;
        a->time = d->time;
        a->robot_body = GeomOrBodyName(m, mjOBJ_BODY, body);
        a->world_geom = GeomOrBodyName(m, mjOBJ_GEOM, w.id);
      };
      if (obstacle) note(&obstacle_);
      if (!effector) note(&body_);
    }
  }
}

void ClearanceMonitor::SampleSweep(const mjData* d, planner::Representation mode) {
  const mjModel* m = model_;
  Eigen::Vector3d origin, forward;
  Extent *legs, *arms, *trunk;
  if (mode == planner::Representation::kBiped) {
    const int left = index_.sole_site[LimbIndex(Limb::kLeftLeg)];
    const int right = index_.sole_site[LimbIndex(Limb::kRightLeg)];
    origin = 0.5 * (Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * left) +
                    Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * right));
    // Mean heading of the soles: the sum of their x axes projected on the ground.
    forward = {d->site_xmat[9 * left] + d->site_xmat[9 * right],
               d->site_xmat[9 * left + 3] + d->site_xmat[9 * right + 3], 0.0};
    legs = &sweep_.walking_legs;
    arms = &sweep_.walking_arms;
    trunk = &sweep_.walking_trunk;
  } else if (mode == planner::Representation::kCrawl) {
    const int root = index_.root_body;
    origin = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * root);
    forward = {d->xmat[9 * root + 2], d->xmat[9 * root + 5], 0.0};  // torso z axis
    legs = &sweep_.crawling_legs;
    arms = &sweep_.crawling_arms;
    trunk = &sweep_.crawling_trunk;
  } else {
    return;
  }
  if (forward.norm() < 1e-6) return;
  forward.normalize();
  const Eigen::Vector3d leftward = Eigen::Vector3d::UnitZ().cross(forward);
  for (const Shapes::Geom& r : shapes_->robot) {
    const Eigen::Vector3d c = GeomPosition(d, r.id) - origin;
    const double along = HalfExtentAlong(m, d, r.id, forward);
    const double across = HalfExtentAlong(m, d, r.id, leftward);
    const Part part = part_[m->geom_bodyid[r.id]];
    Extent* e = part == Part::kLeg ? legs : part == Part::kArm ? arms : trunk;
    e->forward = std::max(e->forward, c.dot(forward) + along);
    e->back = std::max(e->back, -c.dot(forward) + along);
    e->left = std::max(e->left, c.dot(leftward) + across);
    e->right = std::max(e->right, -c.dot(leftward) + across);
  }
}

}  // namespace hmp::sim
