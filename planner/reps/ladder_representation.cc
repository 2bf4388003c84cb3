#include "planner/reps/ladder_representation.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {
namespace {

Eigen::Quaterniond YawQuaternion(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

// Closest point on any handrail axis to p, if within `radius`.
std::optional<Eigen::Vector3d> NearestRail(const WorldModel& world, const Eigen::Vector3d& p,
                                           double radius) {
  std::optional<Eigen::Vector3d> best;
  double best_d = radius;
  for (const Bar& bar : world.handrails) {
    const Eigen::Vector3d q = bar.ClosestPointOnAxis(p);
    const double d = (q - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = q;
    }
  }
  return best;
}

}  // namespace

bool Ladder::CanDismountTop(int k) const {
  if (!top_height) return false;
  const double z = rung_mid[k].z();
  return z <= *top_height + 0.05 && z >= *top_height - 0.35;
}

std::vector<Ladder> FindLadders(const Terrain& terrain, const RobotGeometry& geometry) {
  const WorldModel& world = terrain.world();
  std::vector<Bar> rungs = world.RungsSortedByHeight();
  std::vector<bool> used(rungs.size(), false);
  std::vector<Ladder> ladders;
  for (std::size_t i = 0; i < rungs.size(); ++i) {
    if (used[i]) continue;
    std::vector<const Bar*> stack = {&rungs[i]};
    used[i] = true;
    for (std::size_t j = i + 1; j < rungs.size(); ++j) {
      if (used[j]) continue;
      const Bar& a = *stack.back();
      const Bar& b = rungs[j];
      const bool same = ((a.a - b.a).head<2>().norm() < 0.05 && (a.b - b.b).head<2>().norm() < 0.05) ||
                        ((a.a - b.b).head<2>().norm() < 0.05 && (a.b - b.a).head<2>().norm() < 0.05);
      const double dz = b.Midpoint().z() - a.Midpoint().z();
      if (same && dz > 0.05 && dz < 0.5) {
        stack.push_back(&b);
        used[j] = true;
      }
    }
    if (stack.size() < 2) continue;
    Ladder ladder;
    for (const Bar* bar : stack) ladder.rung_mid.push_back(bar->Midpoint());
    ladder.spacing = (ladder.rung_mid.back().z() - ladder.rung_mid.front().z()) /
                     static_cast<double>(stack.size() - 1);
    ladder.along = (stack.front()->b - stack.front()->a).head<2>().normalized();
    const Eigen::Vector2d normal(-ladder.along.y(), ladder.along.x());
    // Behind the ladder is the side with a platform at (about) the top rung's height.
    const Eigen::Vector3d top = ladder.rung_mid.back();
    const double top_length = stack.back()->Length();
    ladder.behind = normal;
    for (const Eigen::Vector2d& n : {normal, Eigen::Vector2d(-normal)}) {
      const Eigen::Vector2d probe = top.head<2>() + 0.5 * n;
      const auto h = world.SupportHeightAt(probe.x(), probe.y());
      if (h && std::abs(*h - top.z()) < 0.4) {
        ladder.behind = n;
        ladder.top_height = *h;
        ladder.top_stance = top.head<2>() + geometry.ladder_top_distance * n;
        break;
      }
    }
    const Eigen::Vector3d low = ladder.rung_mid.front();
    ladder.base_stance = low.head<2>() - geometry.ladder_stance_distance * ladder.behind;
    const auto base = world.SupportHeightAt(ladder.base_stance.x(), ladder.base_stance.y(), 0.0,
                                            low.z() - 0.1);
    if (base && low.z() - *base <= 0.5) ladder.base_height = *base;
    // Grasps per feet rung.
    const double yaw = ladder.heading();
    const Eigen::Vector3d along3(ladder.along.x(), ladder.along.y(), 0.0);
    // Left limbs are on the climber's left: facing `behind`, left is +90 degrees from it.
    const Eigen::Vector2d left2(-ladder.behind.y(), ladder.behind.x());
    const double left_sign = left2.dot(ladder.along) >= 0 ? 1.0 : -1.0;
    for (int k = 0; k < ladder.num_rungs(); ++k) {
      LadderGrasp g;
      const Eigen::Vector3d feet = ladder.rung_mid[k];
      g.targets[LimbIndex(Limb::kLeftLeg)].position =
          feet + left_sign * geometry.ladder_foot_spread * along3;
      g.targets[LimbIndex(Limb::kRightLeg)].position =
          feet - left_sign * geometry.ladder_foot_spread * along3;
      const int j = k + geometry.hand_rung_offset;
      bool ok = true;
      for (const auto& [limb, sign] : {std::pair{Limb::kLeftArm, left_sign},
                                       std::pair{Limb::kRightArm, -left_sign}}) {
        Eigen::Vector3d target;
        if (j < ladder.num_rungs()) {
          target = ladder.rung_mid[j] + sign * geometry.ladder_hand_spread * along3;
        } else {
          // Above the top rung the hands hold the stiles or grab rails at the rung pitch: near
          // the hand spread, or (a ladder wider than the hands' spread) beside the rung's end.
          const double z = top.z() + (j - (ladder.num_rungs() - 1)) * ladder.spacing;
          Eigen::Vector3d wanted = top + sign * geometry.ladder_hand_spread * along3;
          Eigen::Vector3d rung_end = top + sign * 0.5 * top_length * along3;
          wanted.z() = rung_end.z() = z;
          auto rail = NearestRail(world, wanted, 0.1);
          if (!rail) rail = NearestRail(world, rung_end, 0.1);
          if (!rail) {
            ok = false;
            break;
          }
          target = *rail;
        }
        g.targets[LimbIndex(limb)].position = target;
      }
      for (auto& t : g.targets) t.orientation = YawQuaternion(yaw);
      g.hooked = {true, true, true, true};
      if (ok) {
        ladder.grasps.push_back(g);
      } else {
        ladder.grasps.push_back(std::nullopt);
      }
    }
    ladders.push_back(std::move(ladder));
  }
  return ladders;
}

LadderRepresentation::LadderRepresentation(const Terrain& terrain, const RobotGeometry& geometry,
                                           const CostModel& costs)
    : terrain_(terrain), costs_(costs), ladders_(FindLadders(terrain, geometry)) {}

bool LadderRepresentation::IsValid(const LadderState& s) const {
  return s.ladder >= 0 && s.ladder < static_cast<int>(ladders_.size()) && s.rung >= 0 &&
         s.rung < ladders_[s.ladder].num_rungs() && ladders_[s.ladder].grasps[s.rung].has_value();
}

std::optional<LadderState> LadderRepresentation::Apply(const LadderState& s, int direction,
                                                       ActionKind* kind, double* cost) const {
  LadderState n{s.ladder, s.rung + direction};
  if (!IsValid(n)) return std::nullopt;
  *kind = direction > 0 ? ActionKind::kLadderUp : ActionKind::kLadderDown;
  *cost = std::max(costs_.rung_time,
                   LowerBoundTime(terrain_, costs_, Reference(s), Reference(n)));
  return n;
}

}  // namespace hmp::planner
