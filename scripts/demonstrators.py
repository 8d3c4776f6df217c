#!/usr/bin/env python3
"""One-shot success when the conditioning demo comes from another demonstrator than the
training data's expert.

  scripts/demonstrators.py collect --env pointmass --out data/demonstrators
      one set of demos per demonstrator (collect.launch demonstrator:=NAME), the same
      episode seeds for every set, in OUT/<env>/<demonstrator>/
  scripts/demonstrators.py eval --env pointmass --sets data/demonstrators --run RUN \\
      --dataset DIR --labels FILE --out OUT
      eval.launch on the run's checkpoint once with the labels' own demos ("labels") and once
      per set (demos:=SET), into OUT/<set>/; the same tasks and reset seeds every time
  scripts/demonstrators.py table OUT [OUT ...]
      training-task success per conditioning set: mean ± std over the OUT directories (one
      per training seed), the 95 % Wilson interval of their pooled trials, the worst task
      of the pooled trials, and the difference from the expert's set

Needs a built workspace (scripts/build.sh) and its devel/setup.bash sourced for collect and
eval. Each roslaunch gets a master of its own on a free port."""

import argparse
import collections
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from repro import layout  # noqa: E402
from repro.commands import roslaunch_alone as roslaunch  # noqa: E402
from repro.numbers import mean_std, wilson  # noqa: E402
from repro.protocol import ProtocolError, env_description  # noqa: E402

LABELS_SET = "labels"  # the labels file's own validation demos
# Demonstrators made for training data, not to be measured against (env_info lists them).
TRAINING_ONLY = {"varied_end"}


class Refused(Exception):
    pass


def names_for(env, names):
    try:
        known = env_description(env).get("demonstrators") or []
    except ProtocolError as err:
        raise Refused(str(err))
    known = [n for n in known if n not in TRAINING_ONLY]
    for n in names or []:
        if n not in known:
            raise Refused("no demonstrator '%s' for %s (its: %s)" % (n, env, ", ".join(known)))
    return names or known


def collect(args):
    for name in names_for(args.env, args.names):
        out = os.path.abspath(os.path.join(args.out, args.env, name))
        if os.path.exists(os.path.join(out, "index.csv")):
            print("%s: there" % out)
            continue
        os.makedirs(os.path.dirname(out), exist_ok=True)
        log = out + ".log"
        roslaunch(["ssosil", "collect.launch", "env:=" + args.env, "demonstrator:=" + name,
                   "episodes_per_task:=%d" % args.per_task, "seed:=%d" % args.seed,
                   "out:=" + out], log)
        if not os.path.exists(os.path.join(out, "index.csv")):
            raise Refused("collecting %s failed, see %s" % (name, log))
        print("%s: collected" % out)


def evaluate(args):
    sets = [LABELS_SET] + names_for(args.env, args.names)
    for name in sets:
        out = os.path.abspath(os.path.join(args.out, name))
        if os.path.exists(os.path.join(out, layout.RESULTS_FILE)):
            print("%s: there" % out)
            continue
        os.makedirs(os.path.dirname(out), exist_ok=True)
        launch = ["ssosil", "eval.launch", "env:=" + args.env,
                  "checkpoint:=" + os.path.abspath(args.run),
                  "dataset:=" + os.path.abspath(args.dataset),
                  "labels:=" + os.path.abspath(args.labels), "trials:=%d" % args.trials,
                  "seeds:=%d" % args.seed, "out:=" + out]
        if name != LABELS_SET:
            demos = os.path.abspath(os.path.join(args.sets, args.env, name))
            if not os.path.isdir(demos):
                raise Refused("no set %s (run collect first)" % demos)
            launch.append("demos:=" + demos)
        roslaunch(launch, out + ".log")
        if not os.path.exists(os.path.join(out, "trials.csv")):
            raise Refused("evaluating with %s failed, see %s.log" % (name, out))
        print("%s: evaluated" % out)


def read_trials(path, group="train"):
    """[(task, success)] of one evaluation's trials.csv in group."""
    with open(path) as f:
        return [(int(r["task_id"]), r["success"] == "1") for r in csv.DictReader(f)
                if r["group"] == group]


def table_rows(eval_dirs, group="train"):
    """One row per conditioning set found in every eval dir (sorted: labels, expert, the
    rest by name): rates per dir, pooled counts, the worst task pooled and the difference
    from the expert set's pooled rate."""
    sets = None
    for d in eval_dirs:
        found = {s for s in os.listdir(d) if os.path.exists(os.path.join(d, s, "trials.csv"))}
        sets = found if sets is None else sets & found
    if not sets:
        raise Refused("no conditioning set evaluated in all of " + ", ".join(eval_dirs))
    order = {LABELS_SET: 0, "expert": 1}
    rows = []
    for s in sorted(sets, key=lambda s: (order.get(s, 2), s)):
        rates, k, n = [], 0, 0
        per_task = collections.defaultdict(lambda: [0, 0])
        for d in eval_dirs:
            trials = read_trials(os.path.join(d, s, "trials.csv"), group)
            if not trials:
                continue
            ok = sum(1 for _, won in trials if won)
            rates.append(ok / len(trials))
            k, n = k + ok, n + len(trials)
            for task, won in trials:
                per_task[task][0] += int(won)
                per_task[task][1] += 1
        if not n:
            continue
        worst = min(per_task.items(), key=lambda kv: (kv[1][0] / kv[1][1], kv[0]))
        rows.append({"set": s, "rates": rates, "successes": k, "trials": n,
                     "worst_task": worst[0], "worst": tuple(worst[1])})
    expert = next((r for r in rows if r["set"] == "expert"), None)
    for r in rows:
        r["vs_expert"] = (r["successes"] / r["trials"] - expert["successes"] / expert["trials"]
                          if expert else None)
    return rows


def table_text(rows):
    out = ["| conditioning demos | success (mean ± std over runs; pooled 95 % interval) | "
           "worst task (pooled) | vs expert's demos |", "|---|---|---|---|"]
    for r in rows:
        m, s, n = mean_std(r["rates"])
        low, high = wilson(r["successes"], r["trials"])
        ms = "%.1f" % (100 * m) if n == 1 else "%.1f ± %.1f" % (100 * m, 100 * s)
        diff = "–" if r["vs_expert"] is None or r["set"] == "expert" else \
            "%+.1f" % (100 * r["vs_expert"])
        out.append("| %s | %s %% (%.1f–%.1f), %d/%d | task %d: %d/%d | %s |" % (
            r["set"], ms, 100 * low, 100 * high, r["successes"], r["trials"],
            r["worst_task"], r["worst"][0], r["worst"][1], diff))
    return "\n".join(out)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect", help="a demo set per demonstrator")
    c.add_argument("--env", required=True)
    c.add_argument("--out", required=True)
    c.add_argument("--names", nargs="*", help="demonstrators (default: all of the env's)")
    c.add_argument("--per-task", type=int, default=10)
    c.add_argument("--seed", type=int, default=600000)
    e = sub.add_parser("eval", help="eval.launch with each set")
    e.add_argument("--env", required=True)
    e.add_argument("--sets", required=True, help="collect's --out")
    e.add_argument("--run", required=True, help="checkpoint or run dir")
    e.add_argument("--dataset", required=True)
    e.add_argument("--labels", required=True)
    e.add_argument("--out", required=True)
    e.add_argument("--names", nargs="*")
    e.add_argument("--trials", type=int, default=100)
    e.add_argument("--seed", type=int, default=0)
    t = sub.add_parser("table", help="the markdown table of eval's OUT directories")
    t.add_argument("dirs", nargs="+")
    t.add_argument("--group", default="train", choices=["train", "held_out"])
    args = p.parse_args(argv)
    try:
        if args.command == "collect":
            collect(args)
        elif args.command == "eval":
            evaluate(args)
        else:
            print(table_text(table_rows(args.dirs, args.group)))
    except Refused as err:
        print("demonstrators: %s" % err, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
