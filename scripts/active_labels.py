#!/usr/bin/env python3
"""Which demos to label: a budget of labels chosen by a proposal strategy, in rounds, with
the labeller simulated by the true tasks (an experiment, the evaluation path).

  scripts/active_labels.py truth --dataset DIR --held-out 5,11,18,24 --seed S --out FILE
      make_split --fraction 1: every training demo labelled by its recorded task. Its
      labelled section stands in for the person who names the proposed demos; its
      validation and held_out sections go to the evaluation only (never to a proposal,
      training, stopping or selection).
  scripts/active_labels.py run --dataset DIR --truth FILE --strategies clusters,farthest \\
      --budget 52 --seed S --config CFG --out OUT [--set K=V ...] [--pipeline-arg=--k ...]
      round r of R (R = the strategies given): label_demos proposes budget * r / R minus the
      demos labelled so far among the pool (the truth's labelled demos: training tasks, no
      validation demo) by the round's strategy, on the previous round's teacher's embedding
      (the first round: the demos' last frames); the proposed demos get their true task;
      a teacher trains on them before every later round; the last labels train the
      pipeline (PIPELINE_ARGs), whose last phase eval.launch evaluates. OUT/result.yaml
      records the labels each round added, the tasks they cover, and the evaluation.
  scripts/active_labels.py table OUT [OUT ...]
      one row per strategy sequence: training-task and held-out success, mean ± std over
      the runs and the 95 % Wilson interval of their pooled trials, labels and tasks with
      a labelled pair

Needs a built workspace (scripts/build.sh) and its devel/setup.bash sourced. Every labels
file a run trains on holds only the proposed demos' labels: the budget is all the labels it
used (pipeline.yaml, labels_used)."""

import argparse
import collections
import os
import subprocess
import sys
import time

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from repro import layout  # noqa: E402
from repro.commands import LEARNING_BIN, roslaunch_alone  # noqa: E402
from repro.files import git_commit, load_json, load_yaml, utc_now, write_atomically  # noqa: E402
from repro.numbers import pooled_counts, rate_text  # noqa: E402


class Refused(Exception):
    pass


def tool(name, args, log_path):
    with open(log_path, "w") as log:
        rc = subprocess.call([os.path.join(LEARNING_BIN, name)] + args, stdout=log,
                             stderr=subprocess.STDOUT)
    if rc != 0:
        raise Refused("%s failed (exit %d), see %s" % (name, rc, log_path))


def truth(args):
    tool("make_split", ["--dataset", args.dataset, "--fraction", "1", "--validation",
                        str(args.validation), "--held-out", args.held_out, "--seed",
                        str(args.seed), "--out", args.out], args.out + ".log")
    print("wrote %s" % args.out)


def pool_dir(out, dataset, labelled):
    """OUT/pool: links to the demos a proposal may choose (the truth's labelled ones)."""
    pool = os.path.join(out, "pool")
    os.makedirs(pool, exist_ok=True)
    for d in labelled:
        link = os.path.join(pool, d["file"])
        if not os.path.lexists(link):
            os.symlink(os.path.abspath(os.path.join(dataset, d["file"])), link)
    return pool


def split_pool(truth_labels, chosen):
    """(labelled, unlabelled) of the pool: the chosen demos with their true tasks, the rest's
    files."""
    chosen = set(chosen)
    pool = truth_labels["labelled"]
    return ([d for d in pool if d["file"] in chosen],
            [d["file"] for d in pool if d["file"] not in chosen])


def labels_file(truth_labels, chosen, path):
    """The labels a run trains on: the chosen demos with their true tasks, every other pool
    demo unlabelled; the truth's validation and held-out demos for the evaluation."""
    out = {k: truth_labels[k] for k in ("env", "dataset_fingerprint", "seed", "held_out_tasks")
           if k in truth_labels}
    if truth_labels.get("tasks"):
        out["tasks"] = truth_labels["tasks"]
    labelled, unlabelled = split_pool(truth_labels, chosen)
    out["labelled_fraction"] = len(labelled) / float(len(truth_labels["labelled"]) +
                                                     len(truth_labels["validation"]))
    out["labelled"], out["unlabelled"] = labelled, unlabelled
    out["validation"] = truth_labels["validation"]
    out["held_out"] = truth_labels.get("held_out") or []
    write_atomically(path, yaml.safe_dump(out, sort_keys=False))


def human_labels(truth_labels, chosen, path):
    """What the person has said so far: the chosen demos only (no validation section), the
    file label_demos reads to steer the next proposal."""
    labelled, unlabelled = split_pool(truth_labels, chosen)
    out = {"labelled": labelled, "unlabelled": unlabelled}
    if truth_labels.get("tasks"):
        out["tasks"] = truth_labels["tasks"]
    write_atomically(path, yaml.safe_dump(out, sort_keys=False))


def paired_tasks(truth_labels, chosen):
    """(tasks the chosen demos reach, tasks with two or more of them)."""
    per_task = collections.Counter(d["task"] for d in split_pool(truth_labels, chosen)[0])
    return len(per_task), sum(1 for n in per_task.values() if n >= 2)


def run(args):
    t0 = time.monotonic()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    truth_labels = load_yaml(args.truth)
    if not truth_labels or not truth_labels.get("labelled") or not truth_labels.get("env"):
        raise Refused("%s: no env or no labelled demos (make it with `truth`)" % args.truth)
    strategies = args.strategies.split(",")
    if args.budget < 2 or args.budget > len(truth_labels["labelled"]):
        raise Refused("--budget must be in [2, %d]" % len(truth_labels["labelled"]))
    pool = pool_dir(out, args.dataset, truth_labels["labelled"])
    sets = [a for kv in ["threads=%d" % args.threads] + args.set for a in ("--set", kv)]
    chosen, rounds, teacher = [], [], ""
    for r, strategy in enumerate(strategies, 1):
        want = args.budget * r // len(strategies) - len(chosen)
        rdir = os.path.join(out, "round_%d" % r)
        os.makedirs(rdir, exist_ok=True)
        said = os.path.join(rdir, "said_before.yaml")
        page_args = ["--dataset", pool, "--out", os.path.join(rdir, "page"), "--propose",
                     str(want), "--strategy", strategy, "--seed", str(args.seed), "--thumb", "16",
                     "--frames", "4", "--threads", "1"]
        if chosen:
            human_labels(truth_labels, chosen, said)
            page_args += ["--labels", said]
        if teacher:
            page_args += ["--teacher", teacher]
        tool("label_demos", page_args, os.path.join(rdir, "label_demos.log"))
        proposed = load_yaml(os.path.join(rdir, "page", "proposed.yaml"))["proposed"]
        chosen += proposed
        tasks, paired = paired_tasks(truth_labels, chosen)
        rounds.append({"round": r, "strategy": strategy, "embedding": teacher or "last frames",
                       "proposed": len(proposed), "labelled": len(chosen), "tasks": tasks,
                       "tasks_with_pair": paired})
        print("round %d (%s): %d proposed, %d labelled, %d tasks, %d with a pair"
              % (r, strategy, len(proposed), len(chosen), tasks, paired))
        labels = os.path.join(rdir, "labels.yaml")
        labels_file(truth_labels, chosen, labels)
        later = strategies[r:]
        if later and any(s != "random" for s in later):
            tdir = os.path.join(rdir, "pipeline")
            tool("pipeline", ["--config", args.config, "--dataset", args.dataset, "--labels",
                              labels, "--out", tdir, "--rounds", "0", "--seed", str(args.seed)]
                 + sets, os.path.join(rdir, "pipeline.log"))
            teacher = os.path.join(tdir, layout.TEACHER)
    final = os.path.join(out, "pipeline")
    tool("pipeline", ["--config", args.config, "--dataset", args.dataset, "--labels", labels,
                      "--out", final, "--seed", str(args.seed)] + sets + args.pipeline_arg,
         os.path.join(out, "pipeline.log"))
    summary = load_yaml(os.path.join(final, layout.PIPELINE_FILE))
    phase = summary["selected"]["phase"]
    evaluation = os.path.join(out, "eval_" + phase)
    env = truth_labels["env"]
    rc = roslaunch_alone(["ssosil", "eval.launch", "env:=" + env,
                          "checkpoint:=" + os.path.join(final, phase),
                          "dataset:=" + os.path.abspath(args.dataset), "labels:=" + labels,
                          "trials:=%d" % args.trials, "seeds:=0", "out:=" + evaluation],
                         evaluation + ".log")
    res = load_yaml(os.path.join(evaluation, layout.RESULTS_FILE))
    if rc != 0 or not res:
        raise Refused("evaluation failed, see %s.log" % evaluation)
    write_atomically(os.path.join(out, "result.yaml"), yaml.safe_dump({
        "env": env, "strategies": strategies, "budget": args.budget, "seed": args.seed,
        "dataset": os.path.abspath(args.dataset), "truth": os.path.abspath(args.truth),
        "config": args.config, "overrides": args.set, "pipeline_args": args.pipeline_arg,
        "rounds": rounds,
        "labels_used": summary.get("labels_used"), "phase": phase, "evaluation": evaluation,
        "git_commit": git_commit(), "finished": utc_now(),
        "seconds": round(time.monotonic() - t0, 1)}, sort_keys=False))
    print("wrote %s" % os.path.join(out, "result.yaml"))


def table_rows(dirs):
    by = collections.OrderedDict()
    for d in dirs:
        r = load_yaml(os.path.join(d, "result.yaml"))
        if not r:
            continue
        r["_dir"] = d  # an evaluation's path may be relative to its run
        args = list(r.get("pipeline_args") or [])
        if "--k" in args:  # every run's k is the pipeline's default: not worth a column
            del args[args.index("--k"):args.index("--k") + 2]
        training = " ".join(args)
        by.setdefault((r.get("env", ""), ",".join(r["strategies"]), r["budget"], training),
                      []).append(r)
    rows = []
    # By env, random first (the baseline), then the strategies by name.
    for (env, strategies, budget, training), runs in sorted(
            by.items(), key=lambda kv: (kv[0][0], kv[0][1] != "random", kv[0][1], kv[0][3])):
        row = {"env": env, "strategies": strategies, "budget": budget, "training": training,
               "seeds": [r["seed"] for r in runs],
               "paired": [r["rounds"][-1]["tasks_with_pair"] for r in runs],
               "fraction": [r["labels_used"]["fraction"] for r in runs]}
        for group in ("train", "held_out"):
            counts = [pooled_counts([load_json(os.path.join(r["_dir"], r["evaluation"],
                                                            layout.RESULTS_FILE))], group)
                      for r in runs]
            row[group] = ([k / float(n) for k, n in counts if n],
                          sum(k for k, _ in counts), sum(n for _, n in counts))
        rows.append(row)
    return rows


def table_text(rows):
    out = ["| env | strategy per round | training | labels (fraction used) | tasks with a "
           "labelled pair | train tasks (%) | held-out tasks (%) | seeds |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append("| %s | %s | %s | %d (%.1f %%) | %s | %s | %s | %s |" % (
            r["env"] or "–", r["strategies"].replace(",", " → "), r["training"] or "–", r["budget"],
            100 * sum(r["fraction"]) / len(r["fraction"]), "/".join(map(str, r["paired"])),
            rate_text(r["train"][0], r["train"][1:]), rate_text(r["held_out"][0], r["held_out"][1:]), "/".join(map(str, r["seeds"]))))
    return "\n".join(out)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("truth", help="every training demo labelled by its recorded task")
    t.add_argument("--dataset", required=True)
    t.add_argument("--held-out", required=True)
    t.add_argument("--validation", type=float, default=0.1)
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--out", required=True)
    r = sub.add_parser("run", help="propose, label, train, evaluate")
    r.add_argument("--dataset", required=True)
    r.add_argument("--truth", required=True)
    r.add_argument("--strategies", required=True,
                   help="a label_demos --strategy per round, comma-separated")
    r.add_argument("--budget", type=int, required=True, help="labels in all")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--config", required=True)
    r.add_argument("--threads", type=int, default=1)
    r.add_argument("--trials", type=int, default=100)
    r.add_argument("--out", required=True)
    r.add_argument("--set", action="append", default=[],
                   help="a config override of every phase, KEY=VALUE (repeat)")
    r.add_argument("--pipeline-arg", action="append", default=[],
                   help="an argument of the last pipeline (repeat; e.g. --pipeline-arg=--rounds)")
    b = sub.add_parser("table", help="the markdown table of run's OUT directories")
    b.add_argument("dirs", nargs="+")
    args = p.parse_args(argv)
    try:
        if args.command == "truth":
            truth(args)
        elif args.command == "run":
            run(args)
        else:
            print(table_text(table_rows(args.dirs)))
    except Refused as err:
        print("active_labels: %s" % err, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
