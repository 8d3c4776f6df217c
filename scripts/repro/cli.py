"""Runs the experiment protocol (README, "Reproducing the results"), or a named subset of
it, at a chosen scale: the command line of scripts/reproduce.py.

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
import fcntl
import os
import sys
import time

from . import protocol as protocol_file
from .commands import Commands
from .errors import Interrupted
from .files import REPO, say
from .plan import make_plan, print_plan
from .protocol import fraction_label, same_fraction
from .runner import Reproducer
from .summary import write_summary

DESCRIPTION = ("Runs the experiment protocol (README, \"Reproducing the results\"), or a "
               "named subset of it, at a chosen scale.")
EPILOG = ("Layout: <work>/<env>/demos_<N>pt_seed0/ (dataset), <work>/<env>/labels/, "
          "<work>/<env>/<run>/{pipeline/,eval_<phase>_<T>trials/,logs/}; "
          "<results>/<env>/<run>/ (copies of the small files + run.yaml), "
          "<results>/summary.md, summary.csv. Ctrl-C stops the current step (training "
          "checkpoints); the same command resumes.")


def make_parser(protocol):
    subsets = "\n".join("  %-14s %s" % (k, v["doc"]) for k, v in protocol.subsets.items())
    scales = "\n".join("  %-14s %s" % (k, v["doc"]) for k, v in protocol.scales.items())
    p = argparse.ArgumentParser(
        prog="reproduce", formatter_class=argparse.RawDescriptionHelpFormatter,
        description=DESCRIPTION + "\n\nSubsets:\n" + subsets + "\n\nScales:\n" +
        scales, epilog=EPILOG)
    p.add_argument("--subset", default="cpu", choices=list(protocol.subsets))
    p.add_argument("--scale", default="cpu", choices=list(protocol.scales))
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
    p.add_argument("--precision", choices=["fp32", "bf16", "auto"],
                   help="arithmetic of every training (default: the config's); bf16 needs a "
                   "CPU with avx512_bf16 or amx_bf16")
    p.add_argument("--summary-only", action="store_true",
                   help="only regenerate <results>/summary.md and summary.csv")
    p.add_argument("--dry-run", action="store_true", help="print the plan and exit")
    return p


def parse_args(argv, protocol):
    p = make_parser(protocol)
    args = p.parse_args(argv)

    def int_list(name, text):
        try:
            return [int(x) for x in text.split(",") if x.strip() != ""]
        except ValueError:
            p.error("%s takes a comma list of integers, got '%s'" % (name, text))

    args.seeds = int_list("--seeds", args.seeds) if args.seeds else None
    args.iter_k = int_list("--iter-k", args.iter_k) if args.iter_k else None
    if args.fractions:
        args.fractions = check_fractions(p, args.fractions, args.subset, protocol)
    if args.methods:
        args.methods = [m.strip() for m in args.methods.split(",") if m.strip()]
        for m in args.methods:
            if m not in protocol.methods:
                p.error("--methods: unknown method '%s' (%s)" % (
                    m, ", ".join(protocol.method_order)))
    if args.env:
        args.env = [e.strip() for e in args.env.split(",") if e.strip()]
        for e in args.env:
            if e not in protocol.envs:
                p.error("--env: unknown env '%s' (%s)" % (e, ", ".join(protocol.envs)))
    args.dataset_dir = dataset_dirs(p, args.dataset_dir, protocol)
    for name in ("trials", "steps", "k", "threads"):
        v = getattr(args, name)
        if v is not None and v <= 0:
            p.error("--%s must be > 0" % name)
    return args


def check_fractions(p, text, subset, protocol):
    """--fractions as fractions, each one the subset trains at."""
    try:
        fractions = [float(x) / 100.0 for x in text.split(",") if x.strip()]
    except ValueError:
        p.error("--fractions takes a comma list of percentages, got '%s'" % text)
    known = protocol.subset_fractions(subset)
    for f in fractions:
        if not any(same_fraction(f, k) for k in known):
            p.error("--fractions: subset %s has no %s labelled fraction (it has %s)" % (
                subset, fraction_label(f),
                ", ".join(fraction_label(k) for k in sorted(known, reverse=True))))
    return fractions


def dataset_dirs(p, items, protocol):
    """--dataset-dir ENV=DIR, ... as {env: dir}."""
    out = {}
    for item in items:
        env, sep, d = item.partition("=")
        if not sep or env not in protocol.envs or not d:
            p.error("--dataset-dir takes ENV=DIR with ENV one of %s, got '%s'" % (
                ", ".join(protocol.envs), item))
        out[env] = d
    return out


def lock_envs(work, envs):
    """One lock per env, so runners of different envs (e.g. pointmass-cpu and pinpad-cpu,
    each with --threads 1) may share the work dir; None where another runner holds one."""
    locks = []
    for env in envs:
        lock = open(os.path.join(work, ".reproduce.%s.lock" % env), "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            say("another reproduce run is using %s for %s; wait for it or stop it" % (
                work, env))
            return None
        locks.append(lock)
    return locks


def main(argv, commands=None, protocol=None):
    """The exit status: 0 done, 1 some step failed, 2 nothing could start, 130 stopped.
    commands: the command layer (default: real child processes)."""
    if protocol is None:
        try:
            protocol = protocol_file.load()
        except protocol_file.ProtocolError as e:
            print("reproduce: %s" % e, file=sys.stderr)
            return 2
    args = parse_args(argv, protocol)
    results = os.path.abspath(args.results)
    if args.summary_only:
        write_summary(results, protocol)
        say("wrote %s and summary.csv" % os.path.join(results, "summary.md"))
        return 0
    plan, seeds, trials = make_plan(args, protocol)
    if not any(plan.values()):
        say("nothing to run: subset %s has no runs for --env %s" % (args.subset, args.env))
        return 2
    say("subset %s, scale %s, seeds %s, %d trials; work %s, results %s" % (
        args.subset, args.scale, ",".join(map(str, seeds)), trials, os.path.abspath(args.work),
        results))
    print_plan(plan, trials)
    if args.dry_run:
        return 0
    commands = commands or Commands()
    missing = commands.missing_tools(("pipeline", "make_split"))
    if missing:
        say("missing %s: build the workspace first (scripts/build.sh)" % missing[0])
        return 2
    os.makedirs(args.work, exist_ok=True)
    locks = lock_envs(args.work, [e for e in plan if plan[e]])  # held until main returns
    if locks is None:
        return 2
    return run_plan(Reproducer(args, protocol, commands), plan, seeds, trials, results)


def run_plan(r, plan, seeds, trials, results):
    t0 = time.monotonic()
    code = 0
    try:
        r.main(plan, seeds, trials)
    except Interrupted:
        code = 130
    finally:
        write_summary(results, r.protocol)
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
