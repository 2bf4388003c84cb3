#!/usr/bin/env bash
# Determinism and resumable batches, through the CLI (issue 12 items 8 and 9):
# - `hmp execute` twice in two processes gives the same trajectory_hash (qpos at every control
#   tick), and `hmp bench-controllers` gives that same hash for that fixture and seed with
#   --jobs 1 and --jobs 2;
# - `hmp bench-controllers` and `hmp bench plan` killed (SIGKILL) mid-batch and resumed with
#   --resume end with every record exactly once, equal to an uninterrupted batch's;
# - a torn last line is dropped and rerun, a record of another batch is refused (exit 2).
# Usage: determinism_resume_test.sh HMP_BINARY SOURCE_DIR
set -u
HERE=$(cd "$(dirname "$0")" && pwd)

source "$HERE/expect.sh" "$@"
cd "$SRC" || exit 2

check() {  # check description command...: the command succeeds
  local what=$1
  shift
  checks=$((checks + 1))
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; failures=$((failures + 1)); fi
}

# key_hash FILE: "fixture seed hash" per bench-controllers record, sorted.
key_hash() {
  python3 -c '
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
for r in sorted(rows, key=lambda r: (r["fixture"], r["seed"])):
    print(r["fixture"], r["seed"], r["trajectory_hash"], r["trajectory_ticks"], r["success"])
' "$1"
}

# wait_lines FILE N PID: until FILE has N complete lines or PID has exited.
wait_lines() {
  while kill -0 "$3" 2>/dev/null; do
    [[ -f $1 && $(wc -l <"$1") -ge $2 ]] && return 0
    sleep 0.02
  done
  return 1
}

FIX=tests/data/paths/walk_turn_90.json

# --- determinism: two processes, and bench workers ---------------------------------------------
"$HMP" execute worlds/flat.xml "$FIX" --seed 2 --metrics "$TMP/m1.json" >/dev/null 2>&1
"$HMP" execute worlds/flat.xml "$FIX" --seed 2 --metrics "$TMP/m2.json" >/dev/null 2>&1
h1=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["trajectory_hash"])' "$TMP/m1.json")
h2=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["trajectory_hash"])' "$TMP/m2.json")
check "execute twice: same trajectory_hash ($h1)" test -n "$h1" -a "$h1" = "$h2"

BENCH=(bench-controllers --only walk_turn_90 --seeds 3)
"$HMP" "${BENCH[@]}" --jobs 1 --output "$TMP/ref.jsonl" >/dev/null 2>&1
"$HMP" "${BENCH[@]}" --jobs 2 --output "$TMP/jobs2.jsonl" >/dev/null 2>&1
key_hash "$TMP/ref.jsonl" >"$TMP/ref.txt"
key_hash "$TMP/jobs2.jsonl" >"$TMP/jobs2.txt"
check "bench-controllers: 3 records" test "$(wc -l <"$TMP/ref.txt")" -eq 3
check "bench-controllers --jobs 1 and --jobs 2: same hashes" cmp -s "$TMP/ref.txt" "$TMP/jobs2.txt"
check "bench-controllers seed 2 = execute --seed 2" grep -q "walk_turn_90 2 $h1 " "$TMP/ref.txt"

# --- bench-controllers: kill mid-batch, resume ------------------------------------------------
"$HMP" "${BENCH[@]}" --jobs 1 --output "$TMP/killed.jsonl" >/dev/null 2>&1 &
pid=$!
wait_lines "$TMP/killed.jsonl" 1 $pid
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
before=$(wc -l <"$TMP/killed.jsonl")
check "bench-controllers killed mid-batch ($before of 3 records)" test "$before" -ge 1 -a "$before" -lt 3
"$HMP" "${BENCH[@]}" --jobs 2 --output "$TMP/killed.jsonl" --resume >"$TMP/resume.out" 2>"$TMP/resume.err"
check "bench-controllers --resume exits 0" test $? -eq 0
key_hash "$TMP/killed.jsonl" >"$TMP/resumed.txt"
check "bench-controllers resumed: every run once, as uninterrupted" cmp -s "$TMP/ref.txt" "$TMP/resumed.txt"
check "bench-controllers resume reports the kept runs" grep -q "resuming: $before runs" "$TMP/resume.err"
check "bench-controllers resumed summary counts all 3 runs" grep -q "walk_turn_90 .* 3 " "$TMP/resume.out"

# A torn last line (killed while writing) is dropped and its run done again.
head -n 1 "$TMP/ref.jsonl" >"$TMP/torn.jsonl"
printf '{"fixture": "walk_turn_90", "seed": 2, "succ' >>"$TMP/torn.jsonl"
"$HMP" "${BENCH[@]}" --output "$TMP/torn.jsonl" --resume >/dev/null 2>"$TMP/torn.err"
key_hash "$TMP/torn.jsonl" >"$TMP/torn.txt"
check "torn last line dropped and rerun" cmp -s "$TMP/ref.txt" "$TMP/torn.txt"
check "torn last line reported" grep -q "unfinished last line" "$TMP/torn.err"

# Records of another batch are refused before anything runs.
expect_exit2 "resume with a seed outside --seeds" "not a run of this batch" \
  "$HMP" bench-controllers --only walk_turn_90 --seeds 2 --output "$TMP/ref.jsonl" --resume
cp "$TMP/ref.jsonl" "$TMP/dup.jsonl"
head -n 1 "$TMP/ref.jsonl" >>"$TMP/dup.jsonl"
expect_exit2 "resume with a run recorded twice" "twice" \
  "$HMP" "${BENCH[@]}" --output "$TMP/dup.jsonl" --resume
printf 'not json\n' >"$TMP/garbage.jsonl"
expect_exit2 "resume with a broken line" "garbage.jsonl:1" \
  "$HMP" "${BENCH[@]}" --output "$TMP/garbage.jsonl" --resume
expect_exit2 "resume without --output" "--output" "$HMP" "${BENCH[@]}" --resume

# --- bench plan: kill mid-batch, resume ---------------------------------------------------------
python3 -c '
print("starts:")
for i in range(120):
    print("  - {id: %d, x: %.2f, y: %.2f, yaw: %.3f}" % (i, -1.0 + 0.1 * (i % 20), -0.9 + 0.3 * (i // 20), 0.5 * i))
' >"$TMP/starts.yaml"
PLAN=(bench plan --world worlds/flat.xml --starts "$TMP/starts.yaml" --goals goal_ahead --jobs 1)
plan_keys() {  # goal, start id, status, expansions: what a rerun must reproduce
  python3 -c '
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
for r in sorted(rows, key=lambda r: (r["goal"], r["start"]["id"])):
    print(r["goal"], r["start"]["id"], r["status"], r["expansions"])
' "$1"
}
"$HMP" "${PLAN[@]}" --output "$TMP/plan_ref.jsonl" >/dev/null 2>&1
plan_keys "$TMP/plan_ref.jsonl" >"$TMP/plan_ref.txt"
check "bench plan: 120 records" test "$(wc -l <"$TMP/plan_ref.txt")" -eq 120
"$HMP" "${PLAN[@]}" --output "$TMP/plan_killed.jsonl" >/dev/null 2>&1 &
pid=$!
wait_lines "$TMP/plan_killed.jsonl" 10 $pid
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
before=$(wc -l <"$TMP/plan_killed.jsonl")
check "bench plan killed mid-batch ($before of 120 records)" test "$before" -ge 10 -a "$before" -lt 120
"$HMP" "${PLAN[@]}" --output "$TMP/plan_killed.jsonl" --resume --json >"$TMP/plan_resume.json" 2>"$TMP/plan_resume.err"
check "bench plan --resume exits 0" test $? -eq 0
plan_keys "$TMP/plan_killed.jsonl" >"$TMP/plan_resumed.txt"
check "bench plan resumed: every query once, as uninterrupted" cmp -s "$TMP/plan_ref.txt" "$TMP/plan_resumed.txt"
check "bench plan resumed summary counts 120 queries" \
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(not (d["queries"] == 120 and d["per_goal"]["goal_ahead"]["queries"] == 120))' "$TMP/plan_resume.json"
expect_exit2 "bench plan resume with another batch's records" "not a query of this batch" \
  "$HMP" bench plan --world worlds/flat.xml --starts "$TMP/starts.yaml" --goals goal_ahead \
  --sample 5 --output "$TMP/plan_ref.jsonl" --resume

finish
