"""Which runs and evaluations a subset, a scale and the filters give."""

import unittest

from repro import protocol
from repro.cli import parse_args
from repro.plan import make_plan

PROTOCOL = protocol.load()


def plan_of(*argv):
    """({env: {run name: Run}} in plan order, seeds, trials)."""
    plan, seeds, trials = make_plan(parse_args(list(argv), PROTOCOL), PROTOCOL)
    return {env: {r.name: r for r in runs} for env, runs in plan.items()}, seeds, trials


def counts(plan):
    """(pipelines, evaluations) as the printed plan counts them."""
    runs = [r for by_name in plan.values() for r in by_name.values()]
    return sum(1 for r in runs if r.active), sum(len(r.eval_phases()) for r in runs)


class PlanTest(unittest.TestCase):
    def test_cpu_subset(self):
        plan, seeds, trials = plan_of("--subset", "cpu")
        self.assertEqual(list(plan), ["pointmass", "pinpad"])
        self.assertEqual((seeds, trials), ([0], 100))
        self.assertEqual(list(plan["pointmass"]), [
            "cpu_f100_contrastive_seed0", "cpu_f100_oracle_seed0", "cpu_f100_self_seed0",
            "cpu_f15_contrastive_k10_seed0", "cpu_f15_oracle_seed0", "cpu_f15_self_k10_seed0"])
        self.assertEqual(list(plan["pinpad"]), [
            "cpu_f100_contrastive_seed0", "cpu_f100_oracle_seed0", "cpu_f100_self_seed0",
            "cpu_f5_contrastive_k10_seed0", "cpu_f5_oracle_seed0", "cpu_f5_self_k10_seed0"])
        # The bound beside pinpad's one-shot methods too: trained at 100 % only.
        self.assertEqual(plan["pinpad"]["cpu_f100_oracle_seed0"].methods, {"Oracle": "teacher"})
        self.assertEqual(plan["pinpad"]["cpu_f5_oracle_seed0"].methods, {})
        f15 = plan["pointmass"]["cpu_f15_contrastive_k10_seed0"]
        # One pipeline serves the teacher method and the relabelled student.
        self.assertEqual(f15.methods, {"+Contrastive": "teacher",
                                       "+Contrastive+Relabel": "student_1"})
        self.assertEqual((f15.rounds, f15.k, f15.eval_phases()), (1, 10, ["teacher", "student_1"]))
        self.assertEqual(f15.config, "src/ssosil_learning/config/pointmass.yaml")
        self.assertEqual(counts(plan), (8, 10))

    def test_reacher_subset(self):
        plan, seeds, trials = plan_of("--subset", "reacher-cpu", "--seeds", "0")
        self.assertEqual(list(plan), ["reacher"])
        runs = plan["reacher"]
        self.assertEqual(list(runs), ["cpu_f100_contrastive_seed0", "cpu_f100_aug_seed0",
                                      "cpu_f100_oracle_seed0", "cpu_f15_contrastive_k10_seed0",
                                      "cpu_f15_aug_k10_seed0", "cpu_f15_oracle_seed0"])
        # The scene config, told the env's name; the held-out tasks are the file's ids.
        f15 = runs["cpu_f15_aug_k10_seed0"]
        self.assertEqual(f15.config, "src/ssosil_learning/config/scene.yaml")
        self.assertEqual(f15.overrides[0], "env=reacher")
        self.assertEqual(f15.held_out, [6, 11])
        self.assertEqual(f15.methods, {"+Contrastive+Aug+Relabel (tuned)": "student_1"})
        self.assertEqual(runs["cpu_f100_oracle_seed0"].methods, {"Oracle": "teacher"})
        # No method of the aug variant is fully labelled: its 100 % run trains nothing.
        self.assertFalse(runs["cpu_f100_aug_seed0"].active)

    def test_folds_subset(self):
        plan, seeds, _ = plan_of("--subset", "folds", "--seeds", "0")
        pm = plan["pointmass"]
        self.assertEqual(list(pm), ["cpu_f100_contrastive_fold%d_seed0" % f for f in range(10)])
        self.assertEqual(pm["cpu_f100_contrastive_fold2_seed0"].held_out, [2])
        few, _, _ = plan_of("--subset", "folds-few", "--seeds", "0")
        self.assertEqual(list(few["pointmass"]), ["cpu_f15_aug_k10_fold%d_seed0" % f
                                                  for f in range(10)])
        self.assertEqual(few["pointmass"]["cpu_f15_aug_k10_fold0_seed0"].eval_phases(),
                         ["teacher", "student_1"])
        held = set()
        for runs in list(plan.values()) + list(few.values()):
            for r in runs.values():
                # The planner never trains on a task the run holds out.
                self.assertFalse(set(r.train_tasks) & set(r.held_out), r.name)
                self.assertEqual(sorted(r.train_tasks + r.held_out),
                                 list(range(PROTOCOL.num_tasks[r.env])))
                if r.env == "pointmass":
                    held.update(r.held_out)
        self.assertEqual(held, set(range(10)), "every object is held out in some fold")
        self.assertEqual(len(plan["pinpad"]), 3)
        # A run without folds keeps the env's held-out tasks and its name.
        cpu, _, _ = plan_of("--subset", "cpu")
        r = cpu["pointmass"]["cpu_f100_contrastive_seed0"]
        self.assertEqual((r.fold, r.held_out), (None, [9]))

    def test_not_applicable_methods(self):
        plan, _, _ = plan_of("--subset", "cpu", "--env", "pointmass")
        f100 = plan["pointmass"]["cpu_f100_contrastive_seed0"]
        self.assertEqual(f100.na, {"+Contrastive+Relabel": "no unlabelled demos at 100 %"})
        self_100 = plan["pointmass"]["cpu_f100_self_seed0"]
        self.assertFalse(self_100.active)
        self.assertIn("+Contrastive+Self-pairs", self_100.na)
        oracle_15 = plan["pointmass"]["cpu_f15_oracle_seed0"]
        self.assertEqual(oracle_15.na,
                         {"Oracle": "the oracle is trained fully labelled (see 100 %)"})
        self.assertEqual(oracle_15.methods, {})

    def test_full_subset(self):
        plan, seeds, _ = plan_of("--subset", "full")
        self.assertEqual(seeds, [0, 1, 2])
        # 27 pipelines per seed: pointmass 100 % x 6 variants + 3 fractions x 5 (the oracle and
        # the 2x-steps agent are fully labelled only), pinpad 4 fractions x 3 + its oracle.
        self.assertEqual(counts(plan), (96, 156))
        it = [r for r in plan["pointmass"].values() if r.iterative]
        self.assertEqual(sorted((r.seed, r.k) for r in it),
                         [(s, k) for s in (0, 1, 2) for k in (10, 50, 100, 200)])
        self.assertTrue(all(r.fraction == 0.15 and r.rounds == 3 and r.variant == "aug"
                            for r in it))
        # The iterative k 10 run is the +Aug+Relabel run of 15 %: one pipeline, three rounds.
        r = plan["pointmass"]["cpu_f15_aug_k10_seed1"]
        self.assertEqual((r.iterative, r.rounds), (True, 3))
        self.assertIn("+Contrastive+Aug+Relabel (tuned)", r.methods)
        # Every round's student is judged in closed loop; the teacher for its method.
        self.assertEqual(r.eval_phases(), ["teacher", "student_1", "student_2", "student_3"])
        self.assertEqual(plan["pointmass"]["cpu_f15_aug_k50_seed1"].eval_phases(),
                         ["student_1", "student_2", "student_3"])
        self.assertEqual(plan["pointmass"]["cpu_f15_contrastive_k10_seed1"].rounds, 1)
        # Runs go by seed, then labelled fraction (largest first), variant and k.
        names = list(plan["pinpad"])
        self.assertEqual(names[:4], ["cpu_f100_contrastive_seed0", "cpu_f100_oracle_seed0",
                                     "cpu_f100_self_seed0", "cpu_f30_contrastive_k10_seed0"])
        self.assertTrue(names[-1].endswith("_seed2"))

    def test_steps_factor_scales_the_config_steps(self):
        # The config's 8000 steps at the cpu scale, twice that for the 2x-steps agent.
        plan, _, _ = plan_of("--subset", "same-steps-cpu", "--seeds", "0")
        r = plan["pointmass"]["cpu_f100_contrastive_2x_seed0"]
        self.assertEqual((r.steps, r.methods), (16000, {"+Contrastive (2x steps)": "teacher"}))
        # A scale's (or --steps') steps are scaled the same way.
        plan, _, _ = plan_of("--subset", "full", "--scale", "tiny", "--seeds", "0")
        self.assertEqual(plan["pointmass"]["tiny_f100_contrastive_2x_seed0"].steps, 40)
        self.assertEqual(plan["pointmass"]["tiny_f100_contrastive_seed0"].steps, 20)
        plan, _, _ = plan_of("--subset", "same-steps-cpu", "--seeds", "0", "--steps", "300")
        self.assertEqual(plan["pointmass"]["cpu_f100_contrastive_2x_steps300_seed0"].steps, 600)

    def test_paper_and_tuned_aug_are_separate_runs(self):
        plan, _, _ = plan_of("--subset", "full", "--seeds", "0", "--fractions", "15")
        pm = plan["pointmass"]
        self.assertEqual(pm["cpu_f15_aug_paper_k10_seed0"].methods, {
            "+Contrastive+Aug": "teacher", "+Contrastive+Aug+Relabel": "student_1"})
        self.assertEqual(pm["cpu_f15_aug_paper_k10_seed0"].overrides,
                         ["loss.self_supervised_weight=0.05"])
        self.assertEqual(pm["cpu_f15_aug_k10_seed0"].methods, {
            "+Contrastive+Aug (tuned)": "teacher",
            "+Contrastive+Aug+Relabel (tuned)": "student_1"})

    def test_variants_without_relabelling_have_no_k(self):
        plan, _, _ = plan_of("--subset", "full", "--seeds", "0", "--k", "5")
        pm = plan["pointmass"]
        self.assertIn("cpu_f30_imitation_seed0", pm)
        self.assertEqual(pm["cpu_f30_imitation_seed0"].k, 10)  # the pipeline's default
        self.assertIn("cpu_f30_aug_k5_seed0", pm)
        self.assertEqual(pm["cpu_f30_aug_k5_seed0"].overrides,
                         ["loss.self_supervised_weight=0.5", "loss.augment_labelled=true",
                          "optim.weight_decay=1e-4"])

    def test_scale_tiny(self):
        plan, _, trials = plan_of("--subset", "tiny", "--scale", "tiny")
        self.assertEqual(trials, 4)
        r = plan["pointmass"]["tiny_f50_contrastive_k3_seed0"]
        self.assertEqual((r.k, r.steps, r.rounds, r.iterative), (3, 20, 2, True))
        self.assertEqual(list(plan["pinpad"]), ["tiny_f50_contrastive_k3_seed0"])
        self.assertEqual(counts(plan), (6, 10))

    def test_overrides(self):
        plan, seeds, trials = plan_of("--subset", "full", "--env", "pinpad", "--seeds", "3,4",
                                      "--trials", "7", "--steps", "50")
        self.assertEqual(list(plan), ["pinpad"])
        self.assertEqual((seeds, trials), ([3, 4], 7))
        self.assertIn("cpu_f10_self_k10_steps50_seed4", plan["pinpad"])
        self.assertEqual(plan["pinpad"]["cpu_f10_self_k10_steps50_seed4"].steps, 50)

    def test_fraction_filter(self):
        plan, _, _ = plan_of("--subset", "full", "--fractions", "15", "--seeds", "0")
        self.assertEqual(list(plan["pinpad"]), [])
        self.assertEqual({r.fraction for r in plan["pointmass"].values()}, {0.15})
        self.assertTrue(any(r.iterative for r in plan["pointmass"].values()))

    def test_method_filter_leaves_the_iterative_study_out(self):
        plan, _, _ = plan_of("--subset", "full", "--seeds", "0", "--methods",
                             "+Contrastive+Self-pairs,Oracle")
        runs = [r for by_name in plan.values() for r in by_name.values()]
        self.assertFalse(any(r.iterative for r in runs))
        self.assertEqual({m for r in runs for m in list(r.methods) + list(r.na)},
                         {"+Contrastive+Self-pairs", "Oracle"})
        self.assertEqual(counts(plan), (8, 8))

    def test_iterative_k(self):
        plan, _, _ = plan_of("--subset", "iterative", "--iter-k", "7,9")
        self.assertEqual(list(plan["pointmass"]), ["cpu_f15_aug_k7_seed0",
                                                   "cpu_f15_aug_k9_seed0"])
        self.assertEqual(counts(plan), (2, 6))

    def test_unknown_fraction_is_refused(self):
        with self.assertRaises(SystemExit):
            parse_args(["--subset", "cpu", "--fractions", "30"], PROTOCOL)


if __name__ == "__main__":
    unittest.main()
