#include "sim/disturbance.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "planner/path/number_check.h"

namespace hmp::sim {

nlohmann::json Push::ToJson() const {
  return {{"time", time}, {"duration", duration}, {"force", {force.x(), force.y(), force.z()}}};
}

Push ParsePush(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    return InputError("--push '" + text + "': " + why +
                      "; expected T:FX,FY,FZ:D (s, N, s), e.g. 12.5:100,0,0:0.2");
  };
  // T:FX,FY,FZ:D, each number through the one checker (planner/path/number_check.h).
  std::vector<std::string> fields;
  std::string field;
  for (const char c : text) {
    if (c == ':' || c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      field += c;
    }
  }
  fields.push_back(field);
  const size_t first_colon = text.find(':');
  const size_t last_colon = text.rfind(':');
  if (fields.size() != 5 || first_colon == std::string::npos || first_colon == last_colon ||
      std::count(text.begin(), text.end(), ':') != 2 ||
      std::count(text.begin(), text.end(), ',') != 2 ||
      text.find(',') < first_colon || text.rfind(',') > last_colon) {
    throw fail("not of the form");
  }
  Push push;
  try {
    push.time = ParseChecked(fields[0], 0.0, 1e6, "time T (numbers must be finite)", "s");
    for (int k = 0; k < 3; ++k) {
      push.force[k] =
          ParseChecked(fields[1 + k], -5000.0, 5000.0, "force (numbers must be finite)", "N");
    }
    push.duration = ParseChecked(fields[4], 0.0, 10.0, "duration D (numbers must be finite)", "s");
  } catch (const NumberRangeError& e) {
    throw fail(e.what());
  }
  if (push.duration <= 0) throw fail("the duration must be in (0, 10] s");
  if (push.force.norm() > 5000) throw fail("the force must be at most 5000 N");
  return push;
}

void ApplyPushes(const std::vector<Push>& pushes, Simulation* sim) {
  if (pushes.empty()) return;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const Push& p : pushes) {
    if (sim->time() >= p.time && sim->time() < p.time + p.duration) total += p.force;
  }
  double* wrench = sim->data()->xfrc_applied + 6 * sim->robot().root_body;
  for (int i = 0; i < 3; ++i) {
    wrench[i] = total[i];
    wrench[3 + i] = 0.0;
  }
}

}  // namespace hmp::sim
