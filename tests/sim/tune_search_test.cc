// The objective and the searches of hmp tune (sim/tune_objective.h, sim/tune_search.h,
// sim/controller_tuner.h parsing); no physics here (tests/cli/tune_test.sh runs it).

#include "sim/tune_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/controller_tuner.h"
#include "sim/mujoco_model.h"
#include "sim/tune_objective.h"

namespace hmp::sim {
namespace {

nlohmann::json Record(bool success, double time, double torque = 200, double error = 0.01) {
  return {{"success", success},
          {"sim_time", time},
          {"peak_joint_torque", torque},
          {"error_to_last_waypoint", error}};
}

TEST(TuneObjective, OneMoreSuccessBeatsAnySecondaryGain) {
  const ObjectiveWeights w;
  const TuneScore slow_all =
      ScoreRuns({Record(true, 1000, 5000, 1), Record(true, 1000, 5000, 1)}, w);
  const TuneScore fast_one = ScoreRuns({Record(true, 1, 1, 0), Record(false, 1)}, w);
  EXPECT_LT(slow_all.objective, fast_one.objective);
  EXPECT_LT(slow_all.objective, 1.0);
  EXPECT_GE(fast_one.objective, 1.0);
  EXPECT_EQ(slow_all.successes, 2);
  EXPECT_DOUBLE_EQ(slow_all.success_rate, 1.0);
}

TEST(TuneObjective, SecondaryTermsFollowTheirWeights) {
  ObjectiveWeights time_only{1, 0, 0};
  const double fast = ScoreRuns({Record(true, 30, 9999, 0.5)}, time_only).objective;
  const double slow = ScoreRuns({Record(true, 60, 1, 0.0)}, time_only).objective;
  EXPECT_NEAR(fast, 30.0 / 90.0, 1e-12);
  EXPECT_NEAR(slow, 0.5, 1e-12);
  const ObjectiveWeights none{0, 0, 0};
  EXPECT_EQ(ScoreRuns({Record(true, 30), Record(false, 3)}, none).objective, 1.0);
  // Without a success the secondary is its worst, still under one failure.
  const TuneScore failed = ScoreRuns({Record(false, 3)}, ObjectiveWeights{});
  EXPECT_GT(failed.objective, 1.99);
  EXPECT_LT(failed.objective, 2.0);
}

TEST(TuneObjective, WeightsParseAndRefuseBadItems) {
  const ObjectiveWeights w = ParseWeights("time=2,error=0");
  EXPECT_EQ(w.time, 2);
  EXPECT_EQ(w.torque, 1);
  EXPECT_EQ(w.error, 0);
  EXPECT_THROW(ParseWeights("speed=1"), InputError);
  EXPECT_THROW(ParseWeights("time=-1"), InputError);
  EXPECT_THROW(ParseWeights("time=nan"), InputError);
}

TEST(TuneSearch, GridVisitsEveryPointOnceInOrder) {
  std::vector<std::vector<double>> seen;
  Minimise(Optimizer::kGrid, {0.5, 0.5}, 9, [&](const std::vector<double>& x) {
    seen.push_back(x);
    return 0.0;
  });
  ASSERT_EQ(seen.size(), 9u);
  EXPECT_EQ(seen.front(), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(seen[1], (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(seen.back(), (std::vector<double>{1.0, 1.0}));
  seen.clear();
  Minimise(Optimizer::kGrid, {0.5}, 2, [&](const std::vector<double>& x) {
    seen.push_back(x);
    return 0.0;
  });
  EXPECT_EQ(seen, (std::vector<std::vector<double>>{{0.0}, {1.0}}));
}

TEST(TuneSearch, NloptOptimisersFindAQuadraticsMinimumDeterministically) {
  for (Optimizer o : {Optimizer::kBobyqa, Optimizer::kCobyla, Optimizer::kNelderMead}) {
    auto search = [&]() {
      std::vector<std::vector<double>> xs;
      double best = 1e9;
      Minimise(o, {0.5, 0.5}, 200, [&](const std::vector<double>& x) {
        xs.push_back(x);
        const double v = std::pow(x[0] - 0.3, 2) + std::pow(x[1] - 0.8, 2);
        best = std::min(best, v);
        return v;
      });
      EXPECT_LE(xs.size(), 200u) << ToString(o);
      EXPECT_LT(best, 1e-4) << ToString(o);
      return xs;
    };
    EXPECT_EQ(search(), search()) << ToString(o) << " is not deterministic";
  }
}

TEST(TuneSearch, AnObjectivesExceptionEndsTheSearchWithItsMessage) {
  int calls = 0;
  try {
    Minimise(Optimizer::kNelderMead, {0.5, 0.5}, 50, [&](const std::vector<double>&) -> double {
      if (++calls == 3) throw InputError("record 2 differs");
      return 1.0 * calls;
    });
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "record 2 differs");
  }
  EXPECT_EQ(calls, 3);
  EXPECT_THROW(Minimise(Optimizer::kBobyqa, {0.5}, 5, [](const auto&) { return 0.0; }), InputError);
  EXPECT_THROW(ParseOptimizer("simplex"), InputError);
}

TEST(TuneParams, ParseChecksNamesRangesAndForms) {
  const TuneParam p = ParseTuneParam("walking.feedforward_scale:0.5:1.0");
  EXPECT_EQ(p.name, "walking.feedforward_scale");
  EXPECT_EQ(p.lo, 0.5);
  EXPECT_EQ(p.hi, 1.0);
  EXPECT_THROW(ParseTuneParam("walking.feedforward_scale:0.5"), InputError);
  EXPECT_THROW(ParseTuneParam("walking.nope:0:1"), InputError);
  EXPECT_THROW(ParseTuneParam("walking.reanchor_fade_waypoints:1:3"), InputError);  // a count
  EXPECT_THROW(ParseTuneParam("walking.feedforward_scale:0.5:2"), InputError);  // range [0, 1.5]
  EXPECT_THROW(ParseTuneParam("walking.feedforward_scale:1:1"), InputError);
  const SweepSpec s = ParseSweep("joint_trajectory.error_gain:1:3:5");
  EXPECT_EQ(s.points, 5);
  EXPECT_THROW(ParseSweep("joint_trajectory.error_gain:1:3:2.5"), InputError);
  EXPECT_THROW(ParseSweep("joint_trajectory.error_gain:1:3:0"), InputError);
  EXPECT_EQ(Linspace(3), (std::vector<double>{0.0, 0.5, 1.0}));
}

}  // namespace
}  // namespace hmp::sim
