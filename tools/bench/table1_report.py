#!/usr/bin/env python3
"""Table I report from `hmp bench table1` records (JSON Lines, one shard or merged).

    /usr/bin/python3 tools/bench/table1_report.py runs.jsonl --out DIR

writes into DIR:
  table1.md    our row beside the paper's, per goal: plan %, track %, plan s, track s,
               overall %, total s (the paper's four columns and its two totals), plus
               execution % (planned, tracked and executed in physics), and every failure by cause
  table1.json  the same numbers
  table1.png   the table as a figure
  map_<goal>.png  outcome and total planning time over the start positions
  times.png    distributions: phase-1, tracking and total planning time, simulated execution time

Definitions (the paper's, Section "Experimental Analysis"): plan % of all queries; track % of
the planned ones; overall % = queries planned and tracked (ours: and executed in physics) of all;
plan s, track s = mean times of the two phases (over the queries that ran the phase); total s =
plan s + track s. Execution % = successful executions of the executed (tracked) paths.
Bad input (missing file, a line that is not a table1 record) exits 2 with a message.
"""
import argparse
import json
import math
import os
import sys

PAPER = {  # Table I of the paper, and the totals in its text
    "goal_top": {"plan": 89.6, "track": 57.5, "plan_s": 58.79, "track_s": 42.53,
                 "overall": 51.52, "total_s": 101.3},
    "goal_mid": {"plan": 89.6, "track": 65.7, "plan_s": 57.67, "track_s": 33.61,
                 "overall": 58.87, "total_s": 91.3},
}
REQUIRED = ("index", "start", "goal", "plan", "tracking", "execution", "status", "reason",
            "planning_time", "track_time", "sim_time", "wall_time")
STATUS_COLOURS = {"success": "#2ca02c", "plan_failed": "#d62728", "tracking_failed": "#ff7f0e",
                  "execution_failed": "#9467bd", "tracked": "#7f7f7f"}


class InputError(Exception):
    pass


def load(path):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    records = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                raise InputError(f"{path}:{n}: not JSON ({e}); an unfinished line? "
                                 "resume the batch with --resume") from None
            missing = [k for k in REQUIRED if not isinstance(r, dict) or k not in r]
            if missing:
                raise InputError(f"{path}:{n}: not an hmp bench table1 record "
                                 f"(missing {', '.join(missing)})")
            records.append(r)
    if not records:
        raise InputError(f"{path}: no records")
    keys = [(r["goal"], r["start"]["id"]) for r in records]
    if len(set(keys)) != len(keys):
        raise InputError(f"{path}: a start and goal recorded twice (merge shards with "
                         "`hmp bench merge`)")
    return records


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def pct(a, b):
    return 100.0 * a / b if b else float("nan")


def row(records):
    n = len(records)
    planned = [r for r in records if r["plan"]["status"] == "success"]
    tracking_ran = [r for r in records if isinstance(r["tracking"], dict)]
    tracked = [r for r in tracking_ran if r["tracking"]["status"] == "success"]
    executed = [r for r in records if isinstance(r["execution"], dict)]
    ok = [r for r in records if r["status"] == "success"]
    plan_s = mean([r["planning_time"] for r in records])
    track_s = mean([r["track_time"] for r in tracking_ran])
    causes = {}
    for r in records:
        if r["status"] != "success":
            key = f'{r["status"]}: {r["reason"]}'
            causes.setdefault(key, []).append(r["start"]["id"])
    return {
        "queries": n, "planned": len(planned), "tracked": len(tracked),
        "executed": len(executed), "success": len(ok),
        "plan": pct(len(planned), n), "track": pct(len(tracked), len(planned)),
        "plan_s": plan_s, "track_s": track_s,
        "total_s": plan_s + (0.0 if math.isnan(track_s) else track_s),
        "overall": pct(len(ok), n), "execution": pct(len(ok), len(executed)),
        "total_s_success_mean": mean([r["planning_time"] + r["track_time"] for r in ok]),
        "sim_time_mean": mean([r["sim_time"] for r in executed]),
        "wall_time_total": sum(r["wall_time"] for r in records),
        "failures": {k: sorted(v) for k, v in sorted(causes.items())},
    }


def fmt(v, digits=1):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.{digits}f}"


def write_markdown(rows, path, source):
    cols = [("plan %", "plan", 1), ("track %", "track", 1), ("plan s", "plan_s", 2),
            ("track s", "track_s", 2), ("overall %", "overall", 1), ("total s", "total_s", 1),
            ("execution %", "execution", 1)]
    lines = [f"Table I from `{source}`: ours (planned, tracked and executed in physics) beside the "
             "paper's (planned and tracked; it did not execute).", "",
             "| goal | source | queries | " + " | ".join(c[0] for c in cols) + " |",
             "|---|---|---|" + "---|" * len(cols)]
    for goal, r in rows.items():
        lines.append(f"| {goal} | ours | {r['queries']} | " +
                     " | ".join(fmt(r[k], d) for _, k, d in cols) + " |")
        p = PAPER.get(goal)
        if p:
            lines.append(f"| {goal} | paper | 231 | " +
                         " | ".join(fmt(p.get(k), d) for _, k, d in cols) + " |")
    lines += ["", "Failures by cause (start ids):", ""]
    for goal, r in rows.items():
        if not r["failures"]:
            lines.append(f"- {goal}: none")
        for cause, ids in r["failures"].items():
            shown = ", ".join(map(str, ids[:40])) + (", ..." if len(ids) > 40 else "")
            lines.append(f"- {goal}: {len(ids)} x {cause} ({shown})")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def plot_table(rows, path, plt):
    header = ["goal", "source", "plan %", "track %", "plan s", "track s", "overall %", "total s",
              "exec %"]
    cells = []
    for goal, r in rows.items():
        cells.append([goal, "ours", fmt(r["plan"]), fmt(r["track"]), fmt(r["plan_s"], 2),
                      fmt(r["track_s"], 2), fmt(r["overall"]), fmt(r["total_s"]),
                      fmt(r["execution"])])
        p = PAPER.get(goal)
        if p:
            cells.append([goal, "paper", fmt(p["plan"]), fmt(p["track"]), fmt(p["plan_s"], 2),
                          fmt(p["track_s"], 2), fmt(p["overall"]), fmt(p["total_s"]), "-"])
    fig, ax = plt.subplots(figsize=(10, 0.5 + 0.35 * (len(cells) + 1)))
    ax.axis("off")
    t = ax.table(cellText=cells, colLabels=header, loc="center", cellLoc="center")
    t.scale(1, 1.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_map(goal, records, path, plt):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 6), sharey=True)
    # Three headings share a cell: each start is drawn a little off the cell centre, towards
    # its heading, with an arrow along it.
    for r in records:
        s = r["start"]
        x = s["x"] + 0.18 * math.cos(s["yaw"])
        y = s["y"] + 0.18 * math.sin(s["yaw"])
        c = STATUS_COLOURS.get(r["status"], "black")
        a1.scatter([x], [y], c=c, s=40, edgecolors="black", linewidths=0.3)
        a1.arrow(x, y, 0.12 * math.cos(s["yaw"]), 0.12 * math.sin(s["yaw"]), width=0.01,
                 color=c, length_includes_head=True)
    for status, c in STATUS_COLOURS.items():
        a1.scatter([], [], c=c, label=status, edgecolors="black", linewidths=0.3)
    a1.legend(loc="upper left", fontsize=8, framealpha=0.8)
    a1.set_title(f"{goal}: outcome per start (arrow: heading)")
    ok = [r for r in records if r["status"] == "success"]
    xs = [r["start"]["x"] + 0.18 * math.cos(r["start"]["yaw"]) for r in ok]
    ys = [r["start"]["y"] + 0.18 * math.sin(r["start"]["yaw"]) for r in ok]
    ts = [r["planning_time"] + r["track_time"] for r in ok]
    if ok:
        sc = a2.scatter(xs, ys, c=ts, cmap="viridis", s=50, edgecolors="black", linewidths=0.3)
        fig.colorbar(sc, ax=a2, label="plan + track time, s (successful runs)")
    bad = [r for r in records if r["status"] != "success"]
    a2.scatter([r["start"]["x"] for r in bad], [r["start"]["y"] for r in bad], marker="x",
               c="#d62728", s=30, label="not successful")
    if bad:
        a2.legend(loc="upper left", fontsize=8)
    a2.set_title(f"{goal}: total planning time")
    for a in (a1, a2):
        a.set_xlabel("x (m)")
        a.set_aspect("equal")
        a.grid(alpha=0.3)
    a1.set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_times(by_goal, path, plt):
    fig, axes = plt.subplots(1, 4, figsize=(17, 4))
    series = [("phase 1 (s)", lambda r: r["planning_time"], lambda r: True),
              ("tracking (s)", lambda r: r["track_time"], lambda r: isinstance(r["tracking"], dict)),
              ("plan + track, successful (s)", lambda r: r["planning_time"] + r["track_time"],
               lambda r: r["status"] == "success"),
              ("execution, simulated (s)", lambda r: r["sim_time"],
               lambda r: isinstance(r["execution"], dict))]
    for ax, (title, value, keep) in zip(axes, series):
        for goal, records in by_goal.items():
            v = sorted(value(r) for r in records if keep(r))
            if v:
                ax.step(v, [(i + 1) / len(v) for i in range(len(v))], where="post",
                        label=f"{goal} (n={len(v)})")
        ax.set_xlabel(title)
        ax.set_ylabel("fraction of runs")
        if title.startswith("phase 1") or title.startswith("plan"):
            ax.set_xscale("symlog", linthresh=0.1)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Table I: time distributions (empirical CDFs)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", help="hmp bench table1 JSON Lines (a shard or merged)")
    ap.add_argument("--out", required=True, help="folder for the report")
    args = ap.parse_args(argv)
    try:
        records = load(args.runs)
    except InputError as e:
        print(f"table1_report: error: {e}", file=sys.stderr)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(args.out, exist_ok=True)
    by_goal = {}
    for r in sorted(records, key=lambda r: r["index"]):
        by_goal.setdefault(r["goal"], []).append(r)
    rows = {g: row(rs) for g, rs in by_goal.items()}
    with open(os.path.join(args.out, "table1.json"), "w") as f:
        json.dump({"source": args.runs, "ours": rows, "paper": PAPER}, f, indent=2)
    write_markdown(rows, os.path.join(args.out, "table1.md"), args.runs)
    plot_table(rows, os.path.join(args.out, "table1.png"), plt)
    for g, rs in by_goal.items():
        plot_map(g, rs, os.path.join(args.out, f"map_{g}.png"), plt)
    plot_times(by_goal, os.path.join(args.out, "times.png"), plt)
    with open(os.path.join(args.out, "table1.md")) as f:
        sys.stdout.write(f.read())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
