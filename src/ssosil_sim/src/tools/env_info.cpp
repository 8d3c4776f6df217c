// What an environment is, as the sim runs it: its name, its tasks in id order, its action,
// image, step limit, success rule and demonstrators (collect.launch demonstrator:=), printed
// as YAML. Lets scripts (the experiment runner) ask the env instead of writing down its task
// count.
//
//   env_info --env pointmass|pinpad | --scene TASK_FILE
//
// Exit status 1 with the env's message for an unknown env or a bad task file.

#include <exception>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>
#include <CLI/CLI.hpp>

#include "ssosil_sim/demonstrator.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"

int main(int argc, char** argv) {
  CLI::App app{"Prints an environment's description (tasks, action, image, step limit) as YAML.",
               "env_info"};
  ssosil_sim::EnvConfig config;
  config.env.clear();
  app.add_option("--env", config.env, "pointmass, pinpad or scene (--scene alone is enough)");
  app.add_option("--scene", config.scene, "env scene: the task file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (config.env.empty() && !config.scene.empty()) config.env = "scene";
    if (config.env.empty()) throw std::invalid_argument("--env or --scene is required");
    const std::unique_ptr<ssosil_sim::Env> env = ssosil_sim::makeEnv(config);
    YAML::Emitter out;
    out.SetDoublePrecision(9);  // 0.1, not 0.10000000000000001
    out << YAML::BeginMap;
    out << YAML::Key << "env" << YAML::Value << env->name();
    out << YAML::Key << "tasks" << YAML::Value << YAML::BeginSeq;
    for (int t = 0; t < env->numTasks(); ++t) out << env->taskName(t);
    out << YAML::EndSeq;
    out << YAML::Key << "action" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value
        << (env->actionType() == ssosil_sim::ActionType::Discrete ? "discrete" : "continuous");
    out << YAML::Key << "dim" << YAML::Value << env->actionDim() << YAML::EndMap;
    out << YAML::Key << "image" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "width" << YAML::Value << env->imageWidth();
    out << YAML::Key << "height" << YAML::Value << env->imageHeight() << YAML::EndMap;
    out << YAML::Key << "max_steps" << YAML::Value << env->maxSteps();
    out << YAML::Key << "step_seconds" << YAML::Value << env->stepSeconds();
    out << YAML::Key << "success" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "radius" << YAML::Value << env->successRadius();
    out << YAML::Key << "hold_steps" << YAML::Value << env->successHoldSteps() << YAML::EndMap;
    out << YAML::Key << "demonstrators" << YAML::Value << YAML::Flow
        << ssosil_sim::demonstratorNames(env->name());
    out << YAML::EndMap;
    std::cout << out.c_str() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "env_info: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
