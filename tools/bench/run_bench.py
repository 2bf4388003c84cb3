#!/usr/bin/python3
"""`hmp run` on the facility: interleaved vs sequential timing, and replanning under pushes.

Usage (from the project root):
  /usr/bin/python3 tools/bench/run_bench.py interleave [--hmp build/bin/hmp] [--start-ids 15,60]
      [--goal goal_mid] [--paces 1,4] [--max-sim-time 30] [--out interleave.jsonl]
  /usr/bin/python3 tools/bench/run_bench.py replan [--hmp build/bin/hmp] [--start-id 210]
      [--runs 20] [--push-seed 10] [--force 250,320] [--window 20,90] [--replan 3]
      [--out replan.jsonl]

interleave: each start x pace x {sequential, interleaved}, one after the other (never two at once:
the figures are wall-clock times), each execution stopped after --max-sim-time simulated s (the
planner is done within seconds; the rest of the run cannot add idle time). Records
time_to_first_motion, robot_idle_time, planner_time, total_time per run.

replan: --runs pushes drawn from --push-seed (time uniform in --window s of simulated time, force
uniform in --force N, horizontal, direction uniform, 0.2 s), each run once with --replan 0 and once
with --replan N, unpaced (--pace 0: the physics waits for the planner, so the runs are
deterministic). Records success, reason, fell, replans.

One JSON object per run is appended to --out; a summary goes to stdout, progress to stderr.
"""
import argparse
import json
import math
import random
import subprocess
import sys
import tempfile
import time

import yaml

WORLD = "worlds/facility.xml"
STARTS = "worlds/facility_starts.yaml"


def starts_by_id():
    with open(STARTS) as f:
        return {s["id"]: s for s in yaml.safe_load(f)["starts"]}


def run(hmp, args):
    with tempfile.NamedTemporaryFile(suffix=".json") as m:
        proc = subprocess.run([hmp, "run", WORLD, *args, "--metrics", m.name],
                              capture_output=True, text=True)
        try:
            with open(m.name) as f:
                return proc.returncode, json.load(f)
        except (OSError, ValueError):
            return proc.returncode, {"error": proc.stderr[-500:]}


def interleave(a):
    starts = starts_by_id()
    ids = [int(i) for i in a.start_ids.split(",")]
    paces = [float(p) for p in a.paces.split(",")]
    rows = []
    for sid in ids:
        s = starts[sid]
        for pace in paces:
            for mode in ("sequential", "interleaved"):
                args = ["--start", f"{s['x']},{s['y']},{s['yaw']}", "--goal", a.goal,
                        "--pace", str(pace), "--max-sim-time", str(a.max_sim_time)]
                if mode == "interleaved":
                    args.append("--interleave")
                rc, j = run(a.hmp, args)
                row = {"start_id": sid, "goal": a.goal, "pace": pace, "mode": mode, "exit": rc}
                for k in ("time_to_first_motion", "robot_idle_time", "planner_time", "total_time",
                          "phase1_time", "tracking_time", "handover_times", "reason"):
                    row[k] = j.get(k)
                ex = j.get("execution") or {}
                row["sim_time"] = ex.get("sim_time")
                row["fallen"] = ex.get("fallen")
                rows.append(row)
                with open(a.out, "a") as f:
                    f.write(json.dumps(row) + "\n")
                print(f"start {sid} pace {pace} {mode}: first motion {row['time_to_first_motion']}"
                      f" idle {row['robot_idle_time']} planner {row['planner_time']}",
                      file=sys.stderr)
    for pace in paces:
        for mode in ("sequential", "interleaved"):
            sel = [r for r in rows if r["pace"] == pace and r["mode"] == mode
                   and r["time_to_first_motion"] is not None and r["time_to_first_motion"] >= 0]
            if not sel:
                continue
            ttfm = [r["time_to_first_motion"] for r in sel]
            idle = [r["robot_idle_time"] for r in sel]
            plan = [r["planner_time"] for r in sel]
            print(f"pace {pace:g} {mode:11s} n={len(sel)} first motion mean {sum(ttfm)/len(sel):.2f}"
                  f" max {max(ttfm):.2f} s; idle mean {sum(idle)/len(sel):.3f} max {max(idle):.3f}"
                  f" s; planner mean {sum(plan)/len(sel):.2f} s")


def replan(a):
    s = starts_by_id()[a.start_id]
    rng = random.Random(a.push_seed)
    lo, hi = (float(v) for v in a.force.split(","))
    t0, t1 = (float(v) for v in a.window.split(","))
    pushes = []
    for _ in range(a.runs):
        t, f, th = rng.uniform(t0, t1), rng.uniform(lo, hi), rng.uniform(0, 2 * math.pi)
        pushes.append(f"{t:.2f},{f * math.cos(th):.1f},{f * math.sin(th):.1f},0,0.2")
    summary = {}
    for k, push in enumerate(pushes):
        for n in (0, a.replan):
            began = time.time()
            rc, j = run(a.hmp, ["--start", f"{s['x']},{s['y']},{s['yaw']}", "--goal", a.goal,
                                "--pace", "0", "--push", push, "--replan", str(n)])
            ex = j.get("execution") or {}
            row = {"run": k, "push": push, "replan": n, "exit": rc, "success": j.get("success"),
                   "reason": j.get("reason"), "fallen": ex.get("fallen"),
                   "replans_started": j.get("replans_started"), "replans": j.get("replans"),
                   "trajectory_hash": ex.get("trajectory_hash"), "wall": time.time() - began}
            with open(a.out, "a") as f:
                f.write(json.dumps(row) + "\n")
            summary.setdefault(n, []).append(row)
            print(f"[{k + 1}/{a.runs}] push {push} replan {n}: {row['reason'] or 'success'}"
                  f" ({row['wall']:.0f} s)", file=sys.stderr)
    for n, rows in summary.items():
        ok = sum(1 for r in rows if r["success"])
        fell = sum(1 for r in rows if r["fallen"])
        started = sum(r["replans_started"] or 0 for r in rows)
        print(f"--replan {n}: {ok}/{len(rows)} succeeded, {fell} fell, {started} replans started")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    i = sub.add_parser("interleave")
    i.add_argument("--hmp", default="build/bin/hmp")
    i.add_argument("--start-ids", default="15,60,120,180,210")
    i.add_argument("--goal", default="goal_mid")
    i.add_argument("--paces", default="1,4")
    i.add_argument("--max-sim-time", type=float, default=30.0)
    i.add_argument("--out", default="interleave.jsonl")
    r = sub.add_parser("replan")
    r.add_argument("--hmp", default="build/bin/hmp")
    r.add_argument("--start-id", type=int, default=210)
    r.add_argument("--goal", default="goal_mid")
    r.add_argument("--runs", type=int, default=20)
    r.add_argument("--push-seed", type=int, default=10)
    r.add_argument("--force", default="250,320")
    r.add_argument("--window", default="20,90")
    r.add_argument("--replan", type=int, default=3)
    r.add_argument("--out", default="replan.jsonl")
    a = p.parse_args()
    interleave(a) if a.what == "interleave" else replan(a)


if __name__ == "__main__":
    main()
