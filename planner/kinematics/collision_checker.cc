#include "planner/kinematics/collision_checker.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hmp::planner {
namespace {

using fcl::CollisionObjectd;

std::shared_ptr<fcl::CollisionGeometryd> RobotShape(const CollisionGeometry& g) {
  switch (g.type) {
    case GeometryType::kBox:
      return std::make_shared<fcl::Boxd>(g.size.x(), g.size.y(), g.size.z());
    case GeometryType::kSphere:
      return std::make_shared<fcl::Sphered>(g.size.x());
    case GeometryType::kCylinder:
      return std::make_shared<fcl::Cylinderd>(g.size.x(), g.size.y());
    case GeometryType::kCapsule:
      return std::make_shared<fcl::Capsuled>(g.size.x(), g.size.y());
  }
  return nullptr;
}

std::shared_ptr<fcl::CollisionGeometryd> WorldShape(const CollisionShape& s) {
  const auto bad = [&](const char* what) {
    throw std::invalid_argument("CollisionChecker: world shape '" + s.name + "' has " + what);
  };
  switch (s.type) {
    case CollisionShape::Type::kBox:
      if ((s.half_extents.array() <= 0).any()) bad("a non-positive box half extent");
      return std::make_shared<fcl::Boxd>(2 * s.half_extents);
    case CollisionShape::Type::kSphere:
      if (s.radius <= 0) bad("a non-positive radius");
      return std::make_shared<fcl::Sphered>(s.radius);
    case CollisionShape::Type::kCylinder:
    case CollisionShape::Type::kCapsule:
      if (s.radius <= 0 || s.half_length < 0) bad("a non-positive radius or negative half length");
      if (s.type == CollisionShape::Type::kCylinder) {
        return std::make_shared<fcl::Cylinderd>(s.radius, 2 * s.half_length);
      }
      return std::make_shared<fcl::Capsuled>(s.radius, 2 * s.half_length);
    case CollisionShape::Type::kHalfspace:
      return nullptr;  // handled in closed form, not by FCL (infinite AABB)
  }
  return nullptr;
}

// Signed distance from robot geometry g at world pose x to the halfspace below plane (n, offset):
// the geometry's lowest point along n minus the plane. Exact for these primitives.
double HalfspaceDistance(const CollisionGeometry& g, const Eigen::Isometry3d& x,
                         const Eigen::Vector3d& n, double offset) {
  const Eigen::Vector3d local_n = x.linear().transpose() * n;
  double extent = 0.0;
  switch (g.type) {
    case GeometryType::kBox:
      extent = 0.5 * local_n.cwiseAbs().dot(g.size);
      break;
    case GeometryType::kSphere:
      extent = g.size.x();
      break;
    case GeometryType::kCapsule:
      extent = g.size.x() + 0.5 * g.size.y() * std::abs(local_n.z());
      break;
    case GeometryType::kCylinder:
      extent = 0.5 * g.size.y() * std::abs(local_n.z()) +
               g.size.x() * std::sqrt(std::max(0.0, 1.0 - local_n.z() * local_n.z()));
      break;
  }
  return n.dot(x.translation()) - offset - extent;
}

std::string RobotName(const RobotModel& model, int geometry) {
  const CollisionGeometry& g = model.geometries()[geometry];
  return g.name + " (" + model.links()[g.link].name + ")";
}

struct WorldQuery {
  const CollisionObjectd* robot = nullptr;
  double tolerance = 0.0;
  bool hit = false;
  double depth = 0.0;
  const CollisionObjectd* other = nullptr;
  double distance = std::numeric_limits<double>::infinity();
};

// Deepest contact between two objects, or -1 when they do not touch.
double ContactDepth(const CollisionObjectd* a, const CollisionObjectd* b) {
  fcl::CollisionRequestd request(8, true);
  fcl::CollisionResultd result;
  if (fcl::collide(a, b, request, result) == 0) return -1.0;
  double depth = 0.0;
  for (size_t i = 0; i < result.numContacts(); ++i) {
    depth = std::max(depth, result.getContact(i).penetration_depth);
  }
  return depth;
}

bool CollideCallback(CollisionObjectd* o1, CollisionObjectd* o2, void* cdata) {
  auto* q = static_cast<WorldQuery*>(cdata);
  const CollisionObjectd* other = o1 == q->robot ? o2 : o1;
  const double depth = ContactDepth(q->robot, other);
  if (depth > q->tolerance) {
    q->hit = true, q->depth = depth, q->other = other;
    return true;  // stop
  }
  return false;
}

bool DistanceCallback(CollisionObjectd* o1, CollisionObjectd* o2, void* cdata, double& dist) {
  auto* q = static_cast<WorldQuery*>(cdata);
  const CollisionObjectd* other = o1 == q->robot ? o2 : o1;
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  fcl::DistanceResultd result;
  const double d = fcl::distance(q->robot, other, request, result);
  if (d < q->distance) q->distance = d, q->other = other;
  dist = q->distance;
  return q->distance <= 0.0;
}

int WorldIndex(const CollisionObjectd* o) {
  return static_cast<int>(reinterpret_cast<intptr_t>(o->getUserData()));
}

}  // namespace

struct CollisionChecker::WorldObjects {
  std::vector<std::unique_ptr<CollisionObjectd>> objects;  // finite shapes
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<int> halfspaces;  // indices into world_
};

std::vector<LinkPair> DefaultAllowedSelfPairs(const RobotModel& model) {
  std::vector<LinkPair> pairs;
  const auto& links = model.links();
  for (int i = 1; i < model.num_links(); ++i) {
    if (links[i].geometries.empty()) continue;
    int a = links[i].parent;
    while (a >= 0 && links[a].geometries.empty()) a = links[a].parent;
    if (a >= 0) pairs.emplace_back(links[a].name, links[i].name);
  }
  return pairs;
}

CollisionData::CollisionData(const CollisionChecker& checker)
    : world_allowed_(checker.model().geometries().size(), 0) {
  for (const CollisionGeometry& g : checker.model().geometries()) {
    objects_.push_back(std::make_unique<CollisionObjectd>(RobotShape(g)));
  }
}
CollisionData::~CollisionData() = default;
CollisionData::CollisionData(CollisionData&&) noexcept = default;
CollisionData& CollisionData::operator=(CollisionData&&) noexcept = default;

CollisionChecker::CollisionChecker(const RobotModel& model, std::vector<CollisionShape> world)
    : CollisionChecker(model, std::move(world), DefaultAllowedSelfPairs(model)) {}

CollisionChecker::CollisionChecker(const RobotModel& model, std::vector<CollisionShape> world,
                                   const std::vector<LinkPair>& allowed_self_pairs)
    : model_(model), world_(std::move(world)), world_objects_(std::make_unique<WorldObjects>()) {
  std::vector<CollisionObjectd*> raw;
  for (size_t i = 0; i < world_.size(); ++i) {
    auto shape = WorldShape(world_[i]);
    if (!shape) {
      world_objects_->halfspaces.push_back(static_cast<int>(i));
      continue;
    }
    auto object = std::make_unique<CollisionObjectd>(shape, world_[i].pose);
    object->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    object->computeAABB();
    raw.push_back(object.get());
    world_objects_->objects.push_back(std::move(object));
  }
  world_objects_->manager.registerObjects(raw);
  world_objects_->manager.setup();

  const int n = model_.num_links();
  std::vector<std::vector<char>> allowed(n, std::vector<char>(n, 0));
  for (const LinkPair& p : allowed_self_pairs) {
    const int a = model_.LinkIndex(p.first), b = model_.LinkIndex(p.second);
    if (a < 0 || b < 0) {
      throw std::invalid_argument("CollisionChecker: allowed self pair (" + p.first + ", " +
                                  p.second + ") names a link not in " + model_.source_path());
    }
    allowed[a][b] = allowed[b][a] = 1;
  }
  const auto& geoms = model_.geometries();
  for (size_t i = 0; i < geoms.size(); ++i) {
    for (size_t j = i + 1; j < geoms.size(); ++j) {
      const int a = geoms[i].link, b = geoms[j].link;
      if (a != b && !allowed[a][b])
        self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
}

CollisionChecker::~CollisionChecker() = default;

int CollisionChecker::GeometryIndex(const std::string& name) const {
  const auto& geoms = model_.geometries();
  for (size_t i = 0; i < geoms.size(); ++i) {
    if (geoms[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void CollisionChecker::UpdateRobot(const KinematicsData& fk, const CollisionQuery& query,
                                   CollisionData* d) const {
  const auto& geoms = model_.geometries();
  for (size_t i = 0; i < geoms.size(); ++i) {
    d->objects_[i]->setTransform(fk.link_pose[geoms[i].link] * geoms[i].pose);
    d->objects_[i]->computeAABB();
    d->world_allowed_[i] = 0;
  }
  for (int link : query.allowed_world_links) {
    for (int g : model_.links().at(link).geometries) d->world_allowed_[g] = 1;
  }
  for (int g : query.allowed_world_geometries) d->world_allowed_.at(g) = 1;
}

bool CollisionChecker::CheckWorld(const CollisionQuery& query, CollisionData* d,
                                  CollisionReport* report) const {
  bool hit = false;
  const auto& geoms = model_.geometries();
  for (size_t i = 0; i < geoms.size(); ++i) {
    if (d->world_allowed_[i]) continue;
    const Eigen::Isometry3d x = d->objects_[i]->getTransform();
    for (int h : world_objects_->halfspaces) {
      const Eigen::Isometry3d& plane = world_[h].pose;
      const Eigen::Vector3d n = plane.linear().col(2);
      const double depth = -HalfspaceDistance(geoms[i], x, n, n.dot(plane.translation()));
      if (depth > query.penetration_tolerance) {
        hit = true;
        if (report) {
          report->contacts.push_back(
              {static_cast<int>(i), -1, h, RobotName(model_, i), world_[h].name, depth});
        }
        if (!query.find_all) return true;
      }
    }
    if (world_objects_->objects.empty()) continue;
    WorldQuery q;
    q.robot = d->objects_[i].get();
    q.tolerance = query.penetration_tolerance;
    world_objects_->manager.collide(d->objects_[i].get(), &q, CollideCallback);
    if (q.hit) {
      hit = true;
      if (report) {
        const int w = WorldIndex(q.other);
        report->contacts.push_back(
            {static_cast<int>(i), -1, w, RobotName(model_, i), world_[w].name, q.depth});
      }
      if (!query.find_all) return true;
    }
  }
  return hit;
}

bool CollisionChecker::CheckSelf(const CollisionQuery& query, CollisionData* d,
                                 CollisionReport* report) const {
  bool hit = false;
  for (const auto& [a, b] : self_pairs_) {
    const CollisionObjectd* oa = d->objects_[a].get();
    const CollisionObjectd* ob = d->objects_[b].get();
    if (!oa->getAABB().overlap(ob->getAABB())) continue;
    const double depth = ContactDepth(oa, ob);
    if (depth < 0.0 || depth <= query.penetration_tolerance) continue;
    hit = true;
    if (report) {
      report->contacts.push_back({a, b, -1, RobotName(model_, a), RobotName(model_, b), depth});
    }
    if (!query.find_all) return true;
  }
  return hit;
}

bool CollisionChecker::IsCollisionFree(const KinematicsData& fk, const CollisionQuery& query,
                                       CollisionData* data, CollisionReport* report) const {
  if (report) *report = CollisionReport();
  UpdateRobot(fk, query, data);
  bool hit = query.check_world && CheckWorld(query, data, report);
  if ((!hit || query.find_all) && query.check_self) hit = CheckSelf(query, data, report) || hit;
  if (report) report->in_collision = hit;
  return !hit;
}

double CollisionChecker::WorldDistance(const KinematicsData& fk, const CollisionQuery& query,
                                       CollisionData* data, CollisionContact* closest) const {
  UpdateRobot(fk, query, data);
  double best = std::numeric_limits<double>::infinity();
  const auto& geoms = model_.geometries();
  auto keep = [&](double dist, int g, int w) {
    if (dist >= best) return;
    best = dist;
    if (closest) {
      *closest = {g, -1, w, RobotName(model_, g), world_[w].name, std::max(0.0, -dist)};
    }
  };
  for (size_t i = 0; i < geoms.size(); ++i) {
    if (data->world_allowed_[i]) continue;
    const Eigen::Isometry3d x = data->objects_[i]->getTransform();
    for (int h : world_objects_->halfspaces) {
      const Eigen::Vector3d n = world_[h].pose.linear().col(2);
      keep(HalfspaceDistance(geoms[i], x, n, n.dot(world_[h].pose.translation())),
           static_cast<int>(i), h);
    }
    if (world_objects_->objects.empty()) continue;
    WorldQuery q;
    q.robot = data->objects_[i].get();
    world_objects_->manager.distance(data->objects_[i].get(), &q, DistanceCallback);
    if (q.other) keep(q.distance, static_cast<int>(i), WorldIndex(q.other));
  }
  return best;
}

std::string CollisionReport::Describe() const {
  if (!in_collision) return "collision-free";
  std::ostringstream out;
  for (size_t i = 0; i < contacts.size(); ++i) {
    out << (i ? "; " : "") << contacts[i].first << " vs " << contacts[i].second << " (depth "
        << contacts[i].depth << " m)";
  }
  return out.str();
}

}  // namespace hmp::planner
