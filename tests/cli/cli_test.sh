#!/usr/bin/env bash
# Bad input to the CLI: a message on stderr naming the problem, exit code 2, no crash.
set -u
HERE=$(cd "$(dirname "$0")" && pwd)

source "$HERE/expect.sh" "$@"

printf '<mujoco><worldbody><geom type="box" size="1 1"</worldbody></mujoco>' >"$TMP/malformed.xml"
printf 'not: [valid' >"$TMP/bad.yaml"

expect_exit2 "info missing file" "not found" "$HMP" info "$TMP/missing.xml"
expect_exit2 "info malformed xml" "malformed.xml" "$HMP" info "$TMP/malformed.xml"
expect_exit2 "sim missing file" "not found" "$HMP" sim "$TMP/missing.xml" --duration 0.1
expect_exit2 "sim malformed xml" "cannot load" "$HMP" sim "$TMP/malformed.xml" --duration 0.1
expect_exit2 "sim unknown keyframe" "unknown keyframe 'nope'" \
  "$HMP" sim "$SRC/worlds/flat.xml" --keyframe nope --duration 0.1
expect_exit2 "sim negative duration" "duration" "$HMP" sim "$SRC/worlds/flat.xml" --duration -1
expect_exit2 "sim bad controller yaml" "bad.yaml" \
  "$HMP" sim "$SRC/worlds/flat.xml" --duration 0.1 --controller-config "$TMP/bad.yaml"
expect_exit2 "render unknown camera" "no camera named" \
  "$HMP" render "$SRC/worlds/flat.xml" --out "$TMP/x.png" --camera nosuchcam
expect_exit2 "unknown subcommand" "" "$HMP" frobnicate
expect_exit2 "render without --out" "out" "$HMP" render "$SRC/worlds/flat.xml"

# Numbers that are not numbers, or far outside the world, never reach the lattice.
W="$SRC/worlds/facility.xml"
expect_exit2 "plan NaN start" "must be finite" "$HMP" plan "$W" --start nan,0,0 --goal goal_top
expect_exit2 "plan huge start" "inside the world" "$HMP" plan "$W" --start 1e300,0,0 --goal goal_top
expect_exit2 "plan infinite yaw" "must be finite" "$HMP" plan "$W" --start 0,0,inf --goal goal_top
expect_exit2 "plan far goal" "inside the world" "$HMP" plan "$W" --start 0,0,0 --goal 1e9,0,0
expect_exit2 "plan unknown phase" "phase" "$HMP" plan "$W" --start 0,0,0 --goal goal_top --phase half
expect_exit2 "plan negative tracking limit" "track-time-limit" "$HMP" plan "$W" --start 0,0,0 --goal goal_top --track-time-limit -1
expect_exit2 "plan negative time limit" "--time-limit" "$HMP" plan "$W" --start 0,0,0 --goal goal_top --time-limit -5
expect_exit2 "plan NaN time limit" "--time-limit" "$HMP" plan "$W" --start 0,0,0 --goal goal_top --time-limit nan

finish
