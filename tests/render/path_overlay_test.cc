// A hybrid path drawn over a rendered world: one marker per waypoint plus the route line, and
// the markers really show up in the image.

#include <gtest/gtest.h>

#include "planner/path/hybrid_path.h"
#include "sim/path_overlay.h"
#include "sim/renderer.h"
#include "sim/simulation.h"
#include "tests/support/test_paths.h"
#include "planner/path/path_json.h"

namespace hmp::sim {
namespace {

planner::HybridPath TwoStepsThenCrawl() {
  planner::HybridPath path;
  planner::FootstepWaypoint a{{0.2, 0.11, 0, 0}, {0.0, -0.11, 0, 0}, planner::Foot::kRight};
  planner::FootstepWaypoint b{{0.2, 0.11, 0, 0}, {0.4, -0.11, 0, 0}, planner::Foot::kLeft};
  path.AppendWaypoints(std::vector<planner::FootstepWaypoint>{a, b}, true);
  path.AppendWaypoints(std::vector<planner::CrawlPose>{{0.8, 0, 0.6, 0}, {0.9, 0, 0.6, 0}}, true);
  return path;
}

TEST(PathOverlay, AddsOneMarkerPerWaypointAndRouteLines) {
  mjvScene scene;
  mjv_defaultScene(&scene);
  std::vector<mjvGeom> geoms(100);
  scene.geoms = geoms.data();
  scene.maxgeom = static_cast<int>(geoms.size());
  scene.ngeom = 0;
  EXPECT_EQ(AddPathMarkers(TwoStepsThenCrawl(), &scene), 4 + 3);
  scene.maxgeom = 5;  // a full scene stops quietly
  scene.ngeom = 0;
  EXPECT_EQ(AddPathMarkers(TwoStepsThenCrawl(), &scene), 5);
}

TEST(PathOverlay, MarkersAppearInTheImage) {
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  sim.ResetToKeyframe("stand");
  Renderer renderer(sim.model(), RenderOptions{});
  const CameraSpec camera = CameraSpec::Fixed("overview");
  const Image plain = renderer.Render(sim.data(), camera);
  const planner::HybridPath path = TwoStepsThenCrawl();
  renderer.SetOverlay([&](mjvScene* scene) { AddPathMarkers(path, scene); });
  const Image marked = renderer.Render(sim.data(), camera);
  ASSERT_EQ(plain.rgb.size(), marked.rgb.size());
  size_t changed = 0;
  for (size_t i = 0; i < plain.rgb.size(); ++i) changed += plain.rgb[i] != marked.rgb[i];
  EXPECT_GT(changed, 100u);
}

// Full-body segments drawn as robot ghosts: the stand-crawl-stand fixture's two full-body
// segments give first, middle and last poses each, posed by FK of the waypoint (a ghost geom sits
// where the waypoint's root puts the torso), translucent and out of the segmentation; a walking
// path has none.
TEST(PathOverlay, FullBodySegmentsShowAsRobotGhosts) {
  Simulation sim = Simulation::FromFile(test::SourcePath("worlds/flat.xml"));
  const planner::HybridPath path =
      planner::LoadPathFile(test::SourcePath("tests/data/paths/stand_crawl_stand.json"));
  mjvScene scene;
  mjv_defaultScene(&scene);
  std::vector<mjvGeom> geoms(4000);
  scene.geoms = geoms.data();
  scene.maxgeom = static_cast<int>(geoms.size());
  scene.ngeom = 0;
  int full_body_segments = 0;
  const planner::FullBodyWaypoint* first = nullptr;
  for (const auto& s : path.segments) {
    if (!s.Holds<planner::FullBodyWaypoint>()) continue;
    ++full_body_segments;
    if (first == nullptr) first = &s.As<planner::FullBodyWaypoint>().front();
  }
  ASSERT_GT(full_body_segments, 0);
  EXPECT_EQ(AddRobotGhosts(sim.model(), path, &scene), 3 * full_body_segments);
  ASSERT_GT(scene.ngeom, 0);
  bool torso_at_first_root = false;
  for (int g = 0; g < scene.ngeom; ++g) {
    EXPECT_LT(scene.geoms[g].rgba[3], 0.5f);
    EXPECT_EQ(scene.geoms[g].segid, -1);
    const int body = sim.model()->geom_bodyid[scene.geoms[g].objid];
    if (body == sim.robot().root_body) {
      const Eigen::Vector3d p(scene.geoms[g].pos[0], scene.geoms[g].pos[1], scene.geoms[g].pos[2]);
      torso_at_first_root = torso_at_first_root || (p - first->root.Position()).norm() < 0.3;
    }
  }
  EXPECT_TRUE(torso_at_first_root);
  scene.ngeom = 0;
  EXPECT_EQ(AddRobotGhosts(sim.model(), TwoStepsThenCrawl(), &scene), 0);
  EXPECT_EQ(scene.ngeom, 0);
}

}  // namespace
}  // namespace hmp::sim
