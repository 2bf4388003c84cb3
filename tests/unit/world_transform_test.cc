// Phase 1 must not depend on where a world stands or how it is turned (issue 8, item 5): worlds
// with stairs, a crawl zone, a ladder and a facility-like building are turned about z by seeded
// random angles and moved by seeded random offsets, with their starts and goals, and the same
// queries must be solved at (about) the same cost. Bounded by expansions, never by wall time.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/reps/biped_representation.h"
#include "planner/reps/terrain.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

void AddBar(WorldModel* w, const std::string& name, SemanticClass semantic,
            const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  Bar bar{name, a, b, radius};
  (semantic == SemanticClass::kRung ? w->rungs : w->handrails).push_back(bar);
  Shape s;
  s.type = ShapeType::kCylinder;
  s.position = bar.Midpoint();
  s.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a).normalized())
                   .toRotationMatrix();
  s.size = {radius, 0.5 * bar.Length(), 0.0};
  w->collision_geometry.push_back({name, semantic, s});
}

void AddPost(WorldModel* w, const std::string& name, double x, double y, double z0, double z1) {
  Obstacle o;
  o.name = name;
  o.shape.type = ShapeType::kCylinder;
  o.shape.position = {x, y, 0.5 * (z0 + z1)};
  o.shape.size = {0.025, 0.5 * (z1 - z0), 0.0};
  w->obstacles.push_back(o);
  w->collision_geometry.push_back({name, SemanticClass::kObstacle, o.shape});
}

// Five 0.30 m treads of 1/6 m risers from x = x0, y in [yc - 0.6, yc + 0.6], with handrails
// and posts as worlds/facility.xml's, up to a platform top z = 1 (added by the caller).
void AddStairs(WorldModel* w, double x0, double yc) {
  for (int k = 1; k <= 5; ++k) {
    const double top = k / 6.0;
    Surface s = testing::Box("step_" + std::to_string(k), x0 + 0.3 * k - 0.15, yc, 0.15, 0.6, top);
    w->stair_treads.push_back(s);
    w->collision_geometry.push_back({s.name, SemanticClass::kStair, s.shape});
  }
  for (const double y : {yc - 0.65, yc + 0.65}) {
    const std::string side = y < yc ? "south" : "north";
    AddBar(w, "rail_" + side, SemanticClass::kHandrail, {x0, y, 1.0667}, {x0 + 1.5, y, 1.9}, 0.025);
    AddBar(w, "rail_top_" + side, SemanticClass::kHandrail, {x0 + 1.5, y, 1.9}, {x0 + 2.1, y, 1.9},
           0.025);
    AddPost(w, "post_bottom_" + side, x0, y, 0.0, 1.04);
    AddPost(w, "post_top_" + side, x0 + 2.1, y, 1.0, 1.875);
  }
}

// Ladder facing -y at y = yr, rungs x in [xc - 0.3, xc + 0.3] from z0 every 0.3 m, with stiles
// and grab rails above the top rung as the facility's.
void AddLadderWithRails(WorldModel* w, double xc, double yr, double z0, int n) {
  for (int k = 0; k < n; ++k) {
    AddBar(w, "rung_" + std::to_string(k), SemanticClass::kRung, {xc - 0.3, yr, z0 + 0.3 * k},
           {xc + 0.3, yr, z0 + 0.3 * k}, 0.02);
  }
  const double top = z0 + 0.3 * (n - 1);
  for (const double x : {xc - 0.32, xc + 0.32}) {
    AddBar(w, "stile", SemanticClass::kHandrail, {x, yr, z0 - 0.3}, {x, yr, top + 1.0}, 0.02);
    AddBar(w, "grab_rail", SemanticClass::kHandrail, {x, yr, top + 1.0}, {x, yr + 0.78, top + 1.0},
           0.02);
    AddBar(w, "grab_post", SemanticClass::kHandrail, {x, yr + 0.78, top}, {x, yr + 0.78, top + 1.0},
           0.02);
  }
}

void AddWall(WorldModel* w, const std::string& name, double cx, double cy, double hx, double hy) {
  testing::AddObstacle(w, name, cx, cy, 0.6, hx, hy, 0.6);
}

// worlds/facility.xml as a WorldModel (x in [-1, 11], y in [-4, 4]).
WorldModel FacilityWorld() {
  WorldModel w = testing::FlatWorld(-1.6, 11.6, -4.6, 4.6);
  AddWall(&w, "wall_west", -1.1, 0, 0.1, 4.2);
  AddWall(&w, "wall_east", 11.1, 0, 0.1, 4.2);
  AddWall(&w, "wall_south", 5, -4.1, 6, 0.1);
  AddWall(&w, "wall_north", 5, 4.1, 6, 0.1);
  AddStairs(&w, 6.0, -2.4);
  testing::AddPlatform(&w, "mid_platform", 9.25, 0.0, 1.75, 4.0, 1.0);
  Surface top = testing::Box("top_platform", 9.75, 2.5, 1.25, 1.5, 0.0);
  top.top_z = 2.8;
  top.shape.position = {9.75, 2.5, 1.9};
  top.shape.size = {1.25, 1.5, 0.9};
  w.supports.push_back(top);
  w.collision_geometry.push_back({top.name, SemanticClass::kSupport, top.shape});
  AddLadderWithRails(&w, 9.5, 0.82, 1.3, 6);
  testing::AddCrawlZone(&w, 4.0, 5.0, -4.0, 4.0);
  testing::AddCrawlZone(&w, 1.0, 2.0, -1.05, 1.05);
  w.goals["goal_mid"] = {9.5, -1.8, 1.0};
  w.goals["goal_top"] = {10.2, 2.6, 2.8};
  return w;
}

// Stairs alone: floor, the facility's staircase, a platform at z = 1 behind it.
WorldModel StairsWorld() {
  WorldModel w = testing::FlatWorld(-1.0, 5.0, -2.0, 2.0);
  AddStairs(&w, 1.0, 0.0);
  testing::AddPlatform(&w, "platform", 3.75, 0.0, 1.25, 2.0, 1.0);
  w.goals["goal"] = {3.5, 0.0, 1.0};
  return w;
}

// A crawl-only band across the whole floor between walls: the robot must kneel, crawl, stand.
WorldModel CrawlWorld() {
  WorldModel w = testing::FlatWorld(-1.0, 4.0, -1.5, 1.5);
  AddWall(&w, "wall_left", 1.5, 1.6, 2.5, 0.1);
  AddWall(&w, "wall_right", 1.5, -1.6, 2.5, 0.1);
  testing::AddCrawlZone(&w, 1.0, 2.0, -1.5, 1.5);
  w.goals["goal"] = {3.2, 0.0, 0.0};
  return w;
}

// A platform 1.5 m high reached only by its ladder.
WorldModel LadderWorld() {
  WorldModel w = testing::FlatWorld(-2.0, 2.0, -2.0, 3.5);
  Surface top = testing::Box("top", 0.0, 2.0, 1.5, 1.0, 1.5);
  w.supports.push_back(top);
  w.collision_geometry.push_back({top.name, SemanticClass::kSupport, top.shape});
  AddLadderWithRails(&w, 0.0, 0.82, 0.3, 5);
  w.goals["goal"] = {0.0, 1.6, 1.5};
  return w;
}

struct Query {
  double x, y, yaw;
  std::string goal;
};

struct Case {
  const char* name;
  WorldModel (*make)();
  std::vector<Query> queries;
  std::vector<std::string> modes;  // expected of the first query (empty: not checked)
  std::int64_t max_expansions;
};

PlanResult PlanIn(const WorldModel& w, double yaw, const Eigen::Vector2d& offset, const Query& q,
                  std::int64_t max_expansions) {
  const AdaptivePlanner planner(w, /*robot=*/nullptr);
  const Eigen::Vector2d p = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(q.x, q.y) + offset;
  PlanQuery pq;
  pq.x = p.x();
  pq.y = p.y();
  pq.yaw = q.yaw + yaw;
  pq.goal_name = q.goal;
  PlannerOptions o;
  o.time_limit = 1e9;  // bounded by expansions: deterministic
  o.max_expansions = max_expansions;
  return planner.Plan(pq, o);
}

// The property: for seeded random turns (uniform in [0, 360) degrees) and moves (uniform in
// [-20, 20] m per axis), every query that the original world solves is solved in the turned
// one, with the same modes and a cost within kCostTolerance of the original's. The planner is
// not exactly invariant: the 1 cm / 5 degree lattice is the world's, so footstep sequences
// differ; the tolerance covers that, and MR-MHA*'s suboptimality, not a failure to plan.
constexpr double kCostTolerance = 0.25;
constexpr int kTurnsPerWorld = 3;

class WorldTransform : public ::testing::TestWithParam<Case> {};

TEST_P(WorldTransform, SameQueriesSolvedAtSimilarCost) {
  const Case& c = GetParam();
  const WorldModel base = c.make();
  std::mt19937 rng(20261213u + std::hash<std::string>{}(c.name) % 1000u);
  std::uniform_real_distribution<double> angle(0.0, 360.0), shift(-20.0, 20.0);
  for (std::size_t qi = 0; qi < c.queries.size(); ++qi) {
    const Query& q = c.queries[qi];
    const PlanResult r0 = PlanIn(base, 0.0, Eigen::Vector2d::Zero(), q, c.max_expansions);
    ASSERT_TRUE(r0.ok()) << c.name << " query " << qi << " unturned: " << ToString(r0.status)
                         << ": " << r0.message << " after " << r0.expansions << " expansions";
    if (qi == 0 && !c.modes.empty()) {
      EXPECT_EQ(r0.modes, c.modes);
    }
    for (int t = 0; t < kTurnsPerWorld; ++t) {
      const double deg = angle(rng);
      const Eigen::Vector2d offset(shift(rng), shift(rng));
      const WorldModel w = TransformWorld(base, deg * kDeg, offset);
      const PlanResult r = PlanIn(w, deg * kDeg, offset, q, c.max_expansions);
      SCOPED_TRACE(::testing::Message() << c.name << " query " << qi << " turned by " << deg
                                        << " deg, moved by (" << offset.x() << ", "
                                        << offset.y() << ")");
      ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message << " after "
                          << r.expansions << " expansions (unturned: " << r0.expansions << ")";
      EXPECT_EQ(r.modes, r0.modes);
      EXPECT_NEAR(r.cost, r0.cost, kCostTolerance * r0.cost)
          << "expansions " << r.expansions << " vs " << r0.expansions;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    TurnedAndMoved, WorldTransform,
    ::testing::Values(
        Case{"stairs", &StairsWorld, {{0.0, 0.0, 0.0, "goal"}, {-0.5, 1.2, 120 * kDeg, "goal"}},
             {"biped"}, 300000},
        Case{"crawl_zone", &CrawlWorld, {{0.0, 0.0, 0.0, "goal"}, {0.0, 0.8, 240 * kDeg, "goal"}},
             {"biped", "crawl", "biped"}, 300000},
        Case{"ladder", &LadderWorld, {{0.0, -1.0, 90 * kDeg, "goal"}, {1.0, -1.5, 0.0, "goal"}},
             {"biped", "ladder", "biped"}, 300000},
        Case{"facility", &FacilityWorld,
             {{3.0, -2.4, 0.0, "goal_mid"}, {5.5, 0.0, 0.0, "goal_top"}},
             {"biped", "crawl", "biped"}, 600000}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// The world's transform itself: every feature moves rigidly.
TEST(TransformWorld, MovesEveryFeatureRigidly) {
  const WorldModel base = FacilityWorld();
  const double yaw = 37.0 * kDeg;
  const Eigen::Vector2d offset(3.0, -2.0);
  const WorldModel w = TransformWorld(base, yaw, offset);
  const Eigen::Vector2d p = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(9.5, -1.8) + offset;
  EXPECT_NEAR((w.goals.at("goal_mid") - Eigen::Vector3d(p.x(), p.y(), 1.0)).norm(), 0.0, 1e-9);
  const Eigen::Vector2d q = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(9.25, 0.0) + offset;
  ASSERT_TRUE(w.SupportHeightAt(q.x(), q.y()));
  EXPECT_NEAR(*w.SupportHeightAt(q.x(), q.y()), 1.0, 1e-12);
  const Eigen::Vector2d z = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(4.5, 3.9) + offset;
  EXPECT_TRUE(w.InCrawlZone(z.x(), z.y()));
  ASSERT_EQ(w.stair_treads.size(), base.stair_treads.size());
  EXPECT_NEAR(w.stair_treads[0].area.yaw, yaw, 1e-12);
}

// A handrail turned about z blocks only its own footprint (not its axis-aligned bounds): the
// standing torso fits between the rails of a staircase at any heading.
TEST(Terrain, TurnedBarsKeepTheirFootprint) {
  for (const double deg : {0.0, 37.0, 45.0, 128.0}) {
    SCOPED_TRACE(deg);
    const WorldModel w =
        TransformWorld(StairsWorld(), deg * kDeg, Eigen::Vector2d(1.3, -0.7));
    const Terrain terrain(w);
    const double yaw = deg * kDeg;
    const Eigen::Vector2d c = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(1.75, 0.0) +
                              Eigen::Vector2d(1.3, -0.7);
    // The torso box on the 3rd tread, between the rails (0.65 m either side of the centre line).
    EXPECT_TRUE(terrain.BoxFree(c, yaw, {-0.16, -0.25}, {0.16, 0.25}, 0.85, 2.25, true));
    // ... and a box reaching over a rail is not free.
    EXPECT_FALSE(terrain.BoxFree(c, yaw, {-0.16, -0.25}, {0.16, 0.7}, 0.85, 2.25, true));
  }
}

// A step onto a tread takes the tread's heading and lies wholly on it, whatever the stairs'
// heading: from a stance at the foot of the stairs turned by a non-multiple of 5 degrees, the
// longest primitive reaches the first tread.
TEST(BipedRepresentation, StepsOntoTreadsAlignWithThem) {
  for (const double deg : {0.0, 37.0, 81.6, 212.3}) {
    SCOPED_TRACE(deg);
    const double yaw = deg * kDeg;
    const Eigen::Vector2d offset(-0.4, 2.2);
    const WorldModel w = TransformWorld(StairsWorld(), yaw, offset);
    const Terrain terrain(w);
    BipedRepresentation biped(terrain, RobotGeometry{}, CostModel{});
    auto at = [&](double u, double v) -> Eigen::Vector2d {
      return Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(u, v) + offset;
    };
    // Hook tips 2 cm before the first riser (x = 1.0): sole centres at u = 0.785.
    const Eigen::Vector2d l = at(0.785, 0.11), r = at(0.785, -0.11);
    auto s = biped.MakeState({l.x(), l.y(), 0, yaw}, {r.x(), r.y(), 0, yaw}, Foot::kLeft, true);
    ASSERT_TRUE(s);
    const char* why = "";
    ASSERT_TRUE(biped.IsValid(*s, false, &why)) << why;
    ActionKind kind;
    double cost;
    auto n = biped.Apply(*s, kLeft, {0.24, 0.0, false}, &kind, &cost);
    ASSERT_TRUE(n);
    EXPECT_EQ(kind, ActionKind::kBipedStairStep);
    EXPECT_EQ(n->yaw[kLeft], ToYawBin(yaw));
    ASSERT_TRUE(terrain.TreadAt(FromCell(n->x[kLeft]), FromCell(n->y[kLeft])));
  }
}

}  // namespace
}  // namespace hmp::planner
