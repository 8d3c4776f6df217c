// The rviz config (rviz/ssosil.rviz) is valid YAML and shows what the sim publishes: the
// camera image, the tf frames and the scene markers, in the sim's world frame. rviz itself
// is not started (CI has no display).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace {

YAML::Node loadConfig() { return YAML::LoadFile(SSOSIL_RVIZ_CONFIG); }

// The displays of one rviz class ("rviz/Image", ...).
std::vector<YAML::Node> displaysOf(const YAML::Node& config, const std::string& cls) {
  std::vector<YAML::Node> found;
  for (const YAML::Node& d : config["Visualization Manager"]["Displays"])
    if (d["Class"] && d["Class"].as<std::string>() == cls) found.push_back(d);
  return found;
}

TEST(RvizConfig, Parses) {
  YAML::Node config;
  ASSERT_NO_THROW(config = loadConfig()) << SSOSIL_RVIZ_CONFIG;
  ASSERT_TRUE(config.IsMap());
  ASSERT_TRUE(config["Visualization Manager"].IsMap());
  ASSERT_TRUE(config["Visualization Manager"]["Displays"].IsSequence());
}

TEST(RvizConfig, FixedFrameIsTheSimsWorldFrame) {
  const YAML::Node config = loadConfig();
  // config/sim.yaml: world_frame: world.
  EXPECT_EQ(config["Visualization Manager"]["Global Options"]["Fixed Frame"].as<std::string>(),
            "world");
}

TEST(RvizConfig, ShowsTheCameraImage) {
  const auto images = displaysOf(loadConfig(), "rviz/Image");
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images[0]["Image Topic"].as<std::string>(), "/sim/image");
  EXPECT_TRUE(images[0]["Enabled"].as<bool>());
}

TEST(RvizConfig, ShowsTheTfFrames) {
  const auto tf = displaysOf(loadConfig(), "rviz/TF");
  ASSERT_EQ(tf.size(), 1u);
  EXPECT_TRUE(tf[0]["Enabled"].as<bool>());
  EXPECT_TRUE(tf[0]["Frames"]["All Enabled"].as<bool>());
}

TEST(RvizConfig, ShowsTheSceneMarkers) {
  const auto markers = displaysOf(loadConfig(), "rviz/MarkerArray");
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_EQ(markers[0]["Marker Topic"].as<std::string>(), "/sim/markers");
  EXPECT_TRUE(markers[0]["Enabled"].as<bool>());
}

TEST(RvizConfig, ViewsForBothEnvironments) {
  const YAML::Node views = loadConfig()["Visualization Manager"]["Views"];
  ASSERT_TRUE(views["Current"].IsMap());
  std::vector<std::string> names;
  for (const YAML::Node& v : views["Saved"]) names.push_back(v["Name"].as<std::string>());
  EXPECT_EQ(names, (std::vector<std::string>{"pinpad", "pointmass"}));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
