#!/usr/bin/python3
"""Compare two `hmp bench plan` JSON Lines files query by query.

Usage: /usr/bin/python3 tools/bench/compare_plan_runs.py A.jsonl B.jsonl

Per goal: success in each, queries solved in one only (start ids), median planning time (wall and
thread CPU) and, over the queries both solved, the cost ratio B / A (median, range). Run from
anywhere; reads only the two files.
"""
import json
import statistics
import sys


def load(path):
    runs = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                r = json.loads(line)
                runs[(r["goal"], r["start"]["id"])] = r
    return runs


def ok(r):
    return r.get("status") == "success"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = load(sys.argv[1]), load(sys.argv[2])
    for goal in sorted({k[0] for k in a} | {k[0] for k in b}):
        ka = {k for k in a if k[0] == goal}
        kb = {k for k in b if k[0] == goal}
        sa = {k for k in ka if ok(a[k])}
        sb = {k for k in kb if ok(b[k])}
        print(f"{goal}: A {len(sa)}/{len(ka)}, B {len(sb)}/{len(kb)}")
        print(f"  solved by A only: {sorted(k[1] for k in sa - sb)}")
        print(f"  solved by B only: {sorted(k[1] for k in sb - sa)}")
        for name, runs, keys in (("A", a, ka), ("B", b, kb)):
            wall = [runs[k]["planning_time"] for k in keys]
            cpu = [runs[k].get("cpu_time", float("nan")) for k in keys]
            print(f"  {name}: median time {statistics.median(wall):.3f} s wall / "
                  f"{statistics.median(cpu):.3f} s cpu, mean {statistics.mean(wall):.3f} s, "
                  f"max {max(wall):.1f} s")
        both = sorted(sa & sb)
        if both:
            for name, runs in (("A", a), ("B", b)):
                wall = [runs[k]["planning_time"] for k in both]
                cpu = [runs[k].get("cpu_time", float("nan")) for k in both]
                exp = [runs[k]["expansions"] for k in both]
                print(f"  {name} on the {len(both)} solved by both: median {statistics.median(wall):.3f} s"
                      f" wall / {statistics.median(cpu):.3f} s cpu, mean {statistics.mean(wall):.3f}"
                      f" / {statistics.mean(cpu):.3f} s, expansions median {statistics.median(exp):.0f}"
                      f" mean {statistics.mean(exp):.0f}, cpu per expansion"
                      f" {1e6 * sum(cpu) / max(1, sum(exp)):.1f} us")
            ratio = [b[k]["cost"] / a[k]["cost"] for k in both]
            print(f"  cost B/A over {len(both)} solved by both: median {statistics.median(ratio):.2f}"
                  f", range {min(ratio):.2f}-{max(ratio):.2f}")


if __name__ == "__main__":
    main()
