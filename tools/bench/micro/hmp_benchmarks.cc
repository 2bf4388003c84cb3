// Micro-benchmarks of the planner's per-expansion work (Google Benchmark): forward kinematics,
// limb and whole-body IK, the full-body validity check (collision + stability) in the facility,
// generating the transition motions, tracking a stair flight, and phase-1 successor generation.
// Run: build/bin/hmp_benchmarks [--benchmark_filter=REGEX]; figures in docs/planner.md.

#include <benchmark/benchmark.h>

#include <string>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/adaptive/tracking.h"
#include "planner/fullbody/fullbody_representation.h"
#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/kneeling.h"
#include "planner/fullbody/quasi_static_stepping.h"
#include "planner/reps/biped_representation.h"
#include "sim/plan_query.h"

namespace hmp::planner {
namespace {

const sim::PlanningWorld& Facility() {
  static const sim::PlanningWorld world =
      sim::LoadPlanningWorld(std::string(HMP_SOURCE_DIR) + "/worlds/facility.xml", HMP_SOURCE_DIR);
  return world;
}
const RobotModel& Robot() { return *Facility().robot; }

std::pair<Eigen::Isometry3d, Eigen::Isometry3d> Feet() {
  return StanceSoles({0.0, 0.0}, 0.0, 0.0, RobotGeometry{}.foot_separation);
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Keyframe k = StandKeyframe();
  KinematicsData fk(Robot());
  for (auto _ : state) {
    ForwardKinematics(Robot(), k.root, k.q, &fk);
    benchmark::DoNotOptimize(fk.com);
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_LimbIkSolePose(benchmark::State& state) {
  const Keyframe k = StandKeyframe();
  const Eigen::Isometry3d target = LimbFk(Robot(), Limb::kLeftLeg, LimbSegment(k.q, Limb::kLeftLeg));
  Eigen::Isometry3d moved = target;
  moved.translation() += Eigen::Vector3d(0.05, 0.02, 0.04);
  for (auto _ : state) {
    benchmark::DoNotOptimize(SolveLimbPose(Robot(), Limb::kLeftLeg, moved, LimbJoints::Zero()));
  }
}
BENCHMARK(BM_LimbIkSolePose);

void BM_LimbIkHookPosition(benchmark::State& state) {
  const Eigen::Vector3d target(0.35, 0.25, 0.3);  // an arm reaching forward and up, torso frame
  for (auto _ : state) {
    benchmark::DoNotOptimize(SolveLimbPosition(Robot(), Limb::kLeftArm, target, LimbJoints::Zero()));
  }
}
BENCHMARK(BM_LimbIkHookPosition);

void BM_WholeBodyIkBalanced(benchmark::State& state) {
  WholeBody body(Robot());
  const auto [l, r] = Feet();
  for (auto _ : state) benchmark::DoNotOptimize(StandPostureAt(body, l, r));
}
BENCHMARK(BM_WholeBodyIkBalanced);

void BM_FullBodyValidityCheck(benchmark::State& state) {
  WholeBody body(Robot());
  const auto [l, r] = Feet();
  const BodyPose stand = *StandPostureAt(body, l, r);
  FullBodyValidity validity(Robot(), Facility().world);
  for (auto _ : state) benchmark::DoNotOptimize(validity.Check(stand, LimbContacts::Feet()));
}
BENCHMARK(BM_FullBodyValidityCheck);

// The full-body representation's successors from standing at the facility's origin, one
// primitive type at a time (arg: 0 joint, 1 effector, 2 root, 3 adaptive with a step target
// 0.2 m ahead for the right foot), each validity-checked at its end and along the move.
void BM_FullBodyMoves(benchmark::State& state) {
  FullBodyOptions o;
  o.joints = state.range(0) == 0;
  o.effectors = state.range(0) == 1;
  o.roots = state.range(0) == 2;
  o.adaptive = state.range(0) == 3;
  FullBodyRepresentation rep(Robot(), Facility().world, {}, o);
  const auto [l, r] = Feet();
  const FullBodyState stand{*StandPostureAt(rep.body(), l, r), LimbContacts::Feet()};
  Eigen::Isometry3d target = r;
  target.translation().x() += 0.2;
  rep.SetTargets({{Limb::kRightLeg, target}});
  std::size_t moves = 0;
  for (auto _ : state) moves = rep.Moves(stand).size();
  state.counters["moves"] = static_cast<double>(moves);
}
BENCHMARK(BM_FullBodyMoves)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_KneelDownMotion(benchmark::State& state) {
  WholeBody body(Robot());
  const auto [l, r] = Feet();
  for (auto _ : state) benchmark::DoNotOptimize(KneelDown(body, l, r, KneelParameters{}));
}
BENCHMARK(BM_KneelDownMotion);

void BM_QuasiStaticStep(benchmark::State& state) {
  WholeBody body(Robot());
  const auto [l, r] = Feet();
  const BodyPose stand = *StandPostureAt(body, l, r);
  Eigen::Isometry3d target = l;
  target.translation() += Eigen::Vector3d(0.3, 0.0, 0.17);
  for (auto _ : state) {
    QuasiStaticStepper stepper(body, stand, l, r, SteppingParameters{});
    benchmark::DoNotOptimize(stepper.Step(0, target));
  }
}
BENCHMARK(BM_QuasiStaticStep);

// Tracking of a phase-1 path from the facility's start to goal_mid (kneel, stand up, a stair
// flight): the whole of phase 2 for one query.
void BM_TrackFacilityGoalMid(benchmark::State& state) {
  static const PlanResult plan = [] {
    PlanQuery q;
    q.goal_name = "goal_mid";
    return Plan(Facility().world, &Robot(), q);
  }();
  for (auto _ : state) benchmark::DoNotOptimize(TrackPath(plan.path, Facility().world, Robot()));
}
BENCHMARK(BM_TrackFacilityGoalMid)->Unit(benchmark::kMillisecond);

// Phase 1: all 15 biped primitives applied to one stance in the open (foothold checks, body
// boxes), with a fresh foothold cache each time.
void BM_BipedSuccessors(benchmark::State& state) {
  const Terrain terrain(Facility().world);
  const RobotGeometry geometry = RobotGeometry::FromRobot(Robot());
  for (auto _ : state) {
    BipedRepresentation biped(terrain, geometry, CostModel{});
    auto s = biped.MakeState({0.0, 0.11, 0.0, 0.0}, {0.0, -0.11, 0.0, 0.0}, Foot::kLeft, true);
    ActionKind kind;
    double cost;
    int n = 0;
    for (const BipedPrimitive& p : BipedRepresentation::Primitives()) {
      n += biped.Apply(*s, 0, p, &kind, &cost).has_value();
    }
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_BipedSuccessors);

}  // namespace
}  // namespace hmp::planner

BENCHMARK_MAIN();
