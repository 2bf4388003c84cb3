#pragma once
// The 3D grid search behind every heuristic (paper, Section "MR-MHA*", "Implementation
// Details"): a layered grid over the world (cells of 5 cm in x, y; in each cell one node per
// walkable face height), 8-connected between faces at most one riser apart, plus one link per
// ladder from the stance at its foot to the stance on the platform it leads to. Dijkstra from the
// goal gives, for every node, the least cost to the goal under a cost field (time in seconds).
//
// Built once per world (LayeredGrid) and searched once per goal and cost field (GridDistances);
// both are immutable afterwards and shared across queries and threads.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "planner/reps/ladder_representation.h"
#include "planner/reps/rep_types.h"
#include "planner/reps/terrain.h"

namespace hmp::planner {

struct LayeredGridOptions {
  double cell = 0.05;              // m
  double max_step_height = 0.21;   // m, faces joined across one riser
  double clearance_probe = 0.3;    // m above a face that must not lie deep inside a solid
  double stair_edge_width = 0.2;   // m from a tread's lateral ends: "close to the edge"
  double robot_clearance = 0.15;   // m, solids closer than this to a probe mark it marginal
  // Probe heights above the face: the standing body (knee, hip, chest) and the crawling body
  // (torso; its box reaches 0.82 m, so a 1 m ceiling leaves it free).
  std::vector<double> stand_probes = {0.5, 1.0, 1.5};
  std::vector<double> crawl_probes = {0.5};
  // Where no biped reference point (feet midpoint) can be (kNoBiped): farther than half the
  // largest feet separation from every place a sole fits (outside crawl zones, its inscribed
  // circle free of solids). MakeLayeredGrid sets these from the robot's geometry.
  double sole_inradius = 0.065;  // m, half the sole's width
  double biped_reach = 0.25;     // m, kMaxFeetSeparation / 2
  // How far kneeling down or standing up moves the reference point (feet midpoint <-> COM).
  double kneel_reach = 0.31;     // m
  // Every point of the reference-point polyline (docs/planner.md, admissibility of the anchor)
  // has a horizontal disc of radius reference_clearance free of solids (bars aside) at every
  // height within body_window of body_probe above its face: that band lies inside both the
  // standing and the crawling body box, and the point lies in the union of the body boxes of the
  // states at its edge's ends (two discs of radius r whose centres are d apart cover the disc of
  // radius sqrt(r^2 - d^2 / 4) around every point between them). A node whose cell could hold
  // no such point is dropped. This closes zero-width gaps (two walls touching along an edge)
  // and the cells along a wall's faces, which otherwise carry the anchor through walls
  // (issue 8). MakeLayeredGrid sets these from the robot's geometry; 0 disables the test.
  double reference_clearance = 0.19;  // m
  double body_probe = 0.69;           // m above the face
  double body_window = 0.13;          // m, half height of the band
};

class LayeredGrid {
 public:
  enum NodeFlag : std::uint8_t {
    kCrawlZone = 1,   // inside a crawl-only zone
    kCrawlCore = 2,   // inside a zone shrunk by CostModel::crawl_core_margin plus half a cell
    kStair = 4,       // on a stair tread
    kStairEdge = 8,   // on a tread, near its lateral ends
    // Not for the standing layer of the guiding fields: the cell centre is off the face (the
    // node exists only by the half-cell margin), or a solid is within robot clearance of a
    // standing probe. The anchor field ignores these (it needs a superset of where the robot can
    // be); the guiding fields must not leak through gaps the robot cannot use.
    kMarginal = 16,
    kNearZone = 32,   // within half a cell of a crawl-only zone (guiding fields' zone test)
    // The same for the crawling layer, with the crawling body's probes: under a low ceiling (and
    // along its edge) a node is marginal for standing but not for crawling.
    kCrawlMarginal = 64,
    // No biped reference point can be in this cell: no sole fits within reach (see
    // LayeredGridOptions::sole_inradius) or a solid hangs into the standing body's height span
    // over the whole cell (a low ceiling). Only crawl poses, so the anchor charges crawling
    // speed here (no_biped_speed).
    kNoBiped = 128,
  };
  struct Edge {
    std::int32_t to = 0;
    float length = 0.0f;  // m, 3D
    std::int16_t ladder = -1;  // ladder index for ladder links, else -1
  };

  LayeredGrid(const Terrain& terrain, const std::vector<Ladder>& ladders, const CostModel& costs,
              const LayeredGridOptions& options = {});

  int num_nodes() const { return static_cast<int>(height_.size()); }
  double cell() const { return options_.cell; }
  Eigen::Vector3d NodePosition(int node) const;
  std::uint8_t flags(int node) const { return flags_[node]; }
  // Edges of a node (symmetric: every edge has its reverse).
  const Edge* EdgesBegin(int node) const { return edges_.data() + edge_begin_[node]; }
  const Edge* EdgesEnd(int node) const { return edges_.data() + edge_begin_[node + 1]; }
  // The node whose cell contains (x, y) with the face height nearest z (within 0.12 m); -1 if
  // none. With search_neighbours, falls back to the 8 surrounding cells.
  int NodeAt(const Eigen::Vector3d& p, bool search_neighbours = true) const;
  // Nodes within `radius` (horizontally) of p at p's face height (within 0.05 m).
  std::vector<int> NodesNear(const Eigen::Vector3d& p, double radius) const;
  const std::vector<Ladder>& ladders() const { return ladders_; }
  // The anchor's speed bound in kNoBiped cells (m/s): every edge whose reference point moves
  // there is a crawl move (CostModel::max_crawl_speed) or kneeling / standing up (kneel_reach in
  // kneel_time), so no edge moves it faster.
  double no_biped_speed() const { return no_biped_speed_; }

 private:
  int CellIndex(int ix, int iy) const { return iy * nx_ + ix; }
  bool SoleFitsInCell(const WorldModel& world, int ix, int iy) const;
  void MarkNoBiped(const WorldModel& world);
  bool BodyFitsNear(const WorldModel& world, int node) const;
  LayeredGridOptions options_;
  Eigen::Vector2d origin_;  // centre of cell (0, 0)
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> cell_begin_;  // nodes of cell c: [cell_begin_[c], cell_begin_[c+1])
  std::vector<float> height_;
  std::vector<std::int32_t> node_cell_;
  std::vector<std::uint8_t> flags_;
  std::vector<std::int32_t> edge_begin_;
  std::vector<Edge> edges_;
  std::vector<Ladder> ladders_;
  double no_biped_speed_ = 0.0;
};

// Cost of traversing an edge from node `from` to node `to` (seconds, >= 0, +inf blocks it).
using GridEdgeCost = std::function<double(const LayeredGrid&, int from, const LayeredGrid::Edge&)>;

// Dijkstra from the goal nodes (cost 0) over the grid; with symmetric edge costs the result is
// every node's cost to reach the goal.
class GridDistances {
 public:
  GridDistances(const LayeredGrid& grid, const std::vector<int>& goal_nodes,
                const GridEdgeCost& cost);
  explicit GridDistances(std::vector<float> values) : distance_(std::move(values)) {}
  double at(int node) const {
    return node < 0 ? std::numeric_limits<double>::infinity() : distance_[node];
  }
  const std::vector<float>& values() const { return distance_; }

 private:
  std::vector<float> distance_;
};

}  // namespace hmp::planner
