"""The few-label study section of results/summary.md: pipeline directories run by hand
(results/<env>/few_label_study/<option>_seed<S>/, each a `pipeline --out` directory with
its eval_<phase> evaluations), one row per option and phase, mean ± std over seeds.

An option is its directory name without the seed; what it trained with is read from the
files (the view-loss weight from the phases' config.yaml, selection and k from
relabel.yaml), so the row shows what ran, not what the name says."""

import os
import re

from .files import load_yaml
from .numbers import interval_cells, mean_std, ms_text, pooled_counts, rate_text
from .protocol import fraction_label
from .run_files import largest_eval, read_evals, read_phase, round_of_any
from . import layout

STUDY_DIR = "few_label_study"
_SEEDED = re.compile(r"^(?P<option>.+)_seed(?P<seed>\d+)$")
SELECTED = "selected"


def phase_order(phase):
    """teacher, student_1, student_2, ..., selected: the round (relabel rounds belong to
    their student)."""
    return 1000 if phase == SELECTED else round_of_any(phase)[0]


def selected_student(phases):
    """The pipeline's rule: the student with the highest validation TR@1, the earlier on a
    tie; None where there are fewer than two students to choose from."""
    students = sorted((p for p in phases if layout.is_student(p)), key=phase_order)
    scored = [p for p in students if phases[p].get("validation_tr1") is not None]
    if len(scored) < 2:
        return None
    return max(scored, key=lambda p: (phases[p]["validation_tr1"], -phase_order(p)))


def success_of(res, group):
    """Mean success over the evaluation's seeds in group (train or held_out), or None."""
    vals = [s[group]["success"] for s in (res or {}).get("per_seed", [])
            if s.get(group, {}).get("trials")]
    return sum(vals) / len(vals) if vals else None


def read_study_phase(sdir, phase, evals):
    """One phase of one study run: the numbers its row needs, or None without phase.yaml."""
    ph = read_phase(os.path.join(sdir, phase), phase)
    if not ph:
        return None
    cfg = load_yaml(os.path.join(sdir, phase, "config.yaml")) or {}
    out = {"tr1": ph["tr"].get(1), "validation_tr1": ph["validation_tr1"],
           "weight": (cfg.get("loss") or {}).get("self_supervised_weight"),
           "fingerprint": ph["fingerprint"]}
    if phase != layout.TEACHER:
        rel = layout.relabel_round(phase_order(phase))
        rl = read_phase(os.path.join(sdir, rel), rel) or {}
        out.update({"pairs": rl.get("pairs"), "precision": rl.get("tr_k"),
                    "selection": rl.get("selection"), "k": rl.get("k")})
    best = largest_eval(evals, phase)
    res = best[2] if best else None
    for group in ("train", "held_out"):
        out[group] = success_of(res, group)
        out[group + "_counts"] = pooled_counts([res], group)
    return out


def read_study_run(sdir):
    """{'option', 'seed', 'fraction', 'phases': {phase: numbers}}, or None when sdir is not
    <option>_seed<S> with a pipeline.yaml."""
    m = _SEEDED.match(os.path.basename(sdir))
    p = load_yaml(os.path.join(sdir, layout.PIPELINE_FILE))
    if not m or not isinstance(p, dict):
        return None
    phases = {}
    evals = read_evals(sdir)
    for entry in os.listdir(sdir):
        if layout.is_trainer(entry):
            ph = read_study_phase(sdir, entry, evals)
            if ph:
                phases[entry] = ph
    best = selected_student(phases)
    if best:
        phases[SELECTED] = dict(phases[best], selected=best)
    return {"option": m.group("option"), "seed": int(m.group("seed")),
            "fraction": p.get("labelled_fraction"), "phases": phases,
            "name": os.path.basename(sdir)}


def collect_studies(results):
    """{env: [study run, ...]} over results/<env>/few_label_study/*/."""
    out = {}
    for env in sorted(os.listdir(results)) if os.path.isdir(results) else []:
        sroot = os.path.join(results, env, STUDY_DIR)
        if not os.path.isdir(sroot):
            continue
        runs = [read_study_run(os.path.join(sroot, n)) for n in sorted(os.listdir(sroot))]
        runs = [r for r in runs if r]
        if runs:
            out[env] = runs
    return out


def _same(vals):
    vals = sorted({v for v in vals if v is not None}, key=str)
    return ", ".join(str(v) for v in vals) if vals else "–"


def study_rows(runs):
    """[(option, phase, [(seed, numbers), ...]), ...] in option then round order."""
    rows = {}
    for run in runs:
        for phase, ph in run["phases"].items():
            rows.setdefault((run["option"], phase), []).append((run, ph))
    return [(o, ph, sorted(members, key=lambda m: m[0]["seed"]))
            for (o, ph), members in sorted(rows.items(),
                                           key=lambda kv: (kv[0][0], phase_order(kv[0][1])))]


def write_study(md, csv_row, env, runs):
    """The section of one env: md is a text stream, csv_row(table, env, ...) adds a CSV row."""
    md.write("\n## %s, few-label study\n\nHand runs of `pipeline` under `results/%s/%s/` "
             "(one directory per option and seed, files as the pipeline and eval.launch "
             "wrote them; README, \"Reproducing the results\"). Pairs: pseudo-pairs the "
             "student trained on, with the share whose two demos have the same true task. "
             "View-loss weight: `loss.self_supervised_weight` of the phase. Selected: per seed "
             "the student with the highest validation TR@1 (as `pipeline.yaml` names it), "
             "where a run has two or more; choosing read the labels file's validation demos "
             "too, so a selected row's labels are its labelled fraction plus those "
             "(\"+ validation\"; the protocol's splits keep 10 %% of each training task's "
             "demos for validation: at 5 %% that is twice the labelled demos). "
             "Success: the phase's largest evaluation, mean ± "
             "sample std over seeds, in brackets the 95 %% interval (Wilson score) of the "
             "seeds' trials pooled.\n\n" % (
                 env, env, STUDY_DIR))
    md.write("| Option | Labelled | Phase | View-loss weight | Selection | k | Pairs | "
             "Pair precision | TR@1 | Validation TR@1 | Train tasks (%) | Held-out tasks (%) "
             "| seeds | Dataset |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    for option, phase, members in study_rows(runs):
        phs = [ph for _, ph in members]
        names = " ".join(run["name"] for run, _ in members)
        student = phase != layout.TEACHER
        label = phase
        if phase == SELECTED:
            label = "selected (%s)" % "/".join(ph["selected"] for ph in phs)

        def col(key, scale=1.0, digits=3, metric=None):
            vals = [None if ph.get(key) is None else float(ph[key]) for ph in phs]
            if metric:
                m, s, n = mean_std(vals)
                csv_row("study", env, "", "", members[0][0]["fraction"], option, "", phase,
                        metric, m, s, n, names)
            return ms_text(vals, scale, digits)

        def success_col(group):
            vals = [ph.get(group) for ph in phs]
            k = sum(ph.get(group + "_counts", (0, 0))[0] for ph in phs)
            n = sum(ph.get(group + "_counts", (0, 0))[1] for ph in phs)
            m, s, nn = mean_std(vals)
            csv_row("study", env, "", "", members[0][0]["fraction"], option, "", phase,
                    group + "_success", m, s, nn, names, *interval_cells((k, n)))
            return rate_text(vals, (k, n))

        md.write("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n" % (
            option, fraction_label(members[0][0]["fraction"] or 0)
            + (" + validation" if phase == SELECTED else ""), label,
            _same(ph.get("weight") for ph in phs),
            _same(ph.get("selection") for ph in phs) if student else "–",
            _same(ph.get("k") for ph in phs) if student else "–",
            _same(ph.get("pairs") for ph in phs) if student else "–",
            col("precision", 1.0, 3, "pair_precision") if student else "–",
            col("tr1", 1.0, 3, "tr_at_1"), col("validation_tr1", 1.0, 3, "validation_tr_at_1"),
            success_col("train"), success_col("held_out"),
            "/".join(str(run["seed"]) for run, _ in members),
            _same(ph.get("fingerprint") for ph in phs)))
