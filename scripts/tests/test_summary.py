"""summary.md and summary.csv from a small results tree."""

import json
import os
import shutil
import tempfile
import unittest

import yaml

from repro import protocol
from repro.curve import curves, random_floor
from repro.summary import CURVE, write_summary
from repro.summary_runs import labels_label, rule_stop_round

PROTOCOL = protocol.load()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def add_run(results, env, name, scale="cpu", fraction=1.0, variant="contrastive", seed=0,
            k=10, steps=None, methods=None, na=None, iterative=False):
    rdir = os.path.join(results, env, name)
    rec = {"run": name, "env": env, "scale": scale, "labelled_fraction": fraction,
           "variant": variant, "config": "config/%s.yaml" % env,
           "overrides": ["a=1"] if variant == "oracle" else [], "seed": seed, "k": k,
           "steps": steps, "methods": methods or {}, "not_applicable": na or {},
           "iterative": iterative, "dataset_dir": "/data/%s" % env}
    write(os.path.join(rdir, "run.yaml"), yaml.safe_dump(rec, sort_keys=False))
    return rdir


def add_pipeline(rdir, seconds_by_phase, tr_by_phase, commit="abc", validation=None):
    write(os.path.join(rdir, "pipeline.yaml"), yaml.safe_dump({
        "status": "complete", "dataset_dir": "/data/ds", "dataset_fingerprint": "fp1",
        "git_commit": commit}))
    for phase, seconds in seconds_by_phase.items():
        tr = tr_by_phase.get(phase, {})
        if phase.startswith("relabel_round_"):
            write(os.path.join(rdir, phase, "relabel.yaml"), yaml.safe_dump(
                {"tr_score": tr, "k": 10, "seconds": seconds, "num_pairs": 5}))
        else:
            write(os.path.join(rdir, phase, "phase.yaml"), yaml.safe_dump(
                {"tr_scores": tr, "compute_seconds": seconds, "step": 100,
                 "validation_tr1": (validation or {}).get(phase)}))


def add_eval(rdir, phase, trials, train, held, seconds=10.0, commit="abc"):
    held_trials = trials if held is not None else 0
    per_seed = [{"train": {"trials": trials, "success": train,
                           "successes": round(train * trials)},
                 "held_out": {"trials": held_trials, "success": held or 0.0,
                              "successes": round((held or 0.0) * held_trials)}}]
    write(os.path.join(rdir, "eval_%s_%dtrials" % (phase, trials), "results.json"),
          json.dumps({"config": {"trials_per_group": trials}, "per_seed": per_seed,
                      "compute_seconds": seconds, "git_commit": commit}))


def make_tree(results):
    relabel_na = {"+Contrastive+Relabel": "no unlabelled demos at 100 %"}
    for seed, (train, held, tr1, secs) in enumerate([(0.9, 0.5, 0.9, 100.0),
                                                     (0.8, 0.7, 0.7, 50.0)]):
        r = add_run(results, "pointmass", "cpu_f100_contrastive_seed%d" % seed, seed=seed,
                    methods={"+Contrastive": "teacher"}, na=relabel_na)
        add_pipeline(r, {"teacher": secs}, {"teacher": {1: tr1, 10: tr1 - 0.1}})
        add_eval(r, "teacher", 100, train, held)
        add_eval(r, "teacher", 10, 0.0, 0.0, seconds=1.0)  # fewer trials: not the table's
    r = add_run(results, "pointmass", "cpu_f15_contrastive_k10_seed0", fraction=0.15,
                methods={"+Contrastive": "teacher", "+Contrastive+Relabel": "student_1"},
                iterative=True)
    add_pipeline(r, {"teacher": 30.0, "relabel_round_1": 2.0, "student_1": 40.0},
                 {"teacher": {1: 0.5, 10: 0.4}, "relabel_round_1": 0.45,
                  "student_1": {1: 0.6, 10: 0.55}}, commit="def",
                 validation={"teacher": 0.52, "student_1": 0.63})
    add_eval(r, "teacher", 100, 0.2, 0.1)
    add_eval(r, "student_1", 100, 0.6, None)
    add_run(results, "pointmass", "cpu_f15_oracle_seed0", fraction=0.15, variant="oracle",
            na={"Oracle": "the oracle is trained fully labelled (see 100 %)"})
    add_run(results, "pinpad", "tiny_f50_contrastive_k3_steps20_seed0", scale="tiny",
            fraction=0.5, k=3, steps=20, methods={"+Contrastive": "teacher"})
    os.makedirs(os.path.join(results, "pinpad", "notes"))  # no run.yaml: not a run
    write(os.path.join(results, "REPORT.md"), "# report\n")


SUCCESS = """
### Closed-loop success

Mean ± std over seeds; in brackets the 95 % interval (Wilson score) of all seeds' trials pooled.

| Labelled | Method | k | Train tasks (%) | Held-out tasks (%) | seeds | trials per seed |
|---|---|---|---|---|---|---|
| 100 % | +Contrastive | – | 85.0 ± 7.1 (79.4–89.3) | 60.0 ± 14.1 (53.1–66.5) | 2 | 100 |
| 100 % | +Contrastive+Relabel | – | n/a | n/a | – | – |
| 15 % | +Contrastive | – | 20.0 (13.3–28.9) | 10.0 (5.5–17.4) | 1 | 100 |
| 15 % | +Contrastive+Relabel | 10 | 60.0 (50.2–69.1) | – | 1 | 100 |
| 15 % | Oracle | – | n/a | n/a | – | – |

n/a: Oracle at 15 %: the oracle is trained fully labelled (see 100 %).

n/a: +Contrastive+Relabel at 100 %: no unlabelled demos at 100 %.
"""

RETRIEVAL = """
### Trajectory retrieval (encoder of the method's model)

| Labelled | Method | k | TR@1 | TR@10 | seeds |
|---|---|---|---|---|---|
| 100 % | +Contrastive | – | 0.800 ± 0.141 | 0.700 ± 0.141 | 2 |
| 15 % | +Contrastive | – | 0.500 | 0.400 | 1 |
| 15 % | +Contrastive+Relabel | 10 | 0.600 | 0.550 | 1 |
"""

ITERATIVE = ("| Labelled | Variant | k | Phase | Pseudo-pairs TR@k | TR@k | Val. TR@1 | Train "
             "tasks (%) | Held-out tasks (%) | Rule stops here | seeds |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|\n"
             "| 15 % | contrastive | 10 | teacher | – | 0.400 | 0.520 | 20.0 (13.3–28.9) | "
             "10.0 (5.5–17.4) | – | 1 |\n"
             "| 15 % | contrastive | 10 | student 1 | 0.450 | 0.550 | 0.630 | 60.0 (50.2–69.1) | "
             "– | 1 of 1 | 1 |\n")

PROVENANCE_ROW = ("| cpu_f15_contrastive_k10_seed0 | `config/pointmass.yaml` | 0 | `/data/ds` | "
                  "fp1 | abc, def | 72 (teacher 30, relabel_round_1 2, student_1 40) | "
                  "20 (student_1_100trials 10, teacher_100trials 10) | complete |\n")


class SummaryTest(unittest.TestCase):
    def setUp(self):
        self.results = tempfile.mkdtemp(prefix="repro_summary_")

    def tearDown(self):
        shutil.rmtree(self.results)

    def read(self, name):
        with open(os.path.join(self.results, name)) as f:
            return f.read()

    def test_no_results(self):
        write_summary(self.results, PROTOCOL)
        self.assertFalse(os.path.exists(os.path.join(self.results, CURVE)))
        md = self.read("summary.md")
        self.assertTrue(md.startswith("# Results\n\nRegenerated by `scripts/reproduce.py` "))
        self.assertTrue(md.endswith("\n\nNo results yet.\n"))
        self.assertEqual(self.read("summary.csv"), "table,env,scale,steps,labelled_fraction,"
                         "method,k,phase,metric,mean,std,n,runs,successes,trials,"
                         "ci_low,ci_high\n")

    def test_tables(self):
        make_tree(self.results)
        write_summary(self.results, PROTOCOL)
        md = self.read("summary.md")
        # One section per (env, scale, steps), in the protocol's env and scale order.
        self.assertEqual([line for line in md.splitlines() if line.startswith("## ")],
                         ["## pointmass, scale cpu", "## pinpad, scale tiny, 20 steps"])
        pointmass, pinpad = md.split("\n## ")[1:]
        self.assertIn(SUCCESS, pointmass)
        self.assertIn(RETRIEVAL, pointmass)
        self.assertIn(ITERATIVE, pointmass)
        self.assertIn(PROVENANCE_ROW, pointmass)
        self.assertIn("| cpu_f15_oracle_seed0 | `config/pointmass.yaml` `--set a=1` | 0 | "
                      "`/data/pointmass` | – | – | – | – | n/a |\n", pointmass)
        self.assertIn("| 50 % | +Contrastive | – | – | – | 0 | – |\n", pinpad)
        self.assertIn("| tiny_f50_contrastive_k3_steps20_seed0 | `config/pinpad.yaml` "
                      "(20 steps) | 0 | `/data/pinpad` | – | – | – | – | not run |\n", pinpad)
        self.assertNotIn("Iterative relabelling", pinpad)

    def test_stopping_rule_round(self):
        def phases(*vals):
            out = {"teacher": {"validation_tr1": vals[0]}}
            out.update({"student_%d" % r: {"validation_tr1": v}
                        for r, v in enumerate(vals[1:], 1)})
            return out
        self.assertEqual(rule_stop_round(phases(0.5, 0.6, 0.7, 0.8)), 3)  # rose every round
        self.assertEqual(rule_stop_round(phases(0.5, 0.6, 0.6, 0.9)), 2)  # a tie stops
        self.assertEqual(rule_stop_round(phases(0.5, 0.4, 0.9)), 1)  # below its teacher
        self.assertIsNone(rule_stop_round(phases(0.5, None, 0.9)))  # not measured
        self.assertIsNone(rule_stop_round(phases(0.5)))  # no student

    def test_labelled_cell_counts_the_validation_labels_a_rule_read(self):
        def rec(used):
            return {"_pipeline": {"labels_used": used} if used else {}}
        # Runs from before labels_used, and runs whose decisions read no validation label.
        self.assertEqual(labels_label(0.05, [rec(None)]), "5 %")
        self.assertEqual(labels_label(0.05, [rec({"labelled": 5, "validation": 0,
                                                  "fraction": 0.05})]), "5 %")
        used = {"labelled": 5, "validation": 10, "fraction": 0.15}
        self.assertEqual(labels_label(0.05, [rec(used), rec(used)]),
                         "5 % + validation (15 % in all)")

    def test_curve(self):
        make_tree(self.results)
        write(os.path.join(self.results, "pointmass", "random_f100", "results.json"),
              json.dumps({"summary": {"train": {"mean": 0.02, "std": 0.0, "seeds": 1}}}))
        write_summary(self.results, PROTOCOL)
        with open(os.path.join(self.results, CURVE), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertEqual(random_floor(self.results, "pointmass"), 0.02)
        self.assertIsNone(random_floor(self.results, "pinpad"))

    def test_random_policy_row(self):
        # The floor beside the methods: its own row in the env's success table.
        r = add_run(self.results, "pinpad", "cpu_f100_contrastive_seed0",
                    methods={"+Contrastive": "teacher"})
        add_pipeline(r, {"teacher": 10.0}, {})
        add_eval(r, "teacher", 100, 0.9, 0.5)
        per_seed = [{"train": {"trials": 100, "successes": s, "success": s / 100.0},
                     "held_out": {"trials": 100, "successes": 0, "success": 0.0}}
                    for s in (1, 0)]
        write(os.path.join(self.results, "pinpad", "random_f100", "results.json"),
              json.dumps({"config": {"trials_per_group": 100}, "per_seed": per_seed}))
        write_summary(self.results, PROTOCOL)
        success = self.read("summary.md").split("### Trajectory retrieval")[0]
        self.assertIn("| 100 % | +Contrastive | – | 90.0 (82.6–94.5) |", success)
        self.assertIn("| – | Random | – | 0.5 ± 0.7 (0.1–2.8) | 0.0 ± 0.0 (0.0–1.9) | 2 | 100 |",
                      success)
        self.assertIn("random,pinpad,cpu,,,Random,,,train_success,0.005,0.00707107,2,random,"
                      "1,200,", self.read("summary.csv"))

    def test_curve_points(self):
        def row(fraction, method, k, metric, mean, n=2, steps="", table="success"):
            return [table, "pointmass", "cpu", steps, fraction, method, k, "", metric, mean,
                    0.1, n, "runs"]
        rows = [row(0.15, "+Contrastive+Relabel", 10, "train_success", 0.6),
                row(0.15, "+Contrastive+Relabel", 10, "held_out_success", 0.3),
                row(0.15, "+Contrastive+Relabel", 50, "train_success", 0.9),  # not the k
                row(1.0, "+Contrastive", "", "train_success", 0.9),
                row(0.15, "+Contrastive", "", "train_success", 0.2),
                row(0.15, "+Contrastive", "", "held_out_success", None, n=0),  # no trials
                row(0.3, "+Contrastive", "", "train_success", 0.5, steps=20),  # other steps
                row(0.3, "+Contrastive", "", "tr_at_1", 0.5, table="retrieval")]
        self.assertEqual(curves(rows, 10), {("pointmass", "cpu"): {
            "+Contrastive+Relabel": [(0.15, 0.6, 0.1, 0.3, 0.1)],
            "+Contrastive": [(0.15, 0.2, 0.1, None, None), (1.0, 0.9, 0.1, None, None)]}})

    def test_oracle_has_success_but_no_retrieval_row(self):
        # The oracle is conditioned on the task id: its encoder's retrieval means nothing.
        for name, variant, methods in (("cpu_f100_contrastive_seed0", "contrastive",
                                        {"+Contrastive": "teacher"}),
                                       ("cpu_f100_oracle_seed0", "oracle",
                                        {"Oracle": "teacher"})):
            r = add_run(self.results, "pointmass", name, variant=variant, methods=methods)
            add_pipeline(r, {"teacher": 10.0}, {"teacher": {1: 0.4, 10: 0.3}})
            add_eval(r, "teacher", 100, 0.9, 0.1)
        write_summary(self.results, PROTOCOL)
        md = self.read("summary.md")
        success, rest = md.split("### Trajectory retrieval")
        self.assertIn("| 100 % | Oracle | – | 90.0 (82.6–94.5) | 10.0 (5.5–17.4) | 1 | 100 |",
                      success)
        retrieval = rest.split("###")[0]
        self.assertIn("| 100 % | +Contrastive | – | 0.400 | 0.300 | 1 |", retrieval)
        self.assertNotIn("| Oracle |", retrieval)
        self.assertIn("Oracle has no row: it is conditioned on the task id", retrieval)

    def test_folds_get_their_own_rows_and_per_task_rates(self):
        # Two folds of one seed, each holding out two tasks; plus a run without folds.
        for fold, held in ((0, [4, 9]), (1, [0, 5])):
            name = "cpu_f100_contrastive_fold%d_seed0" % fold
            r = add_run(self.results, "pointmass", name, methods={"+Contrastive": "teacher"})
            with open(os.path.join(r, "run.yaml")) as f:
                rec = yaml.safe_load(f)
            rec.update({"fold": fold, "held_out_tasks": held})
            write(os.path.join(r, "run.yaml"), yaml.safe_dump(rec))
            add_pipeline(r, {"teacher": 10.0}, {"teacher": {1: 0.5}})
            # 10 held-out trials per task: held[0] succeeds 8 times, held[1] 2 + fold times.
            trials = [{"group": "held_out", "task_id": t, "success": i < (8 if t == held[0]
                                                                           else 2 + fold)}
                      for t in held for i in range(10)]
            k = sum(t["success"] for t in trials)
            write(os.path.join(r, "eval_teacher_100trials", "results.json"), json.dumps({
                "config": {"trials_per_group": 100}, "trials": trials,
                "per_seed": [{"train": {"trials": 100, "successes": 90, "success": 0.9},
                              "held_out": {"trials": 20, "successes": k,
                                           "success": k / 20.0}}]}))
        r = add_run(self.results, "pointmass", "cpu_f100_contrastive_seed0",
                    methods={"+Contrastive": "teacher"})
        add_eval(r, "teacher", 100, 0.5, 0.5)
        write_summary(self.results, PROTOCOL)
        md = self.read("summary.md")
        # Held-out: (10 + 11) of 40 pooled; fold means 0.5 and 0.55.
        self.assertIn("| 100 % | +Contrastive | – | 50.0 (40.4–59.6) | 50.0 (40.4–59.6) | 1 "
                      "| 100 |", md)
        self.assertIn("| 100 % | +Contrastive (folds) | – | 90.0 ± 0.0 (85.1–93.4) | "
                      "52.5 ± 3.5 (37.5–67.1) | 2 | 100 |", md)
        self.assertIn("### Held-out tasks in rotation", md)
        self.assertIn("| 100 % | +Contrastive (folds) | – | 2 | 0: 80 (49–94); 4: 80 (49–94); "
                      "5: 30 (11–60); 9: 20 (6–51) |", md)
        rows = self.read("summary.csv").splitlines()
        self.assertIn("held_out_task,pointmass,cpu,,1,+Contrastive (folds),,task_9,"
                      "held_out_success,0.2,,,cpu_f100_contrastive_fold0_seed0,2,10,0.0566822,"
                      "0.509838", rows)

    def test_csv(self):
        make_tree(self.results)
        write_summary(self.results, PROTOCOL)
        rows = self.read("summary.csv").splitlines()
        self.assertEqual(rows[0], "table,env,scale,steps,labelled_fraction,method,k,phase,"
                         "metric,mean,std,n,runs,successes,trials,ci_low,ci_high")
        runs = "cpu_f100_contrastive_seed0 cpu_f100_contrastive_seed1"
        for row in [
                # Success rows: the pooled successes and trials and their 95 % interval.
                "success,pointmass,cpu,,1,+Contrastive,,,train_success,0.85,0.0707107,2,"
                + runs + ",170,200,0.793944,0.892864",
                "success,pointmass,cpu,,0.15,+Contrastive+Relabel,10,,held_out_success,,,0,"
                "cpu_f15_contrastive_k10_seed0,,,,",
                "retrieval,pointmass,cpu,,1,+Contrastive,,,tr_at_10,0.7,0.141421,2," + runs
                + ",,,,",
                "iterative,pointmass,cpu,,0.15,contrastive,10,relabel_round_1,tr_at_k,0.45,0,"
                "1,cpu_f15_contrastive_k10_seed0,,,,",
                "iterative,pointmass,cpu,,0.15,contrastive,10,student_1,validation_tr1,0.63,0,"
                "1,cpu_f15_contrastive_k10_seed0,,,,",
                "iterative,pointmass,cpu,,0.15,contrastive,10,stopping_rule,last_round,1,0,1,"
                "cpu_f15_contrastive_k10_seed0,,,,",
                "iterative,pointmass,cpu,,0.15,contrastive,10,student_1,train_success,0.6,0,1,"
                "cpu_f15_contrastive_k10_seed0,60,100,0.502003,0.690599",
                "provenance,pointmass,cpu,,0.15,contrastive,10,,training_compute_seconds,72,,,"
                "cpu_f15_contrastive_k10_seed0,,,,",
                "provenance,pinpad,tiny,20,0.5,contrastive,3,,eval_compute_seconds,0,,,"
                "tiny_f50_contrastive_k3_steps20_seed0,,,,"]:
            self.assertIn(row, rows)
        # n/a rows are in summary.md only; pinpad has no retrieval (no phase.yaml).
        self.assertEqual([r.split(",")[0] for r in rows[1:]],
                         ["success"] * 6 + ["retrieval"] * 6 + ["iterative"] * 10 +
                         ["provenance"] * 8 + ["success"] * 2 + ["provenance"] * 2)
        self.assertEqual(rows[1].split(",")[4:8], ["1", "+Contrastive", "", ""])


if __name__ == "__main__":
    unittest.main()
