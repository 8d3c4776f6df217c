"""The pipeline directory's names as the scripts read them: phases parse back to their
rounds, and what is not a phase (staging leftovers, other folders) is none."""

import unittest

from repro import layout


class LayoutTest(unittest.TestCase):
    def test_phases_parse_back_to_their_rounds(self):
        self.assertEqual(layout.trainer_round(layout.TEACHER), 0)
        self.assertEqual(layout.trainer_round(layout.student(3)), 3)
        self.assertEqual(layout.relabel_round_of(layout.relabel_round(2)), 2)
        self.assertTrue(layout.is_student("student_12"))
        self.assertFalse(layout.is_student(layout.TEACHER))

    def test_other_names_are_no_phase(self):
        for name in ("student_", "student_0", "student_x", "teachers", "relabel_round_1",
                     "report", ""):
            self.assertIsNone(layout.trainer_round(name), name)
        for name in ("relabel_round_1.tmp.4242", "relabel_round_1.old.7", "relabel_round_0",
                     "student_1"):
            self.assertIsNone(layout.relabel_round_of(name), name)


if __name__ == "__main__":
    unittest.main()
