#include "controllers/segment_contract.h"

#include <cmath>
#include <sstream>

#include "planner/kinematics/forward_kinematics.h"

namespace hmp::controllers {
namespace {

using planner::CrawlPose;
using planner::FootstepWaypoint;
using planner::FullBodyWaypoint;
using planner::LadderGrasp;
using planner::Representation;

struct Body {
  std::array<Eigen::Vector3d, 2> soles;
  Eigen::Vector3d com;
  double tilt = 0.0;  // rad, torso z axis from vertical
};

Body BodyOf(const FullBodyWaypoint& w, const planner::RobotModel& model) {
  planner::JointVector q = planner::JointVector::Zero();
  for (int i = 0; i < kNumLimbJoints; ++i) q[i] = w.joints[i];
  planner::KinematicsData fk(model);
  planner::ForwardKinematics(model, w.root.Position(), w.root.Orientation(), q, &fk);
  Body b;
  b.soles = {fk.SolePose(Limb::kLeftLeg).translation(), fk.SolePose(Limb::kRightLeg).translation()};
  b.com = fk.com;
  b.tilt = std::acos(std::clamp(fk.RootPose().linear()(2, 2), -1.0, 1.0));
  return b;
}

ControllerResult Refuse(const std::string& message) {
  return ControllerResult::Failed(reason::kInvalidSegment, message);
}

// The walking controller keeps the pivot foot of the first footstep waypoint (re-anchored within
// kFootTolerance) and ends with both feet where the last one put them.
ControllerResult FeetMeet(const FootstepWaypoint& w, const Body& b, bool only_pivot,
                          const char* what) {
  const planner::FootPose* feet[2] = {&w.left, &w.right};
  for (int leg = 0; leg < 2; ++leg) {
    if (only_pivot && leg != static_cast<int>(w.pivot)) continue;
    const Eigen::Vector3d planned(feet[leg]->x, feet[leg]->y, feet[leg]->z);
    const double gap = (planned - b.soles[leg]).norm();
    if (gap > kFootTolerance) {
      std::ostringstream m;
      m << what << ": the " << (leg == 0 ? "left" : "right") << " sole is " << gap
        << " m from the footstep (more than " << kFootTolerance << ")";
      return Refuse(m.str());
    }
  }
  return ControllerResult::Succeeded();
}

ControllerResult OnAllFoursAt(const CrawlPose& p, const Body& b, const char* what) {
  if (b.tilt < 1.0) {
    return Refuse(std::string(what) + ": the full-body waypoint is not on all fours");
  }
  const double gap = (Eigen::Vector2d(p.x, p.y) - b.com.head<2>()).norm();
  if (gap > kComTolerance) {
    std::ostringstream m;
    m << what << ": the full-body COM is " << gap << " m from the crawl pose (more than "
      << kComTolerance << ")";
    return Refuse(m.str());
  }
  return ControllerResult::Succeeded();
}

}  // namespace

ControllerResult CheckHandOver(const planner::Segment& before, const planner::Segment& after,
                               const planner::RobotModel& model) {
  const Representation a = before.representation(), b = after.representation();
  if (a == b || before.empty() || after.empty()) return ControllerResult::Succeeded();
  const std::string pair = std::string(planner::ToString(a)) + " -> " + planner::ToString(b);
  using R = Representation;
  if ((a == R::kBiped && b == R::kCrawl) || (a == R::kCrawl && b == R::kBiped)) {
    return Refuse(pair + ": the robot must kneel down or stand up in between (a full-body "
                         "segment; `hmp plan --phase full` makes it)");
  }
  if (b == R::kLadder && a != R::kFullBody) {
    return Refuse(pair + ": mounting a ladder needs a full-body motion first");
  }
  if (a == R::kLadder && b == R::kCrawl) {
    return Refuse(pair + ": getting off a ladder onto all fours is not supported");
  }
  if (a == R::kLadder && b == R::kBiped) {
    const LadderGrasp& last = before.As<LadderGrasp>().back();
    if (last.is_hooked(Limb::kLeftLeg) || last.is_hooked(Limb::kRightLeg)) {
      return Refuse(pair + ": the last grasp still hooks a foot on the ladder (a dismount onto "
                           "the feet must come first)");
    }
    return ControllerResult::Succeeded();
  }
  if (a == R::kBiped && b == R::kFullBody) {
    return FeetMeet(before.As<FootstepWaypoint>().back(),
                    BodyOf(after.As<FullBodyWaypoint>().front(), model), false, pair.c_str());
  }
  if (a == R::kFullBody && b == R::kBiped) {
    return FeetMeet(after.As<FootstepWaypoint>().front(),
                    BodyOf(before.As<FullBodyWaypoint>().back(), model), true, pair.c_str());
  }
  if (a == R::kFullBody && b == R::kCrawl) {
    return OnAllFoursAt(after.As<CrawlPose>().front(),
                        BodyOf(before.As<FullBodyWaypoint>().back(), model), pair.c_str());
  }
  if (a == R::kCrawl && b == R::kFullBody) {
    return OnAllFoursAt(before.As<CrawlPose>().back(),
                        BodyOf(after.As<FullBodyWaypoint>().front(), model), pair.c_str());
  }
  return ControllerResult::Succeeded();
}

}  // namespace hmp::controllers
