#pragma once

// Binary min-heap with decrease-key and removal of arbitrary entries, the OPEN list of the
// searches. Each entry carries a `handle`, an index into a position array owned by the caller,
// where the heap keeps the entry's current heap index (or kNotInHeap). Several heaps can share
// one position array when their handles are disjoint, which is how MHA* keeps one slot per
// (state, queue) pair without a hash map. No allocation after the heap reached its peak size.

#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "planner/search/graph.h"

namespace hmp::planner {

class IndexedHeap {
 public:
  static constexpr int kNotInHeap = -1;

  struct Entry {
    double key;
    double tie;  // secondary key: smaller first (the searches pass h, favouring deeper states)
    StateId state;
    int handle;
  };

  explicit IndexedHeap(std::vector<int>* positions) : positions_(positions) {}

  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  double MinKey() const {
    return entries_.empty() ? std::numeric_limits<double>::infinity() : entries_[0].key;
  }
  const Entry& Top() const {
    assert(!entries_.empty());
    return entries_[0];
  }

  bool Contains(int handle) const { return (*positions_)[handle] != kNotInHeap; }

  // Inserts, or lowers the key if the handle is queued. Keys never rise in these searches (g
  // only decreases, h is fixed), so a rise is not supported.
  void InsertOrDecrease(StateId state, int handle, double key, double tie) {
    int index = (*positions_)[handle];
    if (index == kNotInHeap) {
      index = static_cast<int>(entries_.size());
      entries_.push_back(Entry{key, tie, state, handle});
    } else {
      assert(!Less(entries_[index], Entry{key, tie, state, handle}));
      entries_[index].key = key;
      entries_[index].tie = tie;
    }
    SiftUp(index);
  }

  void Pop() { RemoveAt(0); }

  void Remove(int handle) {
    const int index = (*positions_)[handle];
    if (index != kNotInHeap) RemoveAt(index);
  }

  // Empties the heap and marks every queued handle as not queued.
  void Clear() {
    for (const Entry& entry : entries_) (*positions_)[entry.handle] = kNotInHeap;
    entries_.clear();
  }

 private:
  static bool Less(const Entry& a, const Entry& b) {
    return a.key < b.key || (a.key == b.key && a.tie < b.tie);
  }

  void Place(int index, const Entry& entry) {
    entries_[index] = entry;
    (*positions_)[entry.handle] = index;
  }

  void RemoveAt(int index) {
    (*positions_)[entries_[index].handle] = kNotInHeap;
    const Entry last = entries_.back();
    entries_.pop_back();
    if (index == static_cast<int>(entries_.size())) return;
    Place(index, last);
    // The moved entry may belong above or below its new place.
    if (index > 0 && Less(last, entries_[(index - 1) / 2])) {
      SiftUp(index);
    } else {
      SiftDown(index);
    }
  }

  void SiftUp(int index) {
    const Entry entry = entries_[index];
    while (index > 0) {
      const int parent = (index - 1) / 2;
      if (!Less(entry, entries_[parent])) break;
      Place(index, entries_[parent]);
      index = parent;
    }
    Place(index, entry);
  }

  void SiftDown(int index) {
    const Entry entry = entries_[index];
    const int n = static_cast<int>(entries_.size());
    while (true) {
      int child = 2 * index + 1;
      if (child >= n) break;
      if (child + 1 < n && Less(entries_[child + 1], entries_[child])) ++child;
      if (!Less(entries_[child], entry)) break;
      Place(index, entries_[child]);
      index = child;
    }
    Place(index, entry);
  }

  std::vector<Entry> entries_;
  std::vector<int>* positions_;  // not owned
};

}  // namespace hmp::planner
