#!/usr/bin/python3
"""Runs the experiment protocol (README, "Reproducing the results"), or a named subset of it, at a chosen scale.

For each environment in turn: collect (or reuse) the demo dataset, make the labels files,
run every training pipeline (teacher -> relabel -> student), then every closed-loop
evaluation. Runs whose results exist are skipped; a stopped run (Ctrl-C, kill) resumes
when the same command is given again. Heavy files (datasets, checkpoints, pseudo-pairs) go
under the work dir (default data/repro/); the small result files are copied to
results/<env>/<run>/ and results/summary.md + summary.csv are regenerated at the end of
every invocation.

  scripts/reproduce.sh                              # subset cpu at scale cpu
  scripts/reproduce.sh --subset full --scale paper  # the whole protocol, paper configs
  scripts/reproduce.sh --subset tiny --scale tiny --work /tmp/r/work --results /tmp/r/results
  scripts/reproduce.sh --summary-only
"""

import argparse
import ctypes
import csv
import datetime
import fcntl
import hashlib
import io
import json
import math
import os
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time

import yaml

try:
    YamlLoader = yaml.CSafeLoader
except AttributeError:  # PyYAML without libyaml
    YamlLoader = yaml.SafeLoader

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LEARNING_BIN = os.path.join(REPO, "devel", "lib", "ssosil_learning")
CONFIG_DIR = os.path.join("src", "ssosil_learning", "config")  # relative to REPO

ENVS = ["pointmass", "pinpad"]
NUM_TASKS = {"pointmass": 10, "pinpad": 30}
# Held out of training entirely: pointmass one target object, pinpad 4 of the 30 pairs.
HELD_OUT = {"pointmass": [9], "pinpad": [5, 11, 18, 24]}
COLLECTION_SEED = 0  # episode seeds are COLLECTION_SEED, +1, ... over tasks in order
COLLECT_CHUNKS = 10  # collection runs in up to this many launches (a kill loses one chunk)
DEFAULT_K = 10  # the pipeline's default k; used where no relabelling happens (100 %)
# Datasets made earlier with the exact arguments the runner would use (env, demos per
# task, first seed); each is verified episode by episode before it is used, never modified.
KNOWN_DATASETS = {("pointmass", 800, 0): ["/tmp/ssosil_collection_bench"]}

# Method -> (variant, phase evaluated). Variants are config overrides (config file header).
METHODS = {
    "Imitation": ("imitation", "teacher"),
    "+Contrastive": ("contrastive", "teacher"),
    "+Contrastive+Aug": ("aug", "teacher"),
    "+Contrastive+Relabel": ("contrastive", "student_1"),
    "+Contrastive+Aug+Relabel": ("aug", "student_1"),
    # The student on hindsight pairs: every unlabelled demo paired with itself (relabel
    # selection "self") instead of with its nearest neighbours.
    "+Contrastive+Self-pairs": ("self", "student_1"),
    # The bound beside the one-shot methods: the same network conditioned on the true task
    # id instead of a demo, trained fully labelled.
    "Oracle": ("oracle", "teacher"),
}
METHOD_ORDER = list(METHODS)
VARIANTS = {
    "imitation": ["loss.contrastive_weight=0"],
    "contrastive": [],
    "aug": ["loss.self_supervised_weight=0.05"],
    "oracle": ["loss.contrastive_weight=0", "model.conditioning=task"],
    "self": [],
}
# Variants that differ in how the pipeline relabels, not in what a phase trains.
VARIANT_PIPELINE_ARGS = {"self": ["--selection", "self"]}
VARIANT_ORDER = list(VARIANTS)
C, CR, CS = "+Contrastive", "+Contrastive+Relabel", "+Contrastive+Self-pairs"

SCALES = {
    "cpu": {"episodes": {"pointmass": 800, "pinpad": 100}, "config": "{env}.yaml",
            "steps": None, "k": 10,
            "doc": "CPU-scaled configs (config/<env>.yaml, their steps); pointmass 800 demos "
                   "per task (the paper's 8000), pinpad 100 per task; k 10"},
    "paper": {"episodes": {"pointmass": 800, "pinpad": 100}, "config": "{env}_paper.yaml",
              "steps": None, "k": 10,
              "doc": "the paper's hyper-parameters (config/<env>_paper.yaml); datasets as cpu"},
    "tiny": {"episodes": {"pointmass": 4, "pinpad": 4}, "config": "{env}.yaml",
             "steps": 20, "k": 3,
             "doc": "smoke test: 4 demos per task, 20 training steps, k 3"},
}

ITERATIVE_KS = [10, 50, 100, 200]
SUBSETS = {
    "cpu": {
        "doc": "pointmass {100, 15} % and pinpad {100, 5} % x {+Contrastive, "
               "+Contrastive+Relabel, +Contrastive+Self-pairs} (pointmass also the oracle), "
               "seed 0, 100 trials",
        "envs": {"pointmass": {"fractions": [1.0, 0.15], "methods": [C, CR, CS, "Oracle"]},
                 "pinpad": {"fractions": [1.0, 0.05], "methods": [C, CR, CS]}},
        "seeds": [0], "trials": 100},
    "pointmass-cpu": {
        "doc": "the pointmass half of cpu, with the oracle beside it",
        "envs": {"pointmass": {"fractions": [1.0, 0.15], "methods": [C, CR, CS, "Oracle"]}},
        "seeds": [0], "trials": 100},
    "pinpad-cpu": {
        "doc": "the pinpad half of cpu",
        "envs": {"pinpad": {"fractions": [1.0, 0.05], "methods": [C, CR, CS]}},
        "seeds": [0], "trials": 100},
    "imitation-cpu": {
        "doc": "the Imitation baseline of the cpu subset: pointmass 100 % Imitation (retrieval "
               "beside +Contrastive), seed 0, 100 trials",
        "envs": {"pointmass": {"fractions": [1.0], "methods": ["Imitation"]}},
        "seeds": [0], "trials": 100},
    "full": {
        "doc": "the whole protocol: pointmass {100, 30, 15} % x 5 methods (and the oracle at "
               "100 %), pinpad {100, 10, 5} "
               "% x {+Contrastive, +Contrastive+Relabel, +Contrastive+Self-pairs}, iterative relabelling (pointmass "
               "15 %, k {10, 50, 100, 200} x rounds {1, 2}), seeds 0-2, 100 trials",
        "envs": {"pointmass": {"fractions": [1.0, 0.3, 0.15], "methods": METHOD_ORDER,
                               "iterative": {"fraction": 0.15, "variant": "contrastive",
                                             "ks": ITERATIVE_KS, "rounds": 2}},
                 "pinpad": {"fractions": [1.0, 0.1, 0.05], "methods": [C, CR, CS]}},
        "seeds": [0, 1, 2], "trials": 100},
    "iterative": {
        "doc": "iterative relabelling only (pointmass 15 %, k {10, 50, 100, 200} x rounds "
               "{1, 2}; retrieval, no evaluation), seed 0",
        "envs": {"pointmass": {"fractions": [], "methods": [],
                               "iterative": {"fraction": 0.15, "variant": "contrastive",
                                             "ks": ITERATIVE_KS, "rounds": 2}}},
        "seeds": [0], "trials": 100},
    "tiny": {
        "doc": "smoke test of every code path: pointmass {100, 50} % x {Imitation, "
               "+Contrastive, +Contrastive+Relabel} + iterative (50 %, k {3, 5}), pinpad 50 % "
               "x {+Contrastive, +Contrastive+Relabel}, seed 0, 4 trials",
        "envs": {"pointmass": {"fractions": [1.0, 0.5], "methods": ["Imitation", C, CR],
                               "iterative": {"fraction": 0.5, "variant": "contrastive",
                                             "ks": [3, 5], "rounds": 2}},
                 "pinpad": {"fractions": [0.5], "methods": [C, CR]}},
        "seeds": [0], "trials": 4},
}

EVAL_FILES = ["results.md", "results.json", "summary.csv", "trials.csv"]
PHASE_FILES = ["phase.yaml", "config.yaml", "metrics.csv", "loss_curves.png"]


# ----------------------------------------------------------------------------- utilities

def now_text():
    return datetime.datetime.now().strftime("%H:%M:%S")


def utc_now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def say(text):
    print("[%s] %s" % (now_text(), text), flush=True)


def pct_text(fraction):
    return ("%g" % (fraction * 100.0)).replace(".", "p")


def fraction_label(fraction):
    return "%g %%" % (fraction * 100.0)


def load_yaml(path):
    try:
        with open(path) as f:
            return yaml.load(f, Loader=YamlLoader)
    except (OSError, yaml.YAMLError):
        return None


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def write_atomically(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def copy_atomically(src, dst):
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    tmp = dst + ".tmp"
    shutil.copyfile(src, tmp)
    os.replace(tmp, dst)


def count_lines(path):
    try:
        with open(path, "rb") as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def git_commit():
    try:
        head = subprocess.run(["git", "-C", REPO, "rev-parse", "--short=12", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        # Changes to the code, not to results/ or data/ (which the runner itself writes).
        dirty = subprocess.run(["git", "-C", REPO, "diff", "--quiet", "HEAD", "--", ":/src",
                                ":/scripts"], capture_output=True).returncode != 0
        return head + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def log_tail(path, lines=25):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return "(no log)\n"


class Interrupted(Exception):
    pass


class StepFailed(Exception):
    """A step that cannot be done; `recorded`: already counted and reported (with its log)."""

    def __init__(self, message, recorded=False):
        super().__init__(message)
        self.recorded = recorded


# ------------------------------------------------------------------- child processes

class Children:
    """Runs one child at a time in its own process group and stops it on Ctrl-C / kill.

    SIGINT or SIGTERM to the runner sends SIGINT to the child's group (the pipeline then
    stops after its current step and checkpoints; roslaunch shuts its nodes down); a
    second signal, or a child still running after `grace` seconds, gets SIGTERM, then
    SIGKILL. A child also gets SIGTERM if the runner itself dies (PR_SET_PDEATHSIG)."""

    def __init__(self, grace=120.0):
        self.grace = grace
        self.child = None
        self.stops = 0
        self.signal_time = None
        try:
            self._libc = ctypes.CDLL(None, use_errno=True)
        except OSError:
            self._libc = None
        signal.signal(signal.SIGINT, self._on_signal)
        signal.signal(signal.SIGTERM, self._on_signal)
        signal.signal(signal.SIGHUP, self._on_signal)

    def _preexec(self):
        if self._libc is not None:
            self._libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG

    def _signal_child(self, sig):
        p = self.child
        if p is not None and p.poll() is None:
            try:
                os.killpg(p.pid, sig)
            except (ProcessLookupError, PermissionError):
                pass

    def _on_signal(self, signum, frame):
        self.stops += 1
        if self.signal_time is None:
            self.signal_time = time.monotonic()
        if self.stops == 1:
            print("\n[%s] stop requested (%s): stopping the current step; run the same "
                  "command again to resume" % (now_text(), signal.Signals(signum).name),
                  flush=True)
            self._signal_child(signal.SIGINT)
        elif self.stops == 2:
            self._signal_child(signal.SIGTERM)
        else:
            self._signal_child(signal.SIGKILL)

    @property
    def stopping(self):
        return self.stops > 0

    def check(self):
        if self.stopping:
            raise Interrupted()

    def run(self, cmd, log_path, extra_env=None):
        """Runs cmd from the repository root, output appended to log_path; returns rc."""
        self.check()
        os.makedirs(os.path.dirname(log_path), exist_ok=True)
        env = dict(os.environ)
        env.update(extra_env or {})
        with open(log_path, "ab") as log:
            log.write(("\n=== %s %s\n" % (utc_now(), " ".join(shlex.quote(c) for c in cmd)))
                      .encode())
            log.flush()
            try:
                self.child = subprocess.Popen(cmd, cwd=REPO, env=env, stdin=subprocess.DEVNULL,
                                              stdout=log, stderr=subprocess.STDOUT,
                                              start_new_session=True,
                                              preexec_fn=self._preexec)
            except OSError as e:
                log.write(("cannot start: %s\n" % e).encode())
                return 127
            escalated = 0
            while True:
                try:
                    rc = self.child.wait(timeout=1.0)
                    break
                except subprocess.TimeoutExpired:
                    pass
                if self.signal_time is not None:
                    waited = time.monotonic() - self.signal_time
                    if escalated == 0 and waited > self.grace:
                        self._signal_child(signal.SIGTERM)
                        escalated = 1
                    elif escalated == 1 and waited > self.grace + 30:
                        self._signal_child(signal.SIGKILL)
                        escalated = 2
            self.child = None
            log.write(("=== exit status %d\n" % rc).encode())
        return rc


# --------------------------------------------------------------------------- the plan

class Run:
    """One training pipeline (env, fraction, variant, seed, k) and what is asked of it."""

    def __init__(self, env, scale, fraction, variant, seed, k, steps, steps_override):
        self.env, self.scale, self.fraction = env, scale, fraction
        self.variant, self.seed, self.k = variant, seed, k
        self.steps = steps  # None: the config's steps
        self.name = "%s_f%s_%s%s%s_seed%d" % (
            scale, pct_text(fraction), variant, "_k%d" % k if fraction < 1.0 else "",
            "_steps%d" % steps if steps_override else "", seed)
        if variant in ("imitation", "oracle"):
            self.name = self.name.replace("_k%d_" % k, "_")
        self.rounds = 0
        self.methods = {}  # method -> phase evaluated
        self.na = {}  # method -> why it does not apply
        self.iterative = False
        self.iterative_rounds = 0
        self.config = os.path.join(CONFIG_DIR, SCALES[scale]["config"].format(env=env))
        self.overrides = list(VARIANTS[variant])

    @property
    def active(self):
        return bool(self.methods) or self.iterative

    def eval_phases(self):
        out = []
        for m in METHOD_ORDER:
            if m in self.methods and self.methods[m] not in out:
                out.append(self.methods[m])
        return out

    def sort_key(self):
        return (self.seed, -self.fraction, VARIANT_ORDER.index(self.variant), self.k)


def round_of(phase):
    return 0 if phase == "teacher" else int(phase.split("_")[1])


def make_plan(args):
    subset = SUBSETS[args.subset]
    scale = SCALES[args.scale]
    envs = [e for e in ENVS if e in subset["envs"] and (not args.env or e in args.env)]
    seeds = args.seeds if args.seeds is not None else subset["seeds"]
    k_main = args.k if args.k is not None else scale["k"]
    steps = args.steps if args.steps is not None else scale["steps"]
    runs = {}

    def get(env, fraction, variant, seed, k):
        # k only shapes relabelling: none at 100 %, and Imitation is never relabelled.
        k = k if fraction < 1.0 and variant not in ("imitation", "oracle") else DEFAULT_K
        r = Run(env, args.scale, fraction, variant, seed, k, steps, args.steps is not None)
        return runs.setdefault((env, r.name), r)

    for env in envs:
        spec = subset["envs"][env]
        for seed in seeds:
            for fraction in spec["fractions"]:
                if args.fractions and not any(abs(fraction - f) < 1e-9 for f in args.fractions):
                    continue
                for method in spec["methods"]:
                    if args.methods and method not in args.methods:
                        continue
                    variant, phase = METHODS[method]
                    r = get(env, fraction, variant, seed, k_main)
                    if variant == "oracle" and fraction < 1.0:
                        r.na[method] = "the oracle is trained fully labelled (see 100 %)"
                        continue
                    if round_of(phase) > 0 and fraction >= 1.0:
                        r.na[method] = "no unlabelled demos at 100 %"
                        continue
                    r.methods[method] = phase
                    r.rounds = max(r.rounds, round_of(phase))
            it = spec.get("iterative")
            # --methods names methods; the iterative study is not one, so it runs only
            # without the filter (or with --subset iterative).
            if it and not args.methods and (not args.fractions or
                       any(abs(it["fraction"] - f) < 1e-9 for f in args.fractions)):
                for k in (args.iter_k or it["ks"]):
                    r = get(env, it["fraction"], it["variant"], seed, k)
                    r.iterative = True
                    r.iterative_rounds = max(r.iterative_rounds, it["rounds"])
                    r.rounds = max(r.rounds, it["rounds"])
    plan = {env: sorted([r for (e, _), r in runs.items() if e == env], key=Run.sort_key)
            for env in envs}
    return plan, seeds, (args.trials if args.trials is not None else subset["trials"])


# ----------------------------------------------------------------------------- runner

class Reproducer:
    def __init__(self, args):
        self.args = args
        self.work = os.path.abspath(args.work)
        self.results = os.path.abspath(args.results)
        self.children = Children()
        self.failures = []
        self.commit = git_commit()
        self.ns_counter = 0

    # --- bookkeeping -------------------------------------------------------------------

    def fail(self, what, log):
        self.failures.append(what)
        say("  FAILED: %s; log %s; its tail:" % (what, log))
        sys.stdout.write("".join("    | " + line for line in log_tail(log).splitlines(True)))
        sys.stdout.flush()

    def ros_env(self, log_dir):
        self.ns_counter += 1
        ns = "repro_%d_%d" % (os.getpid(), self.ns_counter)
        # A private master per launch: nothing else on this machine can clash with it.
        env = {"ROS_MASTER_URI": "http://localhost:%d" % free_port(),
               "ROS_LOG_DIR": os.path.join(log_dir, "ros")}
        return ns, env

    def need_ros(self):
        if not shutil.which("roslaunch") or "ROS_PACKAGE_PATH" not in os.environ:
            raise StepFailed("roslaunch / ROS_PACKAGE_PATH not found: run scripts/reproduce.sh "
                             "(it sources devel/setup.bash)")

    def run_dir(self, run):
        return os.path.join(self.work, run.env, run.name)

    def results_dir(self, run):
        return os.path.join(self.results, run.env, run.name)

    # --- datasets ------------------------------------------------------------------------

    def expected_episodes(self, env, n):
        return {(t, COLLECTION_SEED + t * n + e) for t in range(NUM_TASKS[env]) for e in range(n)}

    def read_index(self, d):
        try:
            with open(os.path.join(d, "index.csv"), newline="") as f:
                return list(csv.DictReader(f))
        except OSError:
            return None

    def verify_dataset(self, d, env, n):
        """'' when d holds exactly the episodes collect.launch makes for (env, n, seed 0)."""
        rows = self.read_index(d)
        if rows is None:
            return "no index.csv"
        try:
            got = {(int(r["task_id"]), int(r["seed"])) for r in rows}
        except (KeyError, ValueError):
            return "index.csv is not a collection index"
        if any(r.get("env") != env for r in rows):
            return "index.csv names another env"
        if len(rows) != len(got) or got != self.expected_episodes(env, n):
            return "%d episodes, not the %d x %d of seed %d" % (len(rows), NUM_TASKS[env], n,
                                                                 COLLECTION_SEED)
        missing = [r["file"] for r in rows if not os.path.isfile(os.path.join(d, r["file"]))]
        if missing:
            return "%d bags of index.csv are missing (%s, ...)" % (len(missing), missing[0])
        return ""

    def ensure_dataset(self, env):
        n = SCALES[self.args.scale]["episodes"][env]
        if env in self.args.dataset_dir:
            d = os.path.abspath(self.args.dataset_dir[env])
            lines = count_lines(os.path.join(d, "index.csv"))
            if lines < 2:
                raise StepFailed("--dataset-dir %s=%s: no index.csv with episodes" % (env, d))
            why = self.verify_dataset(d, env, n)
            if why == "index.csv names another env":
                raise StepFailed("--dataset-dir %s=%s: its index.csv names another env" % (env, d))
            say("%-9s dataset   %s (given; %d episodes%s)" % (
                env, d, lines - 1, "" if not why else "; differs from scale %s: %s" % (
                    self.args.scale, why)))
            return d
        d = os.path.join(self.work, env, "demos_%dpt_seed%d" % (n, COLLECTION_SEED))
        expected = n * NUM_TASKS[env] + 1
        lines = count_lines(os.path.join(d, "index.csv"))
        if lines == expected:
            say("%-9s dataset   %s skipped (complete, %d episodes)" % (env, d, lines - 1))
            return d
        if lines > 0:
            raise StepFailed(
                "%s holds a partial collection (%d of %d index lines) that this runner did not "
                "make: collect.launch appends to a directory and cannot resume one (the same "
                "episodes would be written again as *_dup bags). Remove the directory, or "
                "point --dataset-dir %s=DIR at a complete dataset." % (d, lines, expected, env))
        parts = d + ".parts"
        if not os.path.isdir(parts):
            for cand in KNOWN_DATASETS.get((env, n, COLLECTION_SEED), []):
                if os.path.isdir(cand) and not self.verify_dataset(cand, env, n):
                    say("%-9s dataset   %s (existing, verified: %d episodes = collect.launch "
                        "env:=%s episodes_per_task:=%d seed:=%d)" % (
                            env, cand, expected - 1, env, n, COLLECTION_SEED))
                    return cand
            if os.path.isdir(d) and os.listdir(d):
                raise StepFailed("%s is not empty but has no index.csv: remove it" % d)
        self.collect(env, n, d, parts)
        return d

    def collect(self, env, n, d, parts):
        """Collects in chunks of consecutive tasks into d.parts/, then moves the bags into d
        and writes d/index.csv last. The episode seeds are those of one collect.launch over
        all tasks, so the dataset is the same; a killed chunk is collected again."""
        self.need_ros()
        t = NUM_TASKS[env]
        size = -(-t // COLLECT_CHUNKS)
        chunks = [(a, min(a + size, t) - 1) for a in range(0, t, size)]
        log_dir = parts + ".logs"
        os.makedirs(parts, exist_ok=True)
        for a, b in chunks:
            cdir = os.path.join(parts, "tasks_%02d-%02d" % (a, b))
            want = (b - a + 1) * n + 1
            if count_lines(os.path.join(cdir, "index.csv")) == want:
                continue
            if os.path.exists(cdir):
                shutil.rmtree(cdir)  # a chunk stopped midway: collect it again
            log = os.path.join(log_dir, "tasks_%02d-%02d.log" % (a, b))
            ns, ros = self.ros_env(log_dir)
            cmd = ["roslaunch", "ssosil", "collect.launch", "env:=" + env,
                   "episodes_per_task:=%d" % n, "tasks:=" + ",".join(map(str, range(a, b + 1))),
                   "seed:=%d" % (COLLECTION_SEED + a * n), "out:=" + cdir, "ns:=" + ns]
            say("%-9s collect   tasks %d-%d of %d (%d demos each) running -> %s" % (
                env, a, b, t, n, log))
            t0 = time.monotonic()
            rc = self.children.run(cmd, log, ros)
            self.children.check()
            got = count_lines(os.path.join(cdir, "index.csv"))
            if got != want:
                self.fail("collect %s tasks %d-%d (rc %d, %d of %d index lines)" % (
                    env, a, b, rc, got, want), log)
                raise StepFailed("collection of %s failed" % env, recorded=True)
            say("%-9s collect   tasks %d-%d done in %.1f s" % (env, a, b, time.monotonic() - t0))
        # Merge (idempotent: a kill midway leaves the rest in parts/ and no index.csv).
        os.makedirs(d, exist_ok=True)
        header, lines = None, []
        for a, b in chunks:
            cdir = os.path.join(parts, "tasks_%02d-%02d" % (a, b))
            with open(os.path.join(cdir, "index.csv")) as f:
                rows = f.read().splitlines()
            header = header or rows[0]
            for line in rows[1:]:
                lines.append(line)
                name = next(csv.reader([line]))[0]
                src, dst = os.path.join(cdir, name), os.path.join(d, name)
                if os.path.exists(src):
                    os.replace(src, dst)
                elif not os.path.exists(dst):
                    raise StepFailed("collection merge: %s is in neither %s nor %s" % (
                        name, cdir, d))
        write_atomically(os.path.join(d, "index.csv"), "\n".join([header] + lines) + "\n")
        shutil.rmtree(parts)
        say("%-9s dataset   %s complete (%d episodes)" % (env, d, len(lines)))

    # --- labels --------------------------------------------------------------------------

    @staticmethod
    def dataset_key(dataset):
        """Digest of index.csv and the bags' names and sizes: a re-collected dataset (same
        episodes, other bag bytes, so another fingerprint) gets labels files of its own."""
        h = hashlib.sha1()
        with open(os.path.join(dataset, "index.csv"), "rb") as f:
            h.update(f.read())
        for name in sorted(os.listdir(dataset)):
            if name.endswith(".bag"):
                h.update(("%s %d\n" % (name, os.path.getsize(os.path.join(dataset, name))))
                         .encode())
        return h.hexdigest()[:12]

    def ensure_labels(self, env, dataset, fraction, seed):
        key = self.dataset_key(dataset)
        out = os.path.join(self.work, env, "labels",
                           "%s_f%s_seed%d.yaml" % (key, pct_text(fraction), seed))
        if os.path.isfile(out):
            return out
        log = os.path.join(self.work, env, "labels", "make_split.log")
        cmd = [os.path.join(LEARNING_BIN, "make_split"), "--dataset", dataset,
               "--fraction", "%g" % fraction, "--seed", str(seed),
               "--held-out", ",".join(map(str, HELD_OUT[env])), "--out", out + ".part"]
        t0 = time.monotonic()
        rc = self.children.run(cmd, log)
        self.children.check()
        if rc != 0 or not os.path.isfile(out + ".part"):
            self.fail("make_split %s %s seed %d (rc %d)" % (env, fraction_label(fraction), seed,
                                                            rc), log)
            raise StepFailed("labels", recorded=True)
        os.replace(out + ".part", out)
        say("%-9s labels    %s seed %d done in %.1f s -> %s" % (
            env, fraction_label(fraction), seed, time.monotonic() - t0, out))
        return out

    @staticmethod
    def num_unlabelled(labels):
        y = load_yaml(labels) or {}
        return len(y.get("unlabelled") or [])

    # --- pipelines -----------------------------------------------------------------------

    def pipeline_command(self, run, dataset, labels, rounds):
        cmd = [os.path.join(LEARNING_BIN, "pipeline"), "--config", run.config,
               "--dataset", dataset, "--labels", labels,
               "--out", os.path.join(self.run_dir(run), "pipeline"),
               "--rounds", str(rounds), "--k", str(run.k), "--seed", str(run.seed)]
        if run.steps:
            cmd += ["--teacher-steps", str(run.steps), "--student-steps", str(run.steps)]
        for o in run.overrides:
            cmd += ["--set", o]
        cmd += VARIANT_PIPELINE_ARGS.get(run.variant, [])
        if self.args.threads:  # a speed knob: a resumed pipeline may change it
            cmd += ["--set", "threads=%d" % self.args.threads]
        return cmd

    def pipeline_state(self, run):
        """(complete, rounds recorded) from pipeline.yaml (written by the pipeline tool)."""
        pdir = os.path.join(self.run_dir(run), "pipeline")
        y = load_yaml(os.path.join(pdir, "pipeline.yaml")) or {}
        rounds = int(y.get("rounds") or 0)
        complete = (y.get("status") == "complete" and rounds >= run.rounds and
                    os.path.isfile(os.path.join(pdir, "report", "report.md")))
        return complete, rounds

    def ensure_pipeline(self, run, dataset, labels):
        complete, recorded = self.pipeline_state(run)
        label = "%-9s pipeline  %s" % (run.env, run.name)
        if complete:
            say("%s skipped (complete, rounds %d)" % (label, recorded))
            return True
        rounds = max(run.rounds, recorded)  # never lower what an earlier run asked for
        cmd = self.pipeline_command(run, dataset, labels, rounds)
        log = os.path.join(self.run_dir(run), "logs", "pipeline.log")
        self.write_run_record(run, dataset, labels, {"pipeline": cmd})
        say("%s running (rounds %d) -> %s" % (label, rounds, log))
        t0 = time.monotonic()
        rc = self.children.run(cmd, log)
        self.children.check()
        complete, _ = self.pipeline_state(run)
        if rc != 0 or not complete:
            self.fail("pipeline %s/%s (rc %d%s)" % (run.env, run.name, rc,
                                                     "" if rc else ", not complete"), log)
            return False
        say("%s done in %.1f s" % (label, time.monotonic() - t0))
        return True

    # --- evaluations ---------------------------------------------------------------------

    def eval_name(self, phase, trials):
        return "eval_%s_%dtrials" % (phase, trials)

    def ensure_eval(self, run, phase, dataset, labels, trials):
        name = self.eval_name(phase, trials)
        edir = os.path.join(self.run_dir(run), name)
        label = "%-9s eval      %s/%s" % (run.env, run.name, name)
        if os.path.isfile(os.path.join(edir, "results.json")):
            say("%s skipped (results.json exists)" % label)
            return True
        if os.path.exists(edir):
            shutil.rmtree(edir)  # results.json is written last: the rest is partial
        self.need_ros()
        log_dir = os.path.join(self.run_dir(run), "logs")
        log = os.path.join(log_dir, name + ".log")
        ns, ros = self.ros_env(log_dir)
        cmd = ["roslaunch", "ssosil", "eval.launch", "env:=" + run.env,
               "checkpoint:=" + os.path.join(self.run_dir(run), "pipeline", phase),
               "dataset:=" + dataset, "labels:=" + labels, "trials:=%d" % trials,
               "seeds:=%d" % run.seed, "out:=" + edir, "ns:=" + ns]
        if self.args.episode_timeout:
            cmd.append("episode_timeout:=%g" % self.args.episode_timeout)
        self.write_run_record(run, dataset, labels, {name: cmd})
        say("%s running (%d trials per group, seed %d) -> %s" % (label, trials, run.seed, log))
        t0 = time.monotonic()
        rc = self.children.run(cmd, log, ros)
        self.children.check()
        res = load_json(os.path.join(edir, "results.json"))
        if res is None:
            self.fail("eval %s/%s/%s (rc %d, no results.json)" % (run.env, run.name, name, rc), log)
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

    def write_run_record(self, run, dataset, labels, commands=None):
        """results/<env>/<run>/run.yaml: what the run is and how it was made (merged)."""
        path = os.path.join(self.results_dir(run), "run.yaml")
        rec = load_yaml(path) or {}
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
            "held_out_tasks": HELD_OUT[run.env], "dataset_dir": dataset,
            "labels_file": labels, "work_dir": self.run_dir(run), "commands": cmds,
            "runner_git_commit": self.commit, "updated": utc_now()})
        if dataset and os.path.isfile(os.path.join(dataset, "index.csv")):
            rec["dataset_key"] = self.dataset_key(dataset)
        write_atomically(path, yaml.safe_dump(rec, sort_keys=False, allow_unicode=True))

    def sync_results(self, run, dataset, labels):
        """Copies the run's small result files to results/<env>/<run>/."""
        src, dst = self.run_dir(run), self.results_dir(run)
        pdir = os.path.join(src, "pipeline")
        self.write_run_record(run, dataset, labels)
        # The labels file the pipeline trained with, else the one it is about to use.
        trained = (load_yaml(os.path.join(pdir, "pipeline.yaml")) or {}).get("labels_file")
        for lab in (trained, labels):
            if lab and os.path.isfile(lab):
                copy_atomically(lab, os.path.join(dst, "labels.yaml"))
                break
        if self.pipeline_state(run)[0]:
            copy_atomically(os.path.join(pdir, "pipeline.yaml"), os.path.join(dst, "pipeline.yaml"))
            for entry in sorted(os.listdir(pdir)):
                sub = os.path.join(pdir, entry)
                if entry == "teacher" or entry.startswith("student_"):
                    for f in PHASE_FILES:
                        if os.path.isfile(os.path.join(sub, f)):
                            copy_atomically(os.path.join(sub, f), os.path.join(dst, entry, f))
                elif entry.startswith("relabel_round_") and not entry.endswith(".tmp"):
                    if os.path.isfile(os.path.join(sub, "relabel.yaml")):
                        copy_atomically(os.path.join(sub, "relabel.yaml"),
                                        os.path.join(dst, entry, "relabel.yaml"))
                elif entry == "report":
                    for f in sorted(os.listdir(sub)):
                        if f in ("report.md", "report.csv") or f.endswith(".png"):
                            copy_atomically(os.path.join(sub, f), os.path.join(dst, "report", f))
        if os.path.isdir(src):
            for entry in sorted(os.listdir(src)):
                edir = os.path.join(src, entry)
                if entry.startswith("eval_") and os.path.isfile(os.path.join(edir, "results.json")):
                    for f in EVAL_FILES:
                        if os.path.isfile(os.path.join(edir, f)):
                            copy_atomically(os.path.join(edir, f), os.path.join(dst, entry, f))

    # --- the whole thing -----------------------------------------------------------------

    def run_env(self, env, runs, seeds, trials):
        try:
            dataset = self.ensure_dataset(env)
        except StepFailed as e:
            if not e.recorded:
                self.failures.append(str(e))
                say("%-9s dataset   FAILED: %s" % (env, e))
            say("%-9s skipped: no dataset" % env)
            return
        labels = {}
        for run in runs:
            key = (run.fraction, run.seed)
            if key not in labels:
                try:
                    labels[key] = self.ensure_labels(env, dataset, run.fraction, run.seed)
                except StepFailed:
                    labels[key] = None
            lab = labels[key]
            if lab is None:
                continue
            if run.rounds > 0:
                n_unl = self.num_unlabelled(lab)
                if run.k >= n_unl:
                    why = "k %d >= %d unlabelled demos" % (run.k, n_unl)
                    for m, phase in list(run.methods.items()):
                        if round_of(phase) > 0:
                            run.na[m] = why
                            del run.methods[m]
                    if run.iterative:
                        say("%-9s iterative %s n/a: %s" % (env, run.name, why))
                    run.iterative = False
                    run.rounds = max([round_of(p) for p in run.methods.values()] + [0])
        ok = {}
        for run in runs:
            lab = labels.get((run.fraction, run.seed))
            if not run.active or lab is None:
                if lab is not None and run.na:
                    self.write_run_record(run, dataset, lab)
                continue
            ok[run.name] = self.ensure_pipeline(run, dataset, lab)
            self.sync_results(run, dataset, lab)
        for run in runs:
            if not ok.get(run.name):
                if run.name in ok:
                    for phase in run.eval_phases():
                        say("%-9s eval      %s/%s skipped (its pipeline failed)" % (
                            env, run.name, self.eval_name(phase, trials)))
                continue
            lab = labels[(run.fraction, run.seed)]
            for phase in run.eval_phases():
                try:
                    self.ensure_eval(run, phase, dataset, lab, trials)
                except StepFailed as e:
                    self.failures.append(str(e))
                    say("%-9s eval      FAILED: %s" % (env, e))
                self.sync_results(run, dataset, lab)
            write_summary(self.results)

    def main(self, plan, seeds, trials):
        for env, runs in plan.items():
            self.run_env(env, runs, seeds, trials)
            write_summary(self.results)


# ---------------------------------------------------------------------------- summary

def mean_std(values):
    values = [v for v in values if v is not None]
    n = len(values)
    if n == 0:
        return None, None, 0
    m = sum(values) / n
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return m, s, n


def ms_text(values, scale=1.0, digits=1):
    m, s, n = mean_std(values)
    if n == 0:
        return "–"
    if n == 1:
        return "%.*f" % (digits, m * scale)
    return "%.*f ± %.*f" % (digits, m * scale, digits, s * scale)


def scores_of(node):
    out = {}
    for k, v in (node or {}).items():
        try:
            out[int(k)] = float(v)
        except (TypeError, ValueError):
            pass
    return out


def collect_runs(results):
    runs = []
    for env in sorted(os.listdir(results)) if os.path.isdir(results) else []:
        edir = os.path.join(results, env)
        if not os.path.isdir(edir):
            continue
        for name in sorted(os.listdir(edir)):
            rdir = os.path.join(edir, name)
            rec = load_yaml(os.path.join(rdir, "run.yaml"))
            if not isinstance(rec, dict):
                continue
            rec["_dir"] = rdir
            rec["_pipeline"] = load_yaml(os.path.join(rdir, "pipeline.yaml")) or {}
            phases = {}
            for entry in sorted(os.listdir(rdir)):
                sub = os.path.join(rdir, entry)
                if entry == "teacher" or entry.startswith("student_"):
                    y = load_yaml(os.path.join(sub, "phase.yaml"))
                    if y:
                        phases[entry] = {"tr": scores_of(y.get("tr_scores")),
                                         "seconds": float(y.get("compute_seconds") or 0.0),
                                         "step": y.get("step"), "git": y.get("git_commit"),
                                         "fingerprint": y.get("dataset_fingerprint")}
                elif entry.startswith("relabel_round_"):
                    y = load_yaml(os.path.join(sub, "relabel.yaml"))
                    if y:
                        phases[entry] = {"tr": scores_of(y.get("tr_scores")),
                                         "tr_k": float(y["tr_score"]) if y.get("tr_score")
                                         is not None else None,
                                         "k": y.get("k"),
                                         "seconds": float(y.get("seconds") or 0.0),
                                         "pairs": y.get("num_pairs")}
            rec["_phases"] = phases
            evals = {}
            for entry in sorted(os.listdir(rdir)):
                if entry.startswith("eval_"):
                    res = load_json(os.path.join(rdir, entry, "results.json"))
                    if res:
                        evals[entry] = res
            rec["_evals"] = evals
            runs.append(rec)
    return runs


def best_eval(rec, phase):
    """The results.json of `phase` with the most trials (several trial counts may exist)."""
    best = None
    for name, res in rec["_evals"].items():
        if not name.startswith("eval_%s_" % phase):
            continue
        trials = (res.get("config") or {}).get("trials_per_group", 0)
        if best is None or trials > best[0]:
            best = (trials, name, res)
    return best


def method_rows(runs):
    """{(fraction, method, k or None): [run, ...]} over runs claiming the method; a teacher
    method keeps one run per seed (the default-k one first)."""
    rows = {}
    for rec in runs:
        for method, phase in (rec.get("methods") or {}).items():
            k = rec.get("k") if round_of(phase) > 0 else None
            rows.setdefault((rec["labelled_fraction"], method, k), []).append(rec)
        for method, why in (rec.get("not_applicable") or {}).items():
            rows.setdefault((rec["labelled_fraction"], method, None), [])
    for key, members in rows.items():
        if key[2] is None:
            by_seed = {}
            for rec in sorted(members, key=lambda r: (r.get("k") != DEFAULT_K, r.get("k") or 0)):
                by_seed.setdefault(rec.get("seed"), rec)
            rows[key] = list(by_seed.values())
    return sorted(rows.items(), key=lambda kv: (
        -kv[0][0], METHOD_ORDER.index(kv[0][1]) if kv[0][1] in METHOD_ORDER else 99,
        kv[0][2] or 0))


def na_reason(runs, fraction, method):
    for rec in runs:
        if rec["labelled_fraction"] == fraction and method in (rec.get("not_applicable") or {}):
            return rec["not_applicable"][method]
    return ""


def write_summary(results):
    runs = collect_runs(results)
    groups = {}
    for rec in runs:
        groups.setdefault((rec.get("env"), rec.get("scale"), rec.get("steps")), []).append(rec)
    md = io.StringIO()
    rows_csv = []
    md.write("# Results\n\nRegenerated by `scripts/reproduce.py` from the files under "
             "`results/<env>/<run>/` (%s). Success: closed-loop success rate in %%, mean ± "
             "sample std over seeds (one value: one seed). TR@k: trajectory retrieval over "
             "every dataset demo (k capped at N - 1). Protocol: README, \"Reproducing the "
             "results\".\n" % utc_now())
    if not runs:
        md.write("\nNo results yet.\n")

    def env_order(key):
        env, scale, steps = key
        return (ENVS.index(env) if env in ENVS else 9, list(SCALES).index(scale)
                if scale in SCALES else 9, steps or 0)

    for key in sorted(groups, key=env_order):
        env, scale, steps = key
        members = groups[key]
        title = "%s, scale %s%s" % (env, scale, "" if steps is None else ", %s steps" % steps)
        md.write("\n## %s\n" % title)
        rows = method_rows(members)

        # (1) success
        md.write("\n### Closed-loop success\n\n")
        md.write("| Labelled | Method | k | Train tasks (%) | Held-out tasks (%) | seeds | "
                 "trials per seed |\n|---|---|---|---|---|---|---|\n")
        for (fraction, method, k), recs in rows:
            if not recs:
                md.write("| %s | %s | – | n/a | n/a | – | – |\n" % (
                    fraction_label(fraction), method))
                continue
            phase = METHODS[method][1]
            train, held, trials = [], [], set()
            for rec in recs:
                be = best_eval(rec, phase)
                if not be:
                    continue
                trials.add(be[0])
                for s in be[2].get("per_seed", []):
                    train.append(s["train"]["success"] if s["train"]["trials"] else None)
                    held.append(s["held_out"]["success"] if s["held_out"]["trials"] else None)
            n = mean_std(train)[2]
            md.write("| %s | %s | %s | %s | %s | %d | %s |\n" % (
                fraction_label(fraction), method, k if k is not None else "–",
                ms_text(train, 100.0), ms_text(held, 100.0), n,
                ", ".join(str(t) for t in sorted(trials)) or "–"))
            for metric, vals in (("train_success", train), ("held_out_success", held)):
                m, s, nn = mean_std(vals)
                rows_csv.append(["success", env, scale, steps, fraction, method, k, "", metric,
                                 m, s, nn, " ".join(r["run"] for r in recs)])
        na = sorted({(f, m) for (f, m, _), recs in rows if not recs})
        for f, m in na:
            md.write("\nn/a: %s at %s: %s.\n" % (m, fraction_label(f), na_reason(members, f, m)))

        # (2) retrieval
        ks = sorted({kk for (_, method, _), recs in rows for rec in recs
                     for kk in rec["_phases"].get(METHODS[method][1], {}).get("tr", {})})
        md.write("\n### Trajectory retrieval (encoder of the method's model)\n\n")
        md.write("| Labelled | Method | k | %s | seeds |\n|---|---|---|%s---|\n" % (
            " | ".join("TR@%d" % kk for kk in ks), "---|" * len(ks)))
        for (fraction, method, k), recs in rows:
            if not recs:
                continue
            phase = METHODS[method][1]
            cells = []
            present = [rec for rec in recs if phase in rec["_phases"]]
            for kk in ks:
                vals = [rec["_phases"][phase]["tr"].get(kk) for rec in present]
                cells.append(ms_text(vals, 1.0, 3))
                m, s, nn = mean_std(vals)
                rows_csv.append(["retrieval", env, scale, steps, fraction, method, k, "",
                                 "tr_at_%d" % kk, m, s, nn, " ".join(r["run"] for r in present)])
            md.write("| %s | %s | %s | %s | %d |\n" % (
                fraction_label(fraction), method, k if k is not None else "–",
                " | ".join(cells), len(present)))

        # (3) iterative relabelling
        it = {}
        for rec in members:
            if rec.get("iterative"):
                it.setdefault((rec["labelled_fraction"], rec.get("variant"), rec.get("k")),
                              []).append(rec)
        if it:
            max_round = max([int(p.split("_")[1]) for recs in it.values() for rec in recs
                             for p in rec["_phases"] if p.startswith("student_")] + [1])
            cols = ["Teacher TR@k"]
            for r in range(1, max_round + 1):
                cols += ["Round %d pseudo-pairs TR@k" % r, "Student %d TR@k" % r]
            md.write("\n### Iterative relabelling\n\nPseudo-pairs TR@k: share of the k "
                     "pseudo-pairs of each unlabelled demo with its true task (relabel round "
                     "r, made by the previous round's encoder). Teacher / Student TR@k: the "
                     "encoder's TR@k over every demo (– where k is not a reported k).\n\n")
            md.write("| Labelled | Variant | k | %s | seeds |\n|---|---|---|%s---|\n" % (
                " | ".join(cols), "---|" * len(cols)))
            for (fraction, variant, k), recs in sorted(it.items(), key=lambda kv: (
                    -kv[0][0], str(kv[0][1]), kv[0][2] or 0)):
                cells = []

                def add(name, vals):
                    cells.append(ms_text(vals, 1.0, 3))
                    m, s, nn = mean_std(vals)
                    rows_csv.append(["iterative", env, scale, steps, fraction, variant, k,
                                     name, "tr_at_k", m, s, nn, " ".join(r["run"] for r in recs)])

                add("teacher", [rec["_phases"].get("teacher", {}).get("tr", {}).get(k)
                                for rec in recs])
                for r in range(1, max_round + 1):
                    add("relabel_round_%d" % r,
                        [rec["_phases"].get("relabel_round_%d" % r, {}).get("tr_k")
                         for rec in recs])
                    add("student_%d" % r, [rec["_phases"].get("student_%d" % r, {})
                                           .get("tr", {}).get(k) for rec in recs])
                md.write("| %s | %s | %s | %s | %d |\n" % (
                    fraction_label(fraction), variant, k, " | ".join(cells), len(recs)))

        # (4) provenance
        md.write("\n### Provenance\n\n| Run | Config | Seed | Dataset | Fingerprint | Git "
                 "commit | Training compute (s) | Eval compute (s) | Status |\n"
                 "|---|---|---|---|---|---|---|---|---|\n")
        for rec in sorted(members, key=lambda r: r["run"]):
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
            md.write("| %s | %s | %s | `%s` | %s | %s | %s | %s | %s |\n" % (
                rec["run"], cfg, rec.get("seed"), p.get("dataset_dir") or rec.get("dataset_dir"),
                p.get("dataset_fingerprint") or "–", ", ".join(commits) or "–",
                "%.0f (%s)" % (total_train, ", ".join(train_parts)) if phases else "–",
                "%.0f (%s)" % (total_eval, ", ".join(eval_parts)) if eval_parts else "–", status))
            rows_csv.append(["provenance", env, scale, steps, rec.get("labelled_fraction"),
                             rec.get("variant"), rec.get("k"), "", "training_compute_seconds",
                             total_train, "", "", rec["run"]])
            rows_csv.append(["provenance", env, scale, steps, rec.get("labelled_fraction"),
                             rec.get("variant"), rec.get("k"), "", "eval_compute_seconds",
                             total_eval, "", "", rec["run"]])
    os.makedirs(results, exist_ok=True)
    write_atomically(os.path.join(results, "summary.md"), md.getvalue())
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["table", "env", "scale", "steps", "labelled_fraction", "method", "k", "phase",
                "metric", "mean", "std", "n", "runs"])
    for row in rows_csv:
        w.writerow(["" if v is None else ("%.6g" % v if isinstance(v, float) else v)
                    for v in row])
    write_atomically(os.path.join(results, "summary.csv"), out.getvalue())


def round_of_any(phase):
    parts = phase.rsplit("_", 1)
    if phase == "teacher" or len(parts) < 2 or not parts[1].isdigit():
        return (0, 0)
    return (int(parts[1]), 0 if phase.startswith("relabel") else 1)


# ------------------------------------------------------------------------------- main

def parse_args(argv):
    subsets = "\n".join("  %-14s %s" % (k, v["doc"]) for k, v in SUBSETS.items())
    scales = "\n".join("  %-14s %s" % (k, v["doc"]) for k, v in SCALES.items())
    p = argparse.ArgumentParser(
        prog="reproduce", formatter_class=argparse.RawDescriptionHelpFormatter,
        description=__doc__.split("\n\n")[0] + "\n\nSubsets:\n" + subsets + "\n\nScales:\n" +
        scales,
        epilog="Layout: <work>/<env>/demos_<N>pt_seed0/ (dataset), <work>/<env>/labels/, "
               "<work>/<env>/<run>/{pipeline/,eval_<phase>_<T>trials/,logs/}; "
               "<results>/<env>/<run>/ (copies of the small files + run.yaml), "
               "<results>/summary.md, summary.csv. Ctrl-C stops the current step (training "
               "checkpoints); the same command resumes.")
    p.add_argument("--subset", default="cpu", choices=list(SUBSETS))
    p.add_argument("--scale", default="cpu", choices=list(SCALES))
    p.add_argument("--env", help="comma list: only these envs of the subset")
    p.add_argument("--seeds", help="comma list of seeds (default: the subset's)")
    p.add_argument("--fractions", help="comma list of labelled fractions in %% (for example "
                   "100,15): only these of the subset, so two runners with their own --work "
                   "can share a subset")
    p.add_argument("--methods", help="comma list of method names (for example "
                   "'+Contrastive+Self-pairs'): only these of the subset, and no iterative study")
    p.add_argument("--trials", type=int, help="evaluation trials per group and seed")
    p.add_argument("--steps", type=int, help="training steps of every phase (default: the "
                   "scale's, else the config's)")
    p.add_argument("--k", type=int, help="neighbours per unlabelled demo for the +Relabel "
                   "methods (default: the scale's)")
    p.add_argument("--iter-k", help="comma list: k of the iterative relabelling study "
                   "(default 10,50,100,200)")
    p.add_argument("--work", default=os.path.join(REPO, "data", "repro"),
                   help="work dir for datasets, checkpoints, logs (default data/repro)")
    p.add_argument("--results", default=os.path.join(REPO, "results"),
                   help="results dir (default results/)")
    p.add_argument("--dataset-dir", action="append", default=[], metavar="ENV=DIR",
                   help="use this existing dataset for ENV instead of collecting one")
    p.add_argument("--episode-timeout", type=float,
                   help="wall seconds one evaluation episode may take (eval.launch default 30)")
    p.add_argument("--threads", type=int, help="torch threads of each training (default: the "
                   "config's, 2); --threads 1 lets a pointmass and a pinpad runner share 2 "
                   "cores without stalling each other")
    p.add_argument("--summary-only", action="store_true",
                   help="only regenerate <results>/summary.md and summary.csv")
    p.add_argument("--dry-run", action="store_true", help="print the plan and exit")
    args = p.parse_args(argv)

    def int_list(name, text):
        try:
            return [int(x) for x in text.split(",") if x.strip() != ""]
        except ValueError:
            p.error("%s takes a comma list of integers, got '%s'" % (name, text))

    args.seeds = int_list("--seeds", args.seeds) if args.seeds else None
    args.iter_k = int_list("--iter-k", args.iter_k) if args.iter_k else None
    if args.fractions:
        try:
            args.fractions = [float(x) / 100.0 for x in args.fractions.split(",") if x.strip()]
        except ValueError:
            p.error("--fractions takes a comma list of percentages, got '%s'" % args.fractions)
        known = set()
        for spec in SUBSETS[args.subset]["envs"].values():
            known.update(spec["fractions"])
            if spec.get("iterative"):
                known.add(spec["iterative"]["fraction"])
        for f in args.fractions:
            if not any(abs(f - k) < 1e-9 for k in known):
                p.error("--fractions: subset %s has no %s labelled fraction (it has %s)" % (
                    args.subset, fraction_label(f),
                    ", ".join(fraction_label(k) for k in sorted(known, reverse=True))))
    if args.methods:
        args.methods = [m.strip() for m in args.methods.split(",") if m.strip()]
        for m in args.methods:
            if m not in METHODS:
                p.error("--methods: unknown method '%s' (%s)" % (m, ", ".join(METHOD_ORDER)))
    if args.env:
        args.env = [e.strip() for e in args.env.split(",") if e.strip()]
        for e in args.env:
            if e not in ENVS:
                p.error("--env: unknown env '%s' (pointmass, pinpad)" % e)
    dsd = {}
    for item in args.dataset_dir:
        env, sep, d = item.partition("=")
        if not sep or env not in ENVS or not d:
            p.error("--dataset-dir takes ENV=DIR with ENV pointmass or pinpad, got '%s'" % item)
        dsd[env] = d
    args.dataset_dir = dsd
    for name in ("trials", "steps", "k", "threads"):
        v = getattr(args, name)
        if v is not None and v <= 0:
            p.error("--%s must be > 0" % name)
    return args


def print_plan(plan, trials):
    for env, runs in plan.items():
        for run in runs:
            what = ", ".join("%s -> %s" % (m, ph) for m, ph in run.methods.items())
            if run.iterative:
                what += (", " if what else "") + "iterative (rounds %d)" % run.iterative_rounds
            if run.na:
                what += "; n/a: " + ", ".join(run.na)
            say("plan %-9s %-40s rounds %d: %s" % (env, run.name, run.rounds, what or "-"))
    say("plan: %d pipelines, %d evaluations (%d trials per group)" % (
        sum(1 for runs in plan.values() for r in runs if r.active),
        sum(len(r.eval_phases()) for runs in plan.values() for r in runs), trials))


def main(argv):
    args = parse_args(argv)
    results = os.path.abspath(args.results)
    if args.summary_only:
        write_summary(results)
        say("wrote %s and summary.csv" % os.path.join(results, "summary.md"))
        return 0
    plan, seeds, trials = make_plan(args)
    if not any(plan.values()):
        say("nothing to run: subset %s has no runs for --env %s" % (args.subset, args.env))
        return 2
    say("subset %s, scale %s, seeds %s, %d trials; work %s, results %s" % (
        args.subset, args.scale, ",".join(map(str, seeds)), trials, os.path.abspath(args.work),
        results))
    print_plan(plan, trials)
    if args.dry_run:
        return 0
    for tool in ("pipeline", "make_split"):
        if not os.access(os.path.join(LEARNING_BIN, tool), os.X_OK):
            say("missing %s: build the workspace first (scripts/build.sh)" %
                os.path.join(LEARNING_BIN, tool))
            return 2
    os.makedirs(args.work, exist_ok=True)
    # One lock per env: runners of different envs (e.g. pointmass-cpu and pinpad-cpu, each
    # with --threads 1) may share the work dir and run side by side.
    locks = []
    for env in (e for e in plan if plan[e]):
        lock = open(os.path.join(args.work, ".reproduce.%s.lock" % env), "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            say("another reproduce run is using %s for %s; wait for it or stop it" % (
                args.work, env))
            return 2
        locks.append(lock)
    r = Reproducer(args)
    t0 = time.monotonic()
    code = 0
    try:
        r.main(plan, seeds, trials)
    except Interrupted:
        code = 130
    finally:
        write_summary(results)
    elapsed = time.monotonic() - t0
    if code:
        say("stopped after %.0f s; run the same command again to resume. Summary: %s" % (
            elapsed, os.path.join(results, "summary.md")))
        return code
    if r.failures:
        say("finished in %.0f s with %d failure(s): %s" % (elapsed, len(r.failures),
                                                           "; ".join(r.failures)))
        return 1
    say("finished in %.0f s; summary %s" % (elapsed, os.path.join(results, "summary.md")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
