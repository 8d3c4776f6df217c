"""The few-label study section of summary.md from hand-made pipeline directories."""

import json
import os
import shutil
import tempfile
import unittest

import yaml

from repro import protocol
from repro.study import selected_student
from repro.summary import write_summary

PROTOCOL = protocol.load()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def add_phase(sdir, phase, tr1, val, weight, fingerprint="fp1"):
    write(os.path.join(sdir, phase, "phase.yaml"), yaml.safe_dump(
        {"tr_scores": {1: tr1, 10: tr1 - 0.1}, "validation_tr1": val,
         "dataset_fingerprint": fingerprint}))
    write(os.path.join(sdir, phase, "config.yaml"), yaml.safe_dump(
        {"loss": {"self_supervised_weight": weight}}))


def add_relabel(sdir, rnd, pairs, precision, selection="knn", k=10):
    write(os.path.join(sdir, "relabel_round_%d" % rnd, "relabel.yaml"), yaml.safe_dump(
        {"k": k, "num_pairs": pairs, "tr_score": precision,
         "request": {"selection": selection}}))


def add_eval(sdir, name, trials, train, held):
    write(os.path.join(sdir, name, "results.json"), json.dumps({
        "config": {"trials_per_group": trials},
        "per_seed": [{"train": {"trials": trials, "success": train,
                                "successes": round(train * trials)},
                      "held_out": {"trials": trials, "success": held,
                                   "successes": round(held * trials)}}]}))


def make_study(results):
    root = os.path.join(results, "pointmass", "few_label_study")
    for seed, (t_tr, s_tr, prec, train) in enumerate([(0.8, 0.9, 0.7, 0.9),
                                                      (0.6, 0.7, 0.5, 0.7)]):
        sdir = os.path.join(root, "w05_knn_f15_seed%d" % seed)
        write(os.path.join(sdir, "pipeline.yaml"), yaml.safe_dump(
            {"status": "complete", "labelled_fraction": 0.15}))
        add_phase(sdir, "teacher", t_tr, t_tr, 0.5)
        add_relabel(sdir, 1, 100, prec)
        add_phase(sdir, "student_1", s_tr, s_tr - 0.05, 0.5)
        add_eval(sdir, "eval_teacher", 100, 0.2, 0.1)
        add_eval(sdir, "eval_student_1", 100, train, 0.5)
        add_eval(sdir, "eval_student_1_10trials", 10, 0.0, 0.0)  # fewer trials: not used
    # Seed 0 only has a second round (k 50 pairs).
    sdir = os.path.join(root, "w05_knn_f15_seed0")
    add_relabel(sdir, 2, 500, 0.9, k=50)
    add_phase(sdir, "student_2", 0.95, 0.9, 0.5)
    # Not study runs: no seed in the name; no pipeline.yaml.
    write(os.path.join(root, "notes", "pipeline.yaml"), "status: complete\n")
    add_phase(os.path.join(root, "orphan_seed0"), "teacher", 0.1, 0.1, 0.0)


class StudyTest(unittest.TestCase):
    def setUp(self):
        self.results = tempfile.mkdtemp(prefix="repro_study_")

    def tearDown(self):
        shutil.rmtree(self.results)

    def read(self, name):
        with open(os.path.join(self.results, name)) as f:
            return f.read()

    def test_rows(self):
        make_study(self.results)
        write_summary(self.results, PROTOCOL)
        md = self.read("summary.md")
        self.assertNotIn("No results yet.", md)
        self.assertEqual([line for line in md.splitlines() if line.startswith("## ")],
                         ["## pointmass, few-label study"])
        rows = [line for line in md.splitlines() if line.startswith("| w05")]
        self.assertEqual(rows, [
            "| w05_knn_f15 | 15 % | teacher | 0.5 | – | – | – | – | 0.700 ± 0.141 | "
            "0.700 ± 0.141 | 20.0 ± 0.0 (15.0–26.1) | 10.0 ± 0.0 (6.6–14.9) | 0/1 | fp1 |",
            "| w05_knn_f15 | 15 % | student_1 | 0.5 | knn | 10 | 100 | 0.600 ± 0.141 | "
            "0.800 ± 0.141 | 0.750 ± 0.141 | 80.0 ± 14.1 (73.9–85.0) | 50.0 ± 0.0 (43.1–56.9) | "
            "0/1 | fp1 |",
            "| w05_knn_f15 | 15 % | student_2 | 0.5 | knn | 50 | 500 | 0.900 | 0.950 | "
            "0.900 | – | – | 0 | fp1 |",
            # Seed 0's better validation student; seed 1 has one student, nothing to choose.
            # Choosing read the validation labels: counted beside the fraction.
            "| w05_knn_f15 | 15 % + validation | selected (student_2) | 0.5 | knn | 50 | 500 | 0.900 | "
            "0.950 | 0.900 | – | – | 0 | fp1 |"])
        self.assertNotIn("orphan", md)
        self.assertNotIn("| notes", md)

    def test_csv(self):
        make_study(self.results)
        write_summary(self.results, PROTOCOL)
        rows = self.read("summary.csv").splitlines()
        runs = "w05_knn_f15_seed0 w05_knn_f15_seed1"
        # Success rows carry the pooled trials (2 seeds x 100) and their 95 % interval.
        for row in ["study,pointmass,,,0.15,w05_knn_f15,,student_1,pair_precision,0.6,"
                    "0.141421,2," + runs + ",,,,",
                    "study,pointmass,,,0.15,w05_knn_f15,,student_1,train_success,0.8,"
                    "0.141421,2," + runs + ",160,200,0.739145,0.849548",
                    "study,pointmass,,,0.15,w05_knn_f15,,student_2,held_out_success,,,0,"
                    "w05_knn_f15_seed0,,,,"]:
            self.assertIn(row, rows)
        # The teacher has no pairs: no pair_precision row for it.
        self.assertFalse([r for r in rows if ",teacher,pair_precision," in r])

    def test_selected_student(self):
        phases = {"teacher": {"validation_tr1": 0.99}, "student_1": {"validation_tr1": 0.8},
                  "student_2": {"validation_tr1": 0.9}, "student_10": {"validation_tr1": 0.9},
                  "student_3": {"validation_tr1": None}}
        # Never the teacher; the earlier of equal students (10 sorts after 2 by round).
        self.assertEqual(selected_student(phases), "student_2")
        self.assertIsNone(selected_student({"teacher": {}, "student_1": {"validation_tr1": 1}}))


if __name__ == "__main__":
    unittest.main()
