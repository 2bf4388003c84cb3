// The way a moving hook takes between bars (planner/kinematics/hook_way.h), which the ladder
// controller drives and the planner's ladder tracking checks.

#include "planner/kinematics/hook_way.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hmp::planner {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond Yaw(double yaw) { return Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ())); }

void ExpectNear(const Vector3d& a, const Vector3d& b) {
  EXPECT_LT((a - b).norm(), 1e-9) << a.transpose() << " vs " << b.transpose();
}

// Rung to rung on a ladder faced along +y: up out of the rung, back off the ladder, up at that
// standoff to over the next rung, forward over it, down onto it. Each leg starts where the last
// ended.
TEST(HookWay, RungToRungGoesUpBackUpForwardDown) {
  const HookWayParams p;
  const Vector3d from(0.1, 1.0, 1.2), to(0.1, 1.0, 1.5);
  const HookWay w = PlanHookWay(from, Yaw(M_PI / 2), to, Yaw(M_PI / 2), true, Vector3d::UnitY(),
                                true, p);
  const Vector3d up(0, 0, p.clearance), back(0, -p.standoff, 0);
  ASSERT_EQ(w.lift.size(), 3u);
  ExpectNear(w.lift[1], from + up);
  ExpectNear(w.lift[2], from + up + back);
  ExpectNear(w.move.front(), w.lift.back());
  ExpectNear(w.move.back(), to + up + back);
  for (const Vector3d& m : w.move) EXPECT_NEAR(m.y(), 1.0 - p.standoff, 1e-9);
  ExpectNear(w.seat.front(), w.move.back());
  ExpectNear(w.seat[1], to + up);
  ExpectNear(w.seat.back(), to);
}

// A hook on an upright bar lies on its side: it clears the bar sideways, towards its top bar.
TEST(HookWay, AHookOnItsSideClearsItsBarSideways) {
  const HookWayParams p;
  // Facing +y, rolled about its facing so that its top bar (z axis) points to +x.
  const Quaterniond side =
      Yaw(M_PI / 2) * Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()));
  ASSERT_LT(((side * Vector3d::UnitZ()) - Vector3d::UnitX()).norm(), 1e-9);
  const Vector3d from(0.1, 1.0, 1.5), to(-0.32, 1.0, 1.8);
  const HookWay w =
      PlanHookWay(from, Yaw(M_PI / 2), to, side, true, Vector3d::UnitY(), true, p);
  ExpectNear(w.seat[1], to + Vector3d(p.clearance, 0, 0));
  ExpectNear(w.seat.front(), to + Vector3d(p.clearance, -p.standoff, 0));
}

// A foot stepping on past its rung onto the platform ahead only lifts off the rung (no back-off),
// and a move mostly sideways at one height rises over the bar ends between.
TEST(HookWay, AFootSteppingOntoThePlatformAheadDoesNotBackOff) {
  const HookWayParams p;
  const Vector3d from(0.1, 1.0, 1.5), to(0.1, 1.4, 1.53);
  const HookWay w = PlanHookWay(from, Yaw(M_PI / 2), to, Yaw(M_PI / 2), false, Vector3d::UnitY(),
                                true, p);
  ExpectNear(w.lift.back(), from + Vector3d(0, 0, p.clearance));
  double top = -1e9;
  for (const Vector3d& m : w.move) top = std::max(top, m.z());
  EXPECT_NEAR(top, std::max(from.z(), to.z()) + p.clearance + p.across_rise, 1e-9);
  // A re-seat (not a first try) backs off as any move does.
  const HookWay retry = PlanHookWay(from, Yaw(M_PI / 2), to, Yaw(M_PI / 2), false,
                                    Vector3d::UnitY(), false, p);
  ExpectNear(retry.lift.back(), from + Vector3d(0, -p.standoff, p.clearance));
}

TEST(HookWay, SamplesAPolylineAtMostAStepApartWithItsCorners) {
  const std::vector<Vector3d> line = {Vector3d::Zero(), Vector3d(0.1, 0, 0), Vector3d(0.1, 0, 0),
                                      Vector3d(0.1, 0.05, 0)};
  const std::vector<Vector3d> s = SamplePolyline(line, 0.03);
  ExpectNear(s.front(), line.front());
  ExpectNear(s.back(), line.back());
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LE((s[i] - s[i - 1]).norm(), 0.03 + 1e-12);
  bool corner = false;
  for (const Vector3d& v : s) corner = corner || (v - line[1]).norm() < 1e-12;
  EXPECT_TRUE(corner);
}

}  // namespace
}  // namespace hmp::planner
