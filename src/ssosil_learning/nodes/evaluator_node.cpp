// evaluator_node: closed-loop evaluation of a one-shot policy against sim_node (the core:
// policy/evaluator.h, the port: eval_ros_port.h). Per seed, `trials` episodes on training
// tasks and as many on held-out tasks: each is conditioned on a demo never used in training
// (the labels file's validation / held_out sections), resets the sim with a fresh seed and
// runs in lockstep until the episode ends. Writes results.md, summary.csv, trials.csv and
// results.json to ~out, then exits (0 when every episode ran).
//
// The evaluator owns the policy (PolicyRunner) rather than calling policy_node's set_demo:
// one ROS hop less per step, and no set_demo / episode-running hand-shake per trial.
#include <iostream>

#include <ros/ros.h>

#include "ssosil_learning/ros_glue/eval_ros_port.h"
#include "ssosil_learning/ros_glue/policy_params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "evaluator_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  // Callbacks on one spinner thread; the policy runs on this (main) thread.
  ros::AsyncSpinner spinner(1);
  spinner.start();
  try {
    const ssosil_learning::EvalConfig config = ssosil_learning::loadEvalConfig(pnh);
    ssosil_learning::EvalRosPort port(nh, config);
    const ssosil_learning::EvalReport report = ssosil_learning::runEvaluation(config, port);
    std::cout << ssosil_learning::formatMarkdown(report) << std::flush;
    int failed = 0;
    for (const auto& t : report.trials) failed += t.error.empty() ? 0 : 1;
    if (failed > 0) ROS_WARN("evaluator: %d episodes did not run to their end", failed);
    spinner.stop();
    return failed > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    ROS_FATAL("evaluator_node: %s", e.what());
    spinner.stop();
    return 1;
  }
}
