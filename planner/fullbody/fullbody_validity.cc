#include "planner/fullbody/fullbody_validity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hmp::planner {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

std::vector<CollisionShape> CollisionShapesOf(const WorldModel& world, bool obstacles_only) {
  std::vector<CollisionShape> shapes;
  for (std::size_t i = 0; i < world.collision_geometry.size(); ++i) {
    const CollisionObject& o = world.collision_geometry[i];
    if (obstacles_only && o.semantic != SemanticClass::kObstacle) continue;
    Isometry3d pose = Isometry3d::Identity();
    pose.translation() = o.shape.position;
    pose.linear() = o.shape.rotation;
    CollisionShape s;
    switch (o.shape.type) {
      case ShapeType::kPlane:
        s.type = CollisionShape::Type::kHalfspace;
        s.pose = pose;
        s.name = o.name;
        break;
      case ShapeType::kBox:
        s = CollisionShape::Box(o.name, pose, o.shape.size);
        break;
      case ShapeType::kCylinder:
        s = CollisionShape::Cylinder(o.name, pose, o.shape.size.x(), o.shape.size.y());
        break;
      case ShapeType::kCapsule:
        s = CollisionShape::Capsule(o.name, pose, o.shape.size.x(), o.shape.size.y());
        break;
      case ShapeType::kSphere:
        s = CollisionShape::Sphere(o.name, o.shape.position, o.shape.size.x());
        break;
    }
    s.id = static_cast<int>(i);
    shapes.push_back(std::move(s));
  }
  return shapes;
}

FullBodyValidity::FullBodyValidity(const RobotModel& model, const WorldModel& world,
                                   ValidityOptions options)
    : model_(model),
      options_(options),
      checker_(model, CollisionShapesOf(world)),
      obstacle_checker_(model, CollisionShapesOf(world, /*obstacles_only=*/true)),
      fk_(model) {
  collision_data_ = std::make_unique<CollisionData>(checker_);
  obstacle_data_ = std::make_unique<CollisionData>(obstacle_checker_);
  for (int link = 0; link < model.num_links(); ++link) {
    bool end = false;
    for (int l = 0; l < kNumLimbs; ++l)
      end = end || link == checker_.LimbEndLink(static_cast<Limb>(l));
    if (!end) non_end_links_.push_back(link);
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    const std::string limb = kLimbNames[l];
    sole_plate_[l] = checker_.GeometryIndex(limb + "_sole_plate");
    for (int g = 0; g < static_cast<int>(model.geometries().size()); ++g) {
      if (model.geometries()[g].name.rfind(limb + "_hook", 0) == 0) hook_geometries_[l].push_back(g);
    }
  }
}

FullBodyValidity::~FullBodyValidity() = default;

namespace {

// Convex hull (counter-clockwise, Andrew's monotone chain) of 2-D points.
std::vector<Vector2d> ConvexHull(std::vector<Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of q inside a CCW convex polygon (negative outside; -inf if degenerate).
double InsideDistance(const std::vector<Vector2d>& hull, const Vector2d& q) {
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Vector2d e = (b - a).normalized();
    d = std::min(d, e.x() * (q - a).y() - e.y() * (q - a).x());
  }
  return d;
}

}  // namespace

double FullBodyValidity::StabilityMargin(const BodyPose& pose, const LimbContacts& contacts) const {
  ForwardKinematics(model_, pose.root, pose.q, &fk_);
  return StabilityMarginOfFk(contacts);
}

double FullBodyValidity::StabilityMarginOfFk(const LimbContacts& contacts) const {
  std::vector<Vector2d> points;
  // The sole plate's footprint about the sole frame (models/mhi_humanoid.urdf: 0.24 x 0.13 m).
  constexpr double kHalfLength = 0.12, kHalfWidth = 0.065;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (contacts.sole[l]) {
      const Isometry3d& s = fk_.SolePose(static_cast<Limb>(l));
      for (double sx : {-kHalfLength, kHalfLength}) {
        for (double sy : {-kHalfWidth, kHalfWidth}) {
          points.push_back((s * Vector3d(sx, sy, 0.0)).head<2>());
        }
      }
    }
    if (contacts.hook[l]) points.push_back(fk_.HookPose(static_cast<Limb>(l)).translation().head<2>());
  }
  return InsideDistance(ConvexHull(points), fk_.com.head<2>());
}

double FullBodyValidity::BodyClearance(const BodyPose& pose, std::string* closest) const {
  ForwardKinematics(model_, pose.root, pose.q, &fk_);
  return BodyClearanceOfFk(closest);
}

double FullBodyValidity::BodyClearanceOfFk(std::string* closest) const {
  CollisionQuery query;
  query.check_self = false;
  for (int l = 0; l < kNumLimbs; ++l) {
    query.allowed_world_links.push_back(checker_.LimbEndLink(static_cast<Limb>(l)));
  }
  CollisionContact pair;
  const double d = checker_.WorldDistance(fk_, query, collision_data_.get(), &pair);
  if (closest != nullptr) *closest = pair.first + " vs " + pair.second;
  return d;
}

double FullBodyValidity::EffectorClearance(const BodyPose& pose, std::string* closest) const {
  ForwardKinematics(model_, pose.root, pose.q, &fk_);
  return EffectorClearanceOfFk(closest);
}

double FullBodyValidity::EffectorClearanceOfFk(std::string* closest) const {
  if (obstacle_checker_.world().empty()) return std::numeric_limits<double>::infinity();
  CollisionQuery query;
  query.check_self = false;
  query.allowed_world_links = non_end_links_;
  CollisionContact pair;
  const double d = obstacle_checker_.WorldDistance(fk_, query, obstacle_data_.get(), &pair);
  if (closest != nullptr) *closest = pair.first + " vs " + pair.second;
  return d;
}

ValidityReport FullBodyValidity::Check(const BodyPose& pose, const LimbContacts& contacts) const {
  std::ostringstream why;
  for (int i = 0; i < kNumLimbJoints; ++i) {
    const double lo = model_.lower(i) - 1e-6, hi = model_.upper(i) + 1e-6;
    if (!(pose.q[i] >= lo && pose.q[i] <= hi)) {
      why << ActuatedJointName(i) << " = " << pose.q[i] << " rad is outside [" << lo << ", " << hi
          << "]";
      return {false, why.str()};
    }
  }
  ForwardKinematics(model_, pose.root, pose.q, &fk_);
  CollisionQuery query;
  query.penetration_tolerance = options_.penetration_tolerance;
  query.check_self = options_.check_self;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (contacts.sole[l] && sole_plate_[l] >= 0) query.allowed_world_geometries.push_back(sole_plate_[l]);
    if (contacts.hook[l]) {
      query.allowed_world_geometries.insert(query.allowed_world_geometries.end(),
                                            hook_geometries_[l].begin(), hook_geometries_[l].end());
    }
  }
  CollisionReport report;
  if (!checker_.IsCollisionFree(fk_, query, collision_data_.get(), &report)) {
    return {false, "collision: " + report.Describe()};
  }
  std::string closest;
  const double clearance = BodyClearanceOfFk(&closest);
  if (clearance < options_.body_clearance) {
    why << "too close to the world: " << closest << " at " << clearance << " m (less than "
        << options_.body_clearance << ")";
    return {false, why.str()};
  }
  const double effector = EffectorClearanceOfFk(&closest);
  if (effector < options_.effector_clearance) {
    why << "an end link too close to an obstacle: " << closest << " at " << effector
        << " m (less than " << options_.effector_clearance << ")";
    return {false, why.str()};
  }
  const double margin = StabilityMarginOfFk(contacts);
  if (margin < options_.stability_margin) {
    why << "statically unstable: the COM is " << margin
        << " m inside the support polygon, less than " << options_.stability_margin;
    return {false, why.str()};
  }
  return {};
}

ValidityReport FullBodyValidity::CheckMotion(const BodyPose& from, const BodyPose& to,
                                             const LimbContacts& contacts) const {
  const double travel = (to.root.translation() - from.root.translation()).norm();
  const double turn = (to.q - from.q).head<kNumLimbJoints>().cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(travel, turn) /
                                                       options_.motion_step)));
  const Eigen::Quaterniond qa(from.root.linear()), qb(to.root.linear());
  // The limbs in contact keep their soles where they are (the world holds them): each sample's
  // supporting limbs are re-solved onto the soles of `from`; the others move in joint space.
  ForwardKinematics(model_, from.root, from.q, &fk_);
  std::vector<LimbTarget> held;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (!contacts.sole[l]) continue;
    LimbTarget t;
    t.limb = static_cast<Limb>(l);
    t.kind = LimbTarget::Kind::kSolePose;
    t.pose = fk_.SolePose(t.limb);
    held.push_back(t);
  }
  IkOptions ik;
  ik.position_tolerance = 1e-6;
  ik.orientation_tolerance = 1e-6;
  for (int k = 1; k < n; ++k) {
    const double s = static_cast<double>(k) / n;
    BodyPose p;
    p.root.translation() = from.root.translation() + s * (to.root.translation() - from.root.translation());
    p.root.linear() = qa.slerp(s, qb).toRotationMatrix();
    p.q = from.q + s * (to.q - from.q);
    if (!held.empty()) {
      const WholeBodyIkResult solved = SolveWholeBodyIk(model_, p.root, held, p.q, ik);
      if (!solved.ok()) {
        std::ostringstream m;
        m << "at " << s << " of the motion a supporting limb cannot hold its sole: "
          << solved.message;
        return {false, m.str()};
      }
      p.q = solved.q;
    }
    ValidityReport r = Check(p, contacts);
    if (!r.ok) {
      std::ostringstream m;
      m << "at " << s << " of the motion: " << r.message;
      return {false, m.str()};
    }
  }
  return {};
}

}  // namespace hmp::planner
