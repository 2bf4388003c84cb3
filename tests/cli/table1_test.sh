#!/usr/bin/env bash
# `hmp bench table1` and `hmp bench merge` on a tiny sample (4 flat-world starts x goal_ahead,
# phase 1 bounded by expansions): records, determinism, --shard + merge (disjoint, complete),
# --resume after a torn line, --videos, and bad input (exit 2).
# Usage: table1_test.sh HMP_BINARY SOURCE_DIR
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/expect.sh" "$@"
cd "$SRC" || exit 2

check() {
  local what=$1
  shift
  checks=$((checks + 1))
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; failures=$((failures + 1)); fi
}

B=(bench table1 --world worlds/flat.xml --starts tests/data/table1/flat_starts.yaml
   --goals goal_ahead --max-expansions 20000 --time-limit 60 --track-time-limit 60)

# key FILE: "index start goal status plan_status hash" per record, by index.
key() {
  python3 -c '
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
for r in sorted(rows, key=lambda r: r["index"]):
    ex = r["execution"] or {}
    print(r["index"], r["start"]["id"], r["goal"], r["seed"], r["status"], r["plan"]["status"],
          r["plan"]["expansions"], ex.get("trajectory_hash"))
' "$1"
}

"$HMP" "${B[@]}" --jobs 2 --output "$TMP/all.jsonl" --json >"$TMP/summary.json" 2>"$TMP/err"
rc=$?
check "table1: exit 0 (every run succeeded; got $rc)" test $rc -eq 0
check "table1: 4 records" test "$(wc -l <"$TMP/all.jsonl")" -eq 4
check "table1: progress with rate and ETA on stderr" grep -q "runs/s.*ETA" "$TMP/err"
check "table1: record fields" python3 -c '
import json, sys
for l in open(sys.argv[1]):
    r = json.loads(l)
    for k in ("index", "shard", "batch", "start", "goal", "seed", "plan", "tracking", "execution",
              "status", "reason", "success", "planning_time", "track_time", "total_planning_time",
              "sim_time", "wall_time"):
        assert k in r, k
    assert r["plan"]["status"] == "success" and r["tracking"]["status"] == "success", r
    assert r["execution"]["success"] and r["sim_time"] > 0 and r["seed"] == 1 + r["index"], r
' "$TMP/all.jsonl"
check "table1: summary per goal" python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))["per_goal"]["goal_ahead"]
assert s["queries"] == 4 and s["overall_rate"] == 1.0 and s["execution_rate"] == 1.0, s
' "$TMP/summary.json"

# The report (tools/bench/table1_report.py, matplotlib) on these records.
REPORT=(/usr/bin/python3 tools/bench/table1_report.py)
"${REPORT[@]}" "$TMP/all.jsonl" --out "$TMP/report" >"$TMP/report.out" 2>&1
check "report: exit 0" test $? -eq 0
for f in table1.md table1.json table1.png map_goal_ahead.png times.png; do
  check "report: wrote $f" test -s "$TMP/report/$f"
done
check "report: our row (4 queries, 100% overall)" grep -q "| goal_ahead | ours | 4 | 100.0 | 100.0 |.* 100.0 |" "$TMP/report/table1.md"
check "report: numbers" python3 -c '
import json, sys
t = json.load(open(sys.argv[1]))
r = t["ours"]["goal_ahead"]
assert r["queries"] == 4 and r["overall"] == 100.0 and r["execution"] == 100.0, r
assert abs(r["total_s"] - r["plan_s"] - r["track_s"]) < 1e-9, r
assert t["paper"]["goal_top"]["overall"] == 51.52
' "$TMP/report/table1.json"
printf '{"index": 0}\n' >"$TMP/bad.jsonl"
expect_exit2 "report: not a table1 record" "not an hmp bench table1 record" "${REPORT[@]}" "$TMP/bad.jsonl" --out "$TMP/r2"
expect_exit2 "report: no such file" "no such file" "${REPORT[@]}" "$TMP/none.jsonl" --out "$TMP/r2"

# Shards: disjoint, complete, same records as the whole batch (deterministic).
"$HMP" "${B[@]}" --shard 1/2 --output "$TMP/s1.jsonl" >/dev/null 2>&1
"$HMP" "${B[@]}" --shard 2/2 --output "$TMP/s2.jsonl" >/dev/null 2>&1
check "shard 1/2: 2 records" test "$(wc -l <"$TMP/s1.jsonl")" -eq 2
"$HMP" bench merge "$TMP/s1.jsonl" "$TMP/s2.jsonl" --out "$TMP/merged.jsonl" >/dev/null 2>"$TMP/merr"
check "merge: exit 0" test $? -eq 0
key "$TMP/all.jsonl" >"$TMP/k_all"
key "$TMP/merged.jsonl" >"$TMP/k_merged"
check "merge: equal to the whole batch (plans, hashes)" cmp -s "$TMP/k_all" "$TMP/k_merged"
expect_exit2 "merge: a shard missing" "incomplete: 2 of 4" "$HMP" bench merge "$TMP/s1.jsonl" --out "$TMP/x.jsonl"
expect_exit2 "merge: overlapping shards" "overlap" "$HMP" bench merge "$TMP/s1.jsonl" "$TMP/all.jsonl" --out "$TMP/x.jsonl"
head -c 100 "$TMP/s2.jsonl" >"$TMP/torn.jsonl"
expect_exit2 "merge: a torn shard" "unfinished" "$HMP" bench merge "$TMP/s1.jsonl" "$TMP/torn.jsonl" --out "$TMP/x.jsonl"
"$HMP" "${B[@]}" --shard 1/2 --seed 5 --output "$TMP/other.jsonl" >/dev/null 2>&1
expect_exit2 "merge: shards of two batches" "another batch" "$HMP" bench merge "$TMP/other.jsonl" "$TMP/s2.jsonl" --out "$TMP/x.jsonl"

# Resume: one record kept, a torn line dropped, the rest run; every query once.
{ head -n 1 "$TMP/all.jsonl"; sed -n 2p "$TMP/all.jsonl" | head -c 150; } >"$TMP/resume.jsonl"
"$HMP" "${B[@]}" --jobs 2 --resume --output "$TMP/resume.jsonl" >/dev/null 2>"$TMP/rerr"
check "resume: exit 0" test $? -eq 0
check "resume: torn line reported" grep -q "unfinished last line" "$TMP/rerr"
check "resume: 3 runs left to do" grep -q "1 runs already" "$TMP/rerr"
key "$TMP/resume.jsonl" >"$TMP/k_resume"
check "resume: every query once, equal to the uninterrupted batch" cmp -s "$TMP/k_all" "$TMP/k_resume"
expect_exit2 "resume: a record of another batch" "another batch" "$HMP" "${B[@]}" --seed 7 --resume --output "$TMP/resume.jsonl"
expect_exit2 "resume: a record outside the shard" "not in shard" "$HMP" "${B[@]}" --shard 2/2 --resume --output "$TMP/s1.jsonl"

# Videos: the K slowest (no failures here), replayed bit-identically from the saved paths.
"$HMP" "${B[@]}" --shard 4/4 --videos 1 --video-dir "$TMP/v" --output "$TMP/v.jsonl" --json >"$TMP/vs.json" 2>/dev/null
check "videos: one recorded, same trajectory as the run" python3 -c '
import json, os, sys
v = json.load(open(sys.argv[1]))["videos"]
assert len(v) == 1 and v[0]["trajectory_hash_equal"] and v[0]["frames"] > 0, v
assert os.path.getsize(v[0]["video"]) > 1000, v
' "$TMP/vs.json"

# Bad input.
expect_exit2 "bad --shard" "expected I/N" "$HMP" "${B[@]}" --shard 3/2 --output "$TMP/x.jsonl"
expect_exit2 "bad --shard text" "expected I/N" "$HMP" "${B[@]}" --shard a/b --output "$TMP/x.jsonl"
expect_exit2 "unknown goal" "unknown goal 'goal_nowhere'" "$HMP" bench table1 --world worlds/flat.xml \
  --starts tests/data/table1/flat_starts.yaml --goals goal_nowhere --output "$TMP/x.jsonl"
expect_exit2 "missing starts file" "--starts" "$HMP" bench table1 --world worlds/flat.xml \
  --starts "$TMP/none.yaml" --goals goal_ahead --output "$TMP/x.jsonl"
echo '{"fixture": "walk_3m"}' >"$TMP/foreign.jsonl"
expect_exit2 "merge: not a table1 file" "not hmp bench table1" "$HMP" bench merge "$TMP/foreign.jsonl" --out "$TMP/x.jsonl"
expect_exit2 "merge: no such file" "no such file" "$HMP" bench merge "$TMP/nope.jsonl" --out "$TMP/x.jsonl"
check "bad input left no output file" test ! -e "$TMP/x.jsonl"

finish
