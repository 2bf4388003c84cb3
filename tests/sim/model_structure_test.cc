// The MHI humanoid model: degrees of freedom, limb structure, mass, height, actuators, keyframes.

#include <gtest/gtest.h>

#include <cmath>

#include "planner/path/robot_layout.h"
#include "sim/model_info.h"
#include "sim/simulation.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

class ModelStructure : public ::testing::Test {
 protected:
  Simulation sim_ = Simulation::FromFile(test::SourcePath("models/mhi_humanoid.xml"));
  const mjModel* m() const { return sim_.model(); }
};

TEST_F(ModelStructure, HasTheDegreesOfFreedomOfTheRobot) {
  EXPECT_EQ(m()->nq, 37);  // 7 free root + 28 limb joints + 2 head joints
  EXPECT_EQ(m()->nv, 36);
  EXPECT_EQ(m()->nu, kNumActuatedJoints);
  EXPECT_EQ(6 + kNumLimbJoints, 34);  // the paper's planned dimensions
}

TEST_F(ModelStructure, EveryLimbIsTheSameSevenJointChainEndingInSoleAndHook) {
  const RobotIndex& index = sim_.robot();
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    int parent_body = index.root_body;
    for (int j = 0; j < kJointsPerLimb; ++j) {
      const int joint = index.joint[l * kJointsPerLimb + j];
      const int body = m()->jnt_bodyid[joint];
      EXPECT_EQ(m()->body_parentid[body], parent_body) << LimbJointName(limb, j);
      EXPECT_EQ(m()->jnt_type[joint], mjJNT_HINGE);
      // Same axis, range and servo as the same joint of the left leg: four identical limbs.
      const int ref = index.joint[j];
      for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m()->jnt_axis[3 * joint + k], m()->jnt_axis[3 * ref + k]);
      EXPECT_DOUBLE_EQ(m()->jnt_range[2 * joint], m()->jnt_range[2 * ref]);
      EXPECT_DOUBLE_EQ(m()->jnt_range[2 * joint + 1], m()->jnt_range[2 * ref + 1]);
      EXPECT_DOUBLE_EQ(m()->body_mass[body], m()->body_mass[m()->jnt_bodyid[ref]]);
      const int act = index.actuator[l * kJointsPerLimb + j];
      EXPECT_EQ(m()->actuator_trnid[2 * act], joint);
      EXPECT_GT(m()->actuator_forcerange[2 * act + 1], 0.0);
      parent_body = body;
    }
    EXPECT_EQ(m()->site_bodyid[index.sole_site[l]], parent_body);
    EXPECT_EQ(m()->site_bodyid[index.hook_site[l]], parent_body);
  }
}

TEST_F(ModelStructure, MatchesThePublicMassAndHeight) {
  const nlohmann::json info = ModelInfo(test::SourcePath("models/mhi_humanoid.xml"));
  EXPECT_NEAR(info["mass"].get<double>(), 150.0, 1.0);
  EXPECT_NEAR(info["standing_height"].get<double>(), 1.69, 0.01);
}

TEST_F(ModelStructure, VisualAndCollisionGeomsAreSeparate) {
  for (int g = 0; g < m()->ngeom; ++g) {
    const bool collides = m()->geom_contype[g] != 0 || m()->geom_conaffinity[g] != 0;
    EXPECT_EQ(m()->geom_group[g], collides ? 3 : 1) << "geom " << g;
  }
}

TEST_F(ModelStructure, KeyframesPutTheSolesFlatOnTheFloor) {
  for (const char* key : {"stand", "crawl"}) {
    sim_.ResetToKeyframe(key);
    const int feet = std::string(key) == "stand" ? 2 : 4;
    for (int l = 0; l < feet; ++l) {
      const int site = sim_.robot().sole_site[l];
      EXPECT_NEAR(sim_.data()->site_xpos[3 * site + 2], 0.0, 1e-6) << key << " limb " << l;
      EXPECT_NEAR(sim_.data()->site_xmat[9 * site + 8], 1.0, 1e-9) << key << ": sole not level";
    }
  }
}

TEST_F(ModelStructure, UnknownKeyframeIsAClearError) {
  try {
    sim_.ResetToKeyframe("handstand");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown keyframe 'handstand'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("stand"), std::string::npos);
  }
}

TEST(ModelLoading, MissingAndMalformedFilesAreClearErrors) {
  EXPECT_THROW(LoadModel("/nonexistent/robot.xml"), InputError);
  EXPECT_THROW(LoadModelFromString("<mujoco><worldbody><geom type=\"box\"</worldbody>"), InputError);
  try {
    LoadModelFromString("<mujoco><worldbody><body><joint type=\"slide\"/><geom size=\"-1\"/>"
                        "</body></worldbody></mujoco>",
                        "bad_geom.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_geom.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hmp::sim
