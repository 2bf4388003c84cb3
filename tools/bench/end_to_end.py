#!/usr/bin/python3
"""End to end on every world: plan (both phases), then execute in physics over perturbed seeds.

Usage: /usr/bin/python3 tools/bench/end_to_end.py [--hmp build/bin/hmp] [--seeds 20] [--jobs 2]
           [--worlds worlds/*.xml] [--turned K] [--turn-seed S] [--out end_to_end.jsonl]

For every world and every goal site it names (`hmp info --json`), `hmp plan WORLD --start 0,0,0
--goal G` plans with both phases (80 s phase 1, 180 s tracking), then `hmp execute` runs the
tracked path with --seed s for s = 1..--seeds (start pose +-2 cm / +-3 deg, friction and servo
gains perturbed). One JSON object per execution is appended to --out as it finishes (a plan
that fails gets one record with "planned": false); the table (successes per goal, failure
reasons, closest approach of a non-effector body) goes to stdout, progress with ETA to stderr.

--turned K adds, for every world, K copies turned about z and moved in the plane
(tools/worlds/transform_world.py; yaw uniform in [-180, 180) degrees, offsets uniform in [-3, 3] m,
drawn from random.Random(--turn-seed)), each planned from the copy of (0, 0, heading 0): worlds
the planner and controllers have not been tuned on, at any position and heading. Their records
carry "transform": {"yaw_deg", "dx", "dy"} and, as "world", a label (name@yaw) instead of the
world's path; --turned 0 (default) runs the worlds as they are only.
Run from the project root.
"""
import argparse
import collections
import concurrent.futures
import glob
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time


def goals_of(hmp, world):
    out = subprocess.run([hmp, "info", world, "--json"], capture_output=True, text=True).stdout
    return json.loads(out).get("world", {}).get("goals", [])


def turned_copies(worlds, k, seed, out_dir):
    """(label, world file, start "x,y,yaw", transform) for each world and k turned copies of it."""
    rng = random.Random(seed)
    variants = []
    for n, w in enumerate(worlds):
        name = os.path.basename(w)[:-4]
        variants.append((name, w, "0,0,0", None))
        for i in range(k):
            yaw, dx, dy = rng.uniform(-180, 180), rng.uniform(-3, 3), rng.uniform(-3, 3)
            copy = os.path.join(out_dir, f"{n}_{name}_turned{i + 1}.xml")  # unique per world
            subprocess.run([sys.executable, "tools/worlds/transform_world.py", w, "--yaw",
                            str(yaw), "--dx", str(dx), "--dy", str(dy), "--out", copy], check=True,
                           stdout=subprocess.DEVNULL)
            variants.append((f"{name}@{yaw:.0f}deg", copy, f"{dx},{dy},{math.radians(yaw)}",
                             {"yaw_deg": yaw, "dx": dx, "dy": dy}))
    return variants


def plan(hmp, world, start, goal, out_dir):
    path = os.path.join(out_dir, f"{os.path.basename(world)}.{goal}.json")
    proc = subprocess.run([hmp, "plan", world, "--start", start, "--goal", goal, "--out", path,
                           "--json"], capture_output=True, text=True)
    try:
        result = json.loads(proc.stdout)
    except json.JSONDecodeError:
        result = {"status": "error", "message": proc.stderr.strip()[-200:]}
    return (path if proc.returncode == 0 else None), result


def execute(hmp, world, path, seed, out_dir):
    metrics = path + f".seed{seed}.metrics.json"
    subprocess.run([hmp, "execute", world, path, "--seed", str(seed), "--metrics", metrics],
                   capture_output=True, text=True)
    try:
        with open(metrics) as f:
            m = json.load(f)
    except (OSError, json.JSONDecodeError):
        return {"success": False, "reason": "no_metrics"}
    return {"success": bool(m.get("success")), "reason": m.get("reason", ""),
            "message": m.get("message", "")[:200], "sim_time": m.get("sim_time"),
            "wall_time": m.get("wall_time"),
            "body_clearance": m.get("clearance", {}).get("body", {}).get("distance")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--hmp", default="build/bin/hmp")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--worlds", nargs="*", default=sorted(glob.glob("worlds/*.xml")))
    ap.add_argument("--turned", type=int, default=0, help="turned and moved copies per world")
    ap.add_argument("--turn-seed", type=int, default=1)
    ap.add_argument("--out", default="end_to_end.jsonl")
    args = ap.parse_args()
    if args.seeds < 1 or args.jobs < 1 or args.turned < 0:
        sys.exit("end_to_end: --seeds and --jobs must be >= 1, --turned >= 0")
    runs = collections.defaultdict(list)
    plans = {}
    with tempfile.TemporaryDirectory() as tmp, open(args.out, "w") as out, \
            concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        variants = turned_copies(args.worlds, args.turned, args.turn_seed, tmp)
        labels = {w: (label, start, transform) for label, w, start, transform in variants}
        queries = [(w, g) for _, w, _, _ in variants for g in goals_of(args.hmp, w)]
        if not queries:
            sys.exit("end_to_end: no world with goals (run from the project root)")

        def record(w, g, **fields):
            label, _, transform = labels[w]
            r = {"world": label, "goal": g, **fields}
            if transform:
                r["transform"] = transform
            return r

        for (w, g), (path, result) in zip(queries, pool.map(
                lambda q: plan(args.hmp, q[0], labels[q[0]][1], q[1], tmp), queries)):
            plans[(w, g)] = result
            print(f"[e2e] planned {labels[w][0]} {g}: {result.get('status')}", file=sys.stderr)
            if path is None:
                out.write(json.dumps(record(w, g, planned=False, plan_status=result.get("status"),
                                            message=result.get("message", ""))) + "\n")
                out.flush()
        jobs = [(w, g, s) for (w, g), r in plans.items() if r.get("status") == "success"
                for s in range(1, args.seeds + 1)]
        start = time.time()
        futures = {pool.submit(execute, args.hmp, w,
                               os.path.join(tmp, f"{os.path.basename(w)}.{g}.json"), s, tmp): (w, g, s)
                   for w, g, s in jobs}
        for done, f in enumerate(concurrent.futures.as_completed(futures), 1):
            w, g, s = futures[f]
            r = f.result()
            runs[(w, g)].append(r)
            out.write(json.dumps(record(w, g, planned=True, seed=s,
                                        plan_time=plans[(w, g)].get("planning_time"),
                                        track_time=plans[(w, g)].get("track_time"), **r)) + "\n")
            out.flush()
            rate = done / max(time.time() - start, 1e-9)
            print(f"[e2e] {done}/{len(jobs)} executions, {rate:.2f}/s, "
                  f"ETA {(len(jobs) - done) / rate:.0f} s", file=sys.stderr)
    print(f"{'world':<24} {'goal':<14} {'plan':<16} {'executed':>9}  closest body  failures")
    for (w, g), result in plans.items():
        rs = runs.get((w, g), [])
        ok = sum(r["success"] for r in rs)
        reasons = collections.Counter(r["reason"] for r in rs if not r["success"])
        near = [r["body_clearance"] for r in rs if r.get("body_clearance") is not None]
        print(f"{labels[w][0]:<24} {g:<14} {result.get('status', '?'):<16} "
              f"{ok:>4}/{len(rs):<4}  {min(near) if near else float('nan'):>8.3f} m  "
              f"{dict(reasons) if reasons else ''}")


if __name__ == "__main__":
    main()
