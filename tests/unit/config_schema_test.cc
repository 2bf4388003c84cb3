// The one controller config schema and reader (controllers/config_schema.h).

#include "controllers/config_schema.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>

namespace hmp::controllers {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = std::string(::testing::TempDir()) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

bool AnyContains(const std::vector<std::string>& problems, const std::string& a,
                 const std::string& b) {
  for (const auto& p : problems) {
    if (p.find(a) != std::string::npos && p.find(b) != std::string::npos) return true;
  }
  return false;
}

TEST(ConfigSchema, EveryDefaultIsInItsRangeAndEveryNameIsUnique) {
  std::set<std::string> names;
  ControllerConfigSet defaults;
  for (const ParamInfo& p : ParamSchema()) {
    EXPECT_TRUE(names.insert(p.Name()).second) << p.Name();
    EXPECT_GT(std::string(p.meaning).size(), 3u) << p.Name();
    if (p.IsNumber()) {
      const double v = GetNumber(defaults, p.Name());
      EXPECT_GE(v, p.lo) << p.Name();
      EXPECT_LE(v, p.hi) << p.Name();
    }
  }
}

TEST(ConfigSchema, DumpReadsBackToTheSameValues) {
  ControllerConfigSet changed;
  SetNumber(&changed, "walking.feedforward_scale", 0.7123456789);
  SetNumber(&changed, "joint_trajectory.error_gain", 2.5);
  changed.servo.kp[3] = 2600;
  const std::string path = WriteFile("dump.yaml", DumpConfigYaml(changed));
  const ControllerConfigSet read = LoadConfigFile(path);
  EXPECT_EQ(DumpConfigYaml(read), DumpConfigYaml(changed));
  EXPECT_DOUBLE_EQ(read.walking.feedforward_scale, 0.7123456789);
  // The shared servo gains reach every controller that feeds forward with them.
  EXPECT_EQ(read.walking.servo_kp[3], 2600);
  EXPECT_EQ(read.crawl.servo_kp[3], 2600);
  EXPECT_EQ(read.joint_trajectory.servo_kp[3], 2600);
}

TEST(ConfigSchema, TheShippedConfigFilesAreValid) {
  for (const char* name :
       {"walking", "crawl", "ladder", "ladder_hook", "joint_trajectory", "stand"}) {
    const std::string path = std::string(HMP_SOURCE_DIR) + "/controllers/config/" + name + ".yaml";
    const ConfigReport report = CheckConfigFile(path);
    EXPECT_TRUE(report.ok()) << path << ": " << (report.ok() ? "" : report.problems.front());
  }
}

TEST(ConfigSchema, UnknownKeysAndSectionsAreNamedWithTheFile) {
  const std::string path = WriteFile("unknown.yaml",
                                     "walking:\n  feedforward_scal: 0.8\n  com_kp: 0.3\n"
                                     "crawl:\n  servo_kp: [1, 2, 3, 4, 5, 6, 7]\n"
                                     "walkng:\n  com_kp: 0.3\n");
  const ConfigReport report = CheckConfigFile(path);
  ASSERT_EQ(report.problems.size(), 3u);
  EXPECT_TRUE(AnyContains(report.problems, path, "walking.feedforward_scal"));
  EXPECT_TRUE(AnyContains(report.problems, path, "servo.kp"));  // the hint where gains went
  EXPECT_TRUE(AnyContains(report.problems, path, "unknown section 'walkng'"));
  try {
    LoadConfigFile(path);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("walking.feedforward_scal"), std::string::npos);
  }
}

TEST(ConfigSchema, OutOfRangeAndMistypedValuesAreNamed) {
  const std::string path = WriteFile("range.yaml",
                                     "walking:\n  feedforward_scale: 3\n  swing_time: .nan\n"
                                     "  sag_feedforward: maybe\n  reanchor_fade_waypoints: 2.5\n"
                                     "servo:\n  kp: [1, 2]\n"
                                     "ladder:\n  torso_up: -0.1\n");
  const ConfigReport report = CheckConfigFile(path);
  EXPECT_EQ(report.problems.size(), 5u);
  EXPECT_TRUE(AnyContains(report.problems, path, "walking.feedforward_scale = 3"));
  EXPECT_TRUE(AnyContains(report.problems, path, "walking.swing_time"));
  EXPECT_TRUE(AnyContains(report.problems, path, "walking.sag_feedforward must be true or false"));
  EXPECT_TRUE(AnyContains(report.problems, path, "walking.reanchor_fade_waypoints"));
  EXPECT_TRUE(AnyContains(report.problems, path, "servo.kp needs 7 values"));
  EXPECT_DOUBLE_EQ(report.configs.ladder.torso_up, -0.1);  // the valid value is still read
}

TEST(ConfigSchema, UnreadableFilesAndNonMapsAreOneProblem) {
  EXPECT_EQ(CheckConfigFile("/nonexistent/x.yaml").problems.size(), 1u);
  const std::string list = WriteFile("list.yaml", "- 1\n- 2\n");
  EXPECT_TRUE(AnyContains(CheckConfigFile(list).problems, list, "map of sections"));
  const std::string map_key = WriteFile("map_key.yaml", "walking:\n  {a: 1}: 2\n");
  EXPECT_EQ(CheckConfigFile(map_key).problems.size(), 1u);
  const std::string empty = WriteFile("empty.yaml", "");
  EXPECT_TRUE(CheckConfigFile(empty).ok());
}

TEST(ConfigSchema, NumbersByNameAreCheckedAndTyped) {
  ControllerConfigSet c;
  EXPECT_DOUBLE_EQ(GetNumber(c, "walking.feedforward_scale"), 0.8);
  EXPECT_THROW(GetNumber(c, "walking.nope"), std::invalid_argument);
  EXPECT_THROW(GetNumber(c, "walking.sag_feedforward"), std::invalid_argument);
  EXPECT_THROW(SetNumber(&c, "walking.feedforward_scale", 9.0), std::invalid_argument);
  SetNumber(&c, "joint_trajectory.error_gain", 1.5);
  EXPECT_DOUBLE_EQ(c.joint_trajectory.error_gain, 1.5);
}

}  // namespace
}  // namespace hmp::controllers
