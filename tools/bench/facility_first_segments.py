#!/usr/bin/python3
"""Planned facility paths cut at their first mode change, executed in physics: do they touch?

Usage: /usr/bin/python3 tools/bench/facility_first_segments.py [--hmp build/bin/hmp]
           [--starts 40] [--sample-seed 1] [--start-ids 0,1,2] [--jobs 2]
           [--out first_segments.jsonl]

Draws --starts starts (seeded by --sample-seed) from worlds/facility_starts.yaml, skipping those
inside a crawl zone (or takes the starts --start-ids names, crawl-zone ones skipped), plans each to goal_mid and goal_top with `hmp plan --phase low`, keeps the plan's first
segment (the walk up to its first mode change; it must be an executable biped segment) and
executes it with `hmp execute --seed <start id>` from where the plan starts. Each execution
records whether it succeeded and the closest approach of the robot to the world that
sim/clearance_monitor measured (to class obstacle; non-effector bodies to anything). One JSON
object per run is appended to --out as it finishes; the summary (touches, clearance minimum and
5th percentile) goes to stdout, progress to stderr. Run from the project root.
"""
import argparse
import concurrent.futures
import json
import os
import random
import subprocess
import sys
import tempfile
import time

import yaml

WORLD = "worlds/facility.xml"
STARTS = "worlds/facility_starts.yaml"
GOALS = ("goal_mid", "goal_top")


def run_json(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    return proc.returncode, proc


def plan_and_execute(hmp, start, goal, tmp):
    base = {"start_id": start["id"], "start": [start["x"], start["y"], start["yaw"]], "goal": goal}
    plan_file = os.path.join(tmp, f"plan_{start['id']}_{goal}.json")
    # Phase 1 only: its first walking segment is what tracking keeps as it is, and goal_top's
    # paths do not track yet (the ladder mount), which would leave nothing to walk.
    code, proc = run_json([hmp, "plan", WORLD, "--start",
                           f"{start['x']},{start['y']},{start['yaw']}", "--goal", goal,
                           "--phase", "low", "--out", plan_file, "--json"])
    if code != 0:
        return {**base, "planned": False, "reason": "no_plan", "message": proc.stdout[-200:]}
    with open(plan_file) as f:
        path = json.load(f)
    first = path["segments"][0]
    if first["representation"] != "biped" or not first["executable"]:
        return {**base, "planned": True, "executed": False,
                "reason": f"first segment {first['representation']}"}
    # The walk alone: it ends at the first mode change, not at the goal.
    path["segments"] = [first]
    path["goal"] = ""
    path.get("planner", {}).pop("goal", None)
    cut_file = plan_file.replace(".json", "_first.json")
    with open(cut_file, "w") as f:
        json.dump(path, f)
    metrics_file = plan_file.replace(".json", "_metrics.json")
    code, proc = run_json([hmp, "execute", WORLD, cut_file, "--seed", str(start["id"]),
                           "--metrics", metrics_file])
    try:
        with open(metrics_file) as f:
            m = json.load(f)
    except (OSError, json.JSONDecodeError):
        return {**base, "planned": True, "executed": False, "reason": "no_metrics",
                "message": proc.stderr[-200:]}
    clearance = m.get("clearance", {})
    return {**base, "planned": True, "executed": True, "waypoints": len(first["waypoints"]),
            "success": bool(m.get("success")), "reason": m.get("reason", ""),
            "message": m.get("message", ""), "fallen": m.get("fallen"),
            "sim_time": m.get("sim_time"), "clearance_obstacle": clearance.get("obstacle"),
            "clearance_body": clearance.get("body")}


def percentile(values, q):
    values = sorted(values)
    if not values:
        return None
    k = (len(values) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (k - lo)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--hmp", default="build/bin/hmp")
    parser.add_argument("--starts", type=int, default=40)
    parser.add_argument("--sample-seed", type=int, default=1)
    parser.add_argument("--start-ids", default="",
                        help="comma-separated start ids instead of a sample")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default="first_segments.jsonl")
    args = parser.parse_args()

    with open(STARTS) as f:
        starts = [s for s in yaml.safe_load(f)["starts"] if s.get("crawl_zone") is None]
    if args.start_ids:
        wanted = {int(i) for i in args.start_ids.split(",")}
        sample = [s for s in starts if s["id"] in wanted]
    else:
        sample = random.Random(args.sample_seed).sample(starts, min(args.starts, len(starts)))
    jobs = [(s, g) for s in sample for g in GOALS]
    records = []
    t0 = time.time()
    with tempfile.TemporaryDirectory(prefix="first_segments_") as tmp, \
            open(args.out, "w") as out, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(plan_and_execute, args.hmp, s, g, tmp) for s, g in jobs]
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            r = future.result()
            records.append(r)
            out.write(json.dumps(r) + "\n")
            out.flush()
            rate = done / max(time.time() - t0, 1e-9)
            sys.stderr.write(f"\r{done}/{len(jobs)} runs, {rate:.2f}/s, "
                             f"ETA {(len(jobs) - done) / max(rate, 1e-9):.0f} s ")
    sys.stderr.write("\n")

    executed = [r for r in records if r.get("executed")]
    touched = [r for r in executed
               if (r["clearance_obstacle"] or {}).get("distance", 1.0) <= 0.0
               or r["reason"] == "fell" and "body_contact" in r["message"]]
    obstacle = [r["clearance_obstacle"]["distance"] for r in executed if r["clearance_obstacle"]]
    body = [r["clearance_body"]["distance"] for r in executed if r["clearance_body"]]
    ok = sum(r["success"] for r in executed)
    chosen = "given ids" if args.start_ids else f"sample seed {args.sample_seed}"
    print(f"starts: {len(sample)} ({chosen}, crawl-zone starts skipped), "
          f"runs: {len(jobs)}, planned: {sum(r['planned'] for r in records)}, "
          f"first segment walked: {len(executed)}")
    print(f"executed: {ok}/{len(executed)} succeeded; touched the world: {len(touched)}")
    if obstacle:
        print(f"closest approach to an obstacle: min {min(obstacle):.3f} m, "
              f"5th percentile {percentile(obstacle, 0.05):.3f} m (over {len(obstacle)} runs "
              f"that came within 0.5 m of one)")
    if body:
        print(f"closest approach of a non-effector body to the world: min {min(body):.3f} m, "
              f"5th percentile {percentile(body, 0.05):.3f} m")
    for r in sorted(records, key=lambda r: (r["start_id"], r["goal"])):
        if r.get("executed") and not r["success"] or r in touched:
            print(f"  start {r['start_id']} {r['goal']}: {r['reason']}: {r['message'][:160]}")
    print(f"records: {args.out}")
    return 0 if not touched and ok == len(executed) else 1


if __name__ == "__main__":
    sys.exit(main())
