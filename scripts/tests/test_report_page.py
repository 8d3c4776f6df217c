"""Run report pages (repro/page.py), read back from their HTML and in a real browser:
Debian's chromium, headless, driven by python3-selenium through chromedriver."""

import json
import os
import shutil
import tempfile
import unittest

import yaml

from repro.page import INDEX, PAGE, write_index, write_page

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from selenium.webdriver.common.by import By  # noqa: E402

from tests.browser import chromium, media_state  # noqa: E402


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def png(path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig = plt.figure(figsize=(2, 1.5))
    plt.plot([0, 1, 2], [3, 1, 0.5])
    fig.savefig(path)
    plt.close(fig)


def make_pipeline_run(rdir, evaluated=True):
    """A tiny pipeline directory as `pipeline --out` and eval.launch write it: teacher,
    one relabel round, one student, a retrieval report and an evaluation of the student."""
    write(os.path.join(rdir, "pipeline.yaml"), yaml.safe_dump({
        "status": "complete", "seed": 3, "dataset_dir": "/data/pp", "labelled_fraction": 0.1,
        "dataset_fingerprint": "feedface", "labels_file": "/data/pp/labels.yaml",
        "git_commit": "0123abcd"}))
    for phase, rnd in (("teacher", 0), ("student_1", 1)):
        write(os.path.join(rdir, phase, "phase.yaml"), yaml.safe_dump({
            "phase": phase, "round": rnd, "step": 40, "compute_seconds": 12.0,
            "dataset_fingerprint": "feedface", "git_commit": "0123abcd",
            "config": os.path.join(rdir, phase, "config.yaml")}))
        png(os.path.join(rdir, phase, "loss_curves.png"))
    write(os.path.join(rdir, "relabel_round_1", "relabel.yaml"), yaml.safe_dump({
        "round": 1, "num_pairs": 250, "tr_score": 0.84, "seconds": 1.5,
        "dataset_fingerprint": "feedface"}))
    write(os.path.join(rdir, "report", "report.csv"),
          "labelled,method,seed,step,tr_at_1,tr_at_10\n10%,+Contrastive,3,40,0.5,0.4\n")
    png(os.path.join(rdir, "report", "tsne.png"))
    if evaluated:
        write(os.path.join(rdir, "eval_student_1", "results.json"), json.dumps({
            "config": {"policy": "checkpoint", "trials_per_group": 100},
            "compute_seconds": 30.0, "git_commit": "0123abcd",
            "per_seed": [{"seed": 3, "train": {"trials": 100, "successes": 50, "success": 0.5},
                          "held_out": {"trials": 0, "successes": 0, "success": None}}]}))


class ReportPageTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="report_page_")
        self.run = os.path.join(self.root, "pinpad", "tiny_seed3")
        make_pipeline_run(self.run)

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_lists_every_phase_in_order_with_intervals(self):
        with open(write_page(self.run)) as f:
            page = f.read()
        at = [page.index("<td>%s</td>" % p) for p in ("teacher", "relabel_round_1", "student_1")]
        self.assertEqual(at, sorted(at))
        self.assertIn("50/100 = 50.0 % (40.4–59.6)", page)  # Wilson, 50 of 100
        for text in ("feedface", "0123abcd", "/data/pp/labels.yaml", "training 26 s"):  # 12 + 1.5 + 12
            self.assertIn(text, page)
        self.assertNotIn("http", page, "nothing from the network")

    def test_says_what_is_missing(self):
        bare = os.path.join(self.root, "pinpad", "not_evaluated")
        make_pipeline_run(bare, evaluated=False)
        shutil.rmtree(os.path.join(bare, "report"))
        with open(write_page(bare)) as f:
            page = f.read()
        self.assertIn("No closed-loop evaluation", page)
        self.assertIn("No retrieval report", page)
        empty = os.path.join(self.root, "empty")
        os.makedirs(empty)
        with open(write_page(empty)) as f:
            page = f.read()
        self.assertIn("No training phase found", page)
        with self.assertRaises(FileNotFoundError):
            write_page(os.path.join(self.root, "nowhere"))

    def test_in_a_browser(self):
        make_pipeline_run(os.path.join(self.root, "pinpad", "second_seed4"), evaluated=False)
        index = write_index(self.root)
        self.assertEqual(os.path.basename(index), INDEX)
        driver = chromium()
        try:
            driver.get("file://" + index)
            links = driver.find_elements(By.TAG_NAME, "a")
            self.assertEqual(sorted(a.text for a in links),
                             ["pinpad/second_seed4", "pinpad/tiny_seed3"])
            next(a for a in links if a.text == "pinpad/tiny_seed3").click()
            self.assertTrue(driver.current_url.endswith("/tiny_seed3/" + PAGE))
            media = media_state(driver)
            self.assertEqual(len(media["images"]), 3)  # two loss curves and the t-SNE picture
            for img in media["images"]:
                self.assertTrue(img["loaded"], img["src"])
            phases = [r.find_elements(By.TAG_NAME, "td")[0].text
                      for r in driver.find_elements(By.CSS_SELECTOR, "table tr")[1:]
                      if r.find_elements(By.TAG_NAME, "td")]
            for phase in ("teacher", "relabel_round_1", "student_1"):
                self.assertIn(phase, phases)
            # A picture deleted after the page was made: a visible message, not a blank.
            os.remove(os.path.join(self.run, "report", "tsne.png"))
            driver.refresh()
            self.assertEqual(len(driver.find_elements(By.TAG_NAME, "img")), 2)
            missing = media_state(driver)["missing"]
            self.assertTrue(any("tsne.png" in m for m in missing), missing)
        finally:
            driver.quit()


if __name__ == "__main__":
    unittest.main()
