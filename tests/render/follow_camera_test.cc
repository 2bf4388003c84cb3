// The follow camera (sim/follow_camera.h) keeps the robot in view: counted with MuJoCo 2.2.2's
// segmentation rendering (Renderer::CountGeomPixels) in sampled frames of whole runs (the ladder,
// stairs and crawl fixtures, and a planned facility goal_mid run), and in a scene where a wall
// stands where the preferred view would be. Bounded by simulated time and planner expansions.

#include "sim/follow_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/frame_recorder.h"
#include "sim/plan_query.h"
#include "sim/renderer.h"
#include "tests/render/render_test_util.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

constexpr int kWidth = 320, kHeight = 240;
// A robot 3.5 m away covers some thousands of pixels at 320x240; a hidden one none, a sliver a
// few dozen.
constexpr int kMinRobotPixels = 300;

std::vector<char> RobotGeoms(const mjModel* m) {
  const int torso = mj_name2id(m, mjOBJ_BODY, "torso");
  std::vector<char> mask(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    mask[g] = b > 0 && m->body_rootid[b] == m->body_rootid[torso];
  }
  return mask;
}

struct FrameCounts {
  std::vector<double> times;
  std::vector<int> follow, track;  // robot pixels: follow camera, default tracking camera
};

// Executes `path` in `world` with the follow camera rendering a frame every `period` simulated
// seconds, and counts the robot's pixels in each (and, for comparison, from the default tracking
// camera).
FrameCounts RunAndCount(const std::string& world, const planner::HybridPath& path, double period,
                        ExecuteResult* result, bool pin_latch = false) {
  FrameCounts counts;
  ExecuteOptions o;
  o.latch.hook_shape = !pin_latch;
  o.world = test::SourcePath(world);
  o.path = path;
  o.source_dir = test::SourcePath("");
  o.clearance_period = 0;
  RecorderOptions rec;
  rec.fps = 1.0 / period;
  rec.render.width = kWidth;
  rec.render.height = kHeight;
  rec.render.shadows = false;
  rec.camera = CameraSpec::Follow(/*picture_in_picture=*/true);
  std::vector<char> mask;
  std::optional<mjvCamera> track;
  rec.on_frame = [&](const mjData* d, const mjvCamera& cam, Renderer& r) {
    if (mask.empty()) {
      mask = RobotGeoms(r.model());
      track = r.MakeCamera(CameraSpec::Tracking("torso"));
    }
    counts.times.push_back(d->time);
    counts.follow.push_back(r.CountGeomPixels(d, cam, mask));
    counts.track.push_back(r.CountGeomPixels(d, *track, mask));
  };
  o.recording = rec;
  *result = RunExecute(o);
  return counts;
}

void ExpectVisibleInEveryFrame(const FrameCounts& c, const std::string& what) {
  ASSERT_GE(c.follow.size(), 5u) << what;
  int hidden_track = 0;
  for (size_t i = 0; i < c.follow.size(); ++i) {
    EXPECT_GE(c.follow[i], kMinRobotPixels)
        << what << ": robot hardly visible at t=" << c.times[i] << " s (" << c.follow[i]
        << " pixels; tracking camera " << c.track[i] << ")";
    hidden_track += c.track[i] < kMinRobotPixels;
  }
  const int min_follow = *std::min_element(c.follow.begin(), c.follow.end());
  ::testing::Test::RecordProperty("frames", static_cast<int>(c.follow.size()));
  ::testing::Test::RecordProperty("min_robot_pixels_follow", min_follow);
  ::testing::Test::RecordProperty("frames_hidden_from_tracking_camera", hidden_track);
  std::printf("%s: %zu frames, robot pixels min %d (follow); tracking camera hid it in %d\n",
              what.c_str(), c.follow.size(), min_follow, hidden_track);
}

struct Fixture {
  const char* path;
  const char* world;
  // The declared pin latch: the ladder controller does not climb on hooks yet (execute_test.cc).
  bool pin_latch = false;
};

class FollowCameraFixtures : public ::testing::TestWithParam<Fixture> {};

TEST_P(FollowCameraFixtures, RobotVisibleInEverySampledFrame) {
  const Fixture& f = GetParam();
  const planner::HybridPath path = planner::LoadPathFile(test::SourcePath(f.path));
  ExecuteResult r;
  const FrameCounts c = RunAndCount(f.world, path, 4.0, &r, f.pin_latch);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  ExpectVisibleInEveryFrame(c, f.path);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, FollowCameraFixtures,
    ::testing::Values(Fixture{"tests/data/paths/ladder_climb.json", "worlds/ladder.xml", true},
                      Fixture{"tests/data/paths/stairs_up.json", "worlds/stairs.xml"},
                      Fixture{"tests/data/paths/crawl_2m.json", "worlds/crawl.xml"}),
    [](const ::testing::TestParamInfo<Fixture>& info) {
      std::string name = std::filesystem::path(info.param.path).stem().string();
      return name;
    });

TEST(FollowCamera, PlannedFacilityGoalMidRobotVisible) {
  const PlanningWorld world =
      LoadPlanningWorld(test::SourcePath("worlds/facility.xml"), test::SourcePath(""));
  planner::PlanQuery query;
  query.goal_name = "goal_mid";
  planner::PlannerOptions options;
  options.phase = planner::PlanPhase::kFull;
  options.max_expansions = 400000;
  options.time_limit = 1e9;  // bounded by expansions
  const planner::PlanResult plan = planner::Plan(world.world, world.robot.get(), query, options);
  ASSERT_TRUE(plan.ok()) << planner::ToString(plan.status) << ": " << plan.message;
  planner::HybridPath path = plan.path;
  path.metadata.world_file = "worlds/facility.xml";
  ExecuteResult r;
  const FrameCounts c = RunAndCount("worlds/facility.xml", path, 10.0, &r);
  EXPECT_TRUE(r.success) << r.reason << ": " << r.message;
  ExpectVisibleInEveryFrame(c, "facility goal_mid");
}

// A floor, `geoms` (the world's obstacles) and a torso-like free body at 1 m, lit from `light_z`.
std::string TorsoWorld(double light_z, const std::string& geoms) {
  return "<mujoco><worldbody><light pos=\"0 0 " + std::to_string(light_z) +
         "\" dir=\"0 0 -1\" directional=\"true\"/>"
         "<geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" rgba=\"0.5 0.5 0.5 1\"/>" +
         geoms +
         "<body name=\"torso\" pos=\"0 0 1.0\"><freejoint/>"
         "<geom type=\"box\" size=\"0.15 0.2 0.3\" rgba=\"0.9 0.9 0.9 1\"/>"
         "<geom type=\"sphere\" pos=\"0 0 0.45\" size=\"0.12\" rgba=\"0.3 0.3 0.3 1\"/>"
         "</body></worldbody></mujoco>";
}

// A wall where the preferred view would be: the camera moves round and still sees the robot.
TEST(FollowCamera, MovesRoundAWallThatBlocksThePreferredView) {
  const std::string xml = TorsoWorld(6.0, R"(
    <geom name="wall" type="box" pos="-1.6 -1.3 1.2" size="0.2 0.9 1.6" euler="0 0 40"
          rgba="0.6 0.3 0.2 1"/>)");
  const testing::Model model = testing::LoadModelFromXmlString(xml);
  testing::Data data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  FollowCamera follow(model.get());
  Renderer renderer(model.get(), RenderOptions{kWidth, kHeight});
  const std::vector<char> mask = RobotGeoms(model.get());

  // The preferred view (behind the torso's +x heading and 40 degrees round) is blocked.
  FollowCameraOptions defaults;
  mjvCamera preferred;
  mjv_defaultCamera(&preferred);
  preferred.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) preferred.lookat[i] = data->subtree_com[3 + i];
  preferred.distance = defaults.distance;
  preferred.azimuth = defaults.side_deg;
  preferred.elevation = defaults.elevation_deg;
  EXPECT_LT(renderer.CountGeomPixels(data.get(), preferred, mask), kMinRobotPixels)
      << "the wall should hide the robot from the preferred view";

  const FollowView view = follow.Update(data.get());
  EXPECT_TRUE(view.moved);
  EXPECT_TRUE(view.visible);
  EXPECT_GE(renderer.CountGeomPixels(data.get(), follow.Camera(view), mask), kMinRobotPixels);
}

// A closed room smaller than the preferred distance: no direction is free at 3.5 m, so the camera
// is pulled in, inside the room, and still sees the robot.
TEST(FollowCamera, PulledInInsideARoom) {
  const std::string xml = TorsoWorld(2.0, R"(
    <geom name="north" type="box" pos="0 1.6 1.5" size="1.8 0.1 1.5" rgba="0.6 0.3 0.2 1"/>
    <geom name="south" type="box" pos="0 -1.6 1.5" size="1.8 0.1 1.5" rgba="0.6 0.3 0.2 1"/>
    <geom name="east" type="box" pos="1.6 0 1.5" size="0.1 1.8 1.5" rgba="0.6 0.3 0.2 1"/>
    <geom name="west" type="box" pos="-1.6 0 1.5" size="0.1 1.8 1.5" rgba="0.6 0.3 0.2 1"/>
    <geom name="ceiling" type="box" pos="0 0 3.1" size="1.8 1.8 0.1" rgba="0.6 0.6 0.6 1"/>)");
  const testing::Model model = testing::LoadModelFromXmlString(xml);
  testing::Data data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  FollowCamera follow(model.get());
  const FollowView view = follow.Update(data.get());
  EXPECT_TRUE(view.pulled);
  EXPECT_TRUE(view.visible);
  EXPECT_LT(view.distance, FollowCameraOptions().distance);
  EXPECT_GE(view.distance, FollowCameraOptions().min_distance);
  // The eye is inside the room (walls' inner faces at 1.5 m, the ceiling's at 3.0 m).
  const double az = view.azimuth_deg * M_PI / 180, el = view.elevation_deg * M_PI / 180;
  const Eigen::Vector3d eye =
      view.lookat - view.distance * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                    std::cos(el) * std::sin(az), std::sin(el));
  EXPECT_LT(std::abs(eye.x()), 1.5) << eye.transpose();
  EXPECT_LT(std::abs(eye.y()), 1.5) << eye.transpose();
  EXPECT_LT(eye.z(), 3.0) << eye.transpose();
  Renderer renderer(model.get(), RenderOptions{kWidth, kHeight});
  EXPECT_GE(renderer.CountGeomPixels(data.get(), follow.Camera(view), RobotGeoms(model.get())),
            kMinRobotPixels);
}

}  // namespace
}  // namespace hmp::sim
