// The re-anchoring pieces of controllers/quasi_static_gait: the planar anchor carries a planned
// start pose onto the measured one rigidly (headings across the +-pi seam included), in any
// fraction, and the fade reaches the identity before the last two waypoints.

#include "controllers/quasi_static_gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace hmp::controllers::gait {
namespace {

TEST(PlanarAnchorTest, MapsThePlannedPoseOntoTheMeasuredOne) {
  // Planned heading 3.1 rad, measured -3.1 rad: 0.083 rad apart across the seam, not 6.2.
  const Eigen::Vector2d planned(1.0, -0.5), measured(1.03, -0.48);
  const PlanarAnchor a = PlanarAnchor::Between(planned, 3.1, measured, -3.1);
  EXPECT_NEAR(a.yaw, 2.0 * M_PI - 6.2, 1e-12);
  EXPECT_LT((a.Apply(planned) - measured).norm(), 1e-12);
  EXPECT_NEAR(WrapAngle(a.ApplyYaw(3.1) - (-3.1)), 0.0, 1e-12);
  // Rigid: distances and relative headings of the plan are kept.
  const Eigen::Vector2d p(2.0, 0.7), q(-1.0, 1.5);
  EXPECT_NEAR((a.Apply(p) - a.Apply(q)).norm(), (p - q).norm(), 1e-12);
  EXPECT_NEAR((a.Apply(p, 0.4) - a.Apply(q, 0.4)).norm(), (p - q).norm(), 1e-12);
  // Fractions: 0 is the identity, the planned start point moves along the shift.
  EXPECT_LT((a.Apply(p, 0.0) - p).norm(), 1e-12);
  EXPECT_LT((a.Apply(planned, 0.5) - (planned + 0.5 * a.shift)).norm(), 1e-12);
  EXPECT_NEAR(a.ApplyYaw(0.2, 0.5), 0.2 + 0.5 * a.yaw, 1e-12);
}

TEST(PlanarAnchorTest, WithinNamesBothFiguresBeyondTheBounds) {
  std::string why;
  const PlanarAnchor small = PlanarAnchor::Between({0, 0}, 0.0, {0.03, 0.02}, 0.05);
  EXPECT_TRUE(small.Within(0.10, 0.1745, &why));
  EXPECT_TRUE(why.empty());
  const PlanarAnchor far = PlanarAnchor::Between({0, 0}, 0.0, {0.12, 0.0}, 0.05);
  EXPECT_FALSE(far.Within(0.10, 0.1745, &why));
  EXPECT_NE(why.find("0.12"), std::string::npos) << why;
  const PlanarAnchor turned = PlanarAnchor::Between({0, 0}, -3.0, {0, 0}, 3.0);  // 0.28 rad
  EXPECT_FALSE(turned.Within(0.10, 0.1745, &why));
}

TEST(AnchorFadeTest, FallsToZeroBeforeTheLastTwoWaypoints) {
  EXPECT_DOUBLE_EQ(AnchorFade(0, 20, 6), 1.0);
  EXPECT_DOUBLE_EQ(AnchorFade(3, 20, 6), 0.5);
  EXPECT_DOUBLE_EQ(AnchorFade(6, 20, 6), 0.0);
  EXPECT_DOUBLE_EQ(AnchorFade(19, 20, 6), 0.0);
  // Short paths fade faster: done at waypoint count - 2, the last two are where planned.
  EXPECT_DOUBLE_EQ(AnchorFade(0, 5, 6), 1.0);
  EXPECT_DOUBLE_EQ(AnchorFade(3, 5, 6), 0.0);
  EXPECT_DOUBLE_EQ(AnchorFade(4, 5, 6), 0.0);
  // One or two waypoints: only waypoint 0 is anchored.
  EXPECT_DOUBLE_EQ(AnchorFade(0, 2, 6), 1.0);
  EXPECT_DOUBLE_EQ(AnchorFade(1, 2, 6), 0.0);
  EXPECT_DOUBLE_EQ(AnchorFade(0, 1, 6), 1.0);
}

}  // namespace
}  // namespace hmp::controllers::gait
