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

# Experience graphs: a file that is missing, not JSON or not an E-graph; demonstrations that
# cannot be used.
printf '{"format": "hmp.hybrid_path"}' >"$TMP/not_egraph.json"
printf '{"chunks": [' >"$TMP/broken.json"
expect_exit2 "plan missing egraph" "cannot open" "$HMP" plan "$W" --start 0,0,0 --goal goal_mid --egraph "$TMP/missing.json"
expect_exit2 "plan egraph not JSON" "not JSON" "$HMP" plan "$W" --start 0,0,0 --goal goal_mid --egraph "$TMP/broken.json"
expect_exit2 "plan egraph of another format" "format" "$HMP" plan "$W" --start 0,0,0 --goal goal_mid --egraph "$TMP/not_egraph.json"
expect_exit2 "egraph build missing demo" "missing.json" "$HMP" egraph build "$TMP/missing.json" --out "$TMP/e.json"
expect_exit2 "egraph build demo without full-body motion" "no limb placement" \
  "$HMP" egraph build "$SRC/tests/data/paths/walk_3m.json" --out "$TMP/e.json" --source-dir "$SRC"
expect_exit2 "egraph build without --out" "out" "$HMP" egraph build "$SRC/tests/data/paths/stairs_up.json"
checks=$((checks + 1))
if [[ -e "$TMP/e.json" ]]; then
  echo "FAIL: egraph build wrote a graph from bad input"; failures=$((failures + 1))
fi

finish
