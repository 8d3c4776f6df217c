"""The steps of the protocol per env: dataset, labels, training pipelines, evaluations, and
the copies of their small result files. A step whose result exists is skipped."""

import os
import shlex
import shutil
import sys
import time

import yaml

from .datasets import Datasets, dataset_key
from .errors import StepFailed, need_ros
from .files import copy_atomically, load_json, load_yaml, log_tail, say, utc_now, \
    write_atomically
from .protocol import fold_tasks, fraction_label, pct_text, round_of
from .summary import write_summary
from . import layout

EVAL_FILES = ["results.md", layout.RESULTS_FILE, "summary.csv", "trials.csv"]
PHASE_FILES = [layout.PHASE_FILE, "config.yaml", "metrics.csv", "loss_curves.png"]


def eval_name(phase, trials):
    return "eval_%s_%dtrials" % (phase, trials)


def num_unlabelled(labels):
    y = load_yaml(labels) or {}
    return len(y.get("unlabelled") or [])


class Reproducer:
    """Runs a plan (plan.make_plan) through a command layer (commands.Commands)."""

    def __init__(self, args, protocol, commands):
        self.args = args
        self.protocol = protocol
        self.commands = commands
        self.work = os.path.abspath(args.work)
        self.results = os.path.abspath(args.results)
        self.commands.start()
        self.failures = []
        self.commit = commands.git_commit()
        self.datasets = Datasets(protocol, args.scale, self.work, args.dataset_dir, commands)

    # --- bookkeeping -------------------------------------------------------------------

    def fail(self, what, log):
        self.failures.append(what)
        say("  FAILED: %s; log %s; its tail:" % (what, log))
        sys.stdout.write("".join("    | " + line for line in log_tail(log).splitlines(True)))
        sys.stdout.flush()

    def report(self, env, step, error):
        """Counts a failed step and says why (with its command's log tail, if one ran)."""
        if error.log:
            self.fail(str(error), error.log)
        else:
            self.failures.append(str(error))
            say("%-9s %-9s FAILED: %s" % (env, step, error))

    def run_dir(self, run):
        return os.path.join(self.work, run.env, run.name)

    def results_dir(self, run):
        return os.path.join(self.results, run.env, run.name)

    # --- labels --------------------------------------------------------------------------

    def ensure_labels(self, env, dataset, fraction, seed, fold=None):
        """The labels file of (fraction, seed) holding out the fold's tasks (None: the
        env's held_out), made by make_split where it does not exist yet."""
        key = dataset_key(dataset)
        held_out = fold_tasks(self.protocol, env, fold)[1]
        out = os.path.join(self.work, env, "labels", "%s_f%s%s_seed%d.yaml" % (
            key, pct_text(fraction), "" if fold is None else "_fold%d" % fold, seed))
        if os.path.isfile(out):
            return out
        log = os.path.join(self.work, env, "labels", "make_split.log")
        cmd = [self.commands.tool("make_split"), "--dataset", dataset,
               "--fraction", "%g" % fraction, "--seed", str(seed),
               "--held-out", ",".join(map(str, held_out)),
               "--out", out + ".part"]
        t0 = time.monotonic()
        rc = self.commands.run(cmd, log)
        self.commands.check()
        if rc != 0 or not os.path.isfile(out + ".part"):
            raise StepFailed("make_split %s %s seed %d (rc %d)" % (
                env, fraction_label(fraction), seed, rc), log)
        os.replace(out + ".part", out)
        say("%-9s labels    %s seed %d done in %.1f s -> %s" % (
            env, fraction_label(fraction), seed, time.monotonic() - t0, out))
        return out

    # --- pipelines -----------------------------------------------------------------------

    def pipeline_command(self, run, dataset, labels, rounds):
        cmd = [self.commands.tool("pipeline"), "--config", run.config,
               "--dataset", dataset, "--labels", labels,
               "--out", os.path.join(self.run_dir(run), "pipeline"),
               "--rounds", str(rounds), "--k", str(run.k), "--seed", str(run.seed)]
        if run.steps:
            cmd += ["--teacher-steps", str(run.steps), "--student-steps", str(run.steps)]
        for o in run.overrides:
            cmd += ["--set", o]
        cmd += self.protocol.variant_pipeline_args.get(run.variant, [])
        if self.args.threads:  # a speed knob: a resumed pipeline may change it
            cmd += ["--set", "threads=%d" % self.args.threads]
        if self.args.precision:  # recorded in each phase's config.yaml as the one that ran
            cmd += ["--set", "precision=%s" % self.args.precision]
        return cmd

    def pipeline_state(self, run):
        """(complete, rounds recorded) from pipeline.yaml (written by the pipeline tool)."""
        pdir = os.path.join(self.run_dir(run), "pipeline")
        y = load_yaml(os.path.join(pdir, layout.PIPELINE_FILE)) or {}
        rounds = int(y.get("rounds") or 0)
        complete = (y.get("status") == "complete" and rounds >= run.rounds and
                    os.path.isfile(os.path.join(pdir, "report", "report.md")))
        return complete, rounds

    def teacher_dir(self, run):
        return os.path.join(self.run_dir(run), "pipeline", layout.TEACHER)

    def teacher_complete(self, run):
        y = load_yaml(os.path.join(self.teacher_dir(run), layout.PHASE_FILE)) or {}
        return bool(y.get("complete")) and os.path.isdir(str(y.get("checkpoint")))

    def share_teacher(self, run, runs):
        """Runs that differ only in k and rounds train the same teacher: the first one
        trained is linked into the others' pipeline dirs (the pipeline skips a trained
        phase), its phase.yaml pointing at the copy. Returns the donor run, or None."""
        if os.path.exists(os.path.join(self.teacher_dir(run), layout.PHASE_FILE)):
            return None
        for other in runs:
            if other is run or teacher_key(other) != teacher_key(run):
                continue
            if not self.teacher_complete(other):
                continue
            src, dst = self.teacher_dir(other), self.teacher_dir(run)
            if os.path.exists(dst):
                shutil.rmtree(dst)  # a teacher stopped midway: the shared one replaces it
            shutil.copytree(src, dst, symlinks=True, copy_function=link_or_copy,
                            ignore=shutil.ignore_patterns(layout.PHASE_FILE, "*.tmp"))
            with open(os.path.join(src, layout.PHASE_FILE)) as f:
                text = f.read()
            # phase.yaml last: without it the pipeline would retrain the teacher.
            write_atomically(os.path.join(dst, layout.PHASE_FILE), text.replace(src, dst))
            return other
        return None

    def ensure_pipeline(self, run, dataset, labels, runs=()):
        complete, recorded = self.pipeline_state(run)
        label = "%-9s pipeline  %s" % (run.env, run.name)
        if complete:
            say("%s skipped (complete, rounds %d)" % (label, recorded))
            return True
        donor = self.share_teacher(run, runs)
        if donor is not None:
            say("%s teacher shared from %s (the same config, overrides, seed and labels)" % (
                label, donor.name))
            self.write_run_record(run, dataset, labels, teacher_from=donor.name)
        rounds = max(run.rounds, recorded)  # never lower what an earlier run asked for
        cmd = self.pipeline_command(run, dataset, labels, rounds)
        log = os.path.join(self.run_dir(run), "logs", "pipeline.log")
        self.write_run_record(run, dataset, labels, {"pipeline": cmd})
        say("%s running (rounds %d) -> %s" % (label, rounds, log))
        t0 = time.monotonic()
        rc = self.commands.run(cmd, log)
        self.commands.check()
        complete, _ = self.pipeline_state(run)
        if rc != 0 or not complete:
            self.fail("pipeline %s/%s (rc %d%s)" % (
                run.env, run.name, rc, "" if rc else ", not complete"), log)
            return False
        say("%s done in %.1f s" % (label, time.monotonic() - t0))
        return True

    # --- evaluations ---------------------------------------------------------------------

    def eval_command(self, run, phase, dataset, labels, trials, edir, ns):
        cmd = (["roslaunch", "ssosil", "eval.launch"] + self.protocol.launch_env(run.env) +
               ["checkpoint:=" + os.path.join(self.run_dir(run), "pipeline", phase),
                "dataset:=" + dataset, "labels:=" + labels, "trials:=%d" % trials,
                "seeds:=%d" % run.seed, "out:=" + edir, "ns:=" + ns])
        if self.args.episode_timeout:
            cmd.append("episode_timeout:=%g" % self.args.episode_timeout)
        return cmd

    def ensure_eval(self, run, phase, dataset, labels, trials):
        name = eval_name(phase, trials)
        edir = os.path.join(self.run_dir(run), name)
        label = "%-9s eval      %s/%s" % (run.env, run.name, name)
        if os.path.isfile(os.path.join(edir, layout.RESULTS_FILE)):
            say("%s skipped (results.json exists)" % label)
            return True
        if os.path.exists(edir):
            shutil.rmtree(edir)  # results.json is written last: the rest is partial
        need_ros(self.commands)
        log_dir = os.path.join(self.run_dir(run), "logs")
        log = os.path.join(log_dir, name + ".log")
        ns, ros = self.commands.ros_env(log_dir)
        cmd = self.eval_command(run, phase, dataset, labels, trials, edir, ns)
        self.write_run_record(run, dataset, labels, {name: cmd})
        say("%s running (%d trials per group, seed %d) -> %s" % (label, trials, run.seed, log))
        t0 = time.monotonic()
        rc = self.commands.run(cmd, log, ros)
        self.commands.check()
        res = load_json(os.path.join(edir, layout.RESULTS_FILE))
        if res is None:
            self.fail("eval %s/%s/%s (rc %d, no results.json)" % (run.env, run.name, name, rc),
                      log)
            return False
        errors = sum(1 for t in res.get("trials", []) if t.get("error"))
        s = res.get("summary", {})
        ho = s.get("held_out") or {}
        say("%s done in %.1f s: train %.1f %%, held-out %s%s" % (
            label, time.monotonic() - t0, 100.0 * s.get("train", {}).get("mean", 0.0),
            "%.1f %%" % (100.0 * ho["mean"]) if "mean" in ho else "n/a",
            "; %d trials did not run to their end (counted as failures)" % errors
            if errors else ""))
        return True

    # --- results -------------------------------------------------------------------------

    def write_run_record(self, run, dataset, labels, commands=None, teacher_from=None):
        """results/<env>/<run>/run.yaml: what the run is and how it was made (merged)."""
        path = os.path.join(self.results_dir(run), "run.yaml")
        rec = load_yaml(path) or {}
        if teacher_from:
            rec["teacher_from"] = teacher_from
        methods = dict(rec.get("methods") or {})
        methods.update(run.methods)
        na = dict(rec.get("not_applicable") or {})
        na.update(run.na)
        for m in methods:
            na.pop(m, None)
        cmds = dict(rec.get("commands") or {})
        for k, v in (commands or {}).items():
            cmds[k] = " ".join(shlex.quote(c) for c in v)
        rec.update({
            "run": run.name, "env": run.env, "scale": run.scale,
            "labelled_fraction": run.fraction, "variant": run.variant,
            "config": run.config, "overrides": run.overrides, "seed": run.seed, "k": run.k,
            "steps": run.steps, "rounds": max(run.rounds, int(rec.get("rounds") or 0)),
            "methods": methods, "not_applicable": na,
            "iterative": bool(run.iterative or rec.get("iterative")),
            "fold": run.fold, "held_out_tasks": run.held_out, "dataset_dir": dataset,
            "labels_file": labels, "work_dir": self.run_dir(run), "commands": cmds,
            "runner_git_commit": self.commit, "updated": utc_now()})
        if dataset and os.path.isfile(os.path.join(dataset, "index.csv")):
            rec["dataset_key"] = dataset_key(dataset)
        write_atomically(path, yaml.safe_dump(rec, sort_keys=False, allow_unicode=True))

    def sync_results(self, run, dataset, labels):
        """Copies the run's small result files to results/<env>/<run>/."""
        src, dst = self.run_dir(run), self.results_dir(run)
        pdir = os.path.join(src, "pipeline")
        self.write_run_record(run, dataset, labels)
        # The labels file the pipeline trained with, else the one it is about to use.
        trained = (load_yaml(os.path.join(pdir, layout.PIPELINE_FILE)) or {}).get("labels_file")
        for lab in (trained, labels):
            if lab and os.path.isfile(lab):
                copy_atomically(lab, os.path.join(dst, "labels.yaml"))
                break
        if self.pipeline_state(run)[0]:
            copy_atomically(os.path.join(pdir, layout.PIPELINE_FILE),
                            os.path.join(dst, layout.PIPELINE_FILE))
            for entry in sorted(os.listdir(pdir)):
                copy_pipeline_entry(os.path.join(pdir, entry), os.path.join(dst, entry), entry)
        if os.path.isdir(src):
            for entry in sorted(os.listdir(src)):
                edir = os.path.join(src, entry)
                # results.json is written last: without it the evaluation is partial.
                if entry.startswith("eval_") and os.path.isfile(
                        os.path.join(edir, layout.RESULTS_FILE)):
                    copy_files(edir, os.path.join(dst, entry), EVAL_FILES)

    # --- the whole thing -----------------------------------------------------------------

    def run_env(self, env, runs, seeds, trials):
        try:
            dataset = self.datasets.ensure(env)
        except StepFailed as e:
            self.report(env, "dataset", e)
            say("%-9s skipped: no dataset" % env)
            return
        labels = self.make_labels(env, dataset, runs)
        ok = self.train(runs, dataset, labels)
        self.evaluate(env, runs, dataset, labels, ok, trials)

    def make_labels(self, env, dataset, runs):
        """{(fraction, seed): labels file, or None where make_split failed}; drops the
        relabelling a run cannot have (k not below its unlabelled demos)."""
        labels = {}
        for run in runs:
            key = labels_key(run)
            if key not in labels:
                try:
                    labels[key] = self.ensure_labels(env, dataset, run.fraction, run.seed,
                                                     run.fold)
                except StepFailed as e:
                    self.report(env, "labels", e)
                    labels[key] = None
            if labels[key] is not None and run.rounds > 0:
                self.drop_relabelling_beyond(run, num_unlabelled(labels[key]))
        return labels

    @staticmethod
    def drop_relabelling_beyond(run, n_unl):
        """A student needs k neighbours among the unlabelled demos: with k >= their number,
        its methods (and the iterative study) are n/a."""
        if run.k < n_unl:
            return
        why = "k %d >= %d unlabelled demos" % (run.k, n_unl)
        for m, phase in list(run.methods.items()):
            if round_of(phase) > 0:
                run.na[m] = why
                del run.methods[m]
        if run.iterative:
            say("%-9s iterative %s n/a: %s" % (run.env, run.name, why))
        run.iterative = False
        run.rounds = max([round_of(p) for p in run.methods.values()] + [0])

    def train(self, runs, dataset, labels):
        """{run name: pipeline complete} over the runs that train."""
        ok = {}
        for run in runs:
            lab = labels.get(labels_key(run))
            if not run.active or lab is None:
                if lab is not None and run.na:
                    self.write_run_record(run, dataset, lab)
                continue
            ok[run.name] = self.ensure_pipeline(run, dataset, lab, runs)
            self.sync_results(run, dataset, lab)
        return ok

    def evaluate(self, env, runs, dataset, labels, ok, trials):
        for run in runs:
            if not ok.get(run.name):
                if run.name in ok:
                    for phase in run.eval_phases():
                        say("%-9s eval      %s/%s skipped (its pipeline failed)" % (
                            env, run.name, eval_name(phase, trials)))
                continue
            lab = labels[labels_key(run)]
            for phase in run.eval_phases():
                try:
                    self.ensure_eval(run, phase, dataset, lab, trials)
                except StepFailed as e:
                    self.report(env, "eval", e)
                self.sync_results(run, dataset, lab)
            write_summary(self.results, self.protocol)

    def main(self, plan, seeds, trials):
        for env, runs in plan.items():
            self.run_env(env, runs, seeds, trials)
            write_summary(self.results, self.protocol)


def labels_key(run):
    """What a run's labels file depends on."""
    return (run.fraction, run.seed, run.fold)


def teacher_key(run):
    """What a run's teacher depends on (k and the rounds only shape its students)."""
    return (run.env, run.variant, run.config, tuple(run.overrides), run.seed, run.steps,
            run.fraction, run.fold)


def link_or_copy(src, dst):
    try:
        os.link(src, dst)
    except OSError:
        shutil.copy2(src, dst)


def copy_files(src_dir, dst_dir, names):
    for f in names:
        if os.path.isfile(os.path.join(src_dir, f)):
            copy_atomically(os.path.join(src_dir, f), os.path.join(dst_dir, f))


def copy_pipeline_entry(sub, dst, entry):
    """The small files of one entry of a pipeline dir: a phase, a relabel round, the report."""
    if layout.is_trainer(entry):
        copy_files(sub, dst, PHASE_FILES)
    elif layout.relabel_round_of(entry):
        copy_files(sub, dst, [layout.RELABEL_FILE])
    elif entry == layout.REPORT_DIR:
        copy_files(sub, dst, [f for f in sorted(os.listdir(sub))
                              if f in ("report.md", "report.csv") or f.endswith(".png")])
