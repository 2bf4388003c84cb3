#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "planner/search/indexed_heap.h"

namespace hmp::planner {
namespace {

// Random inserts, decreases, removals and pops against a std::set of (key, tie, handle).
TEST(IndexedHeapTest, MatchesOrderedSetUnderRandomOperations) {
  constexpr int kHandles = 200;
  std::mt19937 rng(7);
  std::vector<int> positions(kHandles, IndexedHeap::kNotInHeap);
  IndexedHeap heap(&positions);
  std::set<std::tuple<double, double, int>> reference;
  std::vector<std::pair<double, double>> current(kHandles);
  std::uniform_int_distribution<int> handle_dist(0, kHandles - 1);
  std::uniform_int_distribution<int> op_dist(0, 3);
  std::uniform_int_distribution<int> key_dist(0, 50);  // small range: many equal keys
  for (int step = 0; step < 20000; ++step) {
    const int handle = handle_dist(rng);
    const int op = op_dist(rng);
    if (op <= 1) {
      double key = key_dist(rng);
      const double tie = key_dist(rng);
      if (heap.Contains(handle)) {
        // Only decreases are allowed.
        const auto [old_key, old_tie] = current[handle];
        if (key > old_key || (key == old_key && tie > old_tie)) continue;
        reference.erase({old_key, old_tie, handle});
      }
      heap.InsertOrDecrease(handle, handle, key, tie);
      reference.insert({key, tie, handle});
      current[handle] = {key, tie};
    } else if (op == 2) {
      if (heap.Contains(handle)) {
        reference.erase({current[handle].first, current[handle].second, handle});
      }
      heap.Remove(handle);
    } else if (!heap.empty()) {
      const IndexedHeap::Entry top = heap.Top();
      EXPECT_EQ(top.key, std::get<0>(*reference.begin()));
      EXPECT_EQ(top.tie, std::get<1>(*reference.begin()));
      reference.erase({top.key, top.tie, top.handle});
      heap.Pop();
      EXPECT_FALSE(heap.Contains(top.handle));
    }
    ASSERT_EQ(heap.size(), reference.size());
    if (!reference.empty()) {
      ASSERT_EQ(heap.MinKey(), std::get<0>(*reference.begin()));
    }
  }
  heap.Clear();
  for (int handle = 0; handle < kHandles; ++handle) EXPECT_FALSE(heap.Contains(handle));
}

TEST(IndexedHeapTest, EmptyMinKeyIsInfinity) {
  std::vector<int> positions;
  IndexedHeap heap(&positions);
  EXPECT_TRUE(heap.empty());
  EXPECT_EQ(heap.MinKey(), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace hmp::planner
