"""A command layer for tests: records each command instead of starting it and writes the
files the real program would (collect.launch, make_split, pipeline, eval.launch), so the
runner's skip and resume logic sees what it would see after real runs."""

import csv
import json
import math
import os

from repro.errors import Interrupted


def launch_arg(cmd, name):
    for a in cmd:
        if a.startswith(name + ":="):
            return a[len(name) + 2:]
    return None


def option(cmd, name):
    return cmd[cmd.index(name) + 1] if name in cmd else None


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def kind(cmd):
    """collect, eval, make_split or pipeline."""
    if cmd[0] == "roslaunch":
        return {"collect.launch": "collect", "eval.launch": "eval"}[cmd[2]]
    return os.path.basename(cmd[0])


class FakeCommands:
    """stop: a predicate on the command list; the first command it matches is cut short
    (it leaves partial output, as a killed one would) and the invocation is stopped, as by
    Ctrl-C. fail: a predicate; matching commands exit 1 and write nothing. unlabelled: the
    unlabelled demos per training task that make_split leaves (None: by the fraction)."""

    def __init__(self, stop=None, fail=None, unlabelled=None):
        self.stop = stop
        self.fail = fail
        self.unlabelled = unlabelled
        self.commands = []
        self.stopping = False
        self.started = False
        self.launches = 0
        self.teachers_trained = []  # the --out of each pipeline that trained its teacher

    # --- the command layer's interface ----------------------------------------------------

    def start(self):
        self.started = True

    def tool(self, name):
        return "/fake/bin/" + name

    def missing_tools(self, names):
        return []

    def ros_available(self):
        return True

    def ros_env(self, log_dir):
        self.launches += 1
        return "fake_%d" % self.launches, {"ROS_LOG_DIR": os.path.join(log_dir, "ros")}

    def check(self):
        if self.stopping:
            raise Interrupted()

    def git_commit(self):
        return "fakecommit"

    def run(self, cmd, log_path, extra_env=None):
        self.check()
        self.commands.append(list(cmd))
        write(log_path, "fake log of %s\n" % " ".join(cmd))
        if self.fail and self.fail(cmd):
            return 1
        cut = bool(self.stop and self.stop(cmd))
        getattr(self, "_" + kind(cmd))(cmd, cut)
        if cut:
            self.stop = None
            self.stopping = True
            return 130
        return 0

    # --- what each command leaves behind ------------------------------------------------

    def of_kind(self, name):
        return [c for c in self.commands if kind(c) == name]

    def _collect(self, cmd, cut):
        env, n = launch_arg(cmd, "env"), int(launch_arg(cmd, "episodes_per_task"))
        seed, out = int(launch_arg(cmd, "seed")), launch_arg(cmd, "out")
        rows = ["file,env,task_id,task_name,seed,success,steps,image_width,image_height"]
        for t in [int(x) for x in launch_arg(cmd, "tasks").split(",")]:
            for _ in range(n):
                name = "%s_task%02d_seed%06d.bag" % (env, t, seed)
                write(os.path.join(out, name), "bag %d\n" % seed)
                rows.append('%s,%s,%d,"task %d",%d,1,10,16,16' % (name, env, t, t, seed))
                seed += 1
        if cut:
            rows = rows[:2]  # killed after its first episode
        write(os.path.join(out, "index.csv"), "\n".join(rows) + "\n")

    def _make_split(self, cmd, cut):
        fraction = float(option(cmd, "--fraction"))
        held = {int(x) for x in option(cmd, "--held-out").split(",")}
        with open(os.path.join(option(cmd, "--dataset"), "index.csv")) as f:
            rows = list(csv.DictReader(f))
        by_task = {}
        for r in rows:
            by_task.setdefault(int(r["task_id"]), []).append(r["file"])
        labelled, unlabelled = [], []
        for t, names in sorted(by_task.items()):
            if t in held:
                continue
            n = max(1, int(math.ceil(fraction * len(names) - 1e-9)))
            if self.unlabelled is not None and fraction < 1.0:
                n = len(names) - self.unlabelled
            labelled += ["  - {file: %s, task: %d}" % (x, t) for x in names[:n]]
            unlabelled += ["  - {file: %s}" % x for x in names[n:]]
        write(option(cmd, "--out"), "labelled:\n%s\nunlabelled:%s\n" % (
            "\n".join(labelled), "\n" + "\n".join(unlabelled) if unlabelled else " []"))

    def _pipeline(self, cmd, cut):
        out, rounds = option(cmd, "--out"), int(option(cmd, "--rounds"))
        k = int(option(cmd, "--k"))

        def phase(name, seconds):
            ckpt = os.path.join(out, name, "ckpt_000020")
            write(os.path.join(ckpt, "model.pt"), "weights of %s\n" % out)
            if not os.path.islink(os.path.join(out, name, "latest")):
                os.symlink("ckpt_000020", os.path.join(out, name, "latest"))
            write(os.path.join(out, name, "metrics.csv"), "step,loss\n")
            write(os.path.join(out, name, "phase.yaml"),
                  "step: 20\ncomplete: true\ncheckpoint: %s\ncompute_seconds: %g\n"
                  "tr_scores:\n  1: 0.5\n  %d: 0.25\n" % (ckpt, seconds, k))

        # As the pipeline: a trained phase (its phase.yaml) is not trained again.
        if not os.path.isfile(os.path.join(out, "teacher", "phase.yaml")):
            phase("teacher", 10)
            self.teachers_trained.append(out)
        if cut:  # stopped after its teacher: no report, not complete
            write(os.path.join(out, "pipeline.yaml"), "status: running\nrounds: %d\n" % rounds)
            return
        for r in range(1, rounds + 1):
            write(os.path.join(out, "relabel_round_%d" % r, "relabel.yaml"),
                  "k: %d\ntr_score: 0.4\nseconds: 1\nnum_pairs: 10\n" % k)
            phase("student_%d" % r, 20)
        write(os.path.join(out, "report", "report.md"), "# report\n")
        write(os.path.join(out, "pipeline.yaml"),
              "status: complete\nrounds: %d\nlabels_file: %s\ngit_commit: fake\n" % (
                  rounds, option(cmd, "--labels")))

    def _eval(self, cmd, cut):
        out, trials = launch_arg(cmd, "out"), int(launch_arg(cmd, "trials"))
        write(os.path.join(out, "results.md"), "# eval\n")
        if cut:  # results.json is written last
            return
        res = {"config": {"trials_per_group": trials}, "compute_seconds": 2.0,
               "summary": {"train": {"mean": 0.75}, "held_out": {"mean": 0.5}},
               "per_seed": [{"seed": int(launch_arg(cmd, "seeds")),
                             "train": {"trials": trials, "success": 0.75,
                                       "successes": round(0.75 * trials)},
                             "held_out": {"trials": trials, "success": 0.5,
                                          "successes": round(0.5 * trials)}}],
               "trials": []}
        write(os.path.join(out, "results.json"), json.dumps(res))
