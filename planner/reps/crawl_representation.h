#pragma once
// The crawl representation (paper, Section "Low-Dimensional Representations for Humanoid
// Mobility"): state (x, y, z, yaw) of the centre of mass at 1 cm / 5 degrees; actions 10 cm
// forward or back and 45 degree turns in place, all executable by the crawl controller. A pose is
// valid when all four soles stand flat on support at one height and the crawling body (an
// upright box around torso, head and limbs in the crawl keyframe, measured by FK) is free of
// world solids: low ceilings and walls.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "planner/path/hybrid_path.h"
#include "planner/reps/rep_types.h"
#include "planner/reps/terrain.h"

namespace hmp::planner {

enum class CrawlSpecial : std::int8_t { kNone = 0, kLadderStance = 1 };

struct CrawlState {
  int x = 0, y = 0, z = 0;  // COM, cells
  int yaw = 0;              // bin
  CrawlSpecial special = CrawlSpecial::kNone;
  std::int8_t ladder = -1;

  bool operator==(const CrawlState& o) const {
    return x == o.x && y == o.y && z == o.z && yaw == o.yaw && special == o.special &&
           ladder == o.ladder;
  }
  Eigen::Vector3d Com() const { return {FromCell(x), FromCell(y), FromCell(z)}; }
};

struct CrawlStateHash {
  std::size_t operator()(const CrawlState& s) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : {std::int64_t{s.x}, std::int64_t{s.y}, std::int64_t{s.z},
                           std::int64_t{s.yaw}, static_cast<std::int64_t>(s.special) * 256 + s.ladder}) {
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

struct CrawlPrimitive {
  double forward = 0.0;  // m along the heading
  int turn_bins = 0;     // yaw change in 5 degree bins
};

class CrawlRepresentation {
 public:
  CrawlRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                      const CostModel& costs);

  // The paper's crawl actions: 10 cm forward, 10 cm back, 45 degrees left, 45 degrees right.
  static const std::vector<CrawlPrimitive>& Primitives();

  // The crawl state with its COM above (x, y) at heading yaw, z from the support under the
  // soles; nullopt (and `why`) if unsupported or in collision.
  std::optional<CrawlState> MakeState(double x, double y, double yaw, const char** why = nullptr);

  std::optional<CrawlState> Apply(const CrawlState& s, const CrawlPrimitive& p, ActionKind* kind,
                                  double* cost);

  // The support height under the COM (its z minus the COM height).
  double SupportZ(const CrawlState& s) const { return FromCell(s.z) - geometry_.crawl_com_height; }
  // Reference point for costs and heuristics: the COM projected onto its support.
  Eigen::Vector3d Reference(const CrawlState& s) const {
    return {FromCell(s.x), FromCell(s.y), SupportZ(s)};
  }
  CrawlPose Waypoint(const CrawlState& s) const;
  const RobotGeometry& geometry() const { return geometry_; }

 private:
  const Terrain& terrain_;
  RobotGeometry geometry_;
  CostModel costs_;
};

}  // namespace hmp::planner
