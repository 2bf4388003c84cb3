#include "sim/disturbance.h"

#include <cmath>
#include <sstream>

namespace hmp::sim {

nlohmann::json Push::ToJson() const {
  return {{"time", time}, {"duration", duration}, {"force", {force.x(), force.y(), force.z()}}};
}

Push ParsePush(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    return InputError("--push '" + text + "': " + why +
                      "; expected T:FX,FY,FZ:D (s, N, s), e.g. 12.5:100,0,0:0.2");
  };
  std::istringstream in(text);
  Push push;
  char colon1 = 0, comma1 = 0, comma2 = 0, colon2 = 0;
  in >> push.time >> colon1 >> push.force.x() >> comma1 >> push.force.y() >> comma2 >>
      push.force.z() >> colon2 >> push.duration;
  if (in.fail() || colon1 != ':' || comma1 != ',' || comma2 != ',' || colon2 != ':' ||
      (in >> std::ws, !in.eof())) {
    throw fail("not of the form");
  }
  if (!std::isfinite(push.time) || !push.force.allFinite() || !std::isfinite(push.duration)) {
    throw fail("numbers must be finite");
  }
  if (push.time < 0) throw fail("the time must be >= 0");
  if (push.duration <= 0 || push.duration > 10) throw fail("the duration must be in (0, 10] s");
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
