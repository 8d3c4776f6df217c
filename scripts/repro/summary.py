"""results/summary.md and summary.csv, regenerated from the files under results/<env>/<run>/:
success, retrieval, iterative relabelling and provenance tables per (env, scale, steps), then
the few-label studies (study.py)."""

import csv
import io
import os

from .curve import write_curve
from .files import utc_now, write_atomically
from .page import write_index
from .numbers import interval_cells, mean_std, ms_text, pooled_counts, rate_text, wilson
from .protocol import fraction_label, round_of
from .run_files import largest_eval, round_of_any
from .study import collect_studies, write_study
from .summary_runs import (FOLDS, base_method, collect_random, collect_runs, labels_label,
                           method_rows, na_reason, run_names, rule_stop_round, seed_rates)
from . import layout

CURVE = "success_vs_labels.png"
CSV_HEADER = ["table", "env", "scale", "steps", "labelled_fraction", "method", "k", "phase",
              "metric", "mean", "std", "n", "runs", "successes", "trials", "ci_low", "ci_high"]


# ------------------------------------------------------------------------------ tables

class _Group:
    """The runs of one (env, scale, steps) and where its tables go: md (text) and csv
    (rows, each starting with its table and this group's key)."""

    def __init__(self, key, members, protocol, md, rows_csv, random=None):
        self.env, self.scale, self.steps = key
        self.members = members
        self.random = random or []  # the random policy's evaluations, a row of their own
        self.protocol = protocol
        self.md = md
        self.rows_csv = rows_csv
        self.rows = method_rows(members, protocol)

    def csv_row(self, table, *rest):
        self.rows_csv.append([table, self.env, self.scale, self.steps] + list(rest))

    def phase_of(self, method):
        return self.protocol.methods[base_method(method)][1]

    def conditions_on_task(self, method):
        method = base_method(method)
        variant = self.protocol.methods[method][0] if method in self.protocol.methods else None
        return "model.conditioning=task" in self.protocol.variants.get(variant, [])

    def write(self):
        title = "%s, scale %s%s" % (self.env, self.scale,
                                    "" if self.steps is None else ", %s steps" % self.steps)
        self.md.write("\n## %s\n" % title)
        self.success()
        self.folds()
        self.na_notes()
        self.retrieval()
        self.iterative()
        self.provenance()

    def success(self):
        md = self.md
        md.write("\n### Closed-loop success\n\n")
        md.write("Mean ± std over seeds; in brackets the 95 % interval (Wilson score) of all "
                 "seeds' trials pooled.\n\n")
        md.write("| Labelled | Method | k | Train tasks (%) | Held-out tasks (%) | seeds | "
                 "trials per seed |\n|---|---|---|---|---|---|---|\n")
        for (fraction, method, k), recs in self.rows:
            if not recs:
                md.write("| %s | %s | – | n/a | n/a | – | – |\n" % (
                    fraction_label(fraction), method))
                continue
            train, held, trials, counts = self.successes(recs, self.phase_of(method))
            md.write("| %s | %s | %s | %s | %s | %d | %s |\n" % (
                labels_label(fraction, recs), method, k if k is not None else "–",
                rate_text(train, counts["train"]), rate_text(held, counts["held_out"]),
                mean_std(train)[2], ", ".join(str(t) for t in sorted(trials)) or "–"))
            for group, vals in (("train", train), ("held_out", held)):
                m, s, nn = mean_std(vals)
                self.csv_row("success", fraction, method, k, "", group + "_success", m, s, nn,
                             run_names(recs), *interval_cells(counts[group]))
        self.random_row()

    def random_row(self):
        """The floor: a policy that ignores what it sees (results/<env>/random_*/)."""
        if not self.random:
            return
        train, held = seed_rates(self.random)
        vals = {"train": train, "held_out": held}
        trials = {int((res.get("config") or {}).get("trials_per_group") or 0)
                  for res in self.random}
        counts = {g: pooled_counts(self.random, g) for g in vals}
        self.md.write("| – | Random | – | %s | %s | %d | %s |\n" % (
            rate_text(vals["train"], counts["train"]),
            rate_text(vals["held_out"], counts["held_out"]), mean_std(vals["train"])[2],
            ", ".join(str(t) for t in sorted(trials) if t) or "–"))
        for g in vals:
            m, s, nn = mean_std(vals[g])
            self.csv_row("random", "", "Random", "", "", g + "_success", m, s, nn, "random",
                         *interval_cells(counts[g]))

    def folds(self):
        """Held-out success per task of the rows whose runs rotate the held-out tasks: each
        task's trials pooled over the runs (folds x seeds) that held it out."""
        folded = [(key, recs) for key, recs in self.rows if recs and key[1].endswith(FOLDS)]
        if not folded:
            return
        md = self.md
        md.write("\n### Held-out tasks in rotation\n\nRows \"(folds)\": each fold trains on "
                 "every task but its held-out ones; the held-out success above is the mean "
                 "over folds and seeds (its seeds column counts both). Per held-out task: its trials pooled over the seeds, "
                 "in %, with the 95 % interval (Wilson score).\n\n| Labelled | Method | k | "
                 "folds | per held-out task |\n|---|---|---|---|---|\n")
        for (fraction, method, k), recs in folded:
            per_task = {}  # task -> [successes, trials, runs]
            for rec in recs:
                be = largest_eval(rec["_evals"], self.phase_of(method))
                for t in (be[2].get("trials") or []) if be else []:
                    if t.get("group") == "held_out":
                        c = per_task.setdefault(int(t["task_id"]), [0, 0, []])
                        c[0] += 1 if t.get("success") else 0
                        c[1] += 1
                        if rec not in c[2]:
                            c[2].append(rec)
            cells = []
            for task in sorted(per_task):
                kk, n, task_recs = per_task[task]
                low, high = wilson(kk, n)
                cells.append("%d: %.0f (%.0f–%.0f)" % (task, 100.0 * kk / n, 100 * low,
                                                         100 * high))
                self.csv_row("held_out_task", fraction, method, k, "task_%d" % task,
                             "held_out_success", kk / n, "", "", run_names(task_recs), kk, n,
                             low, high)
            md.write("| %s | %s | %s | %d | %s |\n" % (
                fraction_label(fraction), method, k if k is not None else "–",
                len({rec.get("fold") for rec in recs}), "; ".join(cells) or "–"))

    @staticmethod
    def successes(recs, phase):
        """Per-seed success on train and held-out tasks (None: no trials), the trials per
        seed, and {group: (successes, trials)} pooled, from each run's largest evaluation of
        phase."""
        trials, results = set(), []
        for rec in recs:
            be = largest_eval(rec["_evals"], phase)
            if not be:
                continue
            trials.add(be[0])
            results.append(be[2])
        train, held = seed_rates(results)
        counts = {g: pooled_counts(results, g) for g in ("train", "held_out")}
        return train, held, trials, counts

    def na_notes(self):
        na = sorted({(f, m) for (f, m, _), recs in self.rows if not recs})
        for f, m in na:
            self.md.write("\nn/a: %s at %s: %s.\n" % (
                m, fraction_label(f), na_reason(self.members, f, m)))

    def retrieval(self):
        md = self.md
        ks = sorted({kk for (_, method, _), recs in self.rows for rec in recs
                     for kk in rec["_phases"].get(self.phase_of(method), {}).get("tr", {})})
        md.write("\n### Trajectory retrieval (encoder of the method's model)\n\n")
        md.write("| Labelled | Method | k | %s | seeds |\n|---|---|---|%s---|\n" % (
            " | ".join("TR@%d" % kk for kk in ks), "---|" * len(ks)))
        task_conditioned = []
        for (fraction, method, k), recs in self.rows:
            if not recs:
                continue
            if self.conditions_on_task(method):
                task_conditioned.append(method)
                continue
            phase = self.phase_of(method)
            cells = []
            present = [rec for rec in recs if phase in rec["_phases"]]
            for kk in ks:
                vals = [rec["_phases"][phase]["tr"].get(kk) for rec in present]
                cells.append(ms_text(vals, 1.0, 3))
                m, s, nn = mean_std(vals)
                self.csv_row("retrieval", fraction, method, k, "", "tr_at_%d" % kk, m, s, nn,
                             run_names(present))
            md.write("| %s | %s | %s | %s | %d |\n" % (
                fraction_label(fraction), method, k if k is not None else "–",
                " | ".join(cells), len(present)))
        for method in sorted(set(task_conditioned)):
            md.write("\n%s has no row: it is conditioned on the task id, so its demo encoder "
                     "is neither trained by a loss nor used.\n" % method)

    def iterative(self):
        it = {}
        for rec in self.members:
            if rec.get("iterative"):
                it.setdefault((rec["labelled_fraction"], rec.get("variant"), rec.get("k")),
                              []).append(rec)
        if not it:
            return
        self.md.write("\n### Iterative relabelling\n\nOne row per k and phase (round r: "
                      "relabelled by the previous phase's encoder, then student r trained). "
                      "Pseudo-pairs TR@k: share of the k pseudo-pairs of each unlabelled demo "
                      "with its true task. TR@k: the phase's encoder over every demo (– where "
                      "k is not a reported k). Val. TR@1: TR@1 among the labels file's "
                      "validation demos, the quantity the stopping rule watches. Success: "
                      "closed loop, mean ± std over seeds (the pooled trials' 95 % "
                      "interval). Rule stops here: the seeds whose "
                      "rounds `--stop-on-validation-tr` would end after this student (the "
                      "first whose val. TR@1 is not above its teacher's; the study trains "
                      "every round).\n\n"
                      "| Labelled | Variant | k | Phase | Pseudo-pairs TR@k | TR@k | Val. TR@1 "
                      "| Train tasks (%) | Held-out tasks (%) | Rule stops here | seeds |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|\n")
        for (fraction, variant, k), recs in sorted(it.items(), key=lambda kv: (
                -kv[0][0], str(kv[0][1]), kv[0][2] or 0)):
            self.iterative_rows(fraction, variant, k, recs)

    def iterative_rows(self, fraction, variant, k, recs):
        rounds = max([round_of(p) for rec in recs for p in rec["_phases"]
                      if layout.is_student(p)] + [0])
        stops = [rule_stop_round(rec["_phases"]) for rec in recs]
        known = [x for x in stops if x is not None]
        m, s, nn = mean_std(stops)
        self.csv_row("iterative", fraction, variant, k, "stopping_rule", "last_round", m, s, nn,
                     run_names(recs))
        for r in range(rounds + 1):
            phase = layout.student(r) if r else layout.TEACHER
            present = [rec for rec in recs if phase in rec["_phases"]]
            if not present:
                continue
            cells = []

            def add(name, metric, vals, scale=1.0, digits=3, counts=None):
                cells.append(rate_text(vals, counts, scale, digits) if counts
                             else ms_text(vals, scale, digits))
                m, s, nn = mean_std(vals)
                self.csv_row("iterative", fraction, variant, k, name, metric, m, s, nn,
                             run_names(present), *interval_cells(counts or (0, 0)))

            if r:
                add(layout.relabel_round(r), "tr_at_k", [
                    rec["_phases"].get(layout.relabel_round(r), {}).get("tr_k")
                    for rec in present])
            else:
                cells.append("–")
            add(phase, "tr_at_k", [rec["_phases"][phase]["tr"].get(k) for rec in present])
            add(phase, "validation_tr1",
                [rec["_phases"][phase].get("validation_tr1") for rec in present])
            train, held, _, counts = self.successes(present, phase)
            add(phase, "train_success", train, 100.0, 1, counts["train"])
            add(phase, "held_out_success", held, 100.0, 1, counts["held_out"])
            cells.append("%d of %d" % (known.count(r), len(known)) if r and known else "–")
            self.md.write("| %s | %s | %s | %s | %s | %d |\n" % (
                fraction_label(fraction), variant, k, phase.replace("_", " "),
                " | ".join(cells), len(present)))

    def provenance(self):
        self.md.write("\n### Provenance\n\n| Run | Config | Seed | Dataset | Fingerprint | Git "
                      "commit | Training compute (s) | Eval compute (s) | Status |\n"
                      "|---|---|---|---|---|---|---|---|---|\n")
        for rec in sorted(self.members, key=lambda r: r["run"]):
            self.provenance_row(rec)

    def provenance_row(self, rec):
        p = rec["_pipeline"]
        phases = rec["_phases"]
        train_parts = ["%s %.0f" % (name, ph["seconds"]) for name, ph in sorted(
            phases.items(), key=lambda kv: (round_of_any(kv[0]), kv[0]))]
        total_train = sum(ph["seconds"] for ph in phases.values())
        eval_parts = ["%s %.0f" % (name[len("eval_"):], float(res.get("compute_seconds") or 0))
                      for name, res in sorted(rec["_evals"].items())]
        total_eval = sum(float(res.get("compute_seconds") or 0)
                         for res in rec["_evals"].values())
        commits = sorted({c for c in [p.get("git_commit")] + [
            res.get("git_commit") for res in rec["_evals"].values()] if c})
        cfg = "`%s`%s" % (rec.get("config"), "".join(
            " `--set %s`" % o for o in rec.get("overrides") or []))
        if rec.get("steps"):
            cfg += " (%s steps)" % rec["steps"]
        status = p.get("status") or ("n/a" if not rec.get("methods") and
                                     not rec.get("iterative") else "not run")
        self.md.write("| %s | %s | %s | `%s` | %s | %s | %s | %s | %s |\n" % (
            rec["run"], cfg, rec.get("seed"), p.get("dataset_dir") or rec.get("dataset_dir"),
            p.get("dataset_fingerprint") or "–", ", ".join(commits) or "–",
            "%.0f (%s)" % (total_train, ", ".join(train_parts)) if phases else "–",
            "%.0f (%s)" % (total_eval, ", ".join(eval_parts)) if eval_parts else "–", status))
        for metric, total in (("training_compute_seconds", total_train),
                              ("eval_compute_seconds", total_eval)):
            self.csv_row("provenance", rec.get("labelled_fraction"), rec.get("variant"),
                         rec.get("k"), "", metric, total, "", "", rec["run"])


# ------------------------------------------------------------------------------- files

def group_order(protocol):
    def key(group):
        env, scale, steps = group
        return (protocol.envs.index(env) if env in protocol.envs else 9,
                list(protocol.scales).index(scale) if scale in protocol.scales else 9,
                steps or 0)
    return key


def render(runs, protocol, studies=None, random=None):
    """(summary.md text, summary.csv rows without the header) of the runs and of the
    few-label studies ({env: [study run, ...]}, after the runs); random: {env: [the random
    policy's results.json, ...]}, a row in the env's first success table."""
    studies = studies or {}
    random = dict(random or {})
    groups = {}
    for rec in runs:
        groups.setdefault((rec.get("env"), rec.get("scale"), rec.get("steps")), []).append(rec)
    md = io.StringIO()
    rows_csv = []
    md.write("# Results\n\nRegenerated by `scripts/reproduce.py` from the files under "
             "`results/<env>/<run>/` (%s). Success: closed-loop success rate in %%, mean ± "
             "sample std over seeds (one value: one seed), and in brackets the 95 %% interval "
             "(Wilson score) of the trials of all seeds pooled: it covers the chance in which "
             "trials succeed, not how much another training seed would differ (the ± std "
             "says that). TR@k: trajectory retrieval over "
             "every dataset demo (k capped at N - 1). Labelled: every label a run used "
             "(its pipeline.yaml, labels_used): the labelled fraction of each training task's "
             "demos, and \"+ validation\" where a stopping rule also read the validation "
             "labels; the validation demos that condition the evaluation's trials decide "
             "nothing in training. Protocol: README, \"Reproducing the results\".\n" % utc_now())
    if not runs and not studies:
        md.write("\nNo results yet.\n")
    for key in sorted(groups, key=group_order(protocol)):
        _Group(key, groups[key], protocol, md, rows_csv, random.pop(key[0], None)).write()
    for env in sorted(studies, key=lambda e: group_order(protocol)((e, None, None))):
        write_study(md, lambda *row: rows_csv.append(list(row)), env, studies[env])
    return md.getvalue(), rows_csv


def csv_text(rows):
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(CSV_HEADER)
    for row in rows:
        row = list(row) + [None] * (len(CSV_HEADER) - len(row))
        w.writerow(["" if v is None else ("%.6g" % v if isinstance(v, float) else v)
                    for v in row])
    return out.getvalue()


def write_summary(results, protocol):
    """Rewrites <results>/summary.md and summary.csv from whatever runs exist, each run's
    report page and the index page of them all."""
    md, rows = render(collect_runs(results), protocol, collect_studies(results),
                      collect_random(results))
    os.makedirs(results, exist_ok=True)
    write_atomically(os.path.join(results, "summary.md"), md)
    write_atomically(os.path.join(results, "summary.csv"), csv_text(rows))
    write_curve(results, rows, protocol, os.path.join(results, CURVE))
    write_index(results)
