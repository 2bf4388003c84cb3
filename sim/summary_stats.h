#pragma once
// Summary statistics of a benchmark's per-query figures (times, expansions), as every bench
// writes them: n, median, p95, mean, max. Percentiles interpolate linearly between order
// statistics.

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <vector>

namespace hmp::sim {

inline double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double idx = p * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(idx)), hi = static_cast<size_t>(std::ceil(idx));
  return v[lo] + (v[hi] - v[lo]) * (idx - lo);
}

inline nlohmann::json SummaryStats(const std::vector<double>& v) {
  if (v.empty()) return {{"n", 0}};
  return {{"n", v.size()},
          {"median", Percentile(v, 0.5)},
          {"p95", Percentile(v, 0.95)},
          {"mean", std::accumulate(v.begin(), v.end(), 0.0) / v.size()},
          {"max", *std::max_element(v.begin(), v.end())}};
}

}  // namespace hmp::sim
