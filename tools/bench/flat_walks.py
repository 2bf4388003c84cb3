#!/usr/bin/python3
"""Benchmark planner-made flat walks: plan, then execute in physics over perturbed seeds.

Usage: /usr/bin/python3 tools/bench/flat_walks.py [--hmp build/bin/hmp] [--goals 24]
           [--seeds 5] [--goal-seed 1] [--jobs 2] [--out flat_walks.jsonl]

From the origin facing +x (the stand keyframe), `hmp plan worlds/flat.xml` plans to --goals goal
positions drawn from a generator seeded with --goal-seed: goal i lies in the i-th of --goals
equal sectors of direction (a uniform angle inside it, so every direction is covered, turn-arounds
included) at a uniform distance of 1-4 m. The CLI takes a goal position only, so the heading at
the goal is the planner's choice. Each plan is executed with `hmp execute --seed s` for
s = 1..--seeds (start pose +-2 cm / +-3 deg, friction, gains perturbed). One JSON object per
execution goes to --out (plan failures get one record with "planned": false); the summary
(successes / executions, failure reasons) is printed on stdout, progress on stderr.
Run from the project root.
"""
import argparse
import collections
import concurrent.futures
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

WORLD = "worlds/flat.xml"


def draw_goals(count, seed):
    rng = random.Random(seed)
    goals = []
    for i in range(count):
        angle = (i + rng.random()) * 2.0 * math.pi / count - math.pi
        distance = rng.uniform(1.0, 4.0)
        goals.append((round(distance * math.cos(angle), 3), round(distance * math.sin(angle), 3)))
    return goals


def plan(hmp, goal, out_dir):
    path = os.path.join(out_dir, f"plan_{goal[0]:+.3f}_{goal[1]:+.3f}.json")
    proc = subprocess.run(
        [hmp, "plan", WORLD, "--start", "0,0,0", "--goal", f"{goal[0]},{goal[1]},0", "--out",
         path, "--json"],
        capture_output=True, text=True)
    try:
        result = json.loads(proc.stdout)
    except json.JSONDecodeError:
        result = {"status": "error", "message": proc.stderr.strip()}
    return path if proc.returncode == 0 else None, result


def execute(hmp, path, seed, out_dir):
    metrics = os.path.join(out_dir, f"m_{os.path.basename(path)}_{seed}.json")
    proc = subprocess.run(
        [hmp, "execute", WORLD, path, "--seed", str(seed), "--metrics", metrics],
        capture_output=True, text=True)
    try:
        with open(metrics) as f:
            m = json.load(f)
    except (OSError, json.JSONDecodeError):
        m = {"success": False, "reason": "no_metrics", "message": proc.stderr.strip()[-300:]}
    return proc.returncode, m


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--hmp", default="build/bin/hmp")
    parser.add_argument("--goals", type=int, default=24)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--goal-seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default="flat_walks.jsonl")
    args = parser.parse_args()

    goals = draw_goals(args.goals, args.goal_seed)
    records = []
    start = time.time()
    with tempfile.TemporaryDirectory(prefix="flat_walks_") as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        plans = list(pool.map(lambda g: (g, *plan(args.hmp, g, tmp)), goals))
        jobs = {}
        for goal, path, result in plans:
            base = {"goal": list(goal), "distance": round(math.hypot(*goal), 3),
                    "direction_deg": round(math.degrees(math.atan2(goal[1], goal[0])), 1),
                    "plan_status": result.get("status"), "plan_cost": result.get("cost"),
                    "waypoints": sum(s.get("waypoints", 0) for s in result.get("segments", []))}
            if path is None:
                records.append({**base, "planned": False, "success": False,
                                "reason": "no_plan", "message": result.get("message", "")})
                continue
            for seed in range(1, args.seeds + 1):
                jobs[pool.submit(execute, args.hmp, path, seed, tmp)] = (base, seed)
        total = len(jobs)
        for done, future in enumerate(concurrent.futures.as_completed(jobs), 1):
            base, seed = jobs[future]
            code, m = future.result()
            records.append({**base, "planned": True, "seed": seed, "exit_code": code,
                            "success": bool(m.get("success")), "reason": m.get("reason", ""),
                            "message": m.get("message", ""), "sim_time": m.get("sim_time"),
                            "error_to_last_waypoint": m.get("error_to_last_waypoint"),
                            "realtime_factor": m.get("realtime_factor")})
            elapsed = time.time() - start
            rate = done / max(elapsed, 1e-9)
            sys.stderr.write(f"\r{done}/{total} executions, {rate:.2f}/s, "
                             f"ETA {(total - done) / max(rate, 1e-9):.0f} s ")
        sys.stderr.write("\n")

    records.sort(key=lambda r: (r["direction_deg"], r.get("seed", 0)))
    with open(args.out, "w") as f:
        for r in records:
            f.write(json.dumps(r) + "\n")
    runs = [r for r in records if r["planned"]]
    ok = sum(r["success"] for r in runs)
    reasons = collections.Counter(r["reason"] for r in records if not r["success"])
    print(f"goals: {len(goals)} (goal seed {args.goal_seed}), planned: "
          f"{sum(1 for _, p, _ in plans if p)}/{len(goals)}")
    print(f"executions: {ok}/{len(runs)} succeeded ({100.0 * ok / max(1, len(runs)):.1f}%) "
          f"over seeds 1-{args.seeds}")
    if reasons:
        print("failures: " + ", ".join(f"{k}: {v}" for k, v in sorted(reasons.items())))
        for r in records:
            if not r["success"]:
                print(f"  goal {r['goal']} seed {r.get('seed')}: {r['reason']}: {r['message']}")
    print(f"records: {args.out}")
    return 0 if ok == len(runs) and len(runs) == len(goals) * args.seeds else 1


if __name__ == "__main__":
    sys.exit(main())
