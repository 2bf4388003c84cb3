#pragma once
// The starts file of `hmp bench plan` (worlds/facility_starts.yaml, written by
// tools/gen_facility_starts.py): a `starts:` list of {id, cell (optional, default id), x, y, yaw,
// crawl_zone (optional, null or a name)}; x, y in metres in the world frame, yaw in radians.

#include <string>
#include <vector>

namespace hmp::sim {

struct PlanStart {
  int id = 0, cell = 0;
  double x = 0, y = 0, yaw = 0;
  std::string crawl_zone;  // empty: none
};

// Parses a starts document. Throws InputError "<source>: starts[i].<field>: <problem>" for
// malformed YAML, a missing or non-numeric field, a value that is not finite, a negative id or
// cell, an id given twice (the batch's records are keyed by id) or an empty list.
std::vector<PlanStart> ParseStartsYaml(const std::string& text, const std::string& source);
std::vector<PlanStart> LoadStartsFile(const std::string& path);

}  // namespace hmp::sim
