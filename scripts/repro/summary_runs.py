"""The runs under results/<env>/<run>/ and their table rows per (labelled fraction, method, k)."""

import os

from .files import load_json, load_yaml
from .protocol import fraction_label, round_of
from .run_files import read_evals, read_phase
from . import layout


def read_run(rdir):
    """run.yaml of rdir with _dir, _pipeline, _phases and _evals added; None without one."""
    rec = load_yaml(os.path.join(rdir, "run.yaml"))
    if not isinstance(rec, dict):
        return None
    rec["_dir"] = rdir
    rec["_pipeline"] = load_yaml(os.path.join(rdir, layout.PIPELINE_FILE)) or {}
    entries = sorted(os.listdir(rdir))
    phases = {}
    for entry in entries:
        ph = read_phase(os.path.join(rdir, entry), entry)
        if ph:
            phases[entry] = ph
    rec["_phases"] = phases
    rec["_evals"] = read_evals(rdir)
    return rec


def collect_runs(results):
    """Every run under results/<env>/<run>/ that has a run.yaml, in name order."""
    runs = []
    for env in sorted(os.listdir(results)) if os.path.isdir(results) else []:
        edir = os.path.join(results, env)
        if not os.path.isdir(edir):
            continue
        for name in sorted(os.listdir(edir)):
            rec = read_run(os.path.join(edir, name))
            if rec is not None:
                runs.append(rec)
    return runs


def collect_random(results):
    """{env: [results.json of every results/<env>/random_*/ evaluation]}: the random policy,
    the floor beside the tables."""
    out = {}
    for env in sorted(os.listdir(results)) if os.path.isdir(results) else []:
        edir = os.path.join(results, env)
        for name in sorted(os.listdir(edir)) if os.path.isdir(edir) else []:
            if not name.startswith("random_"):
                continue
            res = load_json(os.path.join(edir, name, layout.RESULTS_FILE))
            if isinstance(res, dict):
                out.setdefault(env, []).append(res)
    return out


def seed_rates(results):
    """(train, held-out) success of every seed of the evaluations' results.json contents, in
    order (None: the group had no trials)."""
    seeds = [s for res in results for s in res.get("per_seed", [])]
    return ([s["train"]["success"] if s["train"]["trials"] else None for s in seeds],
            [s["held_out"]["success"] if s["held_out"]["trials"] else None for s in seeds])


def method_rows(runs, protocol):
    """[((fraction, method, k or None), [run, ...]), ...] over runs claiming the method; a
    teacher method keeps one run per seed (the default-k one first). n/a rows: no runs."""
    rows = {}
    for rec in runs:
        folded = rec.get("fold") is not None
        for method, phase in (rec.get("methods") or {}).items():
            k = rec.get("k") if round_of(phase) > 0 else None
            rows.setdefault((rec["labelled_fraction"], folds_name(method, folded), k),
                            []).append(rec)
        for method in (rec.get("not_applicable") or {}):
            rows.setdefault((rec["labelled_fraction"], folds_name(method, folded), None), [])
    for key, members in rows.items():
        if key[2] is None:
            by_seed = {}
            for rec in sorted(members, key=lambda r: (r.get("k") != protocol.default_k,
                                                      r.get("k") or 0)):
                by_seed.setdefault((rec.get("seed"), rec.get("fold")), rec)
            rows[key] = list(by_seed.values())
    order = protocol.method_order
    return sorted(rows.items(), key=lambda kv: (
        -kv[0][0], order.index(base_method(kv[0][1])) if base_method(kv[0][1]) in order
        else 99, kv[0][1] != base_method(kv[0][1]), kv[0][2] or 0))


FOLDS = " (folds)"


def folds_name(method, folded):
    """A method's row name: runs with held-out tasks in rotation get their own row."""
    return method + FOLDS if folded else method


def base_method(name):
    return name[:-len(FOLDS)] if name.endswith(FOLDS) else name


def na_reason(runs, fraction, method):
    for rec in runs:
        if rec["labelled_fraction"] == fraction and method in (rec.get("not_applicable") or {}):
            return rec["not_applicable"][method]
    return ""


def labels_label(fraction, recs):
    """The Labelled cell: every label the rows' runs used. pipeline.yaml's labels_used counts
    validation labels only where a stopping rule read them; such a row says so, with the
    fraction of all labels used (mean over its runs)."""
    used = [(r.get("_pipeline") or {}).get("labels_used") or {} for r in recs]
    read = [u for u in used if u.get("validation")]
    if not read:
        return fraction_label(fraction)
    total = sum(float(u["fraction"]) for u in read) / len(read)
    return "%s + validation (%g %% in all)" % (fraction_label(fraction), round(100 * total, 1))


def run_names(recs):
    return " ".join(r["run"] for r in recs)


def rule_stop_round(phases):
    """The round after which the stopping rule would end a run's rounds: the first student
    whose validation TR@1 is not above the previous encoder's, else the last trained
    round; None where a validation TR@1 it needs is missing."""
    prev = phases.get(layout.TEACHER, {}).get("validation_tr1")
    r = 0
    while layout.student(r + 1) in phases:
        r += 1
        val = phases[layout.student(r)].get("validation_tr1")
        if prev is None or val is None:
            return None
        if not val > prev:
            return r
        prev = val
    return r or None
