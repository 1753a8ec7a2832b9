#!/usr/bin/env python3
"""Plots of a taut sweep report, drawn with matplotlib.

Usage: plots.py MEDIANS.csv OUT_DIR

MEDIANS.csv is what `taut report` writes (map,config,agents,metric,median,
solved,runs): this script only draws. For each metric it writes
OUT_DIR/<metric>_vs_agents.svg and .png, one panel per map, one line per config.
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRICS = {
    "solve_s": ("time_vs_agents", "solve time (s, median)", True),
    "reduction_pct": ("reduction_vs_agents", "length reduction (%, median)", False),
    "length_over_lower_bound": ("length_over_lower_bound_vs_agents", "length / any-angle lower bound (median)", False),
}


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    series = defaultdict(list)  # (metric, map, config) -> [(agents, median)]
    with open(argv[1], newline="") as f:
        for row in csv.DictReader(f):
            series[(row["metric"], row["map"], row["config"])].append((int(row["agents"]), float(row["median"])))
    maps = sorted({m for (_, m, _) in series})
    written = []
    for metric, (stem, label, logy) in METRICS.items():
        configs = sorted({c for (k, _, c) in series if k == metric})
        if not configs or not maps:
            continue
        fig, axes = plt.subplots(1, len(maps), figsize=(5.5 * len(maps), 4.2), squeeze=False)
        for ax, m in zip(axes[0], maps):
            for c in configs:
                pts = sorted(series.get((metric, m, c), []))
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=c)
            ax.set_xscale("log")
            if logy:
                ax.set_yscale("log")
            ax.set_title(m)
            ax.set_xlabel("agents")
            ax.set_ylabel(label)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize="small")
        fig.tight_layout()
        for ext in ("svg", "png"):
            path = os.path.join(argv[2], f"{stem}.{ext}")
            fig.savefig(path, dpi=110)
            written.append(path)
        plt.close(fig)
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
