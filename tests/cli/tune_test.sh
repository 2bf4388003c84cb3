#!/usr/bin/env bash
# hmp tune and hmp config on tiny budgets: records, best.yaml, sweeps, resume, bad input.
# Usage: tune_test.sh HMP_BINARY SOURCE_DIR
source "$(dirname "$0")/expect.sh" "$1" "$2"
cd "$SRC" || exit 1

# A tiny search: 2 evaluations, 1 seed, the shortest walking fixture, 1 validation seed.
"$HMP" tune --fixtures walk_turn_90 --params walking.feedforward_scale:0.5:1.0 --optimizer grid \
  --budget 2 --seeds 1 --validation-seeds 1 --jobs 2 --output "$TMP/tune.jsonl" \
  --best "$TMP/best.yaml" >"$TMP/tune.out" 2>"$TMP/tune.err"
rc=$?
checks=$((checks + 1))
if [[ $rc -ne 0 ]]; then echo "FAIL: tiny tune: exit $rc"; cat "$TMP/tune.err"; failures=$((failures + 1)); fi
checks=$((checks + 1))
if python3 - "$TMP/tune.jsonl" <<'PY'
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
ev = [r for r in recs if r["kind"] == "evaluation"]
va = [r for r in recs if r["kind"] == "validation"]
assert [r["index"] for r in ev] == [0, 1], ev
assert [r["params"]["walking.feedforward_scale"] for r in ev] == [0.5, 1.0]
for r in ev:
    assert len(r["runs"]) == 1 and r["runs"][0]["seed"] == 1001 and r["runs"][0]["fixture"] == "walk_turn_90"
    assert r["objective"] == r["score"]["objective"]
    assert 0 <= r["objective"] - (r["score"]["runs"] - r["score"]["successes"]) < 1
assert sorted(r["label"] for r in va) == ["base", "best"]
assert all(r["seeds"] == [1] for r in va)
PY
then echo "ok: tiny tune records"; else echo "FAIL: tiny tune records"; failures=$((failures + 1)); fi
expect_exit 0 out "best.yaml is a valid config" "ok" "$HMP" config check "$TMP/best.yaml"
checks=$((checks + 1))
if grep -q '^\[tune\] 2/2 evaluation 1: .*ETA' "$TMP/tune.err"; then echo "ok: progress with ETA on stderr"
else echo "FAIL: no progress on stderr"; failures=$((failures + 1)); fi

# Resume: every record replayed, none evaluated again.
lines=$(wc -l <"$TMP/tune.jsonl")
expect_exit 0 err "resume replays" "resumed evaluation 1" "$HMP" tune --fixtures walk_turn_90 \
  --params walking.feedforward_scale:0.5:1.0 --optimizer grid --budget 2 --seeds 1 \
  --validation-seeds 1 --output "$TMP/tune.jsonl" --resume
checks=$((checks + 1))
if [[ $(wc -l <"$TMP/tune.jsonl") -eq $lines ]]; then echo "ok: resume adds no record"
else echo "FAIL: resume added records"; failures=$((failures + 1)); fi

# A sweep's records cover its grid: lo, middle, hi.
"$HMP" tune --fixtures walk_turn_90 --sweep joint_trajectory.error_gain:1:3:3 --seeds 1 \
  --validation-seeds 0 --output "$TMP/sweep.jsonl" >/dev/null 2>&1
checks=$((checks + 1))
if python3 - "$TMP/sweep.jsonl" <<'PY'
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
assert [r["params"]["joint_trajectory.error_gain"] for r in recs] == [1.0, 2.0, 3.0], recs
assert all(r["sweep"] == "joint_trajectory.error_gain" for r in recs)
PY
then echo "ok: sweep covers its grid"; else echo "FAIL: sweep grid"; failures=$((failures + 1)); fi

# Bad input: exit 2 with a message naming the problem.
T=(tune --fixtures walk_turn_90 --seeds 1 --validation-seeds 0 --output "$TMP/bad.jsonl")
expect_exit2 "tune unknown parameter" "walking.nope" "$HMP" "${T[@]}" --params walking.nope:0:1
expect_exit2 "tune switch parameter" "not a real number" "$HMP" "${T[@]}" --params walking.sag_feedforward:0:1
expect_exit2 "tune outside the range" "walking.feedforward_scale HI" "$HMP" "${T[@]}" --params walking.feedforward_scale:0.5:9
expect_exit2 "tune LO above HI" "LO must be below HI" "$HMP" "${T[@]}" --params walking.feedforward_scale:0.9:0.5
expect_exit2 "tune bobyqa on one parameter" "at least 2" "$HMP" "${T[@]}" --params walking.feedforward_scale:0.5:1
expect_exit2 "tune sweep without N" "section.key:LO:HI:N" "$HMP" "${T[@]}" --sweep walking.feedforward_scale:0.5:1
expect_exit2 "tune unknown fixture" "no_such_fixture" "$HMP" tune --fixtures no_such_fixture --params walking.feedforward_scale:0.5:1 --output "$TMP/bad.jsonl"
expect_exit2 "tune bad weights" "speed=1" "$HMP" "${T[@]}" --sweep walking.feedforward_scale:0.5:1:2 --weights speed=1
expect_exit2 "tune seeds overlap validation" "overlaps" "$HMP" tune --fixtures walk_turn_90 --params walking.feedforward_scale:0.5:1 --first-seed 3 --validation-seeds 5 --output "$TMP/bad.jsonl"
expect_exit2 "tune resume of another setup" "another tuning setup" "$HMP" tune --fixtures walk_turn_90 \
  --params walking.feedforward_scale:0.5:0.9 --optimizer grid --budget 2 --seeds 1 --output "$TMP/tune.jsonl" --resume

printf 'walking:\n  feedforward_scal: 0.8\n  com_kp: -1\nladdr:\n  x: 1\n' >"$TMP/bad_config.yaml"
expect_exit2 "config check unknown key" "walking.feedforward_scal" "$HMP" config check "$TMP/bad_config.yaml"
expect_exit2 "config check out of range" "walking.com_kp = -1" "$HMP" config check "$TMP/bad_config.yaml"
expect_exit2 "config check unknown section" "unknown section 'laddr'" "$HMP" config check "$TMP/bad_config.yaml"
expect_exit2 "config check names the file" "bad_config.yaml" "$HMP" config check "$TMP/bad_config.yaml"
"$HMP" config dump >"$TMP/dump.yaml"
expect_exit 0 out "config dump reads back" "ok" "$HMP" config check "$TMP/dump.yaml"
expect_exit 0 out "config dump has units and meanings" "feedforward_scale: 0.8  # [0, 1.5]" "$HMP" config dump

finish
