#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "sim/frame_recorder.h"
#include "tests/render/render_test_util.h"

namespace hmp::sim {
namespace {

using testing::ComputeRowStats;
using testing::Data;
using testing::LoadModelFromXmlString;
using testing::Model;

// Geom ids per pixel from MuJoCo's segmentation rendering (mjRND_SEGMENT + mjRND_IDCOLOR encode
// scene-geom index + 1 in RGB); -1 where nothing was drawn (background, skybox).
std::vector<int> RenderGeomIds(Renderer* renderer, const mjData* data, const CameraSpec& camera) {
  mjvScene& scene = renderer->scene();
  scene.flags[mjRND_SEGMENT] = 1;
  scene.flags[mjRND_IDCOLOR] = 1;
  const Image image = renderer->Render(data, camera);
  scene.flags[mjRND_SEGMENT] = 0;
  scene.flags[mjRND_IDCOLOR] = 0;
  std::vector<int> ids(static_cast<size_t>(image.width) * image.height, -1);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      const int segid = (p[0] | (p[1] << 8) | (p[2] << 16)) - 1;
      if (segid >= 0 && segid < scene.ngeom && scene.geoms[segid].objtype == mjOBJ_GEOM) {
        ids[static_cast<size_t>(y) * image.width + x] = scene.geoms[segid].objid;
      }
    }
  }
  return ids;
}

// Fraction of pixels in rows [begin, end) whose geom id is in `wanted`.
double FractionOf(const std::vector<int>& ids, int width, int begin, int end,
                  const std::set<int>& wanted) {
  long hits = 0, total = 0;
  for (int y = begin; y < end; ++y) {
    for (int x = 0; x < width; ++x) {
      hits += wanted.count(ids[static_cast<size_t>(y) * width + x]);
      ++total;
    }
  }
  return total ? static_cast<double>(hits) / total : 0.0;
}

// Ground-level world geoms: geoms of the world body whose top is within 5 cm of z = 0 (the floor
// plane and markings lying on it, such as the facility's crawl zones).
std::set<int> GroundGeoms(const mjModel* m, const mjData* d) {
  std::set<int> ground;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) continue;
    double top = d->geom_xpos[3 * g + 2];
    if (m->geom_type[g] != mjGEOM_PLANE) {
      // Half height of the geom's box extent along world z (exact for boxes).
      const mjtNum* r = d->geom_xmat + 9 * g;
      const mjtNum* size = m->geom_size + 3 * g;
      top += std::abs(r[6]) * size[0] + std::abs(r[7]) * size[1] + std::abs(r[8]) * size[2];
    }
    if (top < 0.05) ground.insert(g);
  }
  return ground;
}

// Geoms of body `root` and its descendants.
std::set<int> SubtreeGeoms(const mjModel* m, int root) {
  std::set<int> geoms;
  for (int g = 0; g < m->ngeom; ++g) {
    for (int b = m->geom_bodyid[g]; b > 0; b = m->body_parentid[b]) {
      if (b == root) {
        geoms.insert(g);
        break;
      }
    }
  }
  return geoms;
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromXmlString(testing::kRenderTestXml);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  Model model_;
  Data data_;
};

// The target world: worlds/facility.xml with the robot standing at its start.
TEST(FacilityRenderTest, TrackingFrameIsNotBlankAndHasFloorBelowSky) {
  Model model = testing::LoadModelFromFile(std::string(HMP_SOURCE_DIR) + "/worlds/facility.xml");
  Data data(mj_makeData(model.get()));
  const int stand = mj_name2id(model.get(), mjOBJ_KEY, "stand");
  if (stand >= 0) mj_resetDataKeyframe(model.get(), data.get(), stand);
  mj_forward(model.get(), data.get());

  Renderer renderer(model.get());
  const Image image = renderer.Render(data.get(), CameraSpec::Tracking("torso"));
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  ASSERT_EQ(image.rgb.size(), 640u * 480u * 3u);
  WritePng(image, testing::OutputDir("facility") + "/tracking.png");  // For a human look.

  const auto all = ComputeRowStats(image, 0, image.height);
  EXPECT_GT(all.luma_variance, 100.0) << "frame looks blank";

  // Sky on top (the blue skybox gradient), grey floor below (with purple crawl zones): much less
  // blue than the sky. An image left bottom-up (as OpenGL reads it) fails these.
  const auto top = ComputeRowStats(image, 0, image.height / 20);
  const auto bottom = ComputeRowStats(image, image.height * 17 / 20, image.height);
  EXPECT_GT(top.mean_b, top.mean_r + 20) << "top rows should be sky";
  EXPECT_LT(bottom.mean_b - bottom.mean_r, top.mean_b - top.mean_r - 10)
      << "bottom rows should be floor, not sky";

  // Per pixel: the bottom rows show ground-level geoms, the top rows none.
  const std::vector<int> ids = RenderGeomIds(&renderer, data.get(), CameraSpec::Tracking());
  const std::set<int> ground = GroundGeoms(model.get(), data.get());
  ASSERT_FALSE(ground.empty());
  EXPECT_GT(FractionOf(ids, image.width, image.height * 17 / 20, image.height, ground), 0.8);
  EXPECT_LT(FractionOf(ids, image.width, 0, image.height / 20, ground), 0.05);
}

// The same checks on the small string world (independent of the facility's evolving content).
TEST_F(RendererTest, TrackingFrameIsNotBlankAndHasFloorBelowSky) {
  Renderer renderer(model_.get());
  const Image image = renderer.Render(data_.get(), CameraSpec::Tracking("torso"));
  EXPECT_GT(ComputeRowStats(image, 0, image.height).luma_variance, 100.0) << "frame looks blank";
  // Floor: brown checker (red > blue); sky: blue gradient (blue > red).
  const auto top = ComputeRowStats(image, 0, image.height / 20);
  const auto bottom = ComputeRowStats(image, image.height * 17 / 20, image.height);
  EXPECT_GT(top.mean_b, top.mean_r + 20) << "top rows should be sky";
  EXPECT_GT(bottom.mean_r, bottom.mean_b + 20) << "bottom rows should be floor";
  const std::vector<int> ids = RenderGeomIds(&renderer, data_.get(), CameraSpec::Tracking());
  const std::set<int> ground = GroundGeoms(model_.get(), data_.get());
  EXPECT_GT(FractionOf(ids, image.width, image.height * 17 / 20, image.height, ground), 0.8);
  EXPECT_LT(FractionOf(ids, image.width, 0, image.height / 20, ground), 0.05);
}

TEST_F(RendererTest, TrackingCameraCentresTheTrackedBody) {
  Renderer renderer(model_.get());
  const int torso = mj_name2id(model_.get(), mjOBJ_BODY, "torso");
  const std::set<int> robot = SubtreeGeoms(model_.get(), torso);
  const int w = renderer.options().width, h = renderer.options().height;
  // Move the body away from the origin: the camera must follow it.
  data_->qpos[0] = 3.0;
  data_->qpos[1] = -2.0;
  mj_forward(model_.get(), data_.get());
  const std::vector<int> ids = RenderGeomIds(&renderer, data_.get(), CameraSpec::Tracking());
  int robot_pixels = 0;
  for (int y = h / 2 - 10; y < h / 2 + 10; ++y) {
    for (int x = w / 2 - 10; x < w / 2 + 10; ++x) robot_pixels += robot.count(ids[y * w + x]);
  }
  EXPECT_GT(robot_pixels, 200) << "the tracked body is not at the image centre";
}

TEST_F(RendererTest, FixedAndFreeCamerasAndNameErrors) {
  Renderer renderer(model_.get());
  const Image tracking = renderer.Render(data_.get(), CameraSpec::Parse("track"));
  const Image fixed = renderer.Render(data_.get(), CameraSpec::Parse("overview"));
  const Image free = renderer.Render(data_.get(), CameraSpec::Parse("free"));
  EXPECT_NE(tracking.rgb, fixed.rgb);
  EXPECT_NE(tracking.rgb, free.rgb);
  EXPECT_GT(ComputeRowStats(fixed, 0, fixed.height).luma_variance, 100.0);

  EXPECT_EQ(CameraSpec::Parse("").mode, CameraMode::kTracking);
  EXPECT_EQ(CameraSpec::Parse("track:box").target, "box");
  EXPECT_EQ(CameraSpec::Parse("overview").mode, CameraMode::kFixed);
  try {
    renderer.MakeCamera(CameraSpec::Fixed("no_such_camera"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_camera"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overview"), std::string::npos) << e.what();
  }
  EXPECT_THROW(renderer.MakeCamera(CameraSpec::Tracking("no_such_body")), RenderError);
}

TEST_F(RendererTest, RenderSizeIsFromOptionsAndModelIsUntouched) {
  const int offwidth = model_->vis.global.offwidth;
  const int shadowsize = model_->vis.quality.shadowsize;
  RenderOptions options;
  options.width = 800;  // Larger than the model's default 640x480 off-screen buffer.
  options.height = 600;
  options.shadow_size = 512;
  Renderer renderer(model_.get(), options);
  const Image image = renderer.Render(data_.get());
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  EXPECT_EQ(model_->vis.global.offwidth, offwidth);
  EXPECT_EQ(model_->vis.quality.shadowsize, shadowsize);
}

TEST_F(RendererTest, ShadowAndReflectionFlagsFollowOptions) {
  RenderOptions options;
  options.shadows = false;
  options.reflections = true;
  Renderer renderer(model_.get(), options);
  EXPECT_EQ(renderer.scene().flags[mjRND_SHADOW], 0);
  EXPECT_EQ(renderer.scene().flags[mjRND_REFLECTION], 1);
  const Image no_shadow = renderer.Render(data_.get());

  Renderer with_shadow(model_.get(), RenderOptions{});
  EXPECT_EQ(with_shadow.scene().flags[mjRND_SHADOW], 1);
  EXPECT_NE(no_shadow.rgb, with_shadow.Render(data_.get()).rgb);
}

TEST_F(RendererTest, GlContextExistsOnlyWhileRendering) {
  EXPECT_EQ(OffscreenContext::LiveCount(), 0);
  {
    FrameClock clock(30.0);  // Scheduling alone must not touch GL.
    clock.Advance(1.0);
    EXPECT_EQ(OffscreenContext::LiveCount(), 0);
    Renderer renderer(model_.get());
    EXPECT_EQ(OffscreenContext::LiveCount(), 1);
    Renderer second(model_.get());  // Two renderers take turns on one thread.
    EXPECT_EQ(renderer.Render(data_.get()).rgb, second.Render(data_.get()).rgb);
  }
  EXPECT_EQ(OffscreenContext::LiveCount(), 0);
}

TEST_F(RendererTest, RenderingDoesNotChangeThePhysics) {
  Data plain(mj_makeData(model_.get()));
  mj_forward(model_.get(), plain.get());
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  Renderer renderer(model_.get(), options);
  for (int step = 0; step < 200; ++step) {  // The body falls and hits the floor: contacts.
    if (step % 10 == 0) renderer.Render(data_.get());
    mj_step(model_.get(), data_.get());
    mj_step(model_.get(), plain.get());
  }
  for (int i = 0; i < model_->nq; ++i) EXPECT_EQ(data_->qpos[i], plain->qpos[i]) << i;
  for (int i = 0; i < model_->nv; ++i) EXPECT_EQ(data_->qvel[i], plain->qvel[i]) << i;
  EXPECT_EQ(data_->time, plain->time);
}

TEST_F(RendererTest, BenchRenderReportsFramesPerSecond) {
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  EXPECT_GT(BenchRender(model_.get(), options, 5), 0.0);
  // A model without a "torso" still benchmarks, with the free camera.
  Model boxes = LoadModelFromXmlString(
      "<mujoco><worldbody><geom type='plane' size='5 5 .1'/><geom type='box' size='.2 .2 .2'/>"
      "</worldbody></mujoco>");
  EXPECT_GT(BenchRender(boxes.get(), options, 3), 0.0);
}

}  // namespace
}  // namespace hmp::sim
