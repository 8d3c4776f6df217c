"""active_labels.py: the labels a run trains on hold the chosen demos only, the simulated
labeller's file no validation demo, and the table pools the runs' trials."""

import json
import os
import shutil
import sys
import tempfile
import unittest

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import active_labels  # noqa: E402

TRUTH = {
    "env": "pinpad", "dataset_fingerprint": "00ff", "seed": 0, "labelled_fraction": 1,
    "held_out_tasks": [2],
    "labelled": [{"file": "a0.bag", "task": 0}, {"file": "a1.bag", "task": 0},
                 {"file": "b0.bag", "task": 1}, {"file": "b1.bag", "task": 1}],
    "unlabelled": [],
    "validation": [{"file": "av.bag", "task": 0}, {"file": "bv.bag", "task": 1}],
    "held_out": [{"file": "c0.bag", "task": 2}],
}


class ActiveLabelsTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def load(self, name):
        with open(os.path.join(self.dir, name)) as f:
            return yaml.safe_load(f)

    def test_training_labels_hold_the_chosen_demos_and_the_evaluations_sections(self):
        active_labels.labels_file(TRUTH, ["a0.bag", "b1.bag"], os.path.join(self.dir, "l.yaml"))
        got = self.load("l.yaml")
        self.assertEqual(got["labelled"], [{"file": "a0.bag", "task": 0},
                                           {"file": "b1.bag", "task": 1}])
        self.assertEqual(got["unlabelled"], ["a1.bag", "b0.bag"])
        self.assertEqual(got["validation"], TRUTH["validation"])
        self.assertEqual(got["held_out"], TRUTH["held_out"])
        self.assertEqual(got["held_out_tasks"], [2])
        self.assertAlmostEqual(got["labelled_fraction"], 2 / 6.0)

    def test_the_labellers_file_says_only_what_was_labelled(self):
        active_labels.human_labels(TRUTH, ["b0.bag"], os.path.join(self.dir, "h.yaml"))
        got = self.load("h.yaml")
        self.assertEqual(got["labelled"], [{"file": "b0.bag", "task": 1}])
        self.assertNotIn("validation", got)
        self.assertNotIn("held_out", got)
        self.assertEqual(active_labels.paired_tasks(TRUTH, ["a0.bag", "a1.bag", "b0.bag"]),
                         (2, 1))

    def add_run(self, name, strategies, seed, train, held):
        run = os.path.join(self.dir, name)
        os.makedirs(os.path.join(run, "eval_student_1"))
        with open(os.path.join(run, "eval_student_1", "results.json"), "w") as f:
            json.dump({"per_seed": [{"train": {"trials": 100, "successes": train},
                                     "held_out": {"trials": 100, "successes": held}}]}, f)
        with open(os.path.join(run, "result.yaml"), "w") as f:
            yaml.safe_dump({"env": "pinpad", "strategies": strategies, "budget": 52, "seed": seed,
                            "pipeline_args": ["--rounds", "1", "--k", "10"],
                            "rounds": [{"tasks_with_pair": 10 + seed}],
                            "labels_used": {"fraction": 0.02}, "evaluation": "eval_student_1"},
                           f)
        return run

    def test_table_pools_each_strategys_runs(self):
        runs = [self.add_run("r0", ["random"], 0, 80, 40), self.add_run("r1", ["random"], 1, 70, 50),
                self.add_run("c0", ["clusters", "farthest"], 0, 90, 60)]
        rows = active_labels.table_rows(runs)
        self.assertEqual([r["strategies"] for r in rows], ["random", "clusters,farthest"])
        self.assertEqual(rows[0]["seeds"], [0, 1])
        self.assertEqual(rows[0]["train"], ([0.8, 0.7], 150, 200))
        self.assertEqual(rows[0]["held_out"], ([0.4, 0.5], 90, 200))
        self.assertEqual(rows[0]["paired"], [10, 11])
        text = active_labels.table_text(rows)
        self.assertIn("| pinpad | clusters → farthest | --rounds 1 | 52 (2.0 %) | 10 | 90.0 (",
                      text)
        self.assertIn("| pinpad | random | --rounds 1 | 52 (2.0 %) | 10/11 | 75.0 ± 7.1 (", text)


if __name__ == "__main__":
    unittest.main()
