// The starts file of `hmp bench plan` (sim/plan_starts.h): the shipped file reads, and every
// malformed entry is an InputError naming the entry and field (the fuzz target
// tests/fuzz/fuzz_starts_yaml.cc holds the parser to the same contract on random input).

#include "sim/plan_starts.h"

#include <gtest/gtest.h>

#include "sim/mujoco_model.h"
#include "tests/support/test_paths.h"

namespace hmp::sim {
namespace {

TEST(PlanStartsTest, ReadsTheFacilityStarts) {
  const std::vector<PlanStart> starts =
      LoadStartsFile(test::SourcePath("worlds/facility_starts.yaml"));
  ASSERT_EQ(starts.size(), 231u);
  EXPECT_EQ(starts[1].id, 1);
  EXPECT_EQ(starts[1].cell, 0);
  EXPECT_DOUBLE_EQ(starts[1].x, -0.5);
  EXPECT_NEAR(starts[1].yaw, 2.0943951023931953, 1e-15);
}

TEST(PlanStartsTest, CellDefaultsToIdAndCrawlZoneIsOptional) {
  const auto starts =
      ParseStartsYaml("starts:\n  - {id: 4, x: 1, y: 2, yaw: 0.5, crawl_zone: tunnel}\n", "t");
  ASSERT_EQ(starts.size(), 1u);
  EXPECT_EQ(starts[0].cell, 4);
  EXPECT_EQ(starts[0].crawl_zone, "tunnel");
}

void ExpectRefused(const std::string& text, const std::string& needle) {
  try {
    ParseStartsYaml(text, "s.yaml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml"), std::string::npos) << e.what();
  }
}

TEST(PlanStartsTest, RefusesMalformedEntries) {
  ExpectRefused("starts: [{id: 0, x: .nan, y: 0, yaw: 0}]", "starts[0].x: not a finite number");
  ExpectRefused("starts: [{id: 0, x: 0, y: .inf, yaw: 0}]", "starts[0].y: not a finite number");
  ExpectRefused("starts: [{id: 0, x: 0, y: 0}]", "starts[0].yaw: missing required field");
  ExpectRefused("starts: [{id: 0, x: zero, y: 0, yaw: 0}]", "starts[0].x: not a number");
  ExpectRefused("starts: [{id: 0, x: [1], y: 0, yaw: 0}]", "starts[0].x: not a number");
  ExpectRefused("starts: [{id: -1, x: 0, y: 0, yaw: 0}]", "starts[0].id: negative");
  ExpectRefused("starts: [{id: 1.5, x: 0, y: 0, yaw: 0}]", "starts[0].id: not an integer");
  ExpectRefused("starts:\n - {id: 3, x: 0, y: 0, yaw: 0}\n - {id: 3, x: 1, y: 0, yaw: 0}\n",
                "starts[1].id: 3 given twice");
  ExpectRefused("starts: []", "no starts");
  ExpectRefused("starts: {id: 0}", "starts: not a list");
  ExpectRefused("starts: [7]", "starts[0]: not a map");
  ExpectRefused("goals: [a]", "needs a `starts:` list");
  ExpectRefused("starts: [", "not YAML");
  ExpectRefused("", "needs a `starts:` list");
}

}  // namespace
}  // namespace hmp::sim
