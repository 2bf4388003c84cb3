// Crawl passages under a low ceiling (issue 8, item 4): the standing robot cannot enter them, the
// crawling one fits, and phase 1 must plan biped -> crawl -> biped through them whatever the
// passage's position and heading (worlds/crawl.xml, then turned and moved copies of it).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/heuristics/heuristic_lists.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The heuristic grids of a ceiling passage in frame f, to a goal 4 m along it (past its end).
std::shared_ptr<const GoalHeuristicGrids> PassageGrids(const testing::Frame2& f) {
  const WorldModel w = testing::CeilingPassageWorld(f);
  const Terrain terrain(w);
  GoalRegion goal;
  const Eigen::Vector2d g = f.Point(4.0, 0.0);
  goal.position = {g.x(), g.y(), 0.0};
  return MakeGoalHeuristicGrids(MakeLayeredGrid(terrain, RobotGeometry{}, CostModel{}), CostModel{},
                                goal);
}

// The guiding fields must lead through the passage: the standing layer from in front of it,
// the crawling layer all along it (the standing robot's clearance band under the ceiling's edge
// must not cut the crawling layer).
TEST(CrawlCeiling, GuidingFieldsLeadThroughThePassage) {
  const testing::Frame2 f{0.37, -1.21, 37.0 * kDeg};
  const auto grids = PassageGrids(f);
  const auto& grid = grids->grid;
  auto at = [&](const GridDistances& field, double u, double v) {
    const Eigen::Vector2d p = f.Point(u, v);
    return grids->FieldAt(field, {p.x(), p.y(), 0.0});
  };
  EXPECT_TRUE(std::isfinite(at(*grids->nominal, -1.0, 0.0)));
  EXPECT_TRUE(std::isfinite(at(*grids->nominal, 4.0, 0.0)));
  for (double u = -0.3; u <= 2.8; u += 0.1) {
    EXPECT_TRUE(std::isfinite(at(*grids->crawl, u, 0.0))) << "u = " << u;
  }
  // Crawling takes the passage: the standing layer in front of it leads to kneeling down.
  EXPECT_GT(at(*grids->crawl, 0.5, 0.0), at(*grids->crawl, 2.0, 0.0));
  EXPECT_GT(at(*grids->nominal, -1.0, 0.0), at(*grids->crawl, 0.5, 0.0));
  // Under the ceiling only crawl poses fit: the anchor charges crawling speed there, so it stays
  // within a factor of the guiding fields (else MR-MHA* suspends them behind the anchor).
  // From the middle, half the passage minus the feet's reach at its end is crawled.
  const double crawl_length = 1.25 - 0.32;
  EXPECT_GT(at(*grids->anchor, 1.25, 0.0), 0.9 * crawl_length / grid->no_biped_speed());
}

// The anchor is not carried past the front wall: the front walls touch the passage walls only
// along an edge and end at the floor's edge, and grid cells along those faces (and the diagonal
// past the shared edge) used to give the anchor a way round at walking speed (h0(start) 11 s
// against the guides' 143 s, which kept every guiding queue suspended). Now its cheapest route
// is the passage, crawled at crawling speed under the ceiling.
TEST(CrawlCeiling, AnchorTakesThePassage) {
  for (const testing::Frame2 f :
       {testing::Frame2{1.0, 0.0, 0.0}, testing::Frame2{0.37, -1.21, 37.0 * kDeg},
        testing::Frame2{-2.3, 0.8, 128.0 * kDeg}, testing::Frame2{4.1, 2.6, 251.0 * kDeg}}) {
    const auto grids = PassageGrids(f);
    const auto& grid = grids->grid;
    const Eigen::Vector2d s = f.Point(-1.0, 0.0);
    const double h0 = grids->AnchorAt({s.x(), s.y(), 0.0});
    // At least the 2.5 m under the ceiling less the feet's reach at both ends, crawled.
    EXPECT_GT(h0, (2.5 - 2 * 0.4) / grid->no_biped_speed() / grids->options.grid_stretch)
        << "yaw " << f.yaw / kDeg;
    EXPECT_LE(h0, grids->FieldAt(*grids->nominal, {s.x(), s.y(), 0.0})) << "yaw " << f.yaw / kDeg;
  }
}

struct CeilingCase {
  const char* name;
  testing::Frame2 frame;
  double start_yaw;  // world heading of the start
};

class CrawlCeilingPlan : public ::testing::TestWithParam<CeilingCase> {};

TEST_P(CrawlCeilingPlan, PlansBipedCrawlBiped) {
  const CeilingCase& c = GetParam();
  const WorldModel w = testing::CeilingPassageWorld(c.frame);
  const AdaptivePlanner planner(w, /*robot=*/nullptr);
  PlanQuery q;
  const Eigen::Vector2d start = c.frame.Point(-1.0, 0.0);
  const Eigen::Vector2d goal = c.frame.Point(4.0, 0.0);
  q.x = start.x();
  q.y = start.y();
  q.yaw = c.start_yaw;
  q.goal_position = {goal.x(), goal.y(), 0.0};
  PlannerOptions o;
  o.time_limit = 1e9;  // bounded by expansions: deterministic
  o.max_expansions = 300000;
  const PlanResult r = planner.Plan(q, o);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message << " after " << r.expansions
                      << " expansions (crawl " << r.expansions_per_representation[1] << ")";
  const std::vector<std::string> modes = {"biped", "crawl", "biped"};
  EXPECT_EQ(r.modes, modes);
  EXPECT_GT(r.expansions_per_representation[1], 0);
}

INSTANTIATE_TEST_SUITE_P(
    TurnedAndMoved, CrawlCeilingPlan,
    ::testing::Values(CeilingCase{"crawl_xml", {1.0, 0.0, 0.0}, 0.0},
                      CeilingCase{"yaw37", {0.37, -1.21, 37.0 * kDeg}, 37.0 * kDeg},
                      CeilingCase{"yaw37_start0", {0.37, -1.21, 37.0 * kDeg}, 0.0},
                      CeilingCase{"yaw128", {-2.3, 0.8, 128.0 * kDeg}, 128.0 * kDeg},
                      CeilingCase{"yaw251", {4.1, 2.6, 251.0 * kDeg}, 251.0 * kDeg}),
    [](const ::testing::TestParamInfo<CeilingCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hmp::planner
