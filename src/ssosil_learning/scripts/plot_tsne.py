#!/usr/bin/python3
"""t-SNE of demo embeddings, one panel per encoder, coloured by true task.

Reads the embeddings files the relabeler, the pipeline and retrieval_report write
(row,episode,file,split,label,true_task,z_0,...). Labelled demos are drawn with a black
edge, demos of unknown task (-1) in grey.

  plot_tsne.py --out tsne.png FILE[=TITLE] [FILE[=TITLE] ...] [--max-points N]
               [--perplexity P] [--seed S]

  e.g. plot_tsne.py --out tsne.png runs/p/teacher/embeddings.csv=teacher \\
                                   runs/p/student_1/embeddings.csv=student_1
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from sklearn.manifold import TSNE  # noqa: E402


def read_embeddings(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        try:
            z0 = header.index("z_0")
            task_col = header.index("true_task")
        except ValueError:
            sys.exit(f"{path}: not an embeddings file (no z_0 / true_task column)")
        split_col = header.index("split") if "split" in header else None
        z, tasks, labelled = [], [], []
        for row in reader:
            if not row:
                continue
            z.append([float(v) for v in row[z0:]])
            tasks.append(int(row[task_col]))
            labelled.append(split_col is not None and row[split_col] == "labelled")
    if not z:
        sys.exit(f"{path}: no rows")
    return np.asarray(z, dtype=np.float32), np.asarray(tasks), np.asarray(labelled)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("files", nargs="+", help="FILE or FILE=TITLE")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--max-points", type=int, default=1500,
                   help="seeded sample per file (t-SNE is O(N^2)); default 1500")
    p.add_argument("--perplexity", type=float, default=30.0)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()

    panels = []
    for spec in args.files:
        path, _, title = spec.partition("=")
        z, tasks, labelled = read_embeddings(path)
        if len(z) > args.max_points:
            keep = np.sort(np.random.default_rng(args.seed).choice(len(z), args.max_points,
                                                                   replace=False))
            z, tasks, labelled = z[keep], tasks[keep], labelled[keep]
        panels.append((title or path, z, tasks, labelled))

    n = len(panels)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 4.6 * rows), squeeze=False)
    known = sorted({int(t) for _, _, tasks, _ in panels for t in tasks if t >= 0})
    cmap = plt.get_cmap("tab10" if len(known) <= 10 else "tab20" if len(known) <= 20 else "hsv")
    colour = {t: cmap(i % cmap.N if len(known) <= 20 else i / max(1, len(known))) for i, t in
              enumerate(known)}
    for ax, (title, z, tasks, labelled) in zip(axes.flat, panels):
        perplexity = min(args.perplexity, max(2.0, (len(z) - 1) / 3.0))
        xy = TSNE(n_components=2, perplexity=perplexity, init="pca", random_state=args.seed,
                  learning_rate="auto").fit_transform(z)
        unknown = tasks < 0
        if unknown.any():
            ax.scatter(xy[unknown, 0], xy[unknown, 1], s=6, c="lightgrey", label="unknown")
        for t in known:
            m = tasks == t
            if not m.any():
                continue
            ax.scatter(xy[m & ~labelled, 0], xy[m & ~labelled, 1], s=8, color=colour[t],
                       label=f"task {t}")
            if (m & labelled).any():
                ax.scatter(xy[m & labelled, 0], xy[m & labelled, 1], s=14, color=colour[t],
                           edgecolors="black", linewidths=0.6)
        ax.set_title(f"{title}\n({len(z)} demos)", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    handles, names = axes.flat[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, names, loc="center right", fontsize=7, markerscale=2)
    fig.suptitle("t-SNE of demo embeddings, coloured by true task (black edge: labelled)",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.9 if handles else 1, 0.95))
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
