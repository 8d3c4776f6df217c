#!/usr/bin/python3
"""Plot the loss curves of a training run.

usage: plot_losses.py RUN_DIR/metrics.csv [OUT.png]

Reads the trainer's metrics.csv (step, phase, ..., one column per loss) and writes a PNG
with one panel per loss (log scale where positive) and the learning rate. Called by the
trainer at the end of a run; safe to run by hand on a run in progress.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LOSSES = ["total_loss", "imitation", "contrastive", "self_supervised", "pseudo_imitation"]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for name in LOSSES + ["lr"]:
        pts = []
        for r in rows:
            v = r.get(name, "")
            if v not in ("", None):
                x = float(v)
                if math.isfinite(x):
                    pts.append((int(r["step"]), x))
        if pts:
            cols[name] = pts
    phase = rows[-1]["phase"] if rows else ""
    return cols, phase


def smooth(ys, window):
    out, acc = [], 0.0
    for i, y in enumerate(ys):
        acc += y
        if i >= window:
            acc -= ys[i - window]
        out.append(acc / min(i + 1, window))
    return out


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    csv_path = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(csv_path), "loss_curves.png")
    cols, phase = read(csv_path)
    if not cols:
        print("no metrics in " + csv_path)
        return 1
    names = [n for n in LOSSES + ["lr"] if n in cols]
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 2.2 * len(names)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        xs = [p[0] for p in cols[name]]
        ys = [p[1] for p in cols[name]]
        if name == "lr":
            ax.plot(xs, ys, lw=1.4, color="C1")
        else:
            ax.plot(xs, ys, lw=0.6, alpha=0.4, color="C0")
            ax.plot(xs, smooth(ys, max(1, len(ys) // 25)), lw=1.4, color="C0")
        if name != "lr" and min(ys) > 0:
            ax.set_yscale("log")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("step")
    fig.suptitle("%s: %s" % (phase, os.path.dirname(os.path.abspath(csv_path))), fontsize=9)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
