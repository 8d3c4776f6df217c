"""Run report pages: one self-contained HTML file per run directory (report.html: loss
curves, retrieval table and t-SNE picture, success tables with their intervals, rollout
videos, provenance) and an index page of every run under a results directory. Pictures and
videos are the run's own files, linked relative to the page: it opens from disk, with no
server and nothing from the network, wherever the run directory is copied. What a run lacks
is said on the page, not a reason to fail."""

import csv
import html
import os

from .files import load_json, load_yaml, write_atomically
from .numbers import group_counts, pooled_counts, wilson
from .run_files import round_of_any
from . import layout

PAGE = "report.html"
INDEX = "index.html"
VIDEO_TYPES = {".webm": "video/webm", ".mp4": "video/mp4"}
STYLE = """body{font-family:sans-serif;margin:1.5em;max-width:70em;color:#222}
table{border-collapse:collapse;margin:.5em 0 1em}td,th{border:1px solid #bbb;padding:.2em .5em}
th{background:#eee}img{max-width:36em}.missing{color:#a40}video{width:20em;margin:.3em}
figure{display:inline-block;margin:.3em}figcaption{font-size:85%}"""


def esc(v):
    return html.escape("–" if v is None else str(v))


def table(header, rows):
    out = ["<table><tr>%s</tr>" % "".join("<th>%s</th>" % esc(h) for h in header)]
    for r in rows:
        out.append("<tr>%s</tr>" % "".join("<td>%s</td>" % esc(c) for c in r))
    return "".join(out) + "</table>"


def picture(path, page_dir, alt):
    """An <img> of path, linked relative to the page; a missing file shows as a message."""
    return ('<img alt="%s" src="%s" onerror="var p = document.createElement(\'p\'); '
            "p.className = 'missing'; p.textContent = 'missing: ' + this.getAttribute('src'); "
            'this.replaceWith(p)">' % (esc(alt), esc(os.path.relpath(path, page_dir))))


def rate_cell(counts):
    """"87/100 = 87.0 % (78.9–92.2)" of (successes, trials), or "–" without trials."""
    k, n = counts
    if not n:
        return "–"
    low, high = wilson(k, n)
    return "%d/%d = %.1f %% (%.1f–%.1f)" % (k, n, 100.0 * k / n, 100 * low, 100 * high)


# ------------------------------------------------------------------------------ a run


def find_parts(run_dir):
    """What run_dir holds, searched two levels down (a runner run, a `pipeline --out`
    directory, the main job's work directory): {"phases": [(name, dir, phase.yaml)],
    "reports": [dir], "evals": [(name, dir, results.json)], "run": run.yaml,
    "pipeline": pipeline.yaml}; phases in round order."""
    parts = {"phases": [], "reports": [], "evals": [], "run": None, "pipeline": None}
    parts["run"] = load_yaml(os.path.join(run_dir, "run.yaml"))
    for top, dirs, files in os.walk(run_dir):
        depth = os.path.relpath(top, run_dir).count(os.sep) + (top != run_dir)
        if depth >= 2:
            dirs[:] = []
        dirs.sort()
        name = os.path.basename(top)
        for f in (layout.PHASE_FILE, layout.RELABEL_FILE):
            ph = load_yaml(os.path.join(top, f)) if f in files else None
            if isinstance(ph, dict):
                parts["phases"].append((ph.get("phase") or name, top, ph))
        if "report.csv" in files:
            parts["reports"].append(top)
        if layout.RESULTS_FILE in files:
            res = load_json(os.path.join(top, layout.RESULTS_FILE))
            if isinstance(res, dict):
                parts["evals"].append((name, top, res))
        if layout.PIPELINE_FILE in files and parts["pipeline"] is None:
            parts["pipeline"] = load_yaml(os.path.join(top, layout.PIPELINE_FILE))
    parts["phases"].sort(key=lambda p: round_of_any(p[0]))
    return parts


def phases_section(parts, page_dir):
    if not parts["phases"]:
        return '<p class="missing">No training phase found (no phase.yaml).</p>'
    rows, figures = [], []
    for name, pdir, ph in parts["phases"]:
        precision = ph.get("tr_score")
        rows.append([name, ph.get("round"), ph.get("step"), ph.get("num_pairs"),
                     None if precision is None else "%.3f" % float(precision),
                     "%.0f" % float(ph.get("compute_seconds") or ph.get("seconds") or 0),
                     ph.get("dataset_fingerprint"), ph.get("git_commit")])
        png = os.path.join(pdir, "loss_curves.png")
        if os.path.isfile(png):
            figures.append("<figure>%s<figcaption>%s: losses</figcaption></figure>" % (
                picture(png, page_dir, name + " losses"), esc(name)))
        elif "relabel" not in name:
            figures.append('<p class="missing">%s: no loss curves (loss_curves.png).</p>'
                           % esc(name))
    return (table(["phase", "round", "steps", "pseudo-pairs", "pair precision", "compute s",
                   "dataset", "commit"], rows) + "".join(figures))


def retrieval_section(parts, page_dir):
    if not parts["reports"]:
        return '<p class="missing">No retrieval report (report/report.csv).</p>'
    out = []
    for rdir in parts["reports"]:
        with open(os.path.join(rdir, "report.csv")) as f:
            rows = list(csv.DictReader(f))
        ks = [c for c in (rows[0].keys() if rows else []) if c.startswith("tr_at_")]
        out.append(table(["labelled", "method", "seed", "step"] + [k.replace("tr_at_", "TR@")
                                                                   for k in ks],
                         [[r.get("labelled"), r.get("method"), r.get("seed"), r.get("step")]
                          + ["%.3f" % float(r[k]) if r.get(k) else "–" for k in ks]
                          for r in rows]))
        tsne = os.path.join(rdir, "tsne.png")
        if os.path.isfile(tsne):
            out.append("<figure>%s<figcaption>t-SNE of the embeddings, coloured by true "
                       "task</figcaption></figure>" % picture(tsne, page_dir, "t-SNE"))
    return "".join(out)


def videos_of(edir, page_dir):
    vdir = os.path.join(edir, "videos")
    if not os.path.isdir(vdir):
        return ""
    out = []
    for f in sorted(os.listdir(vdir)):
        kind = VIDEO_TYPES.get(os.path.splitext(f)[1])
        if kind:
            rel = os.path.relpath(os.path.join(vdir, f), page_dir)
            out.append('<figure><video controls muted loop preload="auto" src="%s" '
                       'type="%s"></video><figcaption>%s</figcaption></figure>' % (
                           esc(rel), kind, esc(f)))
    return "".join(out)


def success_section(parts, page_dir):
    if not parts["evals"]:
        return ('<p class="missing">No closed-loop evaluation (results.json): run '
                "<code>roslaunch ssosil eval.launch checkpoint:=... out:=%s/eval_teacher"
                "</code>.</p>" % esc(page_dir))
    out = ["<p>Success: successes / trials, in brackets the 95 % interval (Wilson score); "
           "the pooled row is every seed's trials together.</p>"]
    for name, edir, res in parts["evals"]:
        cfg = res.get("config") or {}
        rows = [[s.get("seed"), rate_cell(group_counts(s.get("train"))),
                 rate_cell(group_counts(s.get("held_out")))] for s in res.get("per_seed", [])]
        rows.append(["pooled", rate_cell(pooled_counts([res], "train")),
                     rate_cell(pooled_counts([res], "held_out"))])
        out.append("<h3>%s</h3><p>policy %s, %s trials per seed and group, %s s</p>" % (
            esc(name), esc(cfg.get("policy")), esc(cfg.get("trials_per_group")),
            esc("%.0f" % float(res.get("compute_seconds") or 0))))
        out.append(table(["seed", "training tasks", "held-out tasks"], rows))
        out.append(videos_of(edir, page_dir) or
                   '<p class="missing">No rollout videos (eval.launch videos:=N).</p>')
    return "".join(out)


def provenance_section(parts):
    run, pipe = parts["run"] or {}, parts["pipeline"] or {}
    commits = sorted({str(c) for c in [pipe.get("git_commit")] + [
        ph.get("git_commit") for _, _, ph in parts["phases"]] + [
        res.get("git_commit") for _, _, res in parts["evals"]] if c})
    fps = sorted({str(f) for f in [pipe.get("dataset_fingerprint")] + [
        ph.get("dataset_fingerprint") for _, _, ph in parts["phases"]] + [
        res.get("dataset_fingerprint") for _, _, res in parts["evals"]] if f})
    configs = [ph.get("config") for _, _, ph in parts["phases"] if ph.get("config")]
    rows = [["config", run.get("config") or (configs[0] if configs else None)],
            ["overrides", " ".join(run.get("overrides") or []) or None],
            ["seed", run.get("seed", pipe.get("seed"))],
            ["labelled fraction", run.get("labelled_fraction", pipe.get("labelled_fraction"))],
            ["dataset", pipe.get("dataset_dir") or run.get("dataset_dir")],
            ["dataset fingerprint", ", ".join(fps) or None],
            ["labels", pipe.get("labels_file") or run.get("labels_file")],
            ["git commit", ", ".join(commits) or None],
            ["compute time", "training %.0f s, evaluation %.0f s" % (
                sum(float(ph.get("compute_seconds") or ph.get("seconds") or 0)
                    for _, _, ph in parts["phases"]),
                sum(float(res.get("compute_seconds") or 0) for _, _, res in parts["evals"]))],
            ["status", pipe.get("status")]]
    text = "<table>%s</table>" % "".join(
        "<tr><th>%s</th><td>%s</td></tr>" % (esc(k), esc(v)) for k, v in rows)
    if not pipe and not run:
        return ('<p class="missing">No pipeline.yaml or run.yaml: the provenance is what '
                "the phases and evaluations record.</p>") + text
    return text


def write_page(run_dir, out=None, parts=None):
    """Writes run_dir's report page (default run_dir/report.html) from its parts (found
    here unless given); returns its path."""
    run_dir = os.path.abspath(run_dir)
    if not os.path.isdir(run_dir):
        raise FileNotFoundError("no run directory %s" % run_dir)
    out = os.path.abspath(out or os.path.join(run_dir, PAGE))
    page_dir = os.path.dirname(out)
    parts = parts or find_parts(run_dir)
    title = os.path.basename(run_dir)
    body = ("<h1>%s</h1><p>%s</p>" % (esc(title), esc(run_dir))
            + "<h2>Provenance</h2>" + provenance_section(parts)
            + "<h2>Training</h2>" + phases_section(parts, page_dir)
            + "<h2>Trajectory retrieval</h2>" + retrieval_section(parts, page_dir)
            + "<h2>Closed-loop success</h2>" + success_section(parts, page_dir))
    write_atomically(out, '<!DOCTYPE html><html><head><meta charset="utf-8"><title>%s'
                          "</title><style>%s</style></head><body>%s</body></html>\n" % (
                              esc(title), STYLE, body))
    return out


# ------------------------------------------------------------------------------ index


def run_dirs(results):
    """Directories under results holding a run.yaml or pipeline.yaml, three levels down at
    most, not below another run."""
    found = []
    for top, dirs, files in os.walk(results):
        dirs.sort()
        if "run.yaml" in files or layout.PIPELINE_FILE in files:
            found.append(top)
            dirs[:] = []
        elif os.path.relpath(top, results).count(os.sep) >= 2:
            dirs[:] = []
    return found


def write_index(results):
    """Writes every run's page under results and results/index.html, a row per run linking
    its page; returns the index's path."""
    results = os.path.abspath(results)
    rows = []
    for rdir in run_dirs(results):
        parts = find_parts(rdir)
        page = write_page(rdir, parts=parts)
        best = max(parts["evals"], key=lambda e: (e[2].get("config") or {}).get(
            "trials_per_group", 0), default=None)
        rel = os.path.relpath(page, results)
        rows.append('<tr><td><a href="%s">%s</a></td><td>%s</td><td>%s</td><td>%s</td>'
                    "<td>%s</td></tr>" % (
                        esc(rel), esc(os.path.relpath(rdir, results)),
                        esc((parts["run"] or {}).get("variant")),
                        esc(best[0] if best else None),
                        esc(rate_cell(pooled_counts([best[2]], "train")) if best else None),
                        esc(rate_cell(pooled_counts([best[2]], "held_out")) if best else None)))
    body = ("<h1>Runs under %s</h1><p>Success: the largest evaluation's pooled trials, "
            "95 %% interval (Wilson score) in brackets.</p>" % esc(results))
    if rows:
        body += ("<table><tr><th>run</th><th>variant</th><th>evaluation</th><th>training "
                 "tasks</th><th>held-out tasks</th></tr>%s</table>" % "".join(rows))
    else:
        body += '<p class="missing">No runs (no run.yaml or pipeline.yaml) found.</p>'
    out = os.path.join(results, INDEX)
    write_atomically(out, '<!DOCTYPE html><html><head><meta charset="utf-8"><title>Runs'
                          "</title><style>%s</style></head><body>%s</body></html>\n" % (
                              STYLE, body))
    return out
