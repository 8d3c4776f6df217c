"""Faults during collection and training: a node of collect.launch killed mid-collection,
or the disk filling up, loses no complete demo, leaves no partial bag under a bag's name
and keeps index.csv consistent; relaunching the same command records exactly the missing
episodes, byte-identical to an uninterrupted run. A training whose disk fills up stops with
the reason, its last checkpoint intact, and the same command resumes from it.

Each launch gets its own master port and ROS_HOME. Run by `catkin_make run_tests` (the
`pytest_faults` target) in the built workspace's environment.
"""
import os
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import xmlrpc.client

import pytest

ENV = "pinpad"
TASKS = "0,1,2"
PER_TASK = 40
EPISODES = 120
KILL_AFTER = 30  # bags on disk when the node is killed
LAUNCH_TIMEOUT_S = 120


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Launch:
    """`roslaunch ssosil collect.launch` on a master of its own."""

    def __init__(self, out_dir, log_dir):
        self.port = free_port()
        self.log_path = os.path.join(log_dir, "launch_%d.log" % self.port)
        env = dict(os.environ)
        env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % self.port
        env["ROS_HOME"] = log_dir
        self.master_uri = env["ROS_MASTER_URI"]
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen(
            ["roslaunch", "-p", str(self.port), "ssosil", "collect.launch", "env:=" + ENV,
             "tasks:=" + TASKS, "episodes_per_task:=%d" % PER_TASK, "out:=" + out_dir],
            stdout=self.log, stderr=subprocess.STDOUT, env=env, start_new_session=True)

    def wait(self, timeout=LAUNCH_TIMEOUT_S):
        try:
            rc = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
            pytest.fail("roslaunch did not end within %d s; log %s" % (timeout, self.log_path))
        self.log.close()
        return rc

    def output(self):
        with open(self.log_path) as f:
            return f.read()

    def node_pid(self, name, timeout=60.0):
        """The pid of node `name`, asked of the master and the node (ROS slave API)."""
        master = xmlrpc.client.ServerProxy(self.master_uri)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                code, _, uri = master.lookupNode("/fault_test", name)
                if code == 1:
                    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/fault_test")
                    if code == 1:
                        return pid
            except OSError:
                pass  # the master is not up yet
            time.sleep(0.05)
        pytest.fail("node %s never registered; log %s" % (name, self.log_path))


def bags(out_dir):
    return sorted(n for n in os.listdir(out_dir) if n.endswith(".bag"))


def index_lines(out_dir):
    path = os.path.join(out_dir, "index.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        text = f.read()
    assert text.endswith("\n"), "index.csv ends in half a line"
    return text.splitlines()[1:]


def wait_for_bags(out_dir, count, launch):
    deadline = time.monotonic() + LAUNCH_TIMEOUT_S
    while time.monotonic() < deadline:
        if os.path.isdir(out_dir) and len(bags(out_dir)) >= count:
            return
        if launch.proc.poll() is not None:
            pytest.fail("the collection ended before %d bags; log %s" % (count, launch.log_path))
        time.sleep(0.005)
    pytest.fail("fewer than %d bags after %d s" % (count, LAUNCH_TIMEOUT_S))


def assert_complete_bags(out_dir):
    """Every bag in out_dir is whole: read, with its content digest checked."""
    if not bags(out_dir):
        return
    run = subprocess.run(["rosrun", "ssosil_learning", "dataset_summary", out_dir, "--verify"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert run.returncode == 0, run.stdout


def assert_same_dataset(out_dir, reference):
    assert bags(out_dir) == bags(reference)
    for name in bags(reference):
        with open(os.path.join(out_dir, name), "rb") as a, \
                open(os.path.join(reference, name), "rb") as b:
            assert a.read() == b.read(), name + " differs from the uninterrupted run's"
    assert sorted(index_lines(out_dir)) == sorted(index_lines(reference))
    leftovers = [n for n in os.listdir(out_dir) if n != "index.csv" and not n.endswith(".bag")]
    assert leftovers == []


@pytest.fixture(scope="module")
def work_dir(request):
    """The tests' directory; kept, with every launch's log, when a test failed."""
    d = tempfile.mkdtemp(prefix="ssosil_faults_")
    yield d
    if request.session.testsfailed:
        print("\ncollection fault tests: files and launch logs kept in " + d)
    else:
        shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="module")
def reference(work_dir):
    out = os.path.join(work_dir, "reference")
    launch = Launch(out, work_dir)
    assert launch.wait() == 0, launch.output()
    assert len(bags(out)) == EPISODES
    return out


@pytest.mark.parametrize("victim", ["sim_node", "expert_node", "recorder_node"])
def test_killed_node_then_relaunch_records_the_missing_episodes(victim, work_dir, reference):
    out = os.path.join(work_dir, "killed_" + victim)
    launch = Launch(out, work_dir)
    pid = launch.node_pid("/sim/" + victim)
    wait_for_bags(out, KILL_AFTER, launch)
    os.kill(pid, signal.SIGKILL)
    launch.wait()  # a required node died: the launch ends

    recorded = bags(out)
    assert KILL_AFTER <= len(recorded) < EPISODES, "the kill came after the collection"
    assert_complete_bags(out)
    listed = [line.split(",", 1)[0] for line in index_lines(out)]
    assert set(listed) <= set(recorded), "index.csv names a bag that is not there"
    if victim != "recorder_node":  # the recorder stopped cleanly (SIGINT from roslaunch)
        assert sorted(listed) == recorded
        assert not [n for n in os.listdir(out) if n.endswith(".active")]

    again = Launch(out, work_dir)
    assert again.wait() == 0, again.output()
    assert "%d already recorded" % len(recorded) in again.output()
    assert "%d episodes recorded" % (EPISODES - len(recorded)) in again.output()
    assert_same_dataset(out, reference)


def test_full_disk_stops_the_recorder_and_keeps_every_bag(work_dir, reference):
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    disk = os.path.join(work_dir, "small_disk")
    os.makedirs(disk)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=512k", "tmpfs", disk], check=True)
    try:
        out = os.path.join(disk, "demos")
        launch = Launch(out, work_dir)
        launch.wait()
        log = launch.output()
        assert "No space left on device" in log, log
        assert "relaunch the same command" in log
        assert re.search(r"process \[sim/recorder_node-\d+\] has died!\n.*exit code 1,", log)
        recorded = bags(out)
        assert 0 < len(recorded) < EPISODES
        assert_complete_bags(out)
        assert not [n for n in os.listdir(out) if n.endswith(".active")]
        # Every bag is indexed, except one renamed just before the index line failed.
        listed = [line.split(",", 1)[0] for line in index_lines(out)]
        assert set(listed) <= set(recorded) and len(recorded) - len(listed) <= 1

        subprocess.run(["mount", "-o", "remount,size=16m", disk], check=True)
        again = Launch(out, work_dir)
        assert again.wait() == 0, again.output()
        assert "%d already recorded" % len(recorded) in again.output()
        assert_same_dataset(out, reference)
    finally:
        subprocess.run(["umount", "-l", disk])


def test_full_disk_stops_training_and_the_same_command_resumes(work_dir, reference):
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    labels = os.path.join(work_dir, "labels.yaml")
    held_out = ",".join(str(t) for t in range(3, 30))
    subprocess.run(["rosrun", "ssosil_learning", "make_split", "--dataset", reference,
                    "--fraction", "1", "--validation", "0", "--held-out", held_out,
                    "--out", labels], check=True, stdout=subprocess.DEVNULL)
    config = os.path.join(os.path.dirname(__file__), "..", "tiny_pinpad.yaml")
    disk = os.path.join(work_dir, "small_run_disk")
    os.makedirs(disk)
    run = os.path.join(disk, "run")

    def train(run_dir, steps):
        return ["rosrun", "ssosil_learning", "train", "--config", config, "--dataset", reference,
                "--labels", labels, "--run-dir", run_dir, "--steps", str(steps),
                "--set", "checkpoint_every=20", "--set", "keep_checkpoints=1",
                "--set", "resume=true"]

    command = train(run, 60)
    # Measure one checkpoint, then give the run room for its files and one checkpoint only.
    probe = os.path.join(work_dir, "probe_run")
    subprocess.run(train(probe, 20), check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    ckpt_bytes = sum(os.path.getsize(os.path.join(probe, "ckpt_000020", f))
                     for f in os.listdir(os.path.join(probe, "ckpt_000020")))
    other_bytes = sum(os.path.getsize(os.path.join(probe, f)) for f in os.listdir(probe)
                      if os.path.isfile(os.path.join(probe, f)))
    size_kb = (other_bytes + ckpt_bytes * 3 // 2) // 1024 + 64
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%dk" % size_kb, "tmpfs", disk], check=True)
    try:
        first = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, timeout=LAUNCH_TIMEOUT_S)
        assert first.returncode != 0, first.stdout
        assert "No space left on device" in first.stdout, first.stdout
        names = sorted(os.listdir(run))
        assert "ckpt_000020" in names and "latest" in names, names
        assert not [n for n in names if ".tmp" in n or ".old" in n], names
        assert os.path.basename(os.path.realpath(os.path.join(run, "latest"))) == "ckpt_000020"

        subprocess.run(["mount", "-o", "remount,size=16m", disk], check=True)
        again = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, timeout=LAUNCH_TIMEOUT_S)
        assert again.returncode == 0, again.stdout
        assert "resumed from %s/ckpt_000020 at step 20" % run in again.stdout, again.stdout
        assert os.path.isdir(os.path.join(run, "ckpt_000060"))
    finally:
        subprocess.run(["umount", "-l", disk])
