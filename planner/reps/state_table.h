#pragma once
// Open-addressing hash tables for the graph's hot lookups (state -> id, foothold cache): one flat
// array of 64-bit slots, linear probing, power-of-two capacity. std::unordered_map's node
// allocations and pointer chasing were a fifth of the planning time.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hmp::planner {

inline std::uint64_t MixBits(std::uint64_t x) {  // splitmix64 finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

// Index table over a caller-owned vector of states: FindOrInsert returns the index of a state
// equal to `s`, appending `s` to `states` if there is none.
template <typename State, typename Hash>
class StateIndexTable {
 public:
  StateIndexTable() : slots_(1 << 12, 0), mask_((1 << 12) - 1) {}

  std::size_t FindOrInsert(const State& s, std::vector<State>* states, bool* inserted) {
    const std::uint64_t h = MixBits(Hash()(s)) >> 32;
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      const std::uint64_t slot = slots_[i];
      if (slot == 0) {
        const std::size_t index = states->size();
        states->push_back(s);
        slots_[i] = (h << 32) | (index + 1);
        *inserted = true;
        if (2 * states->size() > slots_.size()) Grow(*states);
        return index;
      }
      if ((slot >> 32) == h) {
        const std::size_t index = (slot & 0xffffffffull) - 1;
        if ((*states)[index] == s) {
          *inserted = false;
          return index;
        }
      }
    }
  }

 private:
  void Grow(const std::vector<State>& states) {
    std::vector<std::uint64_t> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, 0);
    mask_ = slots_.size() - 1;
    for (std::uint64_t slot : old) {
      if (slot == 0) continue;
      const std::uint64_t h = slot >> 32;
      std::size_t i = h & mask_;
      while (slots_[i] != 0) i = (i + 1) & mask_;
      slots_[i] = slot;
    }
    (void)states;
  }

  std::vector<std::uint64_t> slots_;
  std::size_t mask_;
};

// Map from 64-bit keys to values stored in a vector; values are default-constructed on insert.
template <typename Value>
class FlatMap64 {
 public:
  FlatMap64() : keys_(1 << 12, 0), index_(1 << 12, 0), mask_((1 << 12) - 1) {}

  // The value of `key`, inserted if absent (*inserted says which). References stay valid until
  // the next insertion.
  Value& FindOrInsert(std::uint64_t key, bool* inserted) {
    const std::uint64_t stored = key + 1;  // 0 marks an empty slot
    for (std::size_t i = MixBits(stored) & mask_;; i = (i + 1) & mask_) {
      if (keys_[i] == stored) {
        *inserted = false;
        return values_[index_[i]];
      }
      if (keys_[i] == 0) {
        keys_[i] = stored;
        index_[i] = static_cast<std::uint32_t>(values_.size());
        values_.emplace_back();
        *inserted = true;
        if (2 * values_.size() > keys_.size()) {
          Grow();
          return values_.back();
        }
        return values_.back();
      }
    }
  }

 private:
  void Grow() {
    std::vector<std::uint64_t> old_keys;
    std::vector<std::uint32_t> old_index;
    old_keys.swap(keys_);
    old_index.swap(index_);
    keys_.assign(old_keys.size() * 2, 0);
    index_.assign(old_keys.size() * 2, 0);
    mask_ = keys_.size() - 1;
    for (std::size_t j = 0; j < old_keys.size(); ++j) {
      if (old_keys[j] == 0) continue;
      std::size_t i = MixBits(old_keys[j]) & mask_;
      while (keys_[i] != 0) i = (i + 1) & mask_;
      keys_[i] = old_keys[j];
      index_[i] = old_index[j];
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> index_;
  std::vector<Value> values_;
  std::size_t mask_;
};

}  // namespace hmp::planner
