// Fuzzes the starts YAML of `hmp bench plan` (sim/plan_starts.h): a list of finite starts with
// unique ids, or an InputError.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "sim/mujoco_model.h"
#include "sim/plan_starts.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<hmp::sim::PlanStart> starts = hmp::sim::ParseStartsYaml(text, "<fuzz>");
    std::set<int> ids;
    for (const auto& s : starts) {
      if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw) || s.id < 0 ||
          !ids.insert(s.id).second) {
        hmp::fuzz::Finding("starts_yaml", "accepted a start that is not finite or unique");
      }
    }
    if (starts.empty()) hmp::fuzz::Finding("starts_yaml", "accepted an empty list");
  } catch (const hmp::sim::InputError&) {
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("starts_yaml", std::string("threw a non-InputError: ") + e.what());
  }
  return 0;
}
