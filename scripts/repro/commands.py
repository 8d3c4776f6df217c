"""The command layer: every program the runner starts (roslaunch, the learning tools, git)
goes through one Commands object, so that tests can give the runner a fake one."""

import os
import shutil
import socket
import subprocess

from . import files
from .supervision import Children

LEARNING_BIN = os.path.join(files.REPO, "devel", "lib", "ssosil_learning")


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def roslaunch_alone(args, log_path):
    """roslaunch ARGS under a master of its own on a free port (beside other launches), its
    output in log_path; the exit status."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    with open(log_path, "w") as log:
        return subprocess.call(["roslaunch", "-p", str(port)] + args, stdout=log,
                               stderr=subprocess.STDOUT, env=env)


class Commands:
    """Runs the runner's commands as supervised children of this process."""

    def __init__(self, learning_bin=None):
        self.learning_bin = learning_bin or LEARNING_BIN
        self.children = None
        self.launches = 0

    def start(self):
        """Takes over Ctrl-C and kill (from now on they stop the current child)."""
        self.children = Children()

    def tool(self, name):
        """The path of a learning tool (make_split, pipeline) of the built workspace."""
        return os.path.join(self.learning_bin, name)

    def missing_tools(self, names):
        return [self.tool(n) for n in names if not os.access(self.tool(n), os.X_OK)]

    def ros_available(self):
        return bool(shutil.which("roslaunch")) and "ROS_PACKAGE_PATH" in os.environ

    def ros_env(self, log_dir):
        """(namespace, environment) for one roslaunch."""
        self.launches += 1
        ns = "repro_%d_%d" % (os.getpid(), self.launches)
        # A private master per launch: nothing else on this machine can clash with it.
        env = {"ROS_MASTER_URI": "http://localhost:%d" % free_port(),
               "ROS_LOG_DIR": os.path.join(log_dir, "ros")}
        return ns, env

    def run(self, cmd, log_path, extra_env=None):
        """Runs cmd (a list) from the repository root, output appended to log_path; the
        exit status (127: it could not start)."""
        return self.children.run(cmd, log_path, extra_env)

    def check(self):
        """Raises Interrupted once a stop was requested."""
        self.children.check()

    def git_commit(self):
        return files.git_commit()
