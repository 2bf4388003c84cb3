#include "sim/trajectory_hash.h"

#include <cstdio>
#include <cstring>

namespace hmp::sim {

void TrajectoryHash::Add(const double* values, int n) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(values);
  const std::size_t size = static_cast<std::size_t>(n) * sizeof(double);
  for (std::size_t i = 0; i < size; ++i) {
    hash_ ^= bytes[i];
    hash_ *= kPrime;
  }
  ++samples_;
}

std::string TrajectoryHash::Hex() const {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
  return text;
}

}  // namespace hmp::sim
