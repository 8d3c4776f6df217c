#!/usr/bin/env python3
"""Drives the sim standing in for a robot (robot_standin.launch), as a user drives a robot.

  record  one stock `rosbag record` per demo of the teleoperator (teleop:=expert), of the
          camera, the commands and the sim's status (which only the stand-in has: it gives
          the bags their task for make_split); a bag that missed part of its episode
          (a frame, a command, a status) is removed and the episode recorded again
  trials  closed-loop trials of a policy node in camera mode (policy.launch robot:=...):
          per trial set_demo, /sim/reset, policy/start, wait for the episode's end,
          policy/stop; prints the success rate with its 95 % Wilson interval and writes
          a JSON result file

Needs a master with the launch files running; see the README's "On your robot".
"""
import argparse
import glob
import json
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time
import xmlrpc.client

import rosbag
import rosgraph
import rospy
from ssosil_msgs.msg import EpisodeStatus, PolicyStatus
from ssosil_msgs.srv import Reset, SetDemo
from std_srvs.srv import Trigger


class Sim:
    """The stand-in's episodes: reset and wait for the end (by /sim/status)."""

    def __init__(self):
        self._lock = threading.Condition()
        self._latest = None
        rospy.Subscriber("/sim/status", EpisodeStatus, self._on_status, queue_size=100)
        rospy.wait_for_service("/sim/reset", timeout=30)
        self._reset = rospy.ServiceProxy("/sim/reset", Reset, persistent=True)

    def _on_status(self, msg):
        with self._lock:
            self._latest = msg
            self._lock.notify_all()

    def reset(self, task, seed):
        res = self._reset(task_id=task, seed=seed)
        if not res.success:
            raise RuntimeError("reset (task %d, seed %d) refused: %s" % (task, seed, res.message))
        return res.episode

    def wait_done(self, episode, timeout):
        deadline = time.monotonic() + timeout
        with self._lock:
            while not (self._latest is not None and self._latest.episode == episode
                       and self._latest.done):
                left = deadline - time.monotonic()
                if left <= 0:
                    raise RuntimeError("episode %d did not end within %.0f s" % (episode, timeout))
                self._lock.wait(left)
            return self._latest


def connected(subscriber, topics):
    """Whether every publisher of every topic has its connection to `subscriber` made.

    The master lists a subscription before the publishers have connected to it, and what is
    published meanwhile never reaches the subscriber: only the publisher's own bus info
    (its outbound connections, by destination node) says that messages will arrive.
    """
    master = rosgraph.Master("/robot_standin")
    pubs, _, _ = master.getSystemState()
    publishers = {t: n for t, n in pubs}
    for topic in topics:
        if not publishers.get(topic):
            return False
        for node in publishers[topic]:
            try:
                _, _, info = xmlrpc.client.ServerProxy(master.lookupNode(node)).getBusInfo(
                    "/robot_standin")
            except (OSError, rosgraph.MasterError):
                continue  # a publisher that is gone sends nothing either way
            if not any(c[2] == "o" and c[1] == subscriber and c[4] == topic and c[5]
                       for c in info):
                return False
    return True


def whole(path, episode, image_topic, command_topic):
    """Why the bag lacks part of the episode (None if it is whole): every status from step 0
    to the final, done one, a frame for each and a command for each but the last."""
    steps, images, commands = [], 0, 0
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/sim/status", image_topic,
                                                       command_topic]):
            if topic == "/sim/status":
                if msg.episode == episode:
                    steps.append((msg.step, msg.done))
            elif topic == image_topic:
                images += 1
            else:
                commands += 1
    if not steps or not steps[-1][1]:
        return "no final status of episode %d" % episode
    last = steps[-1][0]
    if [s for s, _ in steps] != list(range(last + 1)):
        return "statuses of steps 0-%d incomplete (%d)" % (last, len(steps))
    if images < last + 1 or commands < last:
        return "%d frames and %d commands for %d steps" % (images, commands, last)
    return None


def record_one(sim, args, topics, out, task, seed, attempt):
    """One stock `rosbag record` of one episode; the status of its end, or the reason the
    bag was not whole (the bag is then removed)."""
    # A name of its own: a publisher's link to the previous recorder may linger a moment.
    recorder = "robot_standin_record_%d_%d" % (seed, attempt)
    # rosbag writes OUT.active and renames it when closed: a killed run leaves no bag the
    # dataset would read. SIGINT as the default: a shell's background job has it ignored,
    # and rosbag's wrapper then fails to forward Ctrl-C to its recorder.
    rec = subprocess.Popen(["rosbag", "record", "-q", "--lz4", "-O", out] + topics +
                           ["__name:=" + recorder],
                           stdout=subprocess.DEVNULL,
                           preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 20
    while not connected("/" + recorder, topics):
        if time.monotonic() > deadline or rec.poll() is not None:
            rec.kill()
            raise RuntimeError("rosbag record did not connect to %s" % topics)
        time.sleep(0.05)
    episode = sim.reset(task, seed)
    status = sim.wait_done(episode, args.episode_timeout)
    time.sleep(0.3)  # the last frame reaches the bag (checked below)
    rec.send_signal(signal.SIGINT)
    rec.wait(timeout=20)
    # rosbag's wrapper may exit before its recorder has closed OUT.active as OUT.
    deadline = time.monotonic() + 20
    while not os.path.exists(out) or os.path.exists(out + ".active"):
        if time.monotonic() > deadline:
            raise RuntimeError("rosbag record did not close %s" % out)
        time.sleep(0.05)
    why = whole(out, episode, args.image_topic, args.command_topic)
    if why:
        os.remove(out)
        return None, why
    return status, None


def record(args):
    sim = Sim()
    os.makedirs(args.out, exist_ok=True)
    topics = [args.image_topic, args.command_topic, "/sim/status"]
    made = skipped = failures = retried = 0
    index = 0
    for task in args.tasks:
        for _ in range(args.per_task):
            seed = args.seed + index
            index += 1
            out = os.path.join(args.out, "task%02d_seed%d.bag" % (task, seed))
            if os.path.exists(out):
                skipped += 1
                continue
            for attempt in range(args.attempts):
                status, why = record_one(sim, args, topics, out, task, seed, attempt)
                if status:
                    break
                retried += 1
                print("%s: not whole (%s), recording it again" % (out, why), flush=True)
            else:
                raise RuntimeError("%s: not whole after %d attempts" % (out, args.attempts))
            made += 1
            failures += 0 if status.success else 1
            print("%s: %s after %d steps" % (out, "success" if status.success else "failure",
                                             status.step), flush=True)
    print("recorded %d demo(s) (%d teleoperator failures, %d recorded again), %d already there"
          % (made, failures, retried, skipped))


def wilson(k, n, z=1.96):
    if n == 0:
        return (0.0, 0.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def demos_by_task(directory):
    out = {}
    for path in sorted(glob.glob(os.path.join(directory, "*.bag"))):
        m = re.match(r"task(\d+)_seed\d+\.bag$", os.path.basename(path))
        if m:
            out.setdefault(int(m.group(1)), []).append(os.path.abspath(path))
    return out


def trials(args):
    sim = Sim()
    for name in ("/policy/set_demo", "/policy/start", "/policy/stop"):
        rospy.wait_for_service(name, timeout=60)
    set_demo = rospy.ServiceProxy("/policy/set_demo", SetDemo, persistent=True)
    start = rospy.ServiceProxy("/policy/start", Trigger, persistent=True)
    stop = rospy.ServiceProxy("/policy/stop", Trigger, persistent=True)
    # What drove the trials, for the result file.
    policy = rospy.wait_for_message("/policy/status", PolicyStatus, timeout=30)
    demos = demos_by_task(args.demos)
    missing = [t for t in args.tasks if t not in demos]
    if missing:
        raise RuntimeError("no demo of task(s) %s in %s (taskNN_seedS.bag)" % (missing, args.demos))
    began = time.monotonic()
    rows = []
    for i in range(args.trials):
        task = args.tasks[i % len(args.tasks)]
        bags = demos[task]
        demo = bags[(i // len(args.tasks)) % len(bags)]
        seed = args.seed + i
        res = set_demo(bag_path=demo)
        if not res.success:
            raise RuntimeError("set_demo %s refused: %s" % (demo, res.message))
        episode = sim.reset(task, seed)
        res = start()
        if not res.success:
            raise RuntimeError("policy/start refused: %s" % res.message)
        status = sim.wait_done(episode, args.episode_timeout)
        stop()
        rows.append({"task": task, "seed": seed, "demo": os.path.basename(demo),
                     "success": bool(status.success), "steps": status.step})
        print("trial %d: task %d seed %d: %s after %d steps" %
              (i, task, seed, "SUCCESS" if status.success else "failure", status.step),
              flush=True)
    k = sum(r["success"] for r in rows)
    lo, hi = wilson(k, len(rows))
    result = {
        "label": args.label, "checkpoint": policy.checkpoint, "env": policy.env,
        "command_topic": policy.command_topic, "command_type": policy.command_type,
        "trials": len(rows), "successes": k, "success_rate": k / len(rows),
        "wilson95": [lo, hi], "tasks": args.tasks, "seed": args.seed, "demos": args.demos,
        "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True,
                                     text=True, cwd=os.path.dirname(__file__)).stdout.strip(),
        "compute_seconds": time.monotonic() - began, "rows": rows,
    }
    print("%s: %d of %d trials succeeded: %.1f %% (95 %% interval %.1f-%.1f %%)" %
          (args.label, k, len(rows), 100 * k / len(rows), 100 * lo, 100 * hi))
    if args.out:
        tmp = args.out + ".tmp"
        with open(tmp, "w") as f:
            json.dump(result, f, indent=1)
        os.replace(tmp, args.out)


def task_list(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("record", help="record demos of the teleoperator")
    r.add_argument("--out", required=True, help="directory of the demo bags")
    r.add_argument("--per-task", type=int, default=5)
    r.add_argument("--image-topic", default="/camera/image_raw")
    r.add_argument("--command-topic", default="/cmd_vel")
    r.add_argument("--attempts", type=int, default=3,
                   help="recordings of an episode whose bag is not whole before giving up")
    t = sub.add_parser("trials", help="closed-loop trials of the policy node (camera mode)")
    t.add_argument("--demos", required=True, help="directory of demo bags to condition on")
    t.add_argument("--trials", type=int, default=100)
    t.add_argument("--label", default="trials", help="names the result")
    t.add_argument("--out", default="", help="JSON result file")
    for s in (r, t):
        s.add_argument("--tasks", type=task_list, default=task_list("0-9"), help="e.g. 0-8 or 1,3")
        s.add_argument("--seed", type=int, default=0, help="episode seeds: seed, seed + 1, ...")
        s.add_argument("--episode-timeout", type=float, default=60.0)
    args = p.parse_args()
    rospy.init_node("robot_standin", anonymous=True, disable_signals=True)
    try:
        record(args) if args.command == "record" else trials(args)
    except (RuntimeError, rospy.ROSException) as e:
        print("robot_standin: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
