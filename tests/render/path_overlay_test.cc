// A hybrid path drawn over a rendered world: one marker per waypoint plus the route line, and
// the markers really show up in the image.

#include <gtest/gtest.h>

#include "planner/path/hybrid_path.h"
#include "sim/path_overlay.h"
#include "sim/renderer.h"
#include "sim/simulation.h"
#include "tests/support/test_paths.h"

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

}  // namespace
}  // namespace hmp::sim
