#include "planner/heuristics/grid_dijkstra.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace hmp::planner {

LayeredGrid::LayeredGrid(const Terrain& terrain, const std::vector<Ladder>& ladders,
                         const CostModel& costs, const LayeredGridOptions& options)
    : options_(options), ladders_(ladders) {
  const WorldModel& world = terrain.world();
  const double c = options_.cell;
  const double half_diag = 0.5 * std::sqrt(2.0) * c;
  Eigen::AlignedBox2d box;
  for (const auto* list : {&world.supports, &world.stair_treads}) {
    for (const Surface& s : *list) {
      const Eigen::AlignedBox2d b = s.area.Bounds();
      if (b.min().allFinite() && b.max().allFinite()) box.extend(b);
    }
  }
  if (box.isEmpty()) {
    const Eigen::AlignedBox3d b3 = world.Bounds();
    box = Eigen::AlignedBox2d(b3.min().head<2>(), b3.max().head<2>());
  }
  origin_ = box.min() + Eigen::Vector2d::Constant(0.5 * c);
  nx_ = std::max(1, static_cast<int>(std::ceil(box.sizes().x() / c)));
  ny_ = std::max(1, static_cast<int>(std::ceil(box.sizes().y() / c)));
  cell_begin_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);

  // Nodes: every face height whose face reaches into the cell (a superset of where reference
  // points can be, which keeps the anchor a lower bound), unless the cell lies wholly inside a
  // solid just above the face.
  std::vector<float> heights;
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d p = origin_ + c * Eigen::Vector2d(ix, iy);
      heights.clear();
      for (const auto* list : {&world.supports, &world.stair_treads}) {
        for (const Surface& s : *list) {
          if (s.area.Contains(p, half_diag)) heights.push_back(static_cast<float>(s.top_z));
        }
      }
      std::sort(heights.begin(), heights.end());
      heights.erase(std::unique(heights.begin(), heights.end(),
                                [](float a, float b) { return std::abs(a - b) < 0.01f; }),
                    heights.end());
      const int cell = CellIndex(ix, iy);
      cell_begin_[cell] = static_cast<std::int32_t>(height_.size());
      for (float h : heights) {
        const Eigen::Vector3d probe(p.x(), p.y(), h + options_.clearance_probe);
        bool blocked = false, near_solid = false;
        // Clearance is probed at knee, hip and chest height (knee only in crawl zones, whose
        // ceilings may be low): above the next treads of a staircase, at handrail height.
        const bool in_zone = world.InCrawlZone(p.x(), p.y(), half_diag);
        for (const CollisionObject& o : world.collision_geometry) {
          if (o.shape.type == ShapeType::kPlane) continue;
          const bool bar =
              o.semantic == SemanticClass::kRung || o.semantic == SemanticClass::kHandrail;
          if (!bar && o.shape.Contains(probe, -half_diag)) {
            blocked = true;
            break;
          }
          for (double dz : {0.5, 1.0, 1.5}) {
            if (in_zone && dz > 0.6) break;
            const Eigen::Vector3d q(p.x(), p.y(), h + dz);
            // Bars keep the torso's half width off (the robot cannot pass under a handrail).
            if (o.shape.Contains(q, bar ? 0.25 : options_.robot_clearance)) near_solid = true;
          }
        }
        if (blocked) continue;
        std::uint8_t f = 0;
        bool on_face = false;
        for (const auto* list : {&world.supports, &world.stair_treads}) {
          for (const Surface& s : *list) {
            if (std::abs(s.top_z - h) < 0.01 && s.area.Contains(p, -0.02)) on_face = true;
          }
        }
        if (near_solid || !on_face) f |= kMarginal;
        if (world.InCrawlZone(p.x(), p.y(), half_diag)) f |= kNearZone;
        if (world.InCrawlZone(p.x(), p.y())) f |= kCrawlZone;
        if (world.InCrawlZone(p.x(), p.y(), -(costs.crawl_core_margin + half_diag))) f |= kCrawlCore;
        for (const Surface& t : world.stair_treads) {
          if (std::abs(t.top_z - h) > 0.01 || !t.area.Contains(p)) continue;
          f |= kStair;
          // Lateral ends: along the tread's longer axis.
          const Eigen::Vector2d d = p - t.area.center;
          const double cy = std::cos(t.area.yaw), sy = std::sin(t.area.yaw);
          const double lx = cy * d.x() + sy * d.y(), ly = -sy * d.x() + cy * d.y();
          const bool x_long = t.area.half_extents.x() >= t.area.half_extents.y();
          const double along = x_long ? std::abs(lx) : std::abs(ly);
          const double half = x_long ? t.area.half_extents.x() : t.area.half_extents.y();
          if (half - along < options_.stair_edge_width) f |= kStairEdge;
        }
        height_.push_back(h);
        node_cell_.push_back(cell);
        flags_.push_back(f);
      }
    }
  }
  cell_begin_.back() = static_cast<std::int32_t>(height_.size());

  // Edges: 8-connected between faces at most one riser apart, plus ladder links.
  std::vector<std::vector<Edge>> extra(height_.size());
  for (std::size_t l = 0; l < ladders_.size(); ++l) {
    const Ladder& ladder = ladders_[l];
    if (!ladder.base_height || !ladder.top_height) continue;
    const Eigen::Vector3d a(ladder.base_stance.x(), ladder.base_stance.y(), *ladder.base_height);
    const Eigen::Vector3d b(ladder.top_stance.x(), ladder.top_stance.y(), *ladder.top_height);
    const int na = NodeAt(a), nb = NodeAt(b);
    if (na < 0 || nb < 0) continue;
    const float length = static_cast<float>((b - a).norm());
    extra[na].push_back({nb, length, static_cast<std::int16_t>(l)});
    extra[nb].push_back({na, length, static_cast<std::int16_t>(l)});
  }
  edge_begin_.assign(height_.size() + 1, 0);
  for (int n = 0; n < num_nodes(); ++n) {
    edge_begin_[n] = static_cast<std::int32_t>(edges_.size());
    const int cell = node_cell_[n];
    const int ix = cell % nx_, iy = cell / nx_;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
        const int other = CellIndex(jx, jy);
        const double horizontal = c * std::sqrt(static_cast<double>(dx * dx + dy * dy));
        for (int m = cell_begin_[other]; m < cell_begin_[other + 1]; ++m) {
          const double dh = height_[m] - height_[n];
          if (std::abs(dh) > options_.max_step_height) continue;
          edges_.push_back({m, static_cast<float>(std::hypot(horizontal, dh)), -1});
        }
      }
    }
    for (const Edge& e : extra[n]) edges_.push_back(e);
  }
  edge_begin_.back() = static_cast<std::int32_t>(edges_.size());
}

Eigen::Vector3d LayeredGrid::NodePosition(int node) const {
  const int cell = node_cell_[node];
  const Eigen::Vector2d p = origin_ + options_.cell * Eigen::Vector2d(cell % nx_, cell / nx_);
  return {p.x(), p.y(), height_[node]};
}

int LayeredGrid::NodeAt(const Eigen::Vector3d& p, bool search_neighbours) const {
  const int ix = static_cast<int>(std::lround((p.x() - origin_.x()) / options_.cell));
  const int iy = static_cast<int>(std::lround((p.y() - origin_.y()) / options_.cell));
  auto best_in = [&](int jx, int jy, double tolerance) {
    if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) return -1;
    const int cell = CellIndex(jx, jy);
    int best = -1;
    double best_dz = tolerance;
    for (int n = cell_begin_[cell]; n < cell_begin_[cell + 1]; ++n) {
      const double dz = std::abs(height_[n] - p.z());
      if (dz <= best_dz) {
        best_dz = dz;
        best = n;
      }
    }
    return best;
  };
  const int n = best_in(ix, iy, 0.12);
  if (n >= 0 || !search_neighbours) return n;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int m = best_in(ix + dx, iy + dy, 0.12);
      if (m >= 0) return m;
    }
  }
  return -1;
}

std::vector<int> LayeredGrid::NodesNear(const Eigen::Vector3d& p, double radius) const {
  std::vector<int> nodes;
  const int r = static_cast<int>(std::ceil(radius / options_.cell)) + 1;
  const int ix = static_cast<int>(std::lround((p.x() - origin_.x()) / options_.cell));
  const int iy = static_cast<int>(std::lround((p.y() - origin_.y()) / options_.cell));
  for (int jy = std::max(0, iy - r); jy <= std::min(ny_ - 1, iy + r); ++jy) {
    for (int jx = std::max(0, ix - r); jx <= std::min(nx_ - 1, ix + r); ++jx) {
      const int cell = CellIndex(jx, jy);
      for (int n = cell_begin_[cell]; n < cell_begin_[cell + 1]; ++n) {
        const Eigen::Vector3d q = NodePosition(n);
        if ((q.head<2>() - p.head<2>()).norm() <= radius && std::abs(q.z() - p.z()) <= 0.05) {
          nodes.push_back(n);
        }
      }
    }
  }
  return nodes;
}

GridDistances::GridDistances(const LayeredGrid& grid, const std::vector<int>& goal_nodes,
                             const GridEdgeCost& cost) {
  const float inf = std::numeric_limits<float>::infinity();
  distance_.assign(grid.num_nodes(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::vector<double> d(grid.num_nodes(), std::numeric_limits<double>::infinity());
  for (int n : goal_nodes) {
    d[n] = 0.0;
    open.push({0.0, n});
  }
  while (!open.empty()) {
    const auto [dist, n] = open.top();
    open.pop();
    if (dist > d[n]) continue;
    for (const LayeredGrid::Edge* e = grid.EdgesBegin(n); e != grid.EdgesEnd(n); ++e) {
      // Edge costs are symmetric, so the cost of e (n -> e->to) is also the cost towards n.
      const double c = cost(grid, n, *e);
      const double nd = dist + c;
      if (nd < d[e->to]) {
        d[e->to] = nd;
        open.push({nd, e->to});
      }
    }
  }
  for (int n = 0; n < grid.num_nodes(); ++n) distance_[n] = static_cast<float>(d[n]);
}

}  // namespace hmp::planner
