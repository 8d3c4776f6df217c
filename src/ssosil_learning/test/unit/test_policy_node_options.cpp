// policy_node's camera-mode parameters: each wrong value is refused naming its parameter.
#include <gtest/gtest.h>

#include <string>

#include "ssosil_learning/ros_glue/policy_params.h"

namespace ssosil_learning {
namespace {

std::string refusal(const PolicyNodeOptions& o) {
  try {
    o.validate();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

PolicyNodeOptions cameraOptions() {
  PolicyNodeOptions o;
  o.camera_topic = "/camera/image_raw";
  return o;
}

TEST(PolicyNodeOptions, CameraModeDefaultsAreValid) {
  EXPECT_EQ(refusal(cameraOptions()), "");
  PolicyNodeOptions o = cameraOptions();
  o.image_transport = "compressed";
  o.rate = 10.0;
  EXPECT_EQ(refusal(o), "");
}

TEST(PolicyNodeOptions, UnknownTransportIsNamed) {
  PolicyNodeOptions o = cameraOptions();
  o.image_transport = "theora";
  const std::string why = refusal(o);
  EXPECT_NE(why.find("~image_transport"), std::string::npos) << why;
  EXPECT_NE(why.find("theora"), std::string::npos) << why;
}

TEST(PolicyNodeOptions, RateTimeoutAndEpisodesAreChecked) {
  PolicyNodeOptions o = cameraOptions();
  o.rate = -1.0;
  EXPECT_NE(refusal(o).find("~rate"), std::string::npos);
  o = cameraOptions();
  o.frame_timeout = 0.0;
  EXPECT_NE(refusal(o).find("~frame_timeout"), std::string::npos);
  o = cameraOptions();
  o.episodes = 3;  // a robot has no resets: an episode runs from start to stop
  EXPECT_NE(refusal(o).find("~episodes"), std::string::npos);
}

}  // namespace
}  // namespace ssosil_learning
