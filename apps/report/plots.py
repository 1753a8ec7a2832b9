#!/usr/bin/env python3
"""Plots of a taut sweep report, drawn with matplotlib.

Usage: plots.py MEDIANS.csv OUT_DIR

MEDIANS.csv is what `taut report` writes (map,config,agents,metric,median,
solved,runs): this script only draws. For each metric it writes
OUT_DIR/<metric>_vs_agents.svg and .png, one panel per map, one line per config.

Each file is written as taut writes its outputs: to a hidden temporary file
beside it, then renamed into place (a symbolic link is followed, a device or
FIFO is written in place), so a failure leaves no partial file. Standard
output lists the files written, one a line; on failure its last line is
"error: WHY" and the exit code says what failed: 3 matplotlib cannot be
imported, 4 a file cannot be read or written, 5 anything else.
"""
import csv
import io
import math
import os
import stat
import sys
from collections import defaultdict

METRICS = {
    "solve_s": ("time_vs_agents", "solve time (s, median)", True),
    "reduction_pct": ("reduction_vs_agents", "length reduction (%, median)", False),
    "length_over_lower_bound": ("length_over_lower_bound_vs_agents", "length / any-angle lower bound (median)", False),
}


class Failure(Exception):
    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


def read_series(path):
    try:
        return read_medians(path)
    except OSError as e:
        raise Failure(4, f"{path}: cannot read: {e.strerror or e}")


def read_medians(path):
    series = defaultdict(list)  # (metric, map, config) -> [(agents, median)]
    with open(path, newline="") as f:
        for line, row in enumerate(csv.DictReader(f), start=2):
            try:
                point = (int(row["agents"]), float(row["median"]))
            except (KeyError, TypeError, ValueError):
                raise Failure(5, f"{path}:{line}: not a medians row")
            if math.isfinite(point[1]):
                series[(row["metric"], row["map"], row["config"])].append(point)
    return series


def write_output(path, data):
    try:
        write_file(path, data)
    except OSError as e:
        raise Failure(4, f"{path}: cannot write: {e.strerror or e}")


def write_file(path, data):
    """Writes `data` to `path` through a temporary file and a rename."""
    target = os.path.realpath(path)
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        mode = None
    if mode is not None and not stat.S_ISREG(mode):
        with open(target, "wb") as f:  # a device or FIFO: in place
            f.write(data)
        return
    folder, name = os.path.split(target)
    temp = os.path.join(folder, f".{name}.tmp.{os.getpid()}.0")
    try:
        with open(temp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temp, target)
        folder_fd = os.open(folder or ".", os.O_RDONLY)  # the rename lasts, as taut's own writes
        try:
            os.fsync(folder_fd)
        finally:
            os.close(folder_fd)
    except BaseException:
        try:
            os.unlink(temp)
        except OSError:
            pass
        raise


def draw(series, out_dir, plt):
    maps = sorted({m for (_, m, _) in series})
    written = []
    for metric, (stem, label, logy) in METRICS.items():
        configs = sorted({c for (k, _, c) in series if k == metric})
        if not configs or not maps:
            continue
        fig, axes = plt.subplots(1, len(maps), figsize=(5.5 * len(maps), 4.2), squeeze=False)
        for ax, m in zip(axes[0], maps):
            for c in configs:
                pts = sorted(p for p in series.get((metric, m, c), []) if p[0] > 0 and (p[1] > 0 or not logy))
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=c)
            ax.set_xscale("log")
            if logy:
                ax.set_yscale("log")
            ax.set_title(m)
            ax.set_xlabel("agents")
            ax.set_ylabel(label)
            ax.grid(True, which="both", alpha=0.3)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize="small")
        fig.tight_layout()
        for ext in ("svg", "png"):
            image = io.BytesIO()
            fig.savefig(image, format=ext, dpi=110)
            path = os.path.join(out_dir, f"{stem}.{ext}")
            write_output(path, image.getvalue())
            written.append(path)
            print(path, flush=True)
        plt.close(fig)
    return written


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except Exception as e:  # ImportError, or a broken installation
            raise Failure(3, f"{sys.executable} cannot import matplotlib ({e})")
        draw(read_series(argv[1]), argv[2], plt)
    except Failure as f:
        print(f"error: {f}", flush=True)
        return f.code
    except Exception as e:
        print(f"error: plots.py: {type(e).__name__}: {e}", flush=True)
        return 5
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
