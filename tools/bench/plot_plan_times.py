#!/usr/bin/python3
"""Plot `hmp bench plan` results: planning time over start position and a histogram.

Usage: /usr/bin/python3 tools/bench/plot_plan_times.py runs.jsonl out.png

For each goal one map of the start cells (x, y of the ground floor): the colour is the median
planning time over the cell's start headings (log scale), cells with any failed query are marked
with a red x, and the number of failures is written next to it. The last panel is the histogram
of planning times of all queries per goal (log bins), failures counted at the time limit.
"""
import collections
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    runs = []
    with open(argv[1]) as f:
        for line in f:
            line = line.strip()
            if line:
                record = json.loads(line)
                if "start" in record and "goal" in record:
                    runs.append(record)
    if not runs:
        sys.stderr.write(f"{argv[1]}: no query records\n")
        return 2
    goals = sorted({r["goal"] for r in runs})
    times = [max(r["planning_time"], 1e-3) for r in runs]
    norm = mcolors.LogNorm(vmin=min(times), vmax=max(times))
    fig, axes = plt.subplots(1, len(goals) + 1, figsize=(6 * (len(goals) + 1), 5.2))
    for ax, goal in zip(axes, goals):
        cells = collections.defaultdict(list)
        for r in runs:
            if r["goal"] == goal:
                s = r["start"]
                cells[(s["x"], s["y"])].append(r)
        xs, ys, cs, fx, fy, fn = [], [], [], [], [], []
        for (x, y), rs in cells.items():
            t = sorted(max(r["planning_time"], 1e-3) for r in rs)
            xs.append(x)
            ys.append(y)
            cs.append(t[len(t) // 2])
            failed = sum(r["status"] != "success" for r in rs)
            if failed:
                fx.append(x)
                fy.append(y)
                fn.append(failed)
        sc = ax.scatter(xs, ys, c=cs, cmap="viridis", norm=norm, s=260, marker="s")
        ax.scatter(fx, fy, c="red", marker="x", s=120, linewidths=2.5, label="failed query")
        for x, y, n in zip(fx, fy, fn):
            ax.annotate(str(n), (x, y), textcoords="offset points", xytext=(8, 6), color="red")
        # Crawl zones of worlds/facility.xml for orientation.
        ax.add_patch(plt.Rectangle((4.0, -4.0), 1.0, 8.0, color="purple", alpha=0.15))
        ax.add_patch(plt.Rectangle((1.0, -1.05), 1.0, 2.1, color="purple", alpha=0.15))
        ok = [r for r in runs if r["goal"] == goal and r["status"] == "success"]
        n = sum(1 for r in runs if r["goal"] == goal)
        ax.set_title(f"{goal}: median time per start cell ({len(ok)}/{n} solved)")
        ax.set_xlabel("start x (m)")
        ax.set_ylabel("start y (m)")
        ax.set_aspect("equal")
        ax.set_xlim(-1.2, 6.2)
        ax.set_ylim(-4.2, 4.2)
        if fx:
            ax.legend(loc="lower left", fontsize=8)
        fig.colorbar(sc, ax=ax, label="planning time (s)")
    ax = axes[-1]
    lo, hi = min(times), max(times)
    bins = [lo * (hi / lo) ** (i / 30) for i in range(31)] if hi > lo else 10
    for goal in goals:
        ax.hist([max(r["planning_time"], 1e-3) for r in runs if r["goal"] == goal], bins=bins,
                alpha=0.6, label=goal)
    ax.set_xscale("log")
    ax.set_xlabel("planning time (s)")
    ax.set_ylabel("queries")
    ax.set_title("planning time histogram")
    ax.legend()
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    print(f"wrote {argv[2]} ({len(runs)} queries)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
