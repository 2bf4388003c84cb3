#!/usr/bin/env bash
# Numbers that are not numbers, infinities, values outside the world or outside their range,
# negative limits and counts: every subcommand refuses them where they enter (CLI options, the
# path JSON, the controller YAML configs, the starts YAML) with exit 2 and a message naming the
# option or field and the accepted range (planner/path/number_check.h is the one checker).
# Table-driven: one row per case. Usage: numeric_input_test.sh HMP_BINARY SOURCE_DIR
set -u
HERE=$(cd "$(dirname "$0")" && pwd)

source "$HERE/expect.sh" "$@"
cd "$SRC" || exit 2

W=worlds/facility.xml
F=worlds/flat.xml
FIX=tests/data/paths/walk_3m.json
# Bad files: a YAML config with a NaN, an infinity, a negative time or gain; starts outside the
# world; a path whose numbers are far outside any world.
printf 'walking:\n  swing_time: .nan\n' >"$TMP/walk_nan.yaml"
printf 'walking:\n  com_kp: -1\n' >"$TMP/walk_neg_gain.yaml"
printf 'ladder:\n  latch_timeout: .inf\n' >"$TMP/ladder_inf.yaml"
printf 'joint_trajectory:\n  min_duration: -0.5\n' >"$TMP/jt_neg.yaml"
printf 'stand:\n  max_correction: .nan\n' >"$TMP/stand_nan.yaml"
printf 'crawl:\n  body_time: -2\n' >"$TMP/crawl_neg.yaml"
printf 'starts:\n  - {id: 0, x: 1e300, y: 0, yaw: 0}\n' >"$TMP/starts_far.yaml"
printf 'starts:\n  - {id: 0, x: .nan, y: 0, yaw: 0}\n' >"$TMP/starts_nan.yaml"
printf 'starts:\n  - {id: 0, x: 0, y: 0, yaw: 1e9}\n' >"$TMP/starts_yaw.yaml"
python3 - "$FIX" "$TMP/path_far.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["segments"][0]["waypoints"][0]["left"]["x"] = 1e300
json.dump(p, open(sys.argv[2], "w"))
PY

# subcommand | what | fragment of the message (case-insensitive) | arguments
while IFS='|' read -r sub what fragment args; do
  [[ -z $sub || $sub == \#* ]] && continue
  # shellcheck disable=SC2086
  expect_exit2 "$sub: $what" "$fragment" "$HMP" $sub $args
done <<TABLE
plan|NaN start|must be finite|$W --start nan,0,0 --goal goal_top
plan|start 1e300|inside the world|$W --start 1e300,0,0 --goal goal_top
plan|infinite start y|must be finite|$W --start 0,-inf,0 --goal goal_top
plan|goal outside the world|inside the world|$W --start 0,0,0 --goal 0,1e7,0
plan|NaN goal|must be finite|$W --start 0,0,0 --goal nan,0,0
plan|negative time limit|--time-limit|$W --start 0,0,0 --goal goal_top --time-limit -5
plan|NaN time limit|finite number in [0, 1000000]|$W --start 0,0,0 --goal goal_top --time-limit nan
plan|infinite time limit|--time-limit|$W --start 0,0,0 --goal goal_top --time-limit inf
plan|NaN w1|--w1|$W --start 0,0,0 --goal goal_top --w1 nan
plan|w2 below 1|finite number in [1, 1000000]|$W --start 0,0,0 --goal goal_top --w2 0.5
plan|negative tracking limit|--track-time-limit|$W --start 0,0,0 --goal goal_top --track-time-limit -1
plan|NaN tracking limit|--track-time-limit|$W --start 0,0,0 --goal goal_top --track-time-limit nan
plan|zero plan/track iterations|--max-iterations|$W --start 0,0,0 --goal goal_top --max-iterations 0
plan|NaN replan time limit|--replan-time-limit|$W --start 0,0,0 --goal goal_top --replan-time-limit nan
plan|negative replan time limit|--replan-time-limit|$W --start 0,0,0 --goal goal_top --replan-time-limit -1
plan|NaN epsilon-e|--epsilon-e|$W --start 0,0,0 --goal goal_top --epsilon-e nan
plan|epsilon-e below 1|--epsilon-e|$W --start 0,0,0 --goal goal_top --epsilon-e 0.5
sim|NaN duration|--duration|$F --duration nan
sim|negative duration|finite number in [0, 1000000] s|$F --duration -1
sim|infinite duration|--duration|$F --duration inf
sim|NaN fps|--fps|$F --duration 0.1 --video $TMP/v.mp4 --fps nan
sim|negative width|--width|$F --duration 0.1 --video $TMP/v.mp4 --width -640
sim|NaN in stand config|stand.max_correction|$F --duration 0.1 --controller-config $TMP/stand_nan.yaml
render|negative width|--width|$F --out $TMP/x.png --width -1
render|NaN height|--height|$F --out $TMP/x.png --height nan
execute|negative seed|--seed|$F $FIX --seed -3
execute|NaN seed|--seed|$F $FIX --seed nan
execute|NaN push force|must be finite|$F $FIX --push 1:nan,0,0:0.2
execute|infinite push time|must be finite|$F $FIX --push inf:100,0,0:0.2
execute|negative push duration|duration|$F $FIX --push 1:100,0,0:-0.2
execute|huge push|5000] N|$F $FIX --push 1:1e9,0,0:0.2
execute|NaN crf|--crf|$F $FIX --video $TMP/v.mp4 --crf nan
execute|NaN fps|--fps|$F $FIX --video $TMP/v.mp4 --fps nan
execute|path outside the world|segments[0].waypoints[0].left.x = 1e+300|$F $TMP/path_far.json
execute|NaN walking time|walking.swing_time|$F $FIX --controller-config $TMP/walk_nan.yaml
execute|negative walking gain|walking.com_kp|$F $FIX --controller-config $TMP/walk_neg_gain.yaml
execute|infinite ladder timeout|ladder.latch_timeout|$F $FIX --controller-config $TMP/ladder_inf.yaml
execute|negative full-body duration|joint_trajectory.min_duration|$F $FIX --controller-config $TMP/jt_neg.yaml
execute|negative crawl time|crawl.body_time|$F $FIX --controller-config $TMP/crawl_neg.yaml
bench-controllers|zero seeds|--seeds|--seeds 0 --only walk_3m
bench-controllers|negative seeds|--seeds|--seeds -1 --only walk_3m
bench-controllers|NaN seeds|--seeds|--seeds nan --only walk_3m
bench-controllers|zero jobs|--jobs|--jobs 0 --only walk_3m
bench-controllers|NaN sensor noise|--sensor-noise|--seeds 1 --only walk_3m --estimator imu --sensor-noise nan
bench-controllers|negative sensor noise|finite number in [0, 100]|--seeds 1 --only walk_3m --estimator imu --sensor-noise -1
execute|infinite sensor noise|--sensor-noise|$F $FIX --estimator imu --sensor-noise inf
bench-controllers|NaN in controller config|walking.swing_time|--seeds 1 --only walk_3m --controller-config $TMP/walk_nan.yaml
bench plan|negative time limit|--time-limit|--starts worlds/facility_starts.yaml --output $TMP/o.jsonl --time-limit -1
bench plan|NaN time limit|--time-limit|--starts worlds/facility_starts.yaml --output $TMP/o.jsonl --time-limit nan
bench plan|negative sample|--sample|--starts worlds/facility_starts.yaml --output $TMP/o.jsonl --sample -2
bench plan|negative seed|--seed|--starts worlds/facility_starts.yaml --output $TMP/o.jsonl --seed -2
bench plan|zero jobs|--jobs|--starts worlds/facility_starts.yaml --output $TMP/o.jsonl --jobs 0
bench plan|NaN w1|--w1|--starts worlds/facility_starts.yaml --output $TMP/o.jsonl --w1 nan
bench plan|start outside the world|start id 0 x|--starts $TMP/starts_far.yaml --output $TMP/o.jsonl
bench plan|NaN start|not a finite number|--starts $TMP/starts_nan.yaml --output $TMP/o.jsonl
bench plan|start yaw out of range|start id 0 yaw|--starts $TMP/starts_yaw.yaml --output $TMP/o.jsonl
TABLE

finish
