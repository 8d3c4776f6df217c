"""<results>/success_vs_labels.png: closed-loop success against the labelled fraction, one
panel per env (training tasks solid, held-out tasks dashed), one line per method, from the
success rows of summary.csv (default steps, the protocol's k); the random policy's floor
where a results/<env>/random_*/results.json holds one."""

import glob
import os

from . import layout
from .files import load_json

MARKERS = "osD^v<>ph*"


def curves(rows, default_k):
    """{(env, scale): {method: [(fraction, train mean, train std, held mean, held std)]}},
    points in ascending fraction, from summary.csv rows (CSV_HEADER order)."""
    points = {}
    for row in rows:
        table, env, scale, steps, fraction, method, k, _, metric, mean, std, n, _ = row[:13]
        if table != "success" or steps not in (None, "") or not n or mean is None:
            continue
        if k not in (None, "") and int(k) != default_k:
            continue
        p = points.setdefault((env, scale), {}).setdefault(method, {}).setdefault(
            float(fraction), {})
        p[metric] = (float(mean), float(std or 0.0))
    out = {}
    for key, methods in points.items():
        for method, by_fraction in methods.items():
            line = []
            for fraction in sorted(by_fraction):
                m = by_fraction[fraction]
                train = m.get("train_success", (None, None))
                held = m.get("held_out_success", (None, None))
                line.append((fraction,) + train + held)
            out.setdefault(key, {})[method] = line
    return out


def random_floor(results, env):
    """The random policy's mean training-task success in results/<env>/random_*/, or None."""
    for path in sorted(glob.glob(os.path.join(results, env, "random_*", layout.RESULTS_FILE))):
        summary = (load_json(path) or {}).get("summary") or {}
        if "mean" in (summary.get("train") or {}):
            return float(summary["train"]["mean"])
    return None


def write_curve(results, rows, protocol, path):
    """Draws the curves of rows into path (PNG), each method in one colour and marker in every
    panel (the protocol's method order); False where there is nothing to draw."""
    data = curves(rows, protocol.default_k)
    order = protocol.method_order
    if not data:
        return False
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = sorted(data)
    fig, axes = plt.subplots(1, len(keys), figsize=(6 * len(keys), 4.5), squeeze=False)
    for ax, (env, scale) in zip(axes[0], keys):
        lines = sorted(data[(env, scale)].items(), key=lambda kv: (
            order.index(kv[0]) if kv[0] in order else len(order), kv[0]))
        for method, line in lines:
            i = order.index(method) if method in order else len(order)
            xs = [100 * p[0] for p in line]
            style = dict(marker=MARKERS[i % len(MARKERS)], color="C%d" % (i % 10))
            ax.errorbar(xs, [100 * p[1] for p in line], yerr=[100 * p[2] for p in line],
                        label=method, capsize=3, **style)
            held = [(x, p[3], p[4]) for x, p in zip(xs, line) if p[3] is not None]
            if held:
                ax.errorbar([h[0] for h in held], [100 * h[1] for h in held],
                            yerr=[100 * h[2] for h in held], linestyle="--", alpha=0.6,
                            capsize=3, **style)
        floor = random_floor(results, env)
        if floor is not None:
            ax.axhline(100 * floor, color="grey", linestyle=":", label="random policy")
        ax.set_xscale("log")
        ticks = sorted({100 * p[0] for line in data[(env, scale)].values() for p in line})
        ax.set_xticks(ticks)
        ax.set_xticklabels(["%g" % t for t in ticks])
        ax.minorticks_off()
        ax.set_xlabel("labelled demos (%)")
        ax.set_ylabel("closed-loop success (%)")
        ax.set_ylim(-2, 102)
        ax.set_title("%s, scale %s (solid: training tasks, dashed: held out)" % (env, scale),
                     fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    tmp = path + ".part.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return True
