"""The two ways a step ends early."""


class Interrupted(Exception):
    """A stop was requested (Ctrl-C, kill): the invocation ends; the same command resumes."""


class StepFailed(Exception):
    """A step that cannot be done. `log`: the log of the command that failed, if one ran
    (the runner prints its tail)."""

    def __init__(self, message, log=None):
        super().__init__(message)
        self.log = log


def need_ros(commands):
    if not commands.ros_available():
        raise StepFailed("roslaunch / ROS_PACKAGE_PATH not found: run scripts/reproduce.sh "
                         "(it sources devel/setup.bash)")
