#pragma once

// Reads demo bags with rosbag's storage API, for the dataset and for a demo bag given at run
// time (the policy runner). Rosbag and the message types stay in the .cpp: this header
// declares rosbag::Bag only.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/util/errors.h"

namespace rosbag {
class Bag;
}

namespace ssosil_learning {
namespace detail {

// Topics to read from a bag that our recorder did not write (stock `rosbag record`, a
// camera bag); empty: found by type (see BagTopics).
struct TopicChoice {
  std::string image;   // sensor_msgs/Image or sensor_msgs/CompressedImage
  std::string action;  // ssosil_msgs/Action
  // A robot's commands instead of ssosil_msgs/Action: read from command->topic, of its
  // type, and turned into actions by the robot file's mapping (action is then ignored).
  std::optional<CommandMapping> command;
};

// Where a bag holds its episode. Our recorder's bags (an /episode_info topic) use the demo-bag
// format's fixed topics (ssosil_demo_bag/format.h). Any other bag: the image topic is the one
// chosen or the bag's only Image/CompressedImage topic; the action topic the one chosen, the only
// ssosil_msgs/Action topic, or of several the one named .../action_applied (what the sim applied);
// the status topic its only ssosil_msgs/EpisodeStatus topic. Action and status are optional.
struct BagTopics {
  bool recorder = false;  // written by our recorder
  std::string image;
  bool compressed = false;
  std::string action;        // "": none
  bool command = false;      // action holds a robot's commands (TopicChoice::command)
  std::string status;        // "": none
  std::string text() const;  // "/sim/image, /sim/action, /sim/status"
};

// Message counts from the bag index alone: opening a bag reads its header and index, not
// its (compressed) chunks, so this is cheap enough to run over every bag before loading.
struct BagCounts {
  BagTopics topics;
  std::size_t images = 0;
  std::size_t actions = 0;
  std::size_t infos = 0;
};

// The fields of ssosil_msgs/EpisodeInfo, without the message type.
constexpr std::int32_t EARLIER_RULE = -1;

struct EpisodeInfoFields {
  std::string env;
  int task_id = -1;
  std::string task_name;
  std::uint32_t seed = 0;
  bool success = false;
  std::uint32_t steps = 0;
  std::uint32_t image_width = 0;
  std::uint32_t image_height = 0;
  std::string source;
  std::uint32_t max_steps = 0;  // the success rule the episode ran under (0: not recorded)
  // Pointmass: consecutive steps on the target; 0 for pinpad; EARLIER_RULE for a bag
  // recorded before the rule was recorded (it ended on the target at the step limit).
  std::int32_t success_hold_steps = 0;
  // "xxh3-128:..." of the recorded frames and actions; "" for a bag recorded before the
  // digest was recorded (read unverified).
  std::string content_digest;
  // A bag not written by our recorder: the topics read ("" for ours). Its info comes from
  // its EpisodeStatus topic where it has one (else env "" or inferred from the actions, task
  // -1), source is "rosbag record".
  std::string topics;
};

// Source of a bag read without episode info.
constexpr const char* FOREIGN_SOURCE = "rosbag record";

// What one episode bag must agree with: the dataset's first valid bag, once there is one.
// A readable, valid bag that does not match the dataset's first bag (env, image size or
// action type): a second dataset in the directory rather than a broken bag, so skipping
// broken bags never skips it.
class DatasetMismatch : public DataError {
 public:
  using DataError::DataError;
};

struct EpisodeExpectation {
  bool known = false;
  std::string env;
  std::string first_file;  // named in mismatch messages
  int width = 0;
  int height = 0;
  int action_dim = 0;
  bool discrete = false;
};

struct EpisodeContents {
  EpisodeInfoFields info;
  int width = 0;
  int height = 0;
  int num_images = 0;
  int num_actions = 0;
  int action_dim = 0;
  bool discrete = false;
  std::vector<float> actions;  // num_actions * action_dim
  bool verified = false;       // the info's content digest matched what was read
};

// Where frame t of an episode goes (frame_bytes = width * height * 3, checked against the
// expectation before the call); nullptr: validate the frame but keep nothing. May throw
// DataError (e.g. more frames than the slot holds).
using FrameDest = std::function<std::uint8_t*(std::size_t t, std::size_t frame_bytes)>;

// Reads demo bags one after another through a single rosbag::Bag. Constructing and
// destroying a rosbag::Bag loads and unloads its encryptor plugin (pluginlib: a package
// scan, dlopen, dlclose), which costs milliseconds, far more than reading a small bag;
// reopening one Bag object pays that once. Not thread-safe; use one reader per thread.
//
// Every method throws DataError carrying the problem (no file name: the caller adds it)
// and rosbag::BagException / ros::Exception for unreadable data (truncated, not a bag).
class BagReader {
 public:
  BagReader();
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  // Message counts from the index alone, and the topics they count.
  BagCounts countMessages(const std::string& path, const TopicChoice& choice = {});

  // Only the episode info (for a bag without one, what its topics tell: reads the episode).
  EpisodeInfoFields readEpisodeInfo(const std::string& path, const TopicChoice& choice = {});

  // Reads and validates one episode, copying each frame (rgb8 HWC; bgr8, rgba8, bgra8 and
  // compressed frames converted) straight from rosbag's chunk buffer to `dest`. A bag
  // without actions is an error unless !require_actions (a demo to condition on: its
  // actions are then empty). On a throw `dest` may have received part of the episode.
  EpisodeContents readEpisode(const std::string& path, const EpisodeExpectation& expect,
                              const FrameDest& dest, const TopicChoice& choice = {},
                              bool require_actions = true);

 private:
  // Checks the file's records (and, when `body` reads messages, its chunks and index),
  // opens `path` on bag_ and runs `body`; closes afterwards. After a failure bag_ is
  // replaced, since a Bag that threw mid-open is not known to be reusable.
  template <typename F>
  auto withBag(const std::string& path, bool messages, F&& body) -> decltype(body());

  std::unique_ptr<rosbag::Bag> bag_;
};

}  // namespace detail
}  // namespace ssosil_learning
