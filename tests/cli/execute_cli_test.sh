#!/usr/bin/env bash
# Bad input to `hmp execute` and `hmp bench-controllers`: a message on stderr naming the problem,
# exit code 2, nothing simulated; a run in which the robot falls: exit code 1. Usage: execute_cli_test.sh HMP_BINARY SOURCE_DIR
set -u
HERE=$(cd "$(dirname "$0")" && pwd)

source "$HERE/expect.sh" "$@"
cd "$SRC" || exit 2

FIX=tests/data/paths/stand_crawl_stand.json
printf '{"format": "hmp.hybrid_path", "version": 1, "segments": [{"representation": "swim", "executable": true, "waypoints": [{}]}]}' >"$TMP/unknown.json"
printf '{"format": "hmp.hybrid_path", "version": 1, "segments": []}' >"$TMP/empty.json"
printf '{"format": "hmp.hybrid_path", "version": 1, "segments": [{"representation": "fullbody", "executable": false, "waypoints": [{"root": {"x": 0, "y": 0, "z": 0.93, "roll": 0, "pitch": 0, "yaw": 0}, "joints": [0,0,0,0,0,0,0, 0,0,0,0,0,0,0, 0,0,0,0,0,0,0, 0,0,0,0,0,0,0]}]}]}' >"$TMP/not_executable.json"
printf 'joint_trajectory:\n  no_such_key: 1\n' >"$TMP/bad_key.yaml"

expect_exit2 "execute missing world" "not found" "$HMP" execute "$TMP/missing.xml" "$FIX"
expect_exit2 "execute missing path" "cannot open" "$HMP" execute worlds/flat.xml "$TMP/missing.json"
expect_exit2 "execute unknown waypoint type" "unknown representation" "$HMP" execute worlds/flat.xml "$TMP/unknown.json"
expect_exit2 "execute empty path" "segments" "$HMP" execute worlds/flat.xml "$TMP/empty.json"
expect_exit2 "execute non-executable segment" "not executable" "$HMP" execute worlds/flat.xml "$TMP/not_executable.json"
expect_exit2 "execute bad controller config" "no_such_key" "$HMP" execute worlds/flat.xml "$FIX" --controller-config "$TMP/bad_key.yaml"
expect_exit2 "execute negative seed" "seed" "$HMP" execute worlds/flat.xml "$FIX" --seed -3
expect_exit2 "execute malformed push" "T:FX,FY,FZ:D" "$HMP" execute worlds/flat.xml "$FIX" --push 1:2:3
# A phase-1 path (biped straight into crawl) is refused before anything moves: nothing kneels.
"$HMP" plan worlds/crawl.xml --start 0,0,0 --goal goal_exit --phase low --out "$TMP/phase1.json" >/dev/null
expect_exit2 "execute phase-1 path" "kneel down or stand up" "$HMP" execute worlds/crawl.xml "$TMP/phase1.json"
# Repeated --push before the positionals: each takes one value (WORLD and PATH stay positionals).
out="$("$HMP" execute --push 1:10,0,0:0.1 --push 2:0,10,0:0.1 worlds/flat.xml tests/data/paths/walk_turn_90.json)" \
  || { echo "FAIL: execute with two --push before WORLD"; exit 1; }
[ "$(printf '%s' "$out" | grep -c '"force"')" -eq 2 ] || { echo "FAIL: two pushes not both declared"; exit 1; }
expect_exit1 "execute pushed over" '"fallen": true' "$HMP" execute worlds/flat.xml tests/data/paths/walk_3m.json --push 10:0,1000,0:0.3
expect_exit2 "execute unknown perturbation class" "accepted: none, pose" "$HMP" execute worlds/flat.xml "$FIX" --seed 1 --perturb wind
expect_exit2 "bench two push classes" "at most one" "$HMP" bench-controllers --only walk_3m --seeds 1 --perturb push50,push100
expect_exit2 "bench unknown estimator" "--estimator" "$HMP" bench-controllers --only walk_3m --seeds 1 --estimator gps
expect_exit2 "bench missing fixtures" "does not exist" "$HMP" bench-controllers --fixtures-dir "$TMP/none"

finish
