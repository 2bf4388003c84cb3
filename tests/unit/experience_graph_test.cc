// Experience graphs and snap motions (planner/egraph): a demonstration collapsed to contact-
// relative chunks, its JSON form, and the full-body search of tracking reusing a stair step
// demonstrated elsewhere (another position and heading), re-validated in the query's world.

#include "planner/egraph/experience_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/adaptive/tracking.h"
#include "planner/fullbody/fullbody_search.h"
#include "planner/fullbody/kneeling.h"
#include "planner/reps/rep_types.h"
#include "tests/unit/planner_test_worlds.h"

namespace hmp::planner {
namespace {

using testing::Robot;

constexpr double kRise = 1.0 / 6.0;

// One tread (0.3 m deep, `kRise` high) whose near edge is 0.35 m ahead of a stance at `mid`
// heading `yaw` (0 or pi: the test worlds' boxes are axis-aligned), and the two footsteps up onto
// it, the right foot first.
struct StairQuery {
  WorldModel world;
  HybridPath phase1;
};
StairQuery OneStepUp(double mid_x, double mid_y, double yaw) {
  StairQuery q;
  q.world = testing::FlatWorld(-5, 5, -5, 5);
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto at = [&](double ahead, double left) {
    return Eigen::Vector2d(mid_x + c * ahead - s * left, mid_y + s * ahead + c * left);
  };
  const Eigen::Vector2d tread = at(0.5, 0.0);
  testing::AddStairTread(&q.world, "step", tread.x(), tread.y(), 0.15, 0.6, kRise);
  const double half = 0.5 * RobotGeometry{}.foot_separation;
  auto foot = [&](double ahead, double left, double z) {
    const Eigen::Vector2d p = at(ahead, left);
    return FootPose{p.x(), p.y(), z, yaw};
  };
  FootstepWaypoint start{foot(0.15, half, 0.0), foot(0.15, -half, 0.0), Foot::kLeft};
  FootstepWaypoint right_up{foot(0.15, half, 0.0), foot(0.45, -half, kRise), Foot::kLeft};
  FootstepWaypoint left_up{foot(0.45, half, kRise), foot(0.45, -half, kRise), Foot::kRight};
  q.phase1.AppendWaypoints(std::vector<FootstepWaypoint>{start}, true);
  q.phase1.AppendWaypoints(std::vector<FootstepWaypoint>{right_up, left_up}, false);
  return q;
}

// The demonstration: the stepping generator's tracked path (what a fixture is made of).
ExperienceGraph Demonstrated(const StairQuery& q) {
  const TrackingResult t = TrackPath(q.phase1, q.world, Robot());
  EXPECT_TRUE(t.ok()) << t.message;
  ExperienceGraph g;
  EXPECT_GT(g.AddDemonstration(t.path, q.world, Robot(), "one_step_up"), 0);
  return g;
}

// Standing at the query's first stance, as tracking starts its searches.
FullBodyState StandingAt(FullBodyRepresentation& rep, const StairQuery& q) {
  const FootstepWaypoint& w = q.phase1.segments[0].As<FootstepWaypoint>()[0];
  const auto stand = StandPostureAt(rep.body(), SolePose(w.left), SolePose(w.right));
  EXPECT_TRUE(stand.has_value());
  return {*stand, LimbContacts::Feet()};
}

TrackingOptions SearchOnly() {
  TrackingOptions o;
  o.fullbody_search = true;
  o.stepping_generator = false;
  o.fullbody_step_time = 1e6;  // the expansion budget decides, on any machine
  o.time_limit = 1e6;
  return o;
}

TEST(ExperienceGraph, CutsADemonstrationIntoOnePlacementPerChunk) {
  const ExperienceGraph g = Demonstrated(OneStepUp(0.0, 0.0, 0.0));
  // Right foot up, then left foot up (the stance after it is the stand posture, no placement).
  ASSERT_EQ(g.chunks().size(), 2u);
  EXPECT_EQ(g.chunks()[0].placed, Limb::kRightLeg);
  EXPECT_EQ(g.chunks()[1].placed, Limb::kLeftLeg);
  for (const ExperienceChunk& c : g.chunks()) {
    ASSERT_GE(c.nodes.size(), 3u) << c.source;
    // Both feet loaded at both ends, the placed one free before its placement.
    EXPECT_TRUE(c.nodes.front().contacts.sole[0] && c.nodes.front().contacts.sole[1]) << c.source;
    EXPECT_TRUE(c.nodes.back().contacts.sole[0] && c.nodes.back().contacts.sole[1]) << c.source;
    EXPECT_FALSE(c.nodes[c.nodes.size() - 2].contacts.sole[LimbIndex(c.placed)]) << c.source;
    // Stored relative to the placed sole: the root behind and above it, not where the world was.
    const Eigen::Vector3d root = c.nodes.back().pose.root.translation();
    EXPECT_LT(root.x(), 0.0) << c.source;
    EXPECT_GT(root.x(), -0.5) << c.source;
    EXPECT_GT(root.z(), 0.5) << c.source;
    for (const auto& n : c.nodes) EXPECT_FALSE(n.contacts.sole[2] || n.contacts.sole[3]);
  }
}

TEST(ExperienceGraph, RoundTripsThroughJsonAndNamesTheBadField) {
  const ExperienceGraph g = Demonstrated(OneStepUp(0.0, 0.0, 0.0));
  const ExperienceGraph back = ExperienceGraph::FromJson(g.ToJson());
  ASSERT_EQ(back.chunks().size(), g.chunks().size());
  for (std::size_t c = 0; c < g.chunks().size(); ++c) {
    ASSERT_EQ(back.chunks()[c].nodes.size(), g.chunks()[c].nodes.size());
    for (std::size_t i = 0; i < g.chunks()[c].nodes.size(); ++i) {
      const ExperienceNode& a = g.chunks()[c].nodes[i];
      const ExperienceNode& b = back.chunks()[c].nodes[i];
      EXPECT_TRUE(a.pose.root.isApprox(b.pose.root, 1e-9));
      EXPECT_TRUE(a.pose.q.head<kNumLimbJoints>().isApprox(b.pose.q.head<kNumLimbJoints>(), 1e-12));
      EXPECT_EQ(a.contacts.sole, b.contacts.sole);
      EXPECT_DOUBLE_EQ(a.duration, b.duration);
    }
  }
  nlohmann::json bad = g.ToJson();
  bad["chunks"][1]["nodes"][2]["joints"].erase(0);
  try {
    ExperienceGraph::FromJson(bad, "e.json");
    FAIL() << "a node with 27 joints was accepted";
  } catch (const ExperienceGraphError& e) {
    EXPECT_NE(std::string(e.what()).find("e.json: chunks[1].nodes[2].joints"), std::string::npos)
        << e.what();
  }
  bad = g.ToJson();
  bad["chunks"][0]["placed"] = "tail";
  EXPECT_THROW(ExperienceGraph::FromJson(bad), ExperienceGraphError);
  // Finite but not sensible: each refused, naming the field and the accepted range.
  const auto refused = [&](nlohmann::json value, const char* field, const std::string& range) {
    nlohmann::json j = g.ToJson();
    j["chunks"][0]["nodes"][1][field] = value;
    try {
      ExperienceGraph::FromJson(j, "e.json");
      ADD_FAILURE() << field << " = " << value.dump() << " was accepted";
    } catch (const ExperienceGraphError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("chunks[0].nodes[1].") + field),
                std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(range), std::string::npos) << e.what();
    }
  };
  nlohmann::json far = g.ToJson()["chunks"][0]["nodes"][1]["root"];
  far[0] = 1e300;
  refused(far, "root", "[-10, 10]");
  nlohmann::json spun = g.ToJson()["chunks"][0]["nodes"][1]["joints"];
  spun[3] = -40.0;
  refused(spun, "joints", "[-6.28319, 6.28319]");
  refused(-0.5, "duration", "[0, 60]");
  refused(1e9, "duration", "[0, 60]");
}

// The steps demonstrated at the origin heading +x, reused on a tread 2 m away approached heading
// -x: the search alone tracks both steps with a fraction of the expansions it needs without the
// graph, through the graph's edges.
TEST(ExperienceGraph, TheSearchReusesAStepDemonstratedElsewhere) {
  const auto experience =
      std::make_shared<const ExperienceGraph>(Demonstrated(OneStepUp(0.0, 0.0, 0.0)));
  const StairQuery there = OneStepUp(1.5, -2.0, M_PI);
  const TrackingResult plain = TrackPath(there.phase1, there.world, Robot(), SearchOnly());
  ASSERT_TRUE(plain.ok()) << plain.message;
  TrackingOptions with = SearchOnly();
  with.experience = experience;
  const TrackingResult t = TrackPath(there.phase1, there.world, Robot(), with);
  ASSERT_TRUE(t.ok()) << t.message;
  EXPECT_EQ(t.fullbody_searches, 2);
  EXPECT_GT(t.experience_edges, 0);
  EXPECT_LE(3 * t.fullbody_expansions, plain.fullbody_expansions)
      << t.fullbody_expansions << " expansions with the graph, " << plain.fullbody_expansions
      << " without";
  EXPECT_EQ(plain.experience_edges, 0);
}

// A demonstration from other footholds is no help and no hindrance: the right foot's step
// demonstrated from a stance beside the tread's edge, searched from a stance 0.15 m further
// back, places no node (each leans over a stance foot that is not there) and the search is the
// plain one, move for move. (Searching on with h^E = eps_E h there made the facility's first
// stair step fail from three Table I starts that the plain search tracks: README.)
TEST(ExperienceGraph, NoNodeOnTheQuerysFootholdsLeavesThePlainSearch) {
  const ExperienceGraph experience = Demonstrated(OneStepUp(0.0, 0.0, 0.0));
  StairQuery back = OneStepUp(0.0, 0.0, 0.0);
  auto& start = back.phase1.segments[0].As<FootstepWaypoint>()[0];
  start.left.x = start.right.x = 0.0;
  const auto& right_up = back.phase1.segments[1].As<FootstepWaypoint>()[0];
  FullBodyRepresentation rep(Robot(), back.world);
  rep.SetTargets({{Limb::kRightLeg, SolePose(right_up.right)}});
  const FullBodyState standing = StandingAt(rep, back);
  FullBodySearchOptions plain_options;
  plain_options.budget = {std::int64_t{300}, 1e6, nullptr};
  FullBodySearchOptions with = plain_options;
  with.experience = &experience;
  const FullBodySearchResult plain = SearchFullBody(rep, standing, plain_options);
  const FullBodySearchResult r = SearchFullBody(rep, standing, with);
  EXPECT_EQ(r.experience.nodes, 0);
  EXPECT_GT(r.experience.off_footholds, 0);
  EXPECT_EQ(r.experience.snaps_tried, 0);
  EXPECT_EQ(r.status, plain.status);
  EXPECT_EQ(r.stats.expansions, plain.stats.expansions);
  EXPECT_EQ(r.moves.size(), plain.moves.size());
}

// Re-validated in the query's world: a block where the demonstration's right shin passes over
// the riser. The nodes it meets are dropped when the graph is placed, and the graph breaks there
// (no edge across them); the search still tracks the steps, on its own moves where the graph no
// longer leads and on the graph's surviving parts elsewhere.
TEST(ExperienceGraph, NodesBlockedInTheQueryWorldAreDroppedAndTheSearchGoesRound) {
  const StairQuery here = OneStepUp(0.0, 0.0, 0.0);
  const auto experience = std::make_shared<const ExperienceGraph>(Demonstrated(here));
  // The placed right sole, as the search's target.
  const auto& right_up = here.phase1.segments[1].As<FootstepWaypoint>()[0].right;
  SoleTarget target{Limb::kRightLeg, SolePose(right_up)};
  // The demonstration's right swing, placed on that target.
  FullBodyRepresentation free_rep(Robot(), here.world);
  free_rep.SetTargets({target});
  PlacedExperience free_placed(*experience, free_rep, StandingAt(free_rep, here));
  ASSERT_GT(free_placed.nodes().size(), 3u);
  EXPECT_EQ(free_placed.rejected(), 0);
  EXPECT_EQ(free_placed.off_footholds(), 0);
  std::vector<Eigen::Vector3d> swing;  // the right sole above the tread's height
  for (const auto& n : free_placed.nodes()) {
    if (n.soles[1].z() > kRise + 0.02) swing.push_back(n.soles[1]);
  }
  ASSERT_GE(swing.size(), 2u);
  // Outside the swing over the riser, where the demonstrated shin passes.
  const Eigen::Vector3d block_at = swing[swing.size() / 2] + Eigen::Vector3d(0.0, -0.07, 0.08);

  StairQuery blocked = OneStepUp(0.0, 0.0, 0.0);
  testing::AddObstacle(&blocked.world, "block", block_at.x(), block_at.y(), block_at.z(), 0.015,
                       0.015, 0.015);
  FullBodyRepresentation rep(Robot(), blocked.world);
  rep.SetTargets({target});
  PlacedExperience placed(*experience, rep, StandingAt(rep, blocked));
  EXPECT_GT(placed.rejected(), 0);
  EXPECT_EQ(placed.nodes().size() + placed.rejected(), free_placed.nodes().size());
  int unlinked = 0;
  for (const auto& n : placed.nodes()) unlinked += !n.linked;
  EXPECT_GT(unlinked, 1) << "the chunk is broken where its nodes were dropped";

  TrackingOptions with = SearchOnly();
  with.experience = experience;
  const TrackingResult t = TrackPath(blocked.phase1, blocked.world, Robot(), with);
  ASSERT_TRUE(t.ok()) << t.message;
  EXPECT_EQ(t.path.Modes(), (std::vector<std::string>{"biped", "fullbody"}));
  EXPECT_GT(t.experience_edges, 0) << "the graph's parts that survived are still used";
}

}  // namespace
}  // namespace hmp::planner
