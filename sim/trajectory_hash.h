#pragma once
// A fingerprint of a run: 64-bit FNV-1a over the raw bytes of a state vector (qpos) sampled at
// every control tick. Two runs have the same hash only if every sample is bit-identical (a sign
// of zero or the last bit of a double counts), so it shows determinism across runs, processes
// and worker threads.

#include <cstdint>
#include <string>

namespace hmp::sim {

class TrajectoryHash {
 public:
  // Adds one sample of n doubles.
  void Add(const double* values, int n);
  std::uint64_t value() const { return hash_; }
  int samples() const { return samples_; }
  std::string Hex() const;  // 16 lower-case hex digits

 private:
  std::uint64_t hash_ = 14695981039346656037ull;  // FNV-1a 64 offset basis
  int samples_ = 0;
};

}  // namespace hmp::sim
