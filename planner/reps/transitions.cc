#include "planner/reps/transitions.h"

#include <algorithm>
#include <cmath>

namespace hmp::planner {

Transitions::Transitions(BipedRepresentation* biped, CrawlRepresentation* crawl,
                         LadderRepresentation* ladder, const CostModel& costs)
    : biped_(biped), crawl_(crawl), ladder_(ladder), costs_(costs) {}

bool Transitions::KneelSweepFree(const Eigen::Vector2d& mid, double yaw, double floor_z) const {
  const RobotGeometry& g = biped_->geometry();
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(g.kneel_margin);
  for (const RobotGeometry::SweepBand& band : g.kneel_sweep) {
    if (!biped_->terrain().BoxFree(mid, yaw, band.lo - grow, band.hi + grow, floor_z + band.z_lo,
                                   floor_z + band.z_hi, /*include_bars=*/true)) {
      return false;
    }
  }
  return true;
}

std::optional<CrawlState> Transitions::Kneel(const BipedState& squared, double* cost) {
  const RobotGeometry& g = crawl_->geometry();
  const double yaw = FromYawBin(squared.yaw[kLeft]);
  const Eigen::Vector2d hind = 0.5 * (g.crawl_sole[0] + g.crawl_sole[1]);  // COM frame
  const Eigen::Vector2d mid = squared.Reference().head<2>();
  const Eigen::Vector2d com = mid - Eigen::Rotation2Dd(yaw) * hind;
  auto crawl = crawl_->MakeState(com.x(), com.y(), yaw);
  if (!crawl || crawl->yaw != squared.yaw[kLeft]) return std::nullopt;
  // Kneeling happens on the face the feet stand on.
  if (std::abs(crawl_->SupportZ(*crawl) - FromCell(squared.z[kLeft])) > 0.015) return std::nullopt;
  if (!KneelSweepFree(mid, yaw, FromCell(squared.z[kLeft]))) return std::nullopt;
  *cost = std::max(costs_.kneel_time,
                   biped_->LowerBoundTime(squared.Reference(), crawl_->Reference(*crawl)));
  return crawl;
}

std::optional<BipedState> SquaredStance(BipedRepresentation* biped, const Eigen::Vector2d& mid,
                                        double yaw, bool allow_zone) {
  const double sep = biped->geometry().foot_separation;
  const Eigen::Vector2d left = mid + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0, 0.5 * sep);
  const Eigen::Vector2d right = mid - Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0, 0.5 * sep);
  FootPose l{left.x(), left.y(), 0.0, yaw}, r{right.x(), right.y(), 0.0, yaw};
  auto s = biped->MakeState(l, r, Foot::kLeft, /*free_pivot=*/true);
  if (!s || !biped->IsValid(*s, allow_zone)) return std::nullopt;
  return s;
}

std::optional<BipedState> Transitions::StandUp(const CrawlState& crawl, double* cost) {
  const RobotGeometry& g = crawl_->geometry();
  const double yaw = FromYawBin(crawl.yaw);
  const Eigen::Vector2d hind = 0.5 * (g.crawl_sole[0] + g.crawl_sole[1]);
  const Eigen::Vector2d mid =
      Eigen::Vector2d(FromCell(crawl.x), FromCell(crawl.y)) + Eigen::Rotation2Dd(yaw) * hind;
  auto s = StanceAt(mid, yaw, /*allow_zone=*/false);
  if (!s) return std::nullopt;
  if (std::abs(FromCell(s->z[kLeft]) - crawl_->SupportZ(crawl)) > 0.015) return std::nullopt;
  if (!KneelSweepFree(mid, yaw, FromCell(s->z[kLeft]))) return std::nullopt;
  *cost =
      std::max(costs_.stand_time, biped_->LowerBoundTime(crawl_->Reference(crawl), s->Reference()));
  return s;
}

std::optional<BipedState> Transitions::LadderStance(const BipedState& from, int l, double* cost) {
  const Ladder& ladder = ladder_->ladders()[l];
  if (!ladder.base_height) return std::nullopt;
  const Eigen::Vector3d ref = from.Reference();
  if (std::abs(ref.z() - *ladder.base_height) > 0.015 ||
      (ref.head<2>() - ladder.base_stance).norm() > kStanceReach) {
    return std::nullopt;
  }
  auto s = StanceAt(ladder.base_stance, ladder.heading(), false);
  if (!s) return std::nullopt;
  s->special = BipedSpecial::kLadderStance;
  s->ladder = static_cast<std::int8_t>(l);
  s->free_pivot = false;
  *cost = std::max(costs_.step_time * 2.0, biped_->LowerBoundTime(ref, s->Reference()));
  return s;
}

std::optional<CrawlState> Transitions::CrawlLadderStance(const CrawlState& from, int l,
                                                         double* cost) {
  const Ladder& ladder = ladder_->ladders()[l];
  if (!ladder.base_height) return std::nullopt;
  const Eigen::Vector3d ref = crawl_->Reference(from);
  const Eigen::Vector2d com = ladder.base_stance - 0.2 * ladder.behind;
  if (std::abs(ref.z() - *ladder.base_height) > 0.015 ||
      (ref.head<2>() - com).norm() > kStanceReach) {
    return std::nullopt;
  }
  auto s = crawl_->MakeState(com.x(), com.y(), ladder.heading());
  if (!s) return std::nullopt;
  s->special = CrawlSpecial::kLadderStance;
  s->ladder = static_cast<std::int8_t>(l);
  // The crawl shuffles its COM to the stance at crawling speed (and the anchor charges that
  // speed where only crawl poses can be, docs/planner.md "Admissibility").
  const double shift = (crawl_->Reference(*s) - ref).norm() / costs_.max_crawl_speed;
  *cost = std::max(
      {costs_.crawl_move_time * 2.0, shift, biped_->LowerBoundTime(ref, crawl_->Reference(*s))});
  return s;
}

LadderState Transitions::Mount(int l, const Eigen::Vector3d& from_reference, double* cost) const {
  LadderState s{l, 0};
  *cost =
      std::max(costs_.mount_time, biped_->LowerBoundTime(from_reference, ladder_->Reference(s)));
  return s;
}

std::optional<BipedState> Transitions::DismountTop(const LadderState& s, double* cost) {
  const Ladder& ladder = ladder_->ladders()[s.ladder];
  if (!ladder.CanDismountTop(s.rung)) return std::nullopt;
  auto b = StanceAt(ladder.top_stance, ladder.heading(), false);
  if (!b) return std::nullopt;
  *cost =
      std::max(costs_.dismount_time, biped_->LowerBoundTime(ladder_->Reference(s), b->Reference()));
  return b;
}

std::optional<BipedState> Transitions::DismountBottom(const LadderState& s, double* cost) {
  const Ladder& ladder = ladder_->ladders()[s.ladder];
  if (s.rung != 0 || !ladder.base_height) return std::nullopt;
  auto b = StanceAt(ladder.base_stance, ladder.heading(), false);
  if (!b) return std::nullopt;
  *cost =
      std::max(costs_.mount_time, biped_->LowerBoundTime(ladder_->Reference(s), b->Reference()));
  return b;
}

}  // namespace hmp::planner
