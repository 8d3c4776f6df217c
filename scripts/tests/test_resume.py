"""Resume: an invocation stopped midway (or with a failed step), given again, runs only
what is missing; a finished one runs nothing."""

import contextlib
import io
import os
import shutil
import tempfile
import unittest

from repro import cli
from repro.files import count_lines, load_yaml

from .fake_commands import FakeCommands, kind, launch_arg, option

TINY = ["--subset", "tiny", "--scale", "tiny", "--env", "pointmass"]
PIPELINES = ["tiny_f100_imitation_seed0", "tiny_f100_contrastive_seed0",
             "tiny_f50_imitation_seed0", "tiny_f50_contrastive_k3_seed0",
             "tiny_f50_contrastive_k5_seed0"]
# (run, phase) of each evaluation, in the order they run.
EVALS = [("tiny_f100_imitation_seed0", "teacher"), ("tiny_f100_contrastive_seed0", "teacher"),
         ("tiny_f50_imitation_seed0", "teacher"), ("tiny_f50_contrastive_k3_seed0", "teacher"),
         ("tiny_f50_contrastive_k3_seed0", "student_1"),
         # The iterative study's students, every round.
         ("tiny_f50_contrastive_k3_seed0", "student_2"),
         ("tiny_f50_contrastive_k5_seed0", "student_1"),
         ("tiny_f50_contrastive_k5_seed0", "student_2")]


def run_of(cmd):
    """The run a pipeline or eval command belongs to."""
    out = option(cmd, "--out") if kind(cmd) == "pipeline" else launch_arg(cmd, "out")
    return os.path.basename(os.path.dirname(out))


def pipelines(fake):
    return [run_of(c) for c in fake.of_kind("pipeline")]


def evals(fake):
    return [(run_of(c), os.path.basename(launch_arg(c, "checkpoint")))
            for c in fake.of_kind("eval")]


def collected_tasks(fake):
    return [launch_arg(c, "tasks") for c in fake.of_kind("collect")]


def for_run(name, what):
    return lambda cmd: kind(cmd) == what and run_of(cmd) == name


class ResumeTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="repro_test_")
        self.work = os.path.join(self.dir, "work")
        self.results = os.path.join(self.dir, "results")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def invoke(self, argv=TINY, **fake_args):
        """(exit status, the fake command layer, what was printed)."""
        fake = FakeCommands(**fake_args)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = cli.main(list(argv) + ["--work", self.work, "--results", self.results],
                          commands=fake)
        return rc, fake, out.getvalue()

    def run_record(self, name):
        return load_yaml(os.path.join(self.results, "pointmass", name, "run.yaml"))

    def test_folds_split_and_record_their_own_held_out_tasks(self):
        rc, fake, _ = self.invoke(["--subset", "folds", "--scale", "tiny", "--env", "pinpad",
                                   "--seeds", "0"])
        self.assertEqual(rc, 0)
        held = sorted(option(c, "--held-out") for c in fake.of_kind("make_split"))
        self.assertEqual(held, ["0,13,21,28", "2,9,16,27", "5,11,18,24"])
        for fold, tasks in enumerate([[5, 11, 18, 24], [2, 9, 16, 27], [0, 13, 21, 28]]):
            rec = load_yaml(os.path.join(self.results, "pinpad",
                                         "tiny_f100_contrastive_fold%d_seed0" % fold,
                                         "run.yaml"))
            self.assertEqual((rec["fold"], rec["held_out_tasks"]), (fold, tasks))

    def test_finished_steps_are_skipped(self):
        rc, fake, _ = self.invoke()
        self.assertEqual(rc, 0)
        self.assertTrue(fake.started)
        self.assertEqual(collected_tasks(fake), [str(t) for t in range(10)])
        self.assertEqual(len(fake.of_kind("make_split")), 2)
        self.assertEqual(pipelines(fake), PIPELINES)
        self.assertEqual(evals(fake), EVALS)

        rc, fake, out = self.invoke()
        self.assertEqual(rc, 0)
        self.assertEqual(fake.commands, [])
        self.assertIn("pointmass pipeline  tiny_f50_contrastive_k3_seed0 skipped (complete, "
                      "rounds 2)", out)
        self.assertIn("eval_student_1_4trials skipped (results.json exists)", out)
        self.assertIn("demos_4pt_seed0 skipped (complete, 40 episodes)", out)

    def test_precision_and_threads_reach_every_pipeline(self):
        rc, fake, _ = self.invoke(TINY + ["--precision", "bf16", "--threads", "1"])
        self.assertEqual(rc, 0)
        for c in fake.of_kind("pipeline"):
            sets = [c[i + 1] for i, a in enumerate(c) if a == "--set"]
            self.assertIn("precision=bf16", sets)
            self.assertIn("threads=1", sets)
        rc, fake, _ = self.invoke(["--subset", "tiny", "--scale", "tiny", "--env", "pinpad"])
        self.assertTrue(all("precision=bf16" not in c for c in fake.of_kind("pipeline")))

    def test_run_records_and_copies(self):
        rc, _, _ = self.invoke()
        self.assertEqual(rc, 0)
        rec = self.run_record("tiny_f50_contrastive_k3_seed0")
        self.assertEqual(rec["methods"], {"+Contrastive": "teacher",
                                          "+Contrastive+Relabel": "student_1"})
        self.assertEqual((rec["rounds"], rec["k"], rec["steps"], rec["iterative"]),
                         (2, 3, 20, True))
        self.assertEqual(rec["labelled_fraction"], 0.5)
        self.assertEqual(rec["held_out_tasks"], [9])
        self.assertEqual(rec["runner_git_commit"], "fakecommit")
        self.assertEqual(sorted(rec["commands"]), ["eval_student_1_4trials",
                                                   "eval_student_2_4trials",
                                                   "eval_teacher_4trials", "pipeline"])
        self.assertIn("--rounds 2 --k 3 --seed 0 --teacher-steps 20 --student-steps 20",
                      rec["commands"]["pipeline"])
        self.assertEqual(self.run_record("tiny_f100_contrastive_seed0")["not_applicable"],
                         {"+Contrastive+Relabel": "no unlabelled demos at 100 %"})
        rdir = os.path.join(self.results, "pointmass", "tiny_f50_contrastive_k3_seed0")
        for f in ["labels.yaml", "pipeline.yaml", "teacher/phase.yaml", "student_2/metrics.csv",
                  "relabel_round_2/relabel.yaml", "report/report.md",
                  "eval_student_1_4trials/results.json", "eval_teacher_4trials/results.md"]:
            self.assertTrue(os.path.isfile(os.path.join(rdir, f)), f)
        with open(os.path.join(self.results, "summary.md")) as f:
            self.assertIn("| 50 % | +Contrastive+Relabel | 3 | 75.0 (30.1–95.4) | "
                          "50.0 (15.0–85.0) | 1 | 4 |", f.read())

    def test_variant_pipeline_args_reach_the_pipeline(self):
        rc, fake, _ = self.invoke(["--subset", "full", "--scale", "tiny", "--env", "pointmass",
                                   "--fractions", "15", "--seeds", "0",
                                   "--methods", "+Contrastive+Aug+Relabel (tuned)"])
        self.assertEqual(rc, 0)
        cmd = fake.of_kind("pipeline")[0]
        def values(name):
            return [cmd[i + 1] for i, a in enumerate(cmd) if a == name]
        self.assertEqual(values("--set"),
                         ["loss.self_supervised_weight=0.5", "loss.augment_labelled=true",
                          "optim.weight_decay=1e-4"])
        self.assertEqual(values("--student-set"),
                         ["loss.self_supervised_weight=0.05", "loss.augment_labelled=false"])
        self.assertIn("--warm-start", cmd)

    def test_runs_differing_in_k_share_their_teacher(self):
        rc, fake, out = self.invoke()
        self.assertEqual(rc, 0)
        pdir = os.path.join(self.work, "pointmass", "%s", "pipeline")
        # Every pipeline ran, but the k-5 run of the iterative study (the k-3 run's config,
        # seed and labels) trained only its students.
        self.assertEqual(pipelines(fake), PIPELINES)
        self.assertEqual(fake.teachers_trained,
                         [pdir % r for r in PIPELINES if r != "tiny_f50_contrastive_k5_seed0"])
        self.assertIn("tiny_f50_contrastive_k5_seed0 teacher shared from "
                      "tiny_f50_contrastive_k3_seed0", out)
        self.assertEqual(self.run_record("tiny_f50_contrastive_k5_seed0")["teacher_from"],
                         "tiny_f50_contrastive_k3_seed0")
        self.assertNotIn("teacher_from", self.run_record("tiny_f50_contrastive_k3_seed0"))
        # The copy is the donor's checkpoint, and its phase.yaml points at the copy.
        teacher = os.path.join(pdir % "tiny_f50_contrastive_k5_seed0", "teacher")
        phase = load_yaml(os.path.join(teacher, "phase.yaml"))
        self.assertEqual(phase["checkpoint"], os.path.join(teacher, "ckpt_000020"))
        with open(os.path.join(phase["checkpoint"], "model.pt")) as f:
            self.assertIn("tiny_f50_contrastive_k3_seed0", f.read())
        # The relative link to the latest checkpoint stays a link, into the copy.
        self.assertEqual(os.readlink(os.path.join(teacher, "latest")), "ckpt_000020")

    def test_stopped_teacher_is_replaced_by_a_trained_one(self):
        k5 = "tiny_f50_contrastive_k5_seed0"
        rc, _, _ = self.invoke(stop=for_run(k5, "pipeline"))
        self.assertEqual(rc, 130)
        # As if killed while its own teacher trained: a checkpoint but no phase.yaml.
        teacher = os.path.join(self.work, "pointmass", k5, "pipeline", "teacher")
        shutil.rmtree(teacher)
        os.makedirs(os.path.join(teacher, "ckpt_000010"))
        rc, fake, out = self.invoke()
        self.assertEqual(rc, 0)
        self.assertEqual(fake.teachers_trained, [])
        self.assertIn(k5 + " teacher shared from", out)
        self.assertEqual(sorted(os.listdir(teacher)), ["ckpt_000020", "latest", "metrics.csv",
                                                       "phase.yaml"])

    def test_stopped_pipeline_resumes(self):
        rc, fake, out = self.invoke(stop=for_run("tiny_f50_imitation_seed0", "pipeline"))
        self.assertEqual(rc, 130)
        self.assertEqual(pipelines(fake), PIPELINES[:3])
        self.assertEqual(evals(fake), [])
        self.assertIn("stopped after", out)
        self.assertTrue(os.path.isfile(os.path.join(self.results, "summary.md")))

        rc, fake, _ = self.invoke()
        self.assertEqual(rc, 0)
        self.assertEqual(fake.of_kind("collect") + fake.of_kind("make_split"), [])
        self.assertEqual(pipelines(fake), PIPELINES[2:])
        self.assertEqual(evals(fake), EVALS)

        rc, fake, _ = self.invoke()
        self.assertEqual((rc, fake.commands), (0, []))

    def test_stopped_collection_redoes_only_its_chunk(self):
        rc, fake, _ = self.invoke(stop=lambda cmd: kind(cmd) == "collect" and
                                  launch_arg(cmd, "tasks") == "3")
        self.assertEqual(rc, 130)
        self.assertEqual(collected_tasks(fake), ["0", "1", "2", "3"])
        self.assertEqual(fake.of_kind("make_split"), [])
        dataset = os.path.join(self.work, "pointmass", "demos_4pt_seed0")
        self.assertFalse(os.path.exists(os.path.join(dataset, "index.csv")))

        rc, fake, _ = self.invoke()
        self.assertEqual(rc, 0)
        self.assertEqual(collected_tasks(fake), [str(t) for t in range(3, 10)])
        # Seeds continue over the tasks as in one collect.launch: task t starts at 4 t.
        self.assertEqual(launch_arg(fake.of_kind("collect")[0], "seed"), "12")
        self.assertEqual(count_lines(os.path.join(dataset, "index.csv")), 41)
        self.assertEqual(len([f for f in os.listdir(dataset) if f.endswith(".bag")]), 40)
        self.assertFalse(os.path.exists(dataset + ".parts"))
        self.assertEqual(pipelines(fake), PIPELINES)

    def test_stopped_evaluation_runs_again(self):
        rc, fake, _ = self.invoke(
            stop=lambda cmd: kind(cmd) == "eval" and "student_1" in launch_arg(cmd, "out"))
        self.assertEqual(rc, 130)
        self.assertEqual(evals(fake), EVALS[:5])  # stopped in the fifth
        partial = os.path.join(self.work, "pointmass", "tiny_f50_contrastive_k3_seed0",
                               "eval_student_1_4trials")
        self.assertTrue(os.path.isfile(os.path.join(partial, "results.md")))
        self.assertFalse(os.path.isdir(os.path.join(
            self.results, "pointmass", "tiny_f50_contrastive_k3_seed0",
            "eval_student_1_4trials")))

        rc, fake, _ = self.invoke()
        self.assertEqual(rc, 0)
        self.assertEqual(pipelines(fake), [])
        self.assertEqual(evals(fake), EVALS[4:])
        self.assertTrue(os.path.isfile(os.path.join(partial, "results.json")))

    def test_failed_pipeline_is_reported_and_run_again(self):
        rc, fake, out = self.invoke(fail=for_run("tiny_f50_imitation_seed0", "pipeline"))
        self.assertEqual(rc, 1)
        self.assertIn("FAILED: pipeline pointmass/tiny_f50_imitation_seed0 (rc 1); log ", out)
        self.assertIn("tiny_f50_imitation_seed0/eval_teacher_4trials skipped (its pipeline "
                      "failed)", out)
        self.assertIn("finished in", out)
        self.assertEqual(evals(fake), [e for e in EVALS if e[0] != "tiny_f50_imitation_seed0"])

        rc, fake, _ = self.invoke()
        self.assertEqual(rc, 0)
        self.assertEqual(pipelines(fake), ["tiny_f50_imitation_seed0"])
        self.assertEqual(evals(fake), [("tiny_f50_imitation_seed0", "teacher")])

    def test_failed_labels_skip_their_runs(self):
        rc, fake, out = self.invoke(fail=lambda cmd: kind(cmd) == "make_split" and
                                    option(cmd, "--fraction") == "0.5")
        self.assertEqual(rc, 1)
        self.assertIn("FAILED: make_split pointmass 50 % seed 0 (rc 1)", out)
        self.assertEqual(pipelines(fake), PIPELINES[:2])

    def test_more_rounds_run_a_complete_pipeline_again(self):
        relabel_only = TINY + ["--methods", "+Contrastive+Relabel"]
        rc, fake, _ = self.invoke(relabel_only)
        self.assertEqual(rc, 0)
        self.assertEqual([option(c, "--rounds") for c in fake.of_kind("pipeline")], ["1"])
        # The iterative study asks the same pipeline for two rounds.
        rc, fake, _ = self.invoke()
        self.assertEqual(rc, 0)
        k3 = [c for c in fake.of_kind("pipeline")
              if run_of(c) == "tiny_f50_contrastive_k3_seed0"]
        self.assertEqual([option(c, "--rounds") for c in k3], ["2"])
        # Asking for fewer rounds again runs nothing: the pipeline has more.
        rc, fake, _ = self.invoke(relabel_only)
        self.assertEqual((rc, fake.commands), (0, []))
        self.assertEqual(self.run_record("tiny_f50_contrastive_k3_seed0")["rounds"], 2)

    def test_resumed_pipeline_keeps_the_rounds_it_was_asked_for(self):
        rc, _, _ = self.invoke(stop=for_run("tiny_f50_contrastive_k3_seed0", "pipeline"))
        self.assertEqual(rc, 130)
        rc, fake, _ = self.invoke(TINY + ["--methods", "+Contrastive+Relabel"])
        self.assertEqual(rc, 0)
        self.assertEqual([(run_of(c), option(c, "--rounds")) for c in fake.of_kind("pipeline")],
                         [("tiny_f50_contrastive_k3_seed0", "2")])

    def test_k_not_below_the_unlabelled_demos(self):
        # 9 training tasks x 2 unlabelled demos: k 50 leaves no +Relabel and no study.
        rc, fake, out = self.invoke(TINY + ["--k", "50", "--iter-k", "3,18"])
        self.assertEqual(rc, 0)
        self.assertIn("pointmass iterative tiny_f50_contrastive_k18_seed0 n/a: k 18 >= 18 "
                      "unlabelled demos", out)
        rounds = {run_of(c): option(c, "--rounds") for c in fake.of_kind("pipeline")}
        self.assertEqual(rounds["tiny_f50_contrastive_k50_seed0"], "0")
        self.assertEqual(rounds["tiny_f50_contrastive_k3_seed0"], "2")
        self.assertNotIn("tiny_f50_contrastive_k18_seed0", rounds)
        rec = self.run_record("tiny_f50_contrastive_k50_seed0")
        self.assertEqual(rec["not_applicable"],
                         {"+Contrastive+Relabel": "k 50 >= 18 unlabelled demos"})
        with open(os.path.join(self.results, "summary.md")) as f:
            self.assertIn("\nn/a: +Contrastive+Relabel at 50 %: k 50 >= 18 unlabelled demos.\n",
                          f.read())

    def test_dry_run_runs_nothing(self):
        rc, fake, out = self.invoke(TINY + ["--dry-run"])
        self.assertEqual((rc, fake.commands, fake.started), (0, [], False))
        self.assertIn("plan: 5 pipelines, 8 evaluations (4 trials per group)", out)
        self.assertFalse(os.path.exists(self.work))


if __name__ == "__main__":
    unittest.main()
