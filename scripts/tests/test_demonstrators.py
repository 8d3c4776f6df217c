"""scripts/demonstrators.py's table: per conditioning set, the runs' rates, the pooled trials
with their interval, the worst task and the difference from the expert's set."""

import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import demonstrators  # noqa: E402


def write_trials(path, rows):
    os.makedirs(path)
    with open(os.path.join(path, "trials.csv"), "w") as f:
        f.write("seed,group,trial,task_id,demo,success\n")
        for i, (group, task, success) in enumerate(rows):
            f.write("0,%s,%d,%d,d%d.bag,%d\n" % (group, i, task, i, int(success)))


class TableTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def run_dir(self, name, sets):
        d = os.path.join(self.dir, name)
        for s, rows in sets.items():
            write_trials(os.path.join(d, s), rows)
        return d

    def test_rows_pool_runs_and_compare_with_the_expert(self):
        # Two runs; "edge" fails task 1 in both, the expert's set never fails.
        a = self.run_dir("a", {
            "expert": [("train", t % 2, True) for t in range(10)] + [("held_out", 9, False)],
            "edge": [("train", t % 2, t % 2 == 0) for t in range(10)],
            "labels": [("train", t % 2, True) for t in range(10)]})
        b = self.run_dir("b", {
            "expert": [("train", t % 2, True) for t in range(10)],
            "edge": [("train", t % 2, t % 2 == 0 or t == 1) for t in range(10)],
            "labels": [("train", t % 2, t != 3) for t in range(10)],
            "slow": [("train", 0, True)]})  # only in one run: left out
        rows = demonstrators.table_rows([a, b])
        self.assertEqual([r["set"] for r in rows], ["labels", "expert", "edge"])
        edge = rows[2]
        self.assertEqual((edge["successes"], edge["trials"]), (11, 20))
        self.assertEqual(edge["rates"], [0.5, 0.6])
        self.assertEqual((edge["worst_task"], edge["worst"]), (1, (1, 10)))
        self.assertAlmostEqual(edge["vs_expert"], -0.45)
        self.assertAlmostEqual(rows[0]["vs_expert"], -0.05)
        text = demonstrators.table_text(rows)
        self.assertIn("| edge | 55.0 ± 7.1 % (", text)
        self.assertIn("| task 1: 1/10 | -45.0 |", text)
        held = demonstrators.table_rows([a], group="held_out")
        self.assertEqual([(r["set"], r["trials"]) for r in held], [("expert", 1)])

    def test_refuses_dirs_without_a_common_set(self):
        a = self.run_dir("a", {"expert": [("train", 0, True)]})
        b = self.run_dir("b", {"edge": [("train", 0, True)]})
        with self.assertRaises(demonstrators.Refused):
            demonstrators.table_rows([a, b])


if __name__ == "__main__":
    unittest.main()
