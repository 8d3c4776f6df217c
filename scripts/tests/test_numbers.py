"""The summary's numbers: the 95 % interval of pooled trials, against values computed by hand
from Wilson's formula (z = 1.96), and the success cell that carries it."""

import unittest

from repro.numbers import interval_cells, pooled_counts, rate_text, wilson


class WilsonTest(unittest.TestCase):
    def test_none_all_and_half(self):
        low, high = wilson(0, 10)
        self.assertEqual(low, 0.0)
        self.assertAlmostEqual(high, 0.27753, places=4)
        low, high = wilson(10, 10)
        self.assertAlmostEqual(low, 0.72247, places=4)
        self.assertEqual(high, 1.0)
        low, high = wilson(50, 100)
        self.assertAlmostEqual(low, 0.40383, places=4)
        self.assertAlmostEqual(high, 0.59617, places=4)

    def test_no_trials_and_bad_counts(self):
        self.assertEqual(wilson(0, 0), (0.0, 1.0))
        for k, n in ((5, 4), (-1, 4), (0, -1)):
            with self.assertRaises(ValueError):
                wilson(k, n)

    def test_cell_and_pooling(self):
        results = [{"per_seed": [{"train": {"trials": 100, "successes": 90, "success": 0.9},
                                  "held_out": {"trials": 0, "successes": 0, "success": None}},
                                 {"train": {"trials": 100, "successes": 80, "success": 0.8},
                                  "held_out": {"trials": 0}}]},
                   # An older file: the rate without the count.
                   {"per_seed": [{"train": {"trials": 50, "success": 0.5}}]}]
        self.assertEqual(pooled_counts(results, "train"), (195, 250))
        self.assertEqual(pooled_counts(results, "held_out"), (0, 0))
        self.assertEqual(rate_text([0.9, 0.8], (170, 200)), "85.0 ± 7.1 (79.4–89.3)")
        self.assertEqual(rate_text([None], (0, 0)), "–")
        self.assertEqual(interval_cells((0, 0)), [])
        self.assertEqual(interval_cells((50, 100))[:2], [50, 100])


if __name__ == "__main__":
    unittest.main()
