"""Demo datasets: a given or known one (verified), or a collection in chunks that resumes."""

import csv
import hashlib
import os
import shutil
import time

from .errors import StepFailed, need_ros
from .files import count_lines, say, write_atomically


def dataset_key(dataset):
    """Digest of index.csv and the bags' names and sizes: a re-collected dataset (same
    episodes, other bag bytes, so another fingerprint) gets labels files of its own."""
    h = hashlib.sha1()
    with open(os.path.join(dataset, "index.csv"), "rb") as f:
        h.update(f.read())
    for name in sorted(os.listdir(dataset)):
        if name.endswith(".bag"):
            h.update(("%s %d\n" % (name, os.path.getsize(os.path.join(dataset, name))))
                     .encode())
    return h.hexdigest()[:12]


def read_index(d):
    try:
        with open(os.path.join(d, "index.csv"), newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return None


def chunk_dir(parts, a, b):
    return os.path.join(parts, "tasks_%02d-%02d" % (a, b))


class Datasets:
    """Finds or collects the dataset of each env at the scale's demos per task."""

    def __init__(self, protocol, scale, work, given, commands):
        self.protocol = protocol
        self.scale = scale
        self.work = work
        self.given = given  # env -> dataset dir named on the command line
        self.commands = commands

    def expected_episodes(self, env, n):
        seed = self.protocol.collection_seed
        return {(t, seed + t * n + e)
                for t in range(self.protocol.num_tasks[env]) for e in range(n)}

    def verify(self, d, env, n):
        """'' when d holds exactly the episodes collect.launch makes for (env, n, seed 0)."""
        rows = read_index(d)
        if rows is None:
            return "no index.csv"
        try:
            got = {(int(r["task_id"]), int(r["seed"])) for r in rows}
        except (KeyError, ValueError):
            return "index.csv is not a collection index"
        if any(r.get("env") != env for r in rows):
            return "index.csv names another env"
        if len(rows) != len(got) or got != self.expected_episodes(env, n):
            return "%d episodes, not the %d x %d of seed %d" % (
                len(rows), self.protocol.num_tasks[env], n, self.protocol.collection_seed)
        missing = [r["file"] for r in rows if not os.path.isfile(os.path.join(d, r["file"]))]
        if missing:
            return "%d bags of index.csv are missing (%s, ...)" % (len(missing), missing[0])
        return ""

    def ensure(self, env):
        """The dataset dir of env; raises StepFailed where there is none and none can be made."""
        n = self.protocol.scales[self.scale]["episodes"][env]
        if env in self.given:
            return self._given(env, n)
        d = os.path.join(self.work, env, "demos_%dpt_seed%d" % (n, self.protocol.collection_seed))
        expected = n * self.protocol.num_tasks[env] + 1
        lines = count_lines(os.path.join(d, "index.csv"))
        if lines == expected:
            say("%-9s dataset   %s skipped (complete, %d episodes)" % (env, d, lines - 1))
            return d
        if lines > 0:
            raise StepFailed(
                "%s holds a partial collection (%d of %d index lines) that this runner did not "
                "make: collect.launch appends to a directory and cannot resume one (the same "
                "episodes would be written again as *_dup bags). Remove the directory, or "
                "point --dataset-dir %s=DIR at a complete dataset." % (d, lines, expected, env))
        parts = d + ".parts"
        if not os.path.isdir(parts):
            known = self._known(env, n)
            if known:
                return known
            if os.path.isdir(d) and os.listdir(d):
                raise StepFailed("%s is not empty but has no index.csv: remove it" % d)
        self.collect(env, n, d, parts)
        return d

    def _given(self, env, n):
        """The --dataset-dir of env, used as it is (a difference from the scale is shown)."""
        d = os.path.abspath(self.given[env])
        lines = count_lines(os.path.join(d, "index.csv"))
        if lines < 2:
            raise StepFailed("--dataset-dir %s=%s: no index.csv with episodes" % (env, d))
        why = self.verify(d, env, n)
        if why == "index.csv names another env":
            raise StepFailed("--dataset-dir %s=%s: its index.csv names another env" % (env, d))
        say("%-9s dataset   %s (given; %d episodes%s)" % (
            env, d, lines - 1, "" if not why else "; differs from scale %s: %s" % (
                self.scale, why)))
        return d

    def _known(self, env, n):
        """A dataset made earlier with the runner's arguments that verifies, else None."""
        seed = self.protocol.collection_seed
        for cand in self.protocol.known_datasets.get((env, n, seed), []):
            if os.path.isdir(cand) and not self.verify(cand, env, n):
                say("%-9s dataset   %s (existing, verified: %d episodes = collect.launch "
                    "env:=%s episodes_per_task:=%d seed:=%d)" % (
                        env, cand, n * self.protocol.num_tasks[env], env, n, seed))
                return cand
        return None

    # --- collection ----------------------------------------------------------------------

    def chunks(self, env):
        """[(first task, last task), ...]: consecutive tasks, at most `chunks` launches."""
        t = self.protocol.num_tasks[env]
        size = -(-t // self.protocol.collect_chunks)
        return [(a, min(a + size, t) - 1) for a in range(0, t, size)]

    def collect(self, env, n, d, parts):
        """Collects in chunks of consecutive tasks into d.parts/, then moves the bags into d
        and writes d/index.csv last. The episode seeds are those of one collect.launch over
        all tasks, so the dataset is the same; a killed chunk is collected again."""
        need_ros(self.commands)
        chunks = self.chunks(env)
        os.makedirs(parts, exist_ok=True)
        for a, b in chunks:
            self._collect_chunk(env, n, parts, a, b)
        lines = self._merge(chunks, d, parts)
        shutil.rmtree(parts)
        say("%-9s dataset   %s complete (%d episodes)" % (env, d, lines))

    def _collect_chunk(self, env, n, parts, a, b):
        cdir = chunk_dir(parts, a, b)
        want = (b - a + 1) * n + 1
        if count_lines(os.path.join(cdir, "index.csv")) == want:
            return
        if os.path.exists(cdir):
            shutil.rmtree(cdir)  # a chunk stopped midway: collect it again
        log_dir = parts + ".logs"
        log = os.path.join(log_dir, "tasks_%02d-%02d.log" % (a, b))
        ns, ros = self.commands.ros_env(log_dir)
        cmd = (["roslaunch", "ssosil", "collect.launch"] + self.protocol.launch_env(env) +
               ["episodes_per_task:=%d" % n, "tasks:=" + ",".join(map(str, range(a, b + 1))),
                "seed:=%d" % (self.protocol.collection_seed + a * n), "out:=" + cdir,
                "ns:=" + ns])
        say("%-9s collect   tasks %d-%d of %d (%d demos each) running -> %s" % (
            env, a, b, self.protocol.num_tasks[env], n, log))
        t0 = time.monotonic()
        rc = self.commands.run(cmd, log, ros)
        self.commands.check()
        got = count_lines(os.path.join(cdir, "index.csv"))
        if got != want:
            raise StepFailed("collect %s tasks %d-%d (rc %d, %d of %d index lines)" % (
                env, a, b, rc, got, want), log)
        say("%-9s collect   tasks %d-%d done in %.1f s" % (env, a, b, time.monotonic() - t0))

    @staticmethod
    def _merge(chunks, d, parts):
        """Moves the chunks' bags into d and writes d/index.csv; returns the episodes.
        Idempotent: a kill midway leaves the rest in parts/ and no index.csv."""
        os.makedirs(d, exist_ok=True)
        header, lines = None, []
        for a, b in chunks:
            cdir = chunk_dir(parts, a, b)
            with open(os.path.join(cdir, "index.csv")) as f:
                rows = f.read().splitlines()
            header = header or rows[0]
            for line in rows[1:]:
                lines.append(line)
                name = next(csv.reader([line]))[0]
                src, dst = os.path.join(cdir, name), os.path.join(d, name)
                if os.path.exists(src):
                    os.replace(src, dst)
                elif not os.path.exists(dst):
                    raise StepFailed("collection merge: %s is in neither %s nor %s" % (
                        name, cdir, d))
        write_atomically(os.path.join(d, "index.csv"), "\n".join([header] + lines) + "\n")
        return len(lines)
