"""Child processes: one at a time, each in its own process group with its log, stopped
cleanly on Ctrl-C or kill."""

import ctypes
import os
import shlex
import signal
import subprocess
import time

from .errors import Interrupted
from .files import REPO, now_text, utc_now


class Children:
    """Runs one child at a time in its own process group and stops it on Ctrl-C / kill.

    SIGINT or SIGTERM to the runner sends SIGINT to the child's group (the pipeline then
    stops after its current step and checkpoints; roslaunch shuts its nodes down); a
    second signal, or a child still running after `grace` seconds, gets SIGTERM, then
    SIGKILL. A child also gets SIGTERM if the runner itself dies (PR_SET_PDEATHSIG)."""

    def __init__(self, grace=120.0):
        self.grace = grace
        self.child = None
        self.stops = 0
        self.signal_time = None
        try:
            self._libc = ctypes.CDLL(None, use_errno=True)
        except OSError:
            self._libc = None
        signal.signal(signal.SIGINT, self._on_signal)
        signal.signal(signal.SIGTERM, self._on_signal)
        signal.signal(signal.SIGHUP, self._on_signal)

    def _preexec(self):
        if self._libc is not None:
            self._libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG

    def _signal_child(self, sig):
        p = self.child
        if p is not None and p.poll() is None:
            try:
                os.killpg(p.pid, sig)
            except (ProcessLookupError, PermissionError):
                pass

    def _on_signal(self, signum, frame):
        self.stops += 1
        if self.signal_time is None:
            self.signal_time = time.monotonic()
        if self.stops == 1:
            print("\n[%s] stop requested (%s): stopping the current step; run the same "
                  "command again to resume" % (now_text(), signal.Signals(signum).name),
                  flush=True)
            self._signal_child(signal.SIGINT)
        elif self.stops == 2:
            self._signal_child(signal.SIGTERM)
        else:
            self._signal_child(signal.SIGKILL)

    @property
    def stopping(self):
        return self.stops > 0

    def check(self):
        if self.stopping:
            raise Interrupted()

    def run(self, cmd, log_path, extra_env=None):
        """Runs cmd from the repository root, output appended to log_path; returns rc."""
        self.check()
        os.makedirs(os.path.dirname(log_path), exist_ok=True)
        env = dict(os.environ)
        env.update(extra_env or {})
        with open(log_path, "ab") as log:
            log.write(("\n=== %s %s\n" % (utc_now(), " ".join(shlex.quote(c) for c in cmd)))
                      .encode())
            log.flush()
            try:
                self.child = subprocess.Popen(cmd, cwd=REPO, env=env, stdin=subprocess.DEVNULL,
                                              stdout=log, stderr=subprocess.STDOUT,
                                              start_new_session=True,
                                              preexec_fn=self._preexec)
            except OSError as e:
                log.write(("cannot start: %s\n" % e).encode())
                return 127
            rc = self._wait()
            self.child = None
            log.write(("=== exit status %d\n" % rc).encode())
        return rc

    def _wait(self):
        """Waits for the child; after a stop request, escalates past the grace period."""
        escalated = 0
        while True:
            try:
                return self.child.wait(timeout=1.0)
            except subprocess.TimeoutExpired:
                pass
            if self.signal_time is not None:
                waited = time.monotonic() - self.signal_time
                if escalated == 0 and waited > self.grace:
                    self._signal_child(signal.SIGTERM)
                    escalated = 1
                elif escalated == 1 and waited > self.grace + 30:
                    self._signal_child(signal.SIGKILL)
                    escalated = 2
