#!/usr/bin/python3
"""Plot `hmp tune` records: sensitivity sweeps and an optimiser's progress.

Usage: /usr/bin/python3 tools/bench/plot_tune.py tune.jsonl [more.jsonl ...] --out PREFIX
                                                 [--params a.b,c.d] [--rank]

Writes PREFIX_sweeps.png when the records hold sweeps (`hmp tune --sweep`): one panel per swept
parameter, the objective (sim/tune_objective.h: failures + secondary, lower is better) and the
success rate over the tuning seeds against the parameter's value.
Writes PREFIX_progress.png when they hold a search (`hmp tune --params`): the objective of every
evaluation in order and the best so far. --params keeps only those sweeps; --rank prints the
sweeps ordered by their objective's spread (max - min), the most sensitive first.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(paths):
    records = []
    for path in paths:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                line = line.strip()
                if not line:
                    continue
                try:
                    records.append(json.loads(line))
                except json.JSONDecodeError as e:
                    sys.exit(f"{path}:{n}: not JSON ({e})")
    return [r for r in records if r.get("kind") == "evaluation"]


def sweeps_of(records):
    sweeps = {}
    for r in records:
        if r.get("sweep"):
            name = r["sweep"]
            sweeps.setdefault(name, []).append(
                (r["params"][name], r["objective"], r["score"]["success_rate"]))
    return {k: sorted(v) for k, v in sweeps.items()}


def plot_sweeps(sweeps, out):
    n = len(sweeps)
    cols = min(3, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.4 * rows), squeeze=False)
    for ax, (name, points) in zip(axes.flat, sweeps.items()):
        xs = [p[0] for p in points]
        ax.plot(xs, [p[1] for p in points], "o-", color="tab:blue", label="objective")
        ax.set_xlabel(name)
        ax.set_ylabel("objective (failures + secondary)", color="tab:blue")
        twin = ax.twinx()
        twin.plot(xs, [100 * p[2] for p in points], "s--", color="tab:green", label="success")
        twin.set_ylim(-5, 105)
        twin.set_ylabel("success %", color="tab:green")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def plot_progress(search, out):
    search = sorted(search, key=lambda r: r["index"])
    values = [r["objective"] for r in search]
    best = [min(values[: i + 1]) for i in range(len(values))]
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(range(len(values)), values, "o", color="tab:blue", label="evaluation")
    ax.plot(range(len(values)), best, "-", color="tab:red", label="best so far")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective (failures + secondary)")
    optimizer = search[0].get("setup", {}).get("optimizer", "")
    ax.set_title(f"hmp tune ({optimizer}): {', '.join(search[0]['params'])}", fontsize=8)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--out", required=True, help="output prefix")
    parser.add_argument("--params", default="", help="sweeps to plot, comma-separated")
    parser.add_argument("--rank", action="store_true", help="print sweeps by objective spread")
    args = parser.parse_args()
    records = load(args.files)
    if not records:
        sys.exit("no evaluation records in " + ", ".join(args.files))
    sweeps = sweeps_of(records)
    if args.rank:
        ranked = sorted(sweeps.items(), key=lambda kv: -(max(p[1] for p in kv[1]) -
                                                         min(p[1] for p in kv[1])))
        for name, points in ranked:
            spread = max(p[1] for p in points) - min(p[1] for p in points)
            print(f"{name:34s} objective spread {spread:7.3f}  success "
                  f"{min(p[2] for p in points):.0%}..{max(p[2] for p in points):.0%}")
    if args.params:
        keep = args.params.split(",")
        sweeps = {k: sweeps[k] for k in keep if k in sweeps}
    if sweeps:
        plot_sweeps(sweeps, args.out + "_sweeps.png")
    search = [r for r in records if not r.get("sweep")]
    if search:
        plot_progress(search, args.out + "_progress.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
