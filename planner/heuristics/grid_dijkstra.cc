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
  // Shape::Contains grows boxes per axis (cylinders radially and axially), which reaches at
  // most sqrt 2 times the margin away. A centre within body_margin of a solid at body_probe is
  // within reference_clearance - half_diag of a solid point at most body_window higher or lower,
  // so every point of its cell is within reference_clearance of it: no polyline point there.
  const double body_margin =
      std::min(options_.reference_clearance - half_diag, options_.body_window) / std::sqrt(2.0);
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
        bool blocked = false, near_solid = false, near_solid_crawling = false;
        // Clearance is probed separately for the two bodies: standing at knee, hip and chest
        // height (above the next treads of a staircase, at handrail height), crawling at torso
        // height. One rule for both would either let the standing layer walk under a low
        // ceiling or cut the crawling layer off along the ceiling's edge, where the standing
        // robot must stop and the crawling one passes (issue 8: no crawl under a ceiling).
        for (const CollisionObject& o : world.collision_geometry) {
          if (o.shape.type == ShapeType::kPlane) continue;
          const bool bar =
              o.semantic == SemanticClass::kRung || o.semantic == SemanticClass::kHandrail;
          if (!bar && o.shape.Contains(probe, -half_diag)) {
            blocked = true;
            break;
          }
          // Bars keep the torso's half width off (the robot cannot pass under a handrail).
          const double margin = bar ? 0.25 : options_.robot_clearance;
          auto near = [&](double dz) {
            return o.shape.Contains(Eigen::Vector3d(p.x(), p.y(), h + dz), margin);
          };
          for (double dz : options_.stand_probes) near_solid = near_solid || near(dz);
          for (double dz : options_.crawl_probes) {
            near_solid_crawling = near_solid_crawling || near(dz);
          }
        }
        if (!blocked && body_margin > 0.0) {
          const Eigen::Vector3d body(p.x(), p.y(), h + options_.body_probe);
          for (const CollisionObject& o : world.collision_geometry) {
            if (o.shape.type == ShapeType::kPlane || o.semantic == SemanticClass::kRung ||
                o.semantic == SemanticClass::kHandrail) {
              continue;
            }
            if (o.shape.Contains(body, body_margin)) {
              blocked = true;
              break;
            }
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
        if (near_solid_crawling || !on_face) f |= kCrawlMarginal;
        if (world.InCrawlZone(p.x(), p.y(), half_diag)) f |= kNearZone;
        if (world.InCrawlZone(p.x(), p.y())) f |= kCrawlZone;
        if (world.InCrawlZone(p.x(), p.y(), -(costs.crawl_core_margin + half_diag)))
          f |= kCrawlCore;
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
  MarkNoBiped(world);
  no_biped_speed_ = std::max(costs.max_crawl_speed,
                             options_.kneel_reach / std::min(costs.kneel_time, costs.stand_time));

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

bool LayeredGrid::SoleFitsInCell(const WorldModel& world, int ix, int iy) const {
  // Superset test: some sole centre c in the cell, on a face, outside every crawl zone, with the
  // sole's inscribed circle (in the sole's volume, 5 mm to 15 cm above the face) free of solids.
  // Samples 1 cm apart stand for the points within kSampleSlack of them; solids are grown per
  // axis (boxes), so a growth of m reaches at most m sqrt 2 horizontally.
  const double c = options_.cell;
  constexpr int kSamples = 5;
  const double step = c / kSamples;
  const double slack = 0.5 * std::sqrt(2.0) * step;
  const double grow = (options_.sole_inradius - slack) / std::sqrt(2.0);
  const Eigen::Vector2d corner =
      origin_ + c * Eigen::Vector2d(ix, iy) - Eigen::Vector2d::Constant(0.5 * c - 0.5 * step);
  for (int sy = 0; sy < kSamples; ++sy) {
    for (int sx = 0; sx < kSamples; ++sx) {
      const Eigen::Vector2d q = corner + step * Eigen::Vector2d(sx, sy);
      if (world.InCrawlZone(q.x(), q.y(), -slack)) continue;
      for (const auto* list : {&world.supports, &world.stair_treads}) {
        for (const Surface& face : *list) {
          if (!face.area.Contains(q, slack)) continue;
          const Eigen::Vector3d centre(q.x(), q.y(), face.top_z + 0.075);
          bool free = true;
          for (const CollisionObject& o : world.collision_geometry) {
            if (o.shape.type == ShapeType::kPlane) continue;
            if (o.shape.Contains(centre, grow)) {
              free = false;
              break;
            }
          }
          if (free) return true;
        }
      }
    }
  }
  return false;
}

void LayeredGrid::MarkNoBiped(const WorldModel& world) {
  // A node is kNoBiped when no cell within biped_reach + one cell diagonal of its centre can hold
  // a sole (the reference is within half a cell diagonal of its node centre, a sole centre within
  // half a diagonal of its cell's centre), so the whole cell lies where no feet midpoint can be.
  const double c = options_.cell;
  const double reach = options_.biped_reach + std::sqrt(2.0) * c;
  const int r = static_cast<int>(std::ceil(reach / c));
  std::vector<std::int8_t> fits(static_cast<std::size_t>(nx_) * ny_, -1);  // -1: not yet known
  auto sole_fits = [&](int ix, int iy) {
    std::int8_t& f = fits[CellIndex(ix, iy)];
    if (f < 0) f = SoleFitsInCell(world, ix, iy) ? 1 : 0;
    return f == 1;
  };
  for (int n = 0; n < num_nodes(); ++n) {
    const int ix = node_cell_[n] % nx_, iy = node_cell_[n] / nx_;
    bool near_sole = false;
    // Nearest cells first: on open floor the node's own cell decides at once.
    for (int ring = 0; ring <= r && !near_sole; ++ring) {
      for (int dy = -ring; dy <= ring && !near_sole; ++dy) {
        for (int dx = -ring; dx <= ring && !near_sole; ++dx) {
          if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
          const int jx = ix + dx, jy = iy + dy;
          if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
          if (c * std::hypot(dx, dy) > reach) continue;
          near_sole = sole_fits(jx, jy);
        }
      }
    }
    if (!near_sole || !BodyFitsNear(world, n)) flags_[n] |= kNoBiped;
  }
}

bool LayeredGrid::BodyFitsNear(const WorldModel& world, int node) const {
  // The standing body (checked for every biped state) spans at least from 0.56 to 1.54 m above
  // the face (0.35 above the lower foot to 1.75 above the higher, feet within a riser of the
  // face) right above the feet midpoint. If one convex solid reaches into that span above the
  // four corners and the centre of the cell grown by half a diagonal, it does so above every
  // point of it: no feet midpoint is there (a low ceiling), nor within half a diagonal of it.
  // Sampling heights can only miss a solid, which leaves the cell to the biped (the safe side).
  const double c = options_.cell;
  const double half = 0.5 * c + 0.5 * std::sqrt(2.0) * c;
  const Eigen::Vector3d p = NodePosition(node);
  const double z0 = p.z() + 0.56, z1 = p.z() + 1.54;
  const Eigen::Vector2d points[5] = {p.head<2>(), p.head<2>() + Eigen::Vector2d(half, half),
                                     p.head<2>() + Eigen::Vector2d(-half, half),
                                     p.head<2>() + Eigen::Vector2d(half, -half),
                                     p.head<2>() + Eigen::Vector2d(-half, -half)};
  for (const CollisionObject& o : world.collision_geometry) {
    if (o.shape.type == ShapeType::kPlane) continue;
    const Eigen::AlignedBox3d b = o.shape.Bounds();
    if (b.max().z() < z0 || b.min().z() > z1 || b.min().x() > p.x() - half ||
        b.max().x() < p.x() + half || b.min().y() > p.y() - half || b.max().y() < p.y() + half) {
      continue;
    }
    bool covers = true;
    for (const Eigen::Vector2d& q : points) {
      bool hit = false;
      for (double z = z0; z <= z1 + 1e-9 && !hit; z += 0.02) {
        hit = o.shape.Contains({q.x(), q.y(), z});
      }
      if (!hit) {
        covers = false;
        break;
      }
    }
    if (covers) return false;
  }
  return true;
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
