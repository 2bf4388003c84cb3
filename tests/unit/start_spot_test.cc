// A start standing inside a crawl-only zone near a wall (Table I starts 165-167 and 195-197 of
// the facility: 0.5 m from a wall in the crawl band): kneeling where it stands would put the
// crawling body, or the kneel's sweep, into the wall, so the robot turns on the spot first and
// kneels turned or stepped away from it (MultiRepGraph::StartSpotTurns). On the spot: every stance
// of the turn keeps its feet midpoint within 0.1 m of the start's.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner/adaptive/adaptive_planner.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A floor with a wall along y = -2 (inner face) or y = +2, and a crawl-only band x in [2, 3]
// across it, as the facility's crawl band.
WorldModel BandBesideAWall(double wall_side) {
  WorldModel w = testing::FlatWorld(-1.0, 7.0, -2.0, 2.0);
  testing::AddObstacle(&w, "wall", 3.0, wall_side * 2.1, 0.6, 4.0, 0.1, 0.6);
  testing::AddCrawlZone(&w, 2.0, 3.0, -2.0, 2.0);
  return w;
}

struct SpotCase {
  const char* name;
  double wall_side;  // -1: the wall on the start's right at heading 0; +1: on its left
  double yaw;        // start heading
};

class StartSpot : public ::testing::TestWithParam<SpotCase> {};

TEST_P(StartSpot, TurnsOnTheSpotBeforeItKneels) {
  const SpotCase& c = GetParam();
  const WorldModel w = BandBesideAWall(c.wall_side);
  const AdaptivePlanner planner(w, &testing::Robot());
  PlanQuery q;
  q.x = 2.5;
  q.y = c.wall_side * 1.5;  // 0.5 m from the wall's face
  q.yaw = c.yaw;
  q.goal_position = {5.5, 0.0, 0.0};
  PlannerOptions o;
  o.time_limit = 1e9;  // bounded by expansions: deterministic
  o.max_expansions = 200000;
  const PlanResult r = planner.Plan(q, o);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  ASSERT_GE(r.modes.size(), 3u);
  EXPECT_EQ(r.modes[0], "biped");
  EXPECT_EQ(r.modes[1], "crawl");

  // The first segment turns on the spot: the feet midpoint stays by the start.
  const auto& steps = std::get<std::vector<FootstepWaypoint>>(r.path.segments.front().waypoints);
  ASSERT_FALSE(steps.empty());

  for (const FootstepWaypoint& s : steps) {
    const double mx = 0.5 * (s.left.x + s.right.x), my = 0.5 * (s.left.y + s.right.y);
    EXPECT_LE(std::hypot(mx - q.x, my - q.y), 0.1 + 1e-9);
  }
  // Where it stands the kneel does not fit (without the turn there is no path at all): it
  // kneels turned or stepped away from the wall.
  const FootstepWaypoint& last = steps.back();
  const double turned = std::abs(std::remainder(last.left.yaw - c.yaw, 2.0 * M_PI));
  const double away = c.wall_side * (q.y - 0.5 * (last.left.y + last.right.y));
  EXPECT_TRUE(turned > 10.0 * kDeg || away > 0.02)
      << "kneels at heading " << last.left.yaw / kDeg << " deg, " << away << " m further away";
}

INSTANTIATE_TEST_SUITE_P(WallSidesAndHeadings, StartSpot,
                         ::testing::Values(SpotCase{"wall_right_along", -1.0, 0.0},
                                           SpotCase{"wall_right_facing", -1.0, 240.0 * kDeg},
                                           SpotCase{"wall_left_along", 1.0, 0.0},
                                           SpotCase{"wall_left_facing", 1.0, 120.0 * kDeg}),
                         [](const ::testing::TestParamInfo<SpotCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace hmp::planner
