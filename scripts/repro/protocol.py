"""The experiment protocol (protocol.yaml beside this file): envs, methods, variants,
scales, subsets. Every name a subset or a method uses is checked when the file is loaded."""

import collections
import functools
import os
import subprocess

import yaml

from .files import REPO, load_yaml
from . import layout

DEFAULT_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "protocol.yaml")
# The sim's description of an env (its tasks in id order), built with the workspace.
ENV_INFO = os.path.join(REPO, "devel", "lib", "ssosil_sim", "env_info")

Method = collections.namedtuple("Method", ["variant", "phase"])


class ProtocolError(Exception):
    pass


def pct_text(fraction):
    """A fraction as it appears in file names: 0.15 -> '15', 0.005 -> '0p5'."""
    return ("%g" % (fraction * 100.0)).replace(".", "p")


def fraction_label(fraction):
    return "%g %%" % (fraction * 100.0)


def same_fraction(a, b):
    return abs(a - b) < 1e-9


def round_of(phase):
    """teacher -> 0, student_<r> -> r."""
    return layout.trainer_round(phase)


@functools.lru_cache(maxsize=None)
def env_description(env, scene=None):
    """The env as the sim describes it (ssosil_sim's env_info, parsed): its tasks in id order,
    action, image, step limit, success rule and demonstrators; a built-in env's, or a scene
    task file's (repository-relative)."""
    if scene:
        full = os.path.join(REPO, scene)
        if not os.path.isfile(full):
            raise ProtocolError("scene task file %s does not exist" % scene)
        args = ["--scene", full]
    else:
        args = ["--env", env]
    try:
        run = subprocess.run([ENV_INFO] + args, capture_output=True, text=True, check=False)
    except FileNotFoundError:
        raise ProtocolError("%s is not built (scripts/build.sh): it describes %s" % (
            ENV_INFO, env))
    if run.returncode != 0:
        raise ProtocolError("%s: %s" % (env, run.stderr.strip()))
    return yaml.safe_load(run.stdout) or {}


def env_task_names(env, scene=None):
    """The task names of an env in id order, as the sim describes it."""
    names = env_description(env, scene).get("tasks") or []
    if not names:
        raise ProtocolError("%s: the sim names no tasks" % env)
    return tuple(names)


def task_id(env, task, names):
    """A task given by id or by name."""
    if isinstance(task, int):
        return task
    if task in names:
        return names.index(task)
    raise ProtocolError("%s has no task '%s'%s" % (
        env, task, " (tasks: %s)" % ", ".join(names) if names else ""))


def _known(what, name, known):
    if name not in known:
        raise ProtocolError("unknown %s '%s' (known: %s)" % (what, name, ", ".join(known)))


def check_folds(env, num_tasks, folds):
    """The held-out task lists of env's folds, checked: every task in range, none twice in a
    fold or in two folds (a task held out in one fold is trained on in the others, but one
    fold never holds it out and trains on it), and every fold leaves tasks to train on."""
    out, seen = [], {}
    for i, fold in enumerate(folds):
        tasks = [int(t) for t in fold]
        bad = [t for t in tasks if not 0 <= t < num_tasks]
        if bad:
            raise ProtocolError("%s fold %d: tasks %s are not in 0-%d" % (
                env, i, bad, num_tasks - 1))
        if not tasks or len(set(tasks)) == num_tasks:
            raise ProtocolError("%s fold %d holds out %s: it must leave tasks to train on "
                                "and hold at least one out" % (env, i, tasks or "nothing"))
        twice = sorted({t for t in tasks if tasks.count(t) > 1 or t in seen})
        if twice:
            raise ProtocolError("%s fold %d: tasks %s are held out twice (%s)" % (
                env, i, twice, ", ".join("task %d in fold %d" % (t, seen.get(t, i))
                                         for t in twice)))
        seen.update({t: i for t in tasks})
        out.append(sorted(tasks))
    return out


def fold_tasks(protocol, env, fold):
    """(training tasks, held-out tasks) of env's fold (None: the env's held_out). The two
    never share a task: the training tasks are every task the fold does not hold out."""
    held = protocol.held_out[env] if fold is None else protocol.folds[env][fold]
    return [t for t in range(protocol.num_tasks[env]) if t not in held], list(held)


class Protocol:
    """The protocol file's contents, checked; lookups name the known entries on a miss."""

    def __init__(self, data, path="<protocol>"):
        self.path = path
        try:
            self._read(data)
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise ProtocolError("%s: malformed protocol (%s: %s)" % (path, type(e).__name__, e))
        except ProtocolError as e:
            raise ProtocolError("%s: %s" % (path, e))

    def launch_env(self, env):
        """The launch arguments that name env: a scene env's also give its task file."""
        if env not in self.scenes:
            return ["env:=" + env]
        return ["env:=" + env, "scene:=" + os.path.join(REPO, self.scenes[env])]

    def _read(self, d):
        self.config_dir = d["config_dir"]
        self.envs = list(d["envs"])
        # Scene envs: the task file the sim runs (repository-relative). Every env's tasks are
        # the sim's (a scene's: its file's, in order) and may be named in held_out and folds.
        self.scenes = {e: v["scene"] for e, v in d["envs"].items() if v.get("scene")}
        task_names = {e: env_task_names(e, self.scenes.get(e)) for e in d["envs"]}
        self.num_tasks = {e: len(names) for e, names in task_names.items()}

        def ids(env, tasks):
            return [task_id(env, t, task_names[env]) for t in tasks or []]

        self.held_out = {e: ids(e, v.get("held_out")) for e, v in d["envs"].items()}
        for env, tasks in self.held_out.items():
            if any(not 0 <= t < self.num_tasks[env] for t in tasks):
                raise ProtocolError("%s: held-out tasks %s are not all in 0-%d" % (
                    env, tasks, self.num_tasks[env] - 1))
        self.folds = {e: check_folds(e, self.num_tasks[e],
                                     [ids(e, f) for f in v.get("folds") or []])
                      for e, v in d["envs"].items()}
        coll = d["collection"]
        self.collection_seed = int(coll["seed"])
        self.collect_chunks = int(coll["chunks"])
        self.known_datasets = {}
        for k in coll.get("known_datasets") or []:
            _known("env", k["env"], self.envs)
            key = (k["env"], int(k["episodes_per_task"]), int(k["seed"]))
            self.known_datasets[key] = list(k["dirs"])
        self.default_k = int(d["default_k"])
        self.variants = {v: list(s.get("overrides") or []) for v, s in d["variants"].items()}
        self.variant_order = list(self.variants)
        self.relabelled = {v: bool(s.get("relabels", True)) for v, s in d["variants"].items()}
        self.fully_labelled_only = {v: s["fully_labelled_only"]
                                    for v, s in d["variants"].items()
                                    if s.get("fully_labelled_only")}
        self.steps_factor = {v: int(s["steps_factor"]) for v, s in d["variants"].items()
                             if s.get("steps_factor")}
        for v, f in self.steps_factor.items():
            if f < 1:
                raise ProtocolError("variant %s: steps_factor %d is not >= 1" % (v, f))
        self.variant_pipeline_args = {v: list(s["pipeline_args"])
                                      for v, s in d["variants"].items() if s.get("pipeline_args")}
        self.methods = collections.OrderedDict()
        for name, m in d["methods"].items():
            _known("variant", m["variant"], self.variant_order)
            round_of(m["phase"])  # teacher or student_<r>
            self.methods[name] = Method(m["variant"], m["phase"])
        self.method_order = list(self.methods)
        self.scales = {}
        for name, s in d["scales"].items():
            for env in self.envs:
                if env not in (s.get("episodes") or {}):
                    raise ProtocolError("scale %s has no episodes for %s" % (name, env))
            self.scales[name] = {"doc": s["doc"], "episodes": dict(s["episodes"]),
                                 "config": s["config"], "steps": s.get("steps"), "k": s["k"]}
        self.subsets = {}
        for name, s in d["subsets"].items():
            self.subsets[name] = self._read_subset(s)

    def _read_subset(self, s):
        envs = {}
        for env, spec in s["envs"].items():
            _known("env", env, self.envs)
            out = {"fractions": [float(f) for f in spec.get("fractions") or []],
                   "methods": list(spec.get("methods") or []),
                   "folds": bool(spec.get("folds"))}
            if out["folds"] and not self.folds[env]:
                raise ProtocolError("a subset asks for %s's folds, but %s has none" % (env, env))
            for f in out["fractions"]:
                if not 0.0 < f <= 1.0:
                    raise ProtocolError("labelled fraction %g is not in (0, 1]" % f)
            for m in out["methods"]:
                _known("method", m, self.method_order)
            it = spec.get("iterative")
            if it:
                _known("variant", it["variant"], self.variant_order)
                out["iterative"] = {"fraction": float(it["fraction"]), "variant": it["variant"],
                                    "ks": [int(k) for k in it["ks"]],
                                    "rounds": int(it["rounds"])}
            envs[env] = out
        return {"doc": s["doc"], "envs": envs, "seeds": [int(x) for x in s["seeds"]],
                "trials": int(s["trials"])}

    def subset(self, name):
        _known("subset", name, list(self.subsets))
        return self.subsets[name]

    def scale(self, name):
        _known("scale", name, list(self.scales))
        return self.scales[name]

    def method(self, name):
        _known("method", name, self.method_order)
        return self.methods[name]

    def subset_fractions(self, name):
        """Every labelled fraction a subset trains at (its methods' and its iterative
        study's)."""
        known = set()
        for spec in self.subset(name)["envs"].values():
            known.update(spec["fractions"])
            if spec.get("iterative"):
                known.add(spec["iterative"]["fraction"])
        return known


def load(path=DEFAULT_PATH):
    data = load_yaml(path)
    if not isinstance(data, dict):
        raise ProtocolError("%s: missing or not a YAML mapping" % path)
    return Protocol(data, path)
