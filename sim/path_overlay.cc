#include "sim/path_overlay.h"

#include <memory>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "sim/robot_index.h"

namespace hmp::sim {
namespace {

using Rgba = std::array<float, 4>;
constexpr Rgba kLeftFoot = {0.2f, 0.45f, 1.0f, 0.9f};
constexpr Rgba kRightFoot = {1.0f, 0.25f, 0.25f, 0.9f};
constexpr Rgba kCrawl = {0.1f, 0.85f, 0.3f, 0.9f};
constexpr Rgba kHooked = {1.0f, 0.85f, 0.1f, 1.0f};
constexpr Rgba kFree = {0.95f, 0.95f, 0.95f, 0.9f};
constexpr Rgba kFullBody = {0.1f, 0.9f, 0.95f, 0.9f};
constexpr Rgba kNotExecutable = {1.0f, 0.55f, 0.0f, 0.95f};
constexpr Rgba kRoute = {0.1f, 0.1f, 0.1f, 1.0f};

class MarkerSink {
 public:
  explicit MarkerSink(mjvScene* scene) : scene_(scene) {}
  int added() const { return added_; }

  void Plate(const Eigen::Vector3d& center, double yaw, const Rgba& rgba) {
    mjvGeom* g = Next();
    if (g == nullptr) return;
    const mjtNum size[3] = {0.12, 0.065, 0.004};
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor> mat = r;
    const mjtNum pos[3] = {center.x(), center.y(), center.z() + 0.006};
    mjv_initGeom(g, mjGEOM_BOX, size, pos, mat.data(), rgba.data());
  }

  void Sphere(const Eigen::Vector3d& center, double radius, const Rgba& rgba) {
    mjvGeom* g = Next();
    if (g == nullptr) return;
    const mjtNum size[3] = {radius, radius, radius};
    const mjtNum pos[3] = {center.x(), center.y(), center.z()};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba.data());
  }

  void Connector(int type, double width, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 const Rgba& rgba) {
    if ((b - a).norm() < 1e-6) return;
    mjvGeom* g = Next();
    if (g == nullptr) return;
    mjv_initGeom(g, type, nullptr, nullptr, nullptr, rgba.data());
    mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  }

 private:
  mjvGeom* Next() {
    if (scene_->ngeom >= scene_->maxgeom) return nullptr;
    mjvGeom* g = scene_->geoms + scene_->ngeom++;
    ++added_;
    return g;
  }
  mjvScene* scene_;
  int added_ = 0;
};

Eigen::Vector3d Point(const planner::FootPose& f) { return {f.x, f.y, f.z}; }

// Draws one waypoint and returns the point the route line passes through.
Eigen::Vector3d Draw(const planner::FootstepWaypoint& w, bool executable, MarkerSink* sink) {
  const bool left_moves = w.pivot == planner::Foot::kRight;
  const planner::FootPose& moved = left_moves ? w.left : w.right;
  sink->Plate(Point(moved), moved.yaw, executable ? (left_moves ? kLeftFoot : kRightFoot) : kNotExecutable);
  return 0.5 * (Point(w.left) + Point(w.right)) + Eigen::Vector3d(0, 0, 0.02);
}

Eigen::Vector3d Draw(const planner::CrawlPose& w, bool executable, MarkerSink* sink) {
  const Eigen::Vector3d com(w.x, w.y, w.z);
  const Eigen::Vector3d tip = com + 0.2 * Eigen::Vector3d(std::cos(w.yaw), std::sin(w.yaw), 0);
  sink->Connector(mjGEOM_ARROW, 0.02, com, tip, executable ? kCrawl : kNotExecutable);
  return com;
}

Eigen::Vector3d Draw(const planner::LadderGrasp& w, bool executable, MarkerSink* sink) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int l = 0; l < kNumLimbs; ++l) {
    const Eigen::Vector3d& p = w.targets[l].position;
    sink->Sphere(p, 0.03, !executable ? kNotExecutable : (w.hooked[l] ? kHooked : kFree));
    centroid += p / kNumLimbs;
  }
  return centroid;
}

Eigen::Vector3d Draw(const planner::FullBodyWaypoint& w, bool executable, MarkerSink* sink) {
  const Eigen::Vector3d root(w.root.x, w.root.y, w.root.z);
  sink->Sphere(root, 0.035, executable ? kFullBody : kNotExecutable);
  return root;
}

}  // namespace

int AddPathMarkers(const planner::HybridPath& path, mjvScene* scene) {
  MarkerSink sink(scene);
  std::optional<Eigen::Vector3d> previous;
  for (const planner::Segment& segment : path.segments) {
    std::visit(
        [&](const auto& waypoints) {
          for (const auto& w : waypoints) {
            const Eigen::Vector3d point = Draw(w, segment.executable, &sink);
            if (previous) sink.Connector(mjGEOM_LINE, 3.0, *previous, point, kRoute);
            previous = point;
          }
        },
        segment.waypoints);
  }
  return sink.added();
}

int AddRobotGhosts(const mjModel* m, const planner::HybridPath& path, mjvScene* scene,
                   int max_ghosts) {
  // The waypoints worth seeing: each full-body segment's first, middle and last.
  std::vector<const planner::FullBodyWaypoint*> poses;
  for (const planner::Segment& segment : path.segments) {
    if (!segment.Holds<planner::FullBodyWaypoint>()) continue;
    const auto& w = segment.As<planner::FullBodyWaypoint>();
    if (w.empty()) continue;
    for (std::size_t i : {std::size_t{0}, w.size() / 2, w.size() - 1}) {
      if (poses.empty() || poses.back() != &w[i]) poses.push_back(&w[i]);
    }
  }
  if (poses.empty() || max_ghosts <= 0) return 0;
  // Spread over the path when there are more than asked for.
  std::vector<const planner::FullBodyWaypoint*> shown;
  const std::size_t n = std::min<std::size_t>(poses.size(), max_ghosts);
  for (std::size_t k = 0; k < n; ++k) {
    shown.push_back(poses[n == 1 ? 0 : k * (poses.size() - 1) / (n - 1)]);
  }
  const RobotIndex index = BuildRobotIndex(m);
  const std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mjvOption option;
  mjv_defaultOption(&option);
  int ghosts = 0;
  for (const planner::FullBodyWaypoint* w : shown) {
    mju_copy(d->qpos, m->qpos0, m->nq);
    mjtNum* root = d->qpos + index.root_qpos_adr;
    const Eigen::Quaterniond q = w->root.Orientation();
    const mjtNum pose[7] = {w->root.x, w->root.y, w->root.z, q.w(), q.x(), q.y(), q.z()};
    mju_copy(root, pose, 7);
    for (int j = 0; j < kNumLimbJoints; ++j) d->qpos[index.qpos_adr[j]] = w->joints[j];
    mj_kinematics(m, d.get());
    const int before = scene->ngeom;
    mjv_addGeoms(m, d.get(), &option, nullptr, mjCAT_DYNAMIC, scene);
    if (scene->ngeom == before) break;  // the scene is full
    for (int g = before; g < scene->ngeom; ++g) {
      mjvGeom& geom = scene->geoms[g];
      if (geom.objtype != mjOBJ_GEOM || m->geom_bodyid[geom.objid] == 0 ||
          !index.is_robot_body[m->geom_bodyid[geom.objid]]) {
        continue;
      }
      // Cyan glass, so that the ghosts read as plans, not as robots.
      geom.rgba[0] = 0.3f * geom.rgba[0] + 0.1f;
      geom.rgba[1] = 0.3f * geom.rgba[1] + 0.6f;
      geom.rgba[2] = 0.3f * geom.rgba[2] + 0.65f;
      geom.rgba[3] = 0.35f;
      geom.segid = -1;  // not the robot for segmentation renders
    }
    ++ghosts;
  }
  return ghosts;
}

}  // namespace hmp::sim
