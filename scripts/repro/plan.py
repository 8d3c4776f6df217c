"""The plan: which training pipelines a subset at a scale asks for, and what each is
evaluated on."""

import functools
import os

from .files import REPO, load_yaml, say
from .protocol import ProtocolError, fold_tasks, pct_text, round_of, same_fraction
from . import layout


@functools.lru_cache(maxsize=None)
def config_steps(path):
    """The training steps a config file sets (read once per file: every Run of a variant with a
    steps factor asks)."""
    steps = (load_yaml(os.path.join(REPO, path)) or {}).get("steps")
    if not isinstance(steps, int) or steps < 1:
        raise ProtocolError("%s: no positive 'steps' to scale (found %r)" % (path, steps))
    return steps


class Run:
    """One training pipeline (env, fraction, variant, seed, k) and what is asked of it."""

    def __init__(self, protocol, env, scale, fraction, variant, seed, k, steps,
                 steps_override, fold=None):
        self.env, self.scale, self.fraction = env, scale, fraction
        self.variant, self.seed, self.k = variant, seed, k
        # None: the env's held_out tasks; else the index of one of its folds.
        self.fold = fold
        self.train_tasks, self.held_out = fold_tasks(protocol, env, fold)
        # A scene env trains with the scene config, told the env's name.
        scene = env in protocol.scenes
        self.config = os.path.join(protocol.config_dir, protocol.scales[scale]["config"].format(
            env="scene" if scene else env))
        # None: the config's steps. A variant with a steps factor trains that many times the
        # scale's (or --steps') steps; its name gives the steps asked for.
        self.steps = steps
        factor = protocol.steps_factor.get(variant)
        if factor:
            self.steps = factor * (steps if steps is not None else config_steps(self.config))
        # A variant that is never relabelled has no k in its name.
        with_k = fraction < 1.0 and protocol.relabelled[variant]
        self.name = "%s_f%s_%s%s%s%s_seed%d" % (
            scale, pct_text(fraction), variant, "_k%d" % k if with_k else "",
            "_steps%d" % steps if steps_override else "",
            "" if fold is None else "_fold%d" % fold, seed)
        self.rounds = 0
        self.methods = {}  # method -> phase evaluated
        self.na = {}  # method -> why it does not apply
        self.iterative = False
        self.iterative_rounds = 0
        self.overrides = (["env=" + env] if scene else []) + list(protocol.variants[variant])
        self._method_order = protocol.method_order
        self._variant_rank = protocol.variant_order.index(variant)

    @property
    def active(self):
        return bool(self.methods) or self.iterative

    def eval_phases(self):
        """The phases to evaluate, each once: the methods' in the protocol's method order,
        then every student of the iterative study (its rounds are judged in closed loop)."""
        out = []
        for m in self._method_order:
            if m in self.methods and self.methods[m] not in out:
                out.append(self.methods[m])
        if self.iterative:
            out += [p for p in (layout.student(r) for r in range(1, self.iterative_rounds + 1))
                    if p not in out]
        return out

    def sort_key(self):
        return (self.seed, -1 if self.fold is None else self.fold, -self.fraction,
                self._variant_rank, self.k)


class _Planner:
    """Collects the runs of one plan; one Run per (env, name) however often it is asked."""

    def __init__(self, args, protocol):
        self.args, self.protocol = args, protocol
        scale = protocol.scale(args.scale)
        self.k_main = args.k if args.k is not None else scale["k"]
        self.steps = args.steps if args.steps is not None else scale["steps"]
        self.runs = {}

    def get(self, env, fraction, variant, seed, k, fold=None):
        # k only shapes relabelling: none at 100 %, and some variants are never relabelled.
        if fraction >= 1.0 or not self.protocol.relabelled[variant]:
            k = self.protocol.default_k
        r = Run(self.protocol, env, self.args.scale, fraction, variant, seed, k, self.steps,
                self.args.steps is not None, fold)
        return self.runs.setdefault((env, r.name), r)

    def wanted_fraction(self, fraction):
        return not self.args.fractions or any(same_fraction(fraction, f)
                                              for f in self.args.fractions)

    def add_methods(self, env, spec, seed):
        folds = range(len(self.protocol.folds[env])) if spec.get("folds") else [None]
        for fold in folds:
            self.add_fold_methods(env, spec, seed, fold)

    def add_fold_methods(self, env, spec, seed, fold):
        for fraction in spec["fractions"]:
            if not self.wanted_fraction(fraction):
                continue
            for method in spec["methods"]:
                if self.args.methods and method not in self.args.methods:
                    continue
                variant, phase = self.protocol.methods[method]
                r = self.get(env, fraction, variant, seed, self.k_main, fold)
                if variant in self.protocol.fully_labelled_only and fraction < 1.0:
                    r.na[method] = self.protocol.fully_labelled_only[variant]
                    continue
                if round_of(phase) > 0 and fraction >= 1.0:
                    r.na[method] = "no unlabelled demos at 100 %"
                    continue
                r.methods[method] = phase
                r.rounds = max(r.rounds, round_of(phase))

    def add_iterative(self, env, spec, seed):
        it = spec.get("iterative")
        # --methods names methods; the iterative study is not one, so it runs only
        # without the filter (or with --subset iterative).
        if not it or self.args.methods or not self.wanted_fraction(it["fraction"]):
            return
        for k in (self.args.iter_k or it["ks"]):
            r = self.get(env, it["fraction"], it["variant"], seed, k)
            r.iterative = True
            r.iterative_rounds = max(r.iterative_rounds, it["rounds"])
            r.rounds = max(r.rounds, it["rounds"])


def make_plan(args, protocol):
    """({env: [Run, ...] in run order}, seeds, trials) for the parsed command line."""
    subset = protocol.subset(args.subset)
    envs = [e for e in protocol.envs
            if e in subset["envs"] and (not args.env or e in args.env)]
    seeds = args.seeds if args.seeds is not None else subset["seeds"]
    planner = _Planner(args, protocol)
    for env in envs:
        spec = subset["envs"][env]
        for seed in seeds:
            planner.add_methods(env, spec, seed)
            planner.add_iterative(env, spec, seed)
    plan = {env: sorted([r for (e, _), r in planner.runs.items() if e == env],
                        key=Run.sort_key)
            for env in envs}
    return plan, seeds, (args.trials if args.trials is not None else subset["trials"])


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
