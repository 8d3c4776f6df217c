"""What the summaries read of a pipeline directory's files: phase.yaml, relabel.yaml and the
eval_<phase>[_<T>trials]/results.json beside them."""

import os

from .files import load_json, load_yaml
from . import layout


def scores_of(node):
    out = {}
    for k, v in (node or {}).items():
        try:
            out[int(k)] = float(v)
        except (TypeError, ValueError):
            pass
    return out


def round_of_any(phase):
    """Sort key of a phase or relabel round: teacher, relabel 1, student 1, relabel 2, ..."""
    parts = phase.rsplit("_", 1)
    if phase == layout.TEACHER or len(parts) < 2 or not parts[1].isdigit():
        return (0, 0)
    return (int(parts[1]), 0 if phase.startswith("relabel") else 1)


def read_phase(sub, entry):
    """What the summaries use of a phase.yaml or relabel.yaml; None where there is none."""
    if layout.is_trainer(entry):
        y = load_yaml(os.path.join(sub, layout.PHASE_FILE))
        if y:
            return {"tr": scores_of(y.get("tr_scores")),
                    "seconds": float(y.get("compute_seconds") or 0.0),
                    "step": y.get("step"), "git": y.get("git_commit"),
                    "fingerprint": y.get("dataset_fingerprint"),
                    "validation_tr1": y.get("validation_tr1")}
    elif layout.relabel_round_of(entry):
        y = load_yaml(os.path.join(sub, layout.RELABEL_FILE))
        if y:
            return {"tr": scores_of(y.get("tr_scores")),
                    "tr_k": float(y["tr_score"]) if y.get("tr_score") is not None else None,
                    "k": y.get("k"),
                    "selection": (y.get("request") or {}).get("selection"),
                    "seconds": float(y.get("seconds") or 0.0),
                    "pairs": y.get("num_pairs")}
    return None


def read_evals(rdir):
    """{eval_... entry: its results.json} of the evaluations in rdir."""
    evals = {}
    for entry in sorted(os.listdir(rdir)):
        if entry.startswith("eval_"):
            res = load_json(os.path.join(rdir, entry, layout.RESULTS_FILE))
            if res:
                evals[entry] = res
    return evals


def largest_eval(evals, phase):
    """(trials, name, results.json) of eval_<phase> or eval_<phase>_* with the most trials
    (several trial counts may exist); None without one."""
    best = None
    for name, res in sorted(evals.items()):
        if name != "eval_" + phase and not name.startswith("eval_%s_" % phase):
            continue
        trials = (res.get("config") or {}).get("trials_per_group", 0)
        if best is None or trials > best[0]:
            best = (trials, name, res)
    return best
