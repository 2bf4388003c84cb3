#include "sim/world_loader.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>

namespace hmp::sim {
namespace {

namespace fs = std::filesystem;
using planner::WorldModel;

constexpr double kTol = 1e-6;
constexpr double kRise = 1.0 / 6.0;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

// An object's name, or "#id" for unnamed ones (mj_id2name returns null for those).
std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr ? name : "#" + std::to_string(id);
}

std::string WorldPath(const std::string& file) {
  return std::string(HMP_SOURCE_DIR) + "/worlds/" + file;
}

// Loads an MJCF file; on failure records MuJoCo's message as a test failure and returns null.
ModelPtr Load(const std::string& path) {
  char error[1000] = "";
  ModelPtr model(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  EXPECT_NE(model, nullptr) << "mj_loadXML(" << path << "): " << error;
  return model;
}

// Loads an MJCF text, written to a temporary folder beside a copy of worlds/common (MuJoCo 2.2.2
// resolves includes relative to the model's folder, even absolute ones).
ModelPtr LoadString(const std::string& xml, const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "hmp_world_loader_test";
  fs::create_directories(dir / "common");
  fs::copy_file(WorldPath("common/world_common.xml"), dir / "common/world_common.xml",
                fs::copy_options::overwrite_existing);
  const fs::path path = dir / (name + ".xml");
  std::ofstream(path) << xml;
  return Load(path.string());
}

class FacilityTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = Load(WorldPath("facility.xml")).release();
    if (model_ != nullptr) {
      WorldLoadOptions options;
      options.required_goals = {"goal_mid", "goal_top"};
      world_ = new WorldModel(LoadWorldModel(model_, options));
    }
  }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
    mj_deleteModel(model_);
    model_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(world_, nullptr) << "facility.xml did not load"; }

  static mjModel* model_;
  static WorldModel* world_;
};
mjModel* FacilityTest::model_ = nullptr;
WorldModel* FacilityTest::world_ = nullptr;

TEST_F(FacilityTest, LadderRungsAreEvenlySpacedFromMidToTopPlatform) {
  const auto rungs = world_->RungsSortedByHeight();
  ASSERT_EQ(rungs.size(), 6u);
  for (size_t i = 0; i < rungs.size(); ++i) {
    const auto& r = rungs[i];
    EXPECT_NEAR(r.radius, 0.02, kTol) << r.name;
    EXPECT_NEAR(r.a.z(), r.b.z(), kTol) << r.name << " is not horizontal";
    EXPECT_NEAR(r.Length(), 0.6, kTol) << r.name;
    // 0.18 m out from the top block's face at y = 1.0, centred on x = 9.5.
    EXPECT_NEAR(r.Midpoint().y(), 0.82, kTol) << r.name;
    EXPECT_NEAR(r.Midpoint().x(), 9.5, kTol) << r.name;
    EXPECT_NEAR(r.Midpoint().z(), 1.3 + 0.3 * i, kTol) << r.name;
    if (i > 0) {
      EXPECT_NEAR(r.Midpoint().z() - rungs[i - 1].Midpoint().z(), 0.30, kTol);
    }
  }
  // First rung one spacing above the mid platform, last one level with the top platform.
  EXPECT_NEAR(rungs.front().Midpoint().z() - *world_->SupportHeightAt(9.5, 0.5), 0.3, kTol);
  EXPECT_NEAR(rungs.back().Midpoint().z(), *world_->SupportHeightAt(9.5, 1.5), kTol);
}

TEST_F(FacilityTest, StairTreadsRiseBySixthsUpToTheMidPlatform) {
  const auto& treads = world_->stair_treads;
  ASSERT_EQ(treads.size(), 5u);
  for (size_t i = 0; i < treads.size(); ++i) {
    EXPECT_NEAR(treads[i].top_z, kRise * (i + 1), kTol) << treads[i].name;
    EXPECT_NEAR(treads[i].area.half_extents.x(), 0.15, kTol) << treads[i].name;  // 0.30 m tread
    EXPECT_NEAR(treads[i].area.half_extents.y(), 0.6, kTol) << treads[i].name;   // 1.2 m wide
    EXPECT_NEAR(treads[i].area.center.x(), 6.15 + 0.3 * i, kTol) << treads[i].name;
    if (i > 0) {
      EXPECT_GT(treads[i].top_z, treads[i - 1].top_z);
    }
  }
  // The last riser reaches the mid platform.
  EXPECT_NEAR(*world_->SupportHeightAt(7.6, -2.4) - treads.back().top_z, kRise, kTol);
  EXPECT_NEAR(*world_->SupportHeightAt(6.1, -2.4), kRise, kTol);
  // Handrails both sides of the stairs, 0.9 m above the tread noses.
  int stair_rails = 0;
  for (const auto& rail : world_->handrails) {
    if (rail.name.rfind("stair_rail", 0) != 0) continue;
    ++stair_rails;
    EXPECT_NEAR(rail.radius, 0.02, kTol);
    if (rail.a.z() != rail.b.z()) {  // the sloped part starts above the first nose (x 6.0, 1/6)
      const auto& low = rail.a.z() < rail.b.z() ? rail.a : rail.b;
      EXPECT_NEAR(low.x(), 6.0, kTol);
      EXPECT_NEAR(low.z(), kRise + 0.9, kTol);
    }
  }
  EXPECT_EQ(stair_rails, 4);
}

TEST_F(FacilityTest, CrawlZonesCoverTheBandAndThePatch) {
  EXPECT_EQ(world_->crawl_zones.size(), 2u);
  EXPECT_TRUE(world_->InCrawlZone(4.5, 0.0));
  EXPECT_TRUE(world_->InCrawlZone(4.05, 3.95));  // the band spans the whole width
  EXPECT_TRUE(world_->InCrawlZone(4.95, -3.95));
  EXPECT_TRUE(world_->InCrawlZone(1.5, 0.0));
  EXPECT_TRUE(world_->InCrawlZone(1.1, -1.0));
  EXPECT_FALSE(world_->InCrawlZone(0.0, 0.0));  // the keyframe's spot
  EXPECT_FALSE(world_->InCrawlZone(3.9, 0.0));
  EXPECT_FALSE(world_->InCrawlZone(5.1, 0.0));
  EXPECT_FALSE(world_->InCrawlZone(1.5, 1.2));  // beside the patch: it can be walked around
  EXPECT_FALSE(world_->InCrawlZone(9.5, -1.8));
  for (const auto& zone : world_->crawl_zones) EXPECT_NEAR(zone.z_min, 0.0, kTol) << zone.name;
}

TEST_F(FacilityTest, PlatformHeights) {
  EXPECT_NEAR(*world_->SupportHeightAt(0.0, 0.0), 0.0, kTol);
  EXPECT_NEAR(*world_->SupportHeightAt(9.0, -3.0), 1.0, kTol);
  EXPECT_NEAR(*world_->SupportHeightAt(8.0, 3.0), 1.0, kTol);  // mid platform beside the top block
  EXPECT_NEAR(*world_->SupportHeightAt(10.0, 3.0), 2.8, kTol);
  // Below the top platform's face: the mid platform.
  EXPECT_NEAR(*world_->SupportHeightAt(10.0, 3.0, 0.0, 2.0), 1.0, kTol);
  EXPECT_FALSE(world_->SupportHeightAt(30.0, 0.0).has_value());
  const auto bounds = world_->Bounds();
  EXPECT_LE(bounds.min().x(), -1.0);
  EXPECT_GE(bounds.max().x(), 11.0);
  EXPECT_NEAR(bounds.max().z(), 3.82, 1e-3);  // top of the ladder's grab rails
}

TEST_F(FacilityTest, GoalsSitOnTheirPlatformsWithRoomAround) {
  const auto& mid = world_->Goal("goal_mid");
  const auto& top = world_->Goal("goal_top");
  EXPECT_NEAR(mid.z(), 1.0, kTol);
  EXPECT_NEAR(top.z(), 2.8, kTol);
  for (const auto* goal : {&mid, &top}) {
    // The same surface 0.6 m around, and nothing to bump into up to 1.8 m above it.
    EXPECT_NEAR(*world_->SupportHeightAt(goal->x(), goal->y(), 0.6), goal->z(), kTol);
    for (double z = 0.05; z < 1.8; z += 0.25) {
      const Eigen::Vector3d p = *goal + Eigen::Vector3d(0, 0, z);
      EXPECT_FALSE(world_->InObstacle(p, 0.6)) << p.transpose();
      for (const auto& rail : world_->handrails) EXPECT_GT(rail.DistanceToAxis(p), 0.6);
    }
  }
  EXPECT_THROW(world_->Goal("goal_nowhere"), std::out_of_range);
}

TEST_F(FacilityTest, RobotGeomsAreNotPartOfTheWorld) {
  // floor, 4 walls, 5 steps, 4 rails + 4 posts, 2 platforms, 6 rungs, 6 stile/grab-rail pieces.
  EXPECT_EQ(world_->collision_geometry.size(), 32u);
  EXPECT_EQ(world_->supports.size(), 3u);
  EXPECT_EQ(world_->handrails.size(), 10u);
  EXPECT_EQ(world_->obstacles.size(), 8u);
  for (const auto& o : world_->collision_geometry) {
    const int g = mj_name2id(model_, mjOBJ_GEOM, o.name.c_str());
    ASSERT_GE(g, 0) << o.name;
    EXPECT_EQ(model_->geom_bodyid[g], 0) << o.name << " is not a world geom";
  }
}

TEST_F(FacilityTest, StandKeyframeTouchesOnlyTheFloor) {
  const int key = mj_name2id(model_, mjOBJ_KEY, "stand");
  ASSERT_GE(key, 0);
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model_), &mj_deleteData);
  mj_resetDataKeyframe(model_, data.get(), key);
  mj_forward(model_, data.get());
  const int floor = mj_name2id(model_, mjOBJ_GEOM, "floor");
  for (int c = 0; c < data->ncon; ++c) {
    const auto& con = data->contact[c];
    EXPECT_TRUE(con.geom1 == floor || con.geom2 == floor)
        << Name(model_, mjOBJ_GEOM, con.geom1) << " touches "
        << Name(model_, mjOBJ_GEOM, con.geom2);
  }
}

TEST_F(FacilityTest, StartsFileHas231StartsOnFreeGroundFloor) {
  const YAML::Node root = YAML::LoadFile(WorldPath("facility_starts.yaml"));
  EXPECT_EQ(root["world"].as<std::string>(), "worlds/facility.xml");
  const YAML::Node starts = root["starts"];
  ASSERT_TRUE(starts.IsSequence());
  ASSERT_EQ(starts.size(), 231u);
  std::set<int> ids;
  std::map<int, int> per_cell;
  std::set<std::pair<double, double>> cells;
  int in_zone = 0;
  for (const auto& s : starts) {
    const int id = s["id"].as<int>();
    const double x = s["x"].as<double>(), y = s["y"].as<double>(), yaw = s["yaw"].as<double>();
    ids.insert(id);
    ++per_cell[s["cell"].as<int>()];
    cells.insert({x, y});
    EXPECT_GE(yaw, 0.0);
    EXPECT_LT(yaw, 2 * M_PI);
    // Ground floor, and no higher surface (stairs, platforms) within 0.4 m.
    const auto height = world_->SupportHeightAt(x, y, 0.4);
    ASSERT_TRUE(height.has_value()) << "start " << id;
    EXPECT_NEAR(*height, 0.0, kTol) << "start " << id;
    for (double z = 0.05; z < 1.8; z += 0.25) {
      EXPECT_FALSE(world_->InObstacle({x, y, z}, 0.4)) << "start " << id << " z " << z;
    }
    const bool zone = world_->InCrawlZone(x, y);
    EXPECT_EQ(zone, !s["crawl_zone"].IsNull()) << "start " << id;
    in_zone += zone;
  }
  EXPECT_EQ(ids.size(), 231u);
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), 230);
  EXPECT_EQ(per_cell.size(), 77u);
  EXPECT_EQ(cells.size(), 77u);
  for (const auto& [cell, count] : per_cell) EXPECT_EQ(count, 3) << "cell " << cell;
  EXPECT_EQ(in_zone, 14 * 3);  // README: 3 patch cells + 11 band cells
}

TEST(WorldLoaderTest, EveryWorldLoadsWithFreeFloorAtTheOrigin) {
  int worlds = 0;
  for (const auto& entry : fs::directory_iterator(std::string(HMP_SOURCE_DIR) + "/worlds")) {
    if (entry.path().extension() != ".xml") continue;
    ++worlds;
    SCOPED_TRACE(entry.path().string());
    const ModelPtr model = Load(entry.path().string());
    ASSERT_NE(model, nullptr);
    EXPECT_GE(model->nuser_geom, 1);
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_CAMERA, "overview"), 0);
    WorldModel world;
    ASSERT_NO_THROW(world = LoadWorldModel(model.get())) << "LoadWorldModel failed";
    EXPECT_FALSE(world.supports.empty());
    EXPECT_FALSE(world.goals.empty());
    const auto height = world.SupportHeightAt(0.0, 0.0, 0.4);
    ASSERT_TRUE(height.has_value());
    EXPECT_NEAR(*height, 0.0, kTol);
    EXPECT_FALSE(world.InCrawlZone(0.0, 0.0));
    for (double z = 0.05; z < 1.8; z += 0.25) EXPECT_FALSE(world.InObstacle({0, 0, z}, 0.4));
    // Every robot keyframe (stand, crawl) at the origin touches nothing but the floor.
    const int floor = mj_name2id(model.get(), mjOBJ_GEOM, "floor");
    std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(model.get()),
                                                           &mj_deleteData);
    for (int key = 0; key < model->nkey; ++key) {
      mj_resetDataKeyframe(model.get(), data.get(), key);
      mj_forward(model.get(), data.get());
      for (int c = 0; c < data->ncon; ++c) {
        const auto& con = data->contact[c];
        EXPECT_TRUE(con.geom1 == floor || con.geom2 == floor)
            << "keyframe " << Name(model.get(), mjOBJ_KEY, key) << ": "
            << Name(model.get(), mjOBJ_GEOM, con.geom1) << " touches "
            << Name(model.get(), mjOBJ_GEOM, con.geom2);
      }
    }
  }
  EXPECT_EQ(worlds, 5);
}

TEST(WorldLoaderTest, SmallWorldsHaveTheirFeatures) {
  {
    const ModelPtr model = Load(WorldPath("stairs.xml"));
    ASSERT_NE(model, nullptr);
    const auto world = LoadWorldModel(model.get(), {{"goal_landing"}});
    ASSERT_EQ(world.stair_treads.size(), 5u);
    EXPECT_NEAR(world.stair_treads.front().area.center.x() -
                    world.stair_treads.front().area.half_extents.x(),
                1.0, kTol);
    EXPECT_NEAR(*world.SupportHeightAt(3.5, 0.0), 1.0, kTol);
    EXPECT_EQ(world.handrails.size(), 4u);
  }
  {
    const ModelPtr model = Load(WorldPath("ladder.xml"));
    ASSERT_NE(model, nullptr);
    const auto world = LoadWorldModel(model.get(), {{"goal_platform"}});
    const auto rungs = world.RungsSortedByHeight();
    ASSERT_EQ(rungs.size(), 7u);
    EXPECT_NEAR(rungs.front().Midpoint().z(), 0.3, kTol);
    EXPECT_NEAR(rungs.back().Midpoint().z(), *world.SupportHeightAt(2.0, 0.0), kTol);
    for (const auto& r : rungs) EXPECT_NEAR(r.Midpoint().x(), 1.0, kTol);
  }
  {
    const ModelPtr model = Load(WorldPath("crawl.xml"));
    ASSERT_NE(model, nullptr);
    const auto world = LoadWorldModel(model.get(), {{"goal_exit"}});
    EXPECT_TRUE(world.InCrawlZone(2.0, 0.0));
    EXPECT_FALSE(world.InCrawlZone(0.5, 0.0));
    // Too low to walk (1.69 m), high enough to crawl (~0.8 m).
    EXPECT_TRUE(world.InObstacle({2.0, 0.0, 1.05}));        // in the ceiling slab
    EXPECT_FALSE(world.InObstacle({2.0, 0.0, 0.85}, 0.1));  // a crawling robot's back
    EXPECT_FALSE(world.InObstacle({2.0, 0.75, 0.5}, 0.0));  // 1.6 m between the walls
    EXPECT_TRUE(world.InObstacle({2.0, 0.85, 0.5}, 0.0));
  }
}

// A bare world (no robot) around one extra geom line, to check the loader's errors.
std::string BareWorld(const std::string& extra) {
  return "<mujoco><include file=\"common/world_common.xml\"/><worldbody><geom name=\"floor\" "
         "class=\"support\" type=\"plane\" size=\"5 5 0.1\"/>" +
         extra + "</worldbody></mujoco>";
}

void ExpectLoadError(const std::string& extra, const std::string& name,
                     const std::string& message_part) {
  SCOPED_TRACE(extra);
  const ModelPtr model = LoadString(BareWorld(extra), name);
  ASSERT_NE(model, nullptr);
  try {
    LoadWorldModel(model.get());
    ADD_FAILURE() << "no WorldLoadError";
  } catch (const WorldLoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'bad'"), std::string::npos) << what;
    EXPECT_NE(what.find(message_part), std::string::npos) << what;
  }
}

TEST(WorldLoaderTest, ClearErrorsNameTheGeom) {
  ExpectLoadError("<geom name=\"bad\" class=\"rung\" type=\"box\" size=\"0.3 0.02 0.02\"/>",
                  "box_rung", "cylinder or capsule");
  ExpectLoadError("<geom name=\"bad\" class=\"obstacle\" user=\"9\" size=\"1 1 1\"/>",
                  "unknown_code", "unknown semantic code 9");
  ExpectLoadError("<geom name=\"bad\" type=\"sphere\" size=\"0.3\" pos=\"2 0 0.3\"/>", "untagged",
                  "class obstacle");
  ExpectLoadError("<geom name=\"bad\" class=\"crawl_zone\" contype=\"1\" size=\"1 1 0.01\"/>",
                  "touching_zone", "contype=0");
  ExpectLoadError("<geom name=\"bad\" class=\"stair\" euler=\"0 20 0\" size=\"1 1 0.1\"/>",
                  "tilted_stair", "tilted box");
}

TEST(WorldLoaderTest, MissingRequiredGoalIsAnError) {
  const ModelPtr model = LoadString(BareWorld("<site name=\"goal_a\" pos=\"1 0 0\"/>"), "goals");
  ASSERT_NE(model, nullptr);
  EXPECT_NO_THROW(LoadWorldModel(model.get(), {{"goal_a"}}));
  try {
    LoadWorldModel(model.get(), {{"goal_a", "goal_top"}});
    ADD_FAILURE() << "no WorldLoadError";
  } catch (const WorldLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("goal_top"), std::string::npos) << e.what();
  }
  // Decorative geoms (no contact) need no class.
  const ModelPtr deco = LoadString(
      BareWorld("<geom type=\"sphere\" size=\"0.1\" contype=\"0\" conaffinity=\"0\"/>"), "deco");
  ASSERT_NE(deco, nullptr);
  EXPECT_EQ(LoadWorldModel(deco.get()).collision_geometry.size(), 1u);
}

}  // namespace
}  // namespace hmp::sim
