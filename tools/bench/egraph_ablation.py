#!/usr/bin/env python3
"""The experience-graph ablation as a figure, from `hmp bench table1` records (JSON Lines).

    /usr/bin/python3 tools/bench/egraph_ablation.py LABEL=runs.jsonl ... --out FIG.png

One configuration per argument (e.g. "without the E-graph=plain.jsonl"). For each: the share of
planned queries tracked, and the distribution of tracking time (each query's, success or not,
as an empirical CDF). Prints the same numbers as a table. Bad input (a missing file, a line that
is not a table1 record, an argument without '=') exits 2 with a message.
"""
import argparse
import json
import statistics
import sys


def load(path):
    try:
        with open(path) as f:
            records = [json.loads(line) for line in f if line.strip()]
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"egraph_ablation.py: {path}: {e}")
    planned = [r for r in records if r.get("tracking")]
    if not planned:
        sys.exit(f"egraph_ablation.py: {path}: no tracked query (not hmp bench table1 records?)")
    return planned


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="LABEL=FILE.jsonl")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()
    configs = []
    for item in args.runs:
        if "=" not in item:
            sys.exit(f"egraph_ablation.py: '{item}': expected LABEL=FILE.jsonl")
        label, path = item.split("=", 1)
        configs.append((label, load(path)))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (bars, cdf) = plt.subplots(1, 2, figsize=(11, 4.2))
    print(f"{'configuration':32s} {'tracked':>12s} {'median s':>9s} {'mean s':>8s}")
    for i, (label, planned) in enumerate(configs):
        tracked = sum(r["tracking"]["status"] == "success" for r in planned)
        times = sorted(r["track_time"] for r in planned)
        share = 100.0 * tracked / len(planned)
        print(f"{label:32s} {tracked:4d}/{len(planned):<4d}({share:4.1f}%) "
              f"{statistics.median(times):9.2f} {statistics.mean(times):8.2f}")
        bars.bar(i, share, color=f"C{i}")
        bars.text(i, share + 1, f"{tracked}/{len(planned)}", ha="center")
        cdf.step(times, [(k + 1) / len(times) for k in range(len(times))], where="post",
                 color=f"C{i}", label=label)
    bars.set_xticks(range(len(configs)), [c[0] for c in configs], rotation=12, fontsize=8)
    bars.set_ylabel("tracked, % of planned queries")
    bars.set_ylim(0, 110)
    cdf.set_xscale("log")
    cdf.set_xlabel("tracking time per query, s (log)")
    cdf.set_ylabel("fraction of queries")
    cdf.legend(fontsize=8, loc="lower right")
    cdf.grid(alpha=0.3)
    fig.suptitle("Tracking by the full-body search alone, goal_mid, 60 Table I starts")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
