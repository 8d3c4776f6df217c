"""The launch files take the sim's defaults from sim.yaml alone: an argument left empty keeps
sim.yaml's value, an argument given overrides it, and eval.launch runs every episode to the
step limit. Read from `roslaunch --dump-params` (the parameters a launch would set, nothing
started)."""
import os
import subprocess

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SIM_YAML = os.path.join(HERE, "..", "..", "..", "ssosil_sim", "config", "sim.yaml")

# Each launch file that starts the sim, with the arguments it requires.
LAUNCHES = {
    "sim.launch": [],
    "collect.launch": ["out:=/tmp/ssosil_launch_params"],
    "teleop.launch": [],
    "eval.launch": ["dataset:=/tmp/ssosil_launch_params"],
    "policy.launch": ["checkpoint:=/tmp/ssosil_launch_params"],
    "robot_standin.launch": ["teleop:=expert"],
}


def sim_params(launch, *args):
    out = subprocess.run(["roslaunch", "--dump-params", "ssosil", launch, *args],
                         capture_output=True, text=True, check=True).stdout
    params = yaml.safe_load(out)
    found = {k.rsplit("/", 1)[1]: v for k, v in params.items()
             if k.rsplit("/", 2)[-2] == "sim_node"}
    assert found, f"{launch} sets no sim_node parameter: {sorted(params)}"
    return found


def sim_yaml():
    with open(SIM_YAML) as f:
        return yaml.safe_load(f)


def test_sim_launch_without_arguments_is_sim_yaml():
    params = sim_params("sim.launch")
    for key, value in sim_yaml().items():
        assert params[key] == value, key


def test_every_launch_leaves_the_sim_defaults_to_sim_yaml():
    defaults = sim_yaml()
    for launch, args in LAUNCHES.items():
        params = sim_params(launch, *args)
        for key in ("success_hold_steps", "rate", "initial_seed", "max_steps"):
            assert params[key] == defaults[key], (launch, key)


def test_an_argument_given_overrides_sim_yaml():
    params = sim_params("sim.launch", "rate:=20", "mode:=free_running", "initial_task:=3")
    assert (params["rate"], params["mode"], params["initial_task"]) == (20, "free_running", 3)
    for launch, args in LAUNCHES.items():
        if launch in ("robot_standin.launch", "policy.launch"):
            continue  # no success rule argument: the robot stand-in and the policy take the sim's
        assert sim_params(launch, *args, "success_hold_steps:=5")["success_hold_steps"] == 5, launch


def test_eval_runs_every_episode_to_the_step_limit():
    assert sim_params("eval.launch", *LAUNCHES["eval.launch"])["end_on_success"] is False
    assert sim_params("collect.launch", *LAUNCHES["collect.launch"])["end_on_success"] is True
