#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <ssosil_testing/fuzz.h>

#include "fuzz_targets.h"
#include "ssosil_learning/data/bag_reader.h"
#include "ssosil_learning/data/robot_config.h"

namespace ssosil_learning {
namespace fuzz {
namespace {

void check(bool ok, const std::string& promise) {
  if (!ok) throw std::logic_error("bag reader: " + promise);
}

// The layouts a bag is read as: found by type (ours or any other writer's), and a robot's
// camera and geometry_msgs/Twist commands.
const std::vector<detail::TopicChoice>& choices() {
  static const std::vector<detail::TopicChoice> all = [] {
    detail::TopicChoice robot;
    robot.image = "/camera/image_raw";
    robot.command = robotConfigFromYaml(
                        "image_topic: /camera/image_raw\n"
                        "command:\n"
                        "  type: geometry_msgs/Twist\n"
                        "  topic: /cmd_vel\n"
                        "  dimensions: [{field: linear.x, scale: 0.5}, {field: linear.y, "
                        "scale: 0.5}]\n")
                        .command;
    return std::vector<detail::TopicChoice>{detail::TopicChoice{}, robot};
  }();
  return all;
}

void readEpisodeChecked(detail::BagReader& reader, const std::string& path,
                        const detail::TopicChoice& choice, bool require_actions) {
  // Each frame goes to a slot of exactly its size, so a write past it is a heap overflow.
  std::unique_ptr<std::uint8_t[]> slot;
  std::size_t frames = 0;
  std::size_t slot_bytes = 0;
  const detail::FrameDest dest = [&](std::size_t t, std::size_t frame_bytes) {
    check(t == frames, "frames delivered in order");
    ++frames;
    slot_bytes = frame_bytes;
    slot.reset(new std::uint8_t[frame_bytes]);
    return slot.get();
  };
  detail::EpisodeContents episode;
  try {
    episode = reader.readEpisode(path, detail::EpisodeExpectation{}, dest, choice, require_actions);
  } catch (const std::exception&) {
    return;  // the dataset names the bag and its problem, and goes on
  }
  check(episode.width > 0 && episode.height > 0, "an accepted episode has a frame size");
  check(slot_bytes == static_cast<std::size_t>(episode.width) * episode.height * 3,
        "frames are width x height rgb8");
  check(frames == static_cast<std::size_t>(episode.num_images), "every frame is delivered");
  check(episode.num_actions <= episode.num_images, "no more actions than frames");
  check(!require_actions || episode.num_actions > 0, "a demo to train on has actions");
  check(episode.actions.size() == static_cast<std::size_t>(episode.num_actions) *
                                      static_cast<std::size_t>(episode.action_dim),
        "one action of action_dim values per step");
  for (const float a : episode.actions) check(std::isfinite(a), "actions are finite");
  if (episode.discrete)
    for (const float a : episode.actions)
      check(a >= 0 && a == std::floor(a), "discrete actions are indices");
  check(!episode.verified || !episode.info.content_digest.empty(),
        "verified only against a digest");
}

}  // namespace

int bagReader(const std::uint8_t* data, std::size_t size) {
  static const std::string path = ssosil_testing::fuzzInputPath(".bag");
  static detail::BagReader reader;  // one reader for many bags, as the dataset uses it
  ssosil_testing::writeFuzzInput(path, data, size);
  for (const detail::TopicChoice& choice : choices()) {
    try {
      reader.countMessages(path, choice);
    } catch (const std::exception&) {
    }
    try {
      reader.readEpisodeInfo(path, choice);
    } catch (const std::exception&) {
    }
    readEpisodeChecked(reader, path, choice, true);
    readEpisodeChecked(reader, path, choice, false);
  }
  return 0;
}

}  // namespace fuzz
}  // namespace ssosil_learning

SSOSIL_FUZZ_ENTRY(ssosil_learning::fuzz::bagReader)
