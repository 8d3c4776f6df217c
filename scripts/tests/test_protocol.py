"""The protocol file: it loads, and names it does not define are refused with the known
ones listed."""

import contextlib
import copy
import io
import os
import tempfile
import unittest

import yaml

from repro import protocol
from repro.cli import parse_args
from repro.protocol import ProtocolError

SUBSETS = ["cpu", "pointmass-cpu", "pinpad-cpu", "imitation-cpu", "paper-aug-cpu",
           "same-steps-cpu", "full", "reacher-cpu", "folds", "folds-few", "iterative", "tiny"]
METHODS = ["Imitation", "+Contrastive", "+Contrastive (2x steps)", "+Contrastive+Aug",
           "+Contrastive+Aug (tuned)", "+Contrastive+Relabel", "+Contrastive+Aug+Relabel",
           "+Contrastive+Aug+Relabel (tuned)", "+Contrastive+Self-pairs", "Oracle"]


def raw():
    with open(protocol.DEFAULT_PATH) as f:
        return yaml.safe_load(f)


class LoadTest(unittest.TestCase):
    def setUp(self):
        self.p = protocol.load()

    def test_contents(self):
        p = self.p
        self.assertEqual(p.envs, ["pointmass", "pinpad", "reacher"])
        # The reacher's tasks are its scene file's; its held-out tasks are named there.
        self.assertEqual(p.num_tasks, {"pointmass": 10, "pinpad": 30, "reacher": 12})
        self.assertEqual(p.held_out, {"pointmass": [9], "pinpad": [5, 11, 18, 24],
                                      "reacher": [6, 11]})
        self.assertEqual(p.scenes, {"reacher": "src/ssosil_sim/scenes/reacher.yaml"})
        self.assertEqual(list(p.subsets), SUBSETS)
        self.assertEqual(p.method_order, METHODS)
        self.assertEqual(list(p.scales), ["cpu", "paper", "tiny"])
        self.assertEqual(p.variant_order, ["imitation", "contrastive", "aug_paper", "aug",
                                           "contrastive_2x", "oracle", "self"])
        self.assertEqual(p.method("+Contrastive+Aug+Relabel (tuned)"), ("aug", "student_1"))
        self.assertEqual(p.method("+Contrastive+Aug+Relabel"), ("aug_paper", "student_1"))
        self.assertEqual(p.variants["aug_paper"], ["loss.self_supervised_weight=0.05"])
        self.assertEqual(p.steps_factor, {"contrastive_2x": 2})
        self.assertEqual(p.variants["oracle"],
                         ["loss.contrastive_weight=0", "model.conditioning=task"])
        self.assertEqual(p.variant_pipeline_args, {
            "aug": ["--student-set", "loss.self_supervised_weight=0.05",
                    "--student-set", "loss.augment_labelled=false", "--warm-start"],
            "self": ["--selection", "self"]})
        self.assertEqual(p.relabelled, {"imitation": False, "contrastive": True,
                                        "aug_paper": True, "aug": True, "contrastive_2x": False,
                                        "oracle": False, "self": True})
        self.assertEqual((p.collection_seed, p.collect_chunks, p.default_k), (0, 10, 10))
        self.assertEqual(p.known_datasets,
                         {("pointmass", 800, 0): ["/tmp/ssosil_collection_bench"]})
        self.assertEqual(p.scale("tiny")["episodes"], {"pointmass": 4, "pinpad": 4, "reacher": 4})
        self.assertEqual(p.scale("paper")["config"], "{env}_paper.yaml")
        self.assertIsNone(p.scale("cpu")["steps"])

    def test_fractions_are_floats(self):
        # Run names and run.yaml write them: 1.0, not 1.
        for s in self.p.subsets.values():
            for spec in s["envs"].values():
                for f in spec["fractions"]:
                    self.assertIsInstance(f, float)
        self.assertEqual(self.p.subset_fractions("full"), {1.0, 0.3, 0.15, 0.1, 0.05})
        self.assertEqual(self.p.subset_fractions("iterative"), {0.15})

    def test_unknown_subset(self):
        with self.assertRaises(ProtocolError) as e:
            self.p.subset("huge")
        self.assertIn("unknown subset 'huge'", str(e.exception))
        self.assertIn(", ".join(SUBSETS), str(e.exception))

    def test_unknown_method_and_scale(self):
        with self.assertRaises(ProtocolError) as e:
            self.p.method("+Magic")
        self.assertIn("unknown method '+Magic' (known: %s)" % ", ".join(METHODS),
                      str(e.exception))
        with self.assertRaises(ProtocolError) as e:
            self.p.scale("gpu")
        self.assertIn("(known: cpu, paper, tiny)", str(e.exception))


class BadFileTest(unittest.TestCase):
    """Protocol files with a name that is not defined, or a value out of range."""

    def load_changed(self, change, error=True):
        """The error of loading the changed protocol, or with error=False the protocol."""
        data = copy.deepcopy(raw())
        change(data)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "protocol.yaml")
            with open(path, "w") as f:
                yaml.safe_dump(data, f, sort_keys=False)
            if not error:
                return protocol.load(path)
            with self.assertRaises(ProtocolError) as e:
                protocol.load(path)
        self.assertIn(path, str(e.exception))
        return str(e.exception)

    def test_subset_with_unknown_method(self):
        def change(d):
            d["subsets"]["cpu"]["envs"]["pinpad"]["methods"].append("+Contrastive+Magic")
        msg = self.load_changed(change)
        self.assertIn("unknown method '+Contrastive+Magic' (known: %s)" % ", ".join(METHODS),
                      msg)

    def test_subset_with_unknown_env(self):
        def change(d):
            d["subsets"]["tiny"]["envs"]["maze"] = {"fractions": [1.0], "methods": []}
        self.assertIn("unknown env 'maze' (known: pointmass, pinpad, reacher)", self.load_changed(change))

    def test_method_with_unknown_variant(self):
        def change(d):
            d["methods"]["Oracle"]["variant"] = "cheat"
        self.assertIn("unknown variant 'cheat' (known: imitation, contrastive, aug_paper, aug, "
                      "contrastive_2x, oracle, self)", self.load_changed(change))

    def test_iterative_study_with_unknown_variant(self):
        def change(d):
            d["subsets"]["iterative"]["envs"]["pointmass"]["iterative"]["variant"] = "x"
        self.assertIn("unknown variant 'x'", self.load_changed(change))

    def test_scale_without_an_env(self):
        def change(d):
            del d["scales"]["tiny"]["episodes"]["pinpad"]
        self.assertIn("scale tiny has no episodes for pinpad", self.load_changed(change))

    def test_values_out_of_range(self):
        def fraction(d):
            d["subsets"]["cpu"]["envs"]["pinpad"]["fractions"] = [1.5]
        self.assertIn("labelled fraction 1.5 is not in (0, 1]", self.load_changed(fraction))

        def held_out(d):
            d["envs"]["pointmass"]["held_out"] = [10]
        self.assertIn("held-out tasks [10] are not all in 0-9", self.load_changed(held_out))

    def test_bad_folds(self):
        def twice(d):
            d["envs"]["pointmass"]["folds"] = [[4, 9], [0, 9]]
        self.assertIn("pointmass fold 1: tasks [9] are held out twice (task 9 in fold 0)",
                      self.load_changed(twice))

        def twice_in_one(d):
            d["envs"]["pinpad"]["folds"] = [[3, 3]]
        self.assertIn("pinpad fold 0: tasks [3] are held out twice", self.load_changed(twice_in_one))

        def out_of_range(d):
            d["envs"]["pointmass"]["folds"] = [[4, 12]]
        self.assertIn("pointmass fold 0: tasks [12] are not in 0-9", self.load_changed(out_of_range))

        def everything(d):
            d["envs"]["pointmass"]["folds"] = [list(range(10))]
        self.assertIn("it must leave tasks to train on", self.load_changed(everything))

        def no_folds(d):
            d["envs"]["pinpad"]["folds"] = []
        self.assertIn("a subset asks for pinpad's folds, but pinpad has none",
                      self.load_changed(no_folds))

    def test_tasks_are_the_sims(self):
        # A built-in env's tasks are named as the sim names them, as a scene's are.
        def by_name(d):
            d["envs"]["pointmass"]["held_out"] = ["go to the magenta cylinder"]
        self.assertEqual(self.load_changed(by_name, error=False).held_out["pointmass"], [9])

        def unknown_env(d):
            d["envs"]["cartpole"] = {"held_out": [0]}
        self.assertIn("cartpole: env_info: unknown env 'cartpole'", self.load_changed(unknown_env))

    def test_scene_task_names(self):
        def unknown_name(d):
            d["envs"]["reacher"]["held_out"] = ["reach_purple_box"]
        msg = self.load_changed(unknown_name)
        self.assertIn("reacher has no task 'reach_purple_box' (tasks: reach_red_box,", msg)

        def missing_file(d):
            d["envs"]["reacher"]["scene"] = "src/ssosil_sim/scenes/nowhere.yaml"
        self.assertIn("scene task file src/ssosil_sim/scenes/nowhere.yaml does not exist",
                      self.load_changed(missing_file))

    def test_scene_launch_arguments(self):
        p = protocol.load()
        self.assertEqual(p.launch_env("pointmass"), ["env:=pointmass"])
        env, scene = p.launch_env("reacher")
        self.assertEqual(env, "env:=reacher")
        self.assertTrue(scene.startswith("scene:=/"))
        self.assertTrue(os.path.isfile(scene[len("scene:="):]))

    def test_missing_entry(self):
        def change(d):
            del d["default_k"]
        self.assertIn("malformed protocol (KeyError: 'default_k')", self.load_changed(change))

    def test_not_a_mapping(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "protocol.yaml")
            with open(path, "w") as f:
                f.write("- a list\n")
            with self.assertRaises(ProtocolError):
                protocol.load(path)
            with self.assertRaises(ProtocolError):
                protocol.load(os.path.join(d, "missing.yaml"))


class CommandLineTest(unittest.TestCase):
    """The command line refuses names the protocol does not define, listing the known."""

    def refused(self, *argv):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), self.assertRaises(SystemExit) as e:
            parse_args(list(argv), protocol.load())
        self.assertEqual(e.exception.code, 2)
        return err.getvalue()

    def test_unknown_subset(self):
        self.assertIn("invalid choice: 'huge' (choose from %s)" % ", ".join(
            "'%s'" % s for s in SUBSETS), self.refused("--subset", "huge"))

    def test_unknown_method(self):
        self.assertIn("--methods: unknown method '+Magic' (%s)" % ", ".join(METHODS),
                      self.refused("--methods", "+Contrastive,+Magic"))

    def test_unknown_env_and_dataset_dir(self):
        self.assertIn("--env: unknown env 'maze' (pointmass, pinpad, reacher)",
                      self.refused("--env", "maze"))
        self.assertIn("ENV one of pointmass, pinpad, reacher, got 'maze=/x'",
                      self.refused("--dataset-dir", "maze=/x"))

    def test_fraction_not_in_subset(self):
        self.assertIn("subset pinpad-cpu has no 15 % labelled fraction (it has 100 %, 5 %)",
                      self.refused("--subset", "pinpad-cpu", "--fractions", "15"))


if __name__ == "__main__":
    unittest.main()
