#!/usr/bin/env bash
# `hmp run`: bad input gives a message naming the problem and exit 2 before anything moves; a
# flat-world run (sequential and interleaved, unpaced) plans, executes and reports its timing;
# a robot pushed over exits 1 and is not replanned. Usage: run_cli_test.sh HMP_BINARY SOURCE_DIR
set -u
HERE=$(cd "$(dirname "$0")" && pwd)

source "$HERE/expect.sh" "$@"
cd "$SRC" || exit 2

RUN=("$HMP" run worlds/flat.xml --pace 0)
expect_exit2 "run unknown goal" "unknown goal 'goal_nowhere'" "${RUN[@]}" --start 0,0,0 --goal goal_nowhere
expect_exit2 "run start in collision" "invalid_start" "$HMP" run worlds/crawl.xml --start 2.25,0.9,0 --goal goal_exit --pace 0
expect_exit2 "run start in collision, interleaved" "invalid_start" "$HMP" run worlds/crawl.xml --start 2.25,0.9,0 --goal goal_exit --pace 0 --interleave
expect_exit2 "run malformed start" "expected X,Y,YAW" "${RUN[@]}" --start 0,0 --goal goal_ahead
expect_exit2 "run malformed push" "T,FX,FY,FZ,D" "${RUN[@]}" --start 0,0,0 --goal goal_ahead --push 1,2,3
expect_exit2 "run negative pace" "--pace" "${RUN[@]}" --start 0,0,0 --goal goal_ahead --pace -1
expect_exit2 "run missing world" "not found" "$HMP" run "$TMP/missing.xml" --start 0,0,0 --goal goal_ahead
expect_exit 0 out "run sequential" '"time_to_first_motion"' "${RUN[@]}" --start 0,0,0 --goal goal_ahead --metrics "$TMP/seq.json"
expect_exit 0 out "run interleaved" '"mode": "interleaved"' "${RUN[@]}" --start 0,0,0 --goal goal_ahead --interleave
expect_exit1 "run pushed over, not replanned" '"replans_started": 0' "${RUN[@]}" --start 0,0,0 --goal goal_ahead --replan 3 --push 10,0,1000,0,0.3
checks=$((checks + 1))
if python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j['success'] and j['planner_time'] > 0 and j['total_time'] >= j['time_to_first_motion'] > 0 else 1)" "$TMP/seq.json"; then
  echo "ok: run metrics file"
else
  echo "FAIL: run metrics file"; cat "$TMP/seq.json"; failures=$((failures + 1))
fi

finish
