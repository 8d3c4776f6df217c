// config/sim.yaml, where the launch files take the sim's defaults from, holds the nodes'
// built-in defaults: a sim_node started without the file (rosrun) behaves as one launched.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "ros_glue/params.h"
#include "ssosil_sim/env_config.h"

namespace ssosil_sim {
namespace {

TEST(SimYaml, HoldsTheBuiltInDefaultsAndNothingElse) {
  const YAML::Node yaml = YAML::LoadFile(SSOSIL_SIM_SOURCE_DIR "/config/sim.yaml");
  const EnvConfig env;
  const SimNodeOptions node;
  std::set<std::string> checked;
  auto expect = [&](const std::string& key, auto value) {
    ASSERT_TRUE(yaml[key]) << "sim.yaml lacks " << key;
    EXPECT_EQ(yaml[key].as<decltype(value)>(), value) << key;
    checked.insert(key);
  };
  expect("mode", node.mode);
  expect("rate", node.rate);
  expect("initial_task", node.initial_task);
  expect("initial_seed", node.initial_seed);
  expect("world_frame", node.world_frame);
  expect("agent_frame", node.agent_frame);
  expect("camera_frame", node.camera_frame);
  expect("image_size", env.image_size);
  expect("max_steps", env.max_steps);
  expect("success_hold_steps", env.success_hold_steps);
  expect("end_on_success", env.end_on_success);
  expect("frame_skip", env.frame_skip);
  expect("shadows", env.shadows);
  expect("render_backend", env.render_backend);
  expect("pinpad_max_steps", env.pinpad_max_steps);
  for (const auto& kv : yaml)
    EXPECT_TRUE(checked.count(kv.first.as<std::string>()))
        << "sim.yaml's " << kv.first.as<std::string>() << " is no sim_node parameter";
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
