// sim/table1_bench: the batch's order and seeds, shards, and the merge's checks (no physics; the
// whole command runs in tests/cli/table1_test.sh).

#include "sim/table1_bench.h"

#include <gtest/gtest.h>

#include <set>

#include "sim/mujoco_model.h"

namespace hmp::sim {
namespace {

std::vector<PlanStart> Starts(int n) {
  std::vector<PlanStart> s(n);
  for (int i = 0; i < n; ++i) s[i].id = 10 + i, s[i].x = i;
  return s;
}

TEST(Table1Bench, QueriesAreGoalMajorWithOneSeedEach) {
  const auto q = Table1Queries(Starts(3), {"goal_mid", "goal_top"}, 5);
  ASSERT_EQ(q.size(), 6u);
  EXPECT_EQ(q[0].goal, "goal_mid");
  EXPECT_EQ(q[3].goal, "goal_top");
  EXPECT_EQ(q[4].start.id, 11);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(q[k].index, k);
    EXPECT_EQ(q[k].seed, 5u + k);
  }
}

TEST(Table1Bench, ShardsAreDisjointAndComplete) {
  for (int n = 1; n <= 5; ++n) {
    std::multiset<int> seen;
    for (int i = 1; i <= n; ++i) {
      const Shard s = Shard::Parse(std::to_string(i) + "/" + std::to_string(n));
      for (int k = 0; k < 23; ++k) {
        if (s.Contains(k)) seen.insert(k);
      }
    }
    for (int k = 0; k < 23; ++k) EXPECT_EQ(seen.count(k), 1u) << "query " << k << " of " << n;
  }
}

TEST(Table1Bench, BadShardIsInputError) {
  for (const char* bad : {"", "1", "0/2", "3/2", "a/b", "1/0", "1/2x", "-1/2", "1/-2"}) {
    EXPECT_THROW(Shard::Parse(bad), InputError) << bad;
  }
  EXPECT_EQ(Shard::Parse("2/7").ToString(), "2/7");
}

nlohmann::json Record(int index, int shards, int queries = 4) {
  const Shard s{index % shards + 1, shards};
  return {{"index", index},
          {"shard", s.ToString()},
          {"batch", {{"queries", queries}, {"world", "w"}}},
          {"start", {{"id", index}}},
          {"goal", "g"}};
}

TEST(Table1Bench, MergeJoinsShardsInQueryOrder) {
  const auto merged = MergeTable1Shards(
      {{"a", {Record(2, 2), Record(0, 2)}}, {"b", {Record(3, 2), Record(1, 2)}}});
  ASSERT_EQ(merged.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(merged[k]["index"], k);
}

TEST(Table1Bench, MergeRefusesOverlapGapsForeignBatchesAndMisplacedRecords) {
  auto expect_error = [](const std::vector<std::pair<std::string, std::vector<nlohmann::json>>>& f,
                         const std::string& fragment) {
    try {
      MergeTable1Shards(f);
      ADD_FAILURE() << "no error, expected '" << fragment << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error({{"a", {Record(0, 2), Record(2, 2)}}}, "incomplete: 2 of 4");
  expect_error({{"a", {Record(0, 2), Record(2, 2)}}, {"b", {Record(1, 2), Record(3, 2), Record(1, 2)}}},
               "overlap");
  nlohmann::json other = Record(1, 2);
  other["batch"]["world"] = "other";
  expect_error({{"a", {Record(0, 2), Record(2, 2)}}, {"b", {other}}}, "another batch");
  nlohmann::json misplaced = Record(1, 2);
  misplaced["shard"] = "1/2";
  expect_error({{"a", {misplaced}}}, "not part of shard 1/2");
  expect_error({{"a", {nlohmann::json{{"fixture", "walk_3m"}}}}}, "not hmp bench table1");
  expect_error({}, "no input");
}

TEST(Table1Bench, VideosAreTheFailedExecutionsAndTheSlowest) {
  auto rec = [](int index, bool executed, bool success, double wall) {
    nlohmann::json r = {{"index", index}, {"success", success}, {"wall_time", wall},
                        {"execution", executed ? nlohmann::json::object() : nlohmann::json()}};
    if (executed) r["path_file"] = "p.json";
    return r;
  };
  nlohmann::json refused = rec(5, true, false, 8);
  refused["execution"]["rejected"] = true;
  const auto picked = PickTable1Videos(
      {rec(0, true, true, 5), rec(1, true, false, 1), rec(2, false, false, 9), rec(3, true, true, 7),
       rec(4, true, true, 6), refused},
      2);
  std::vector<int> indices;
  for (const auto& r : picked) indices.push_back(r["index"]);
  EXPECT_EQ(indices, (std::vector<int>{1, 3, 4}));
}

}  // namespace
}  // namespace hmp::sim
