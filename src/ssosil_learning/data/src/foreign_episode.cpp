#include "foreign_episode.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <rosbag/view.h>
#include <sensor_msgs/CompressedImage.h>
#include <ssosil_demo_bag/bounded_message.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <std_msgs/Float64MultiArray.h>

#include "bag_messages.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace detail {
namespace {

using ssosil_demo_bag::instantiateBounded;

// The slot values of one recorded command of the robot file's type.
std::vector<double> commandSlots(const rosbag::MessageInstance& m, const CommandMapping& c,
                                 int index) {
  auto twist = [](const geometry_msgs::Twist& t) {
    return std::vector<double>{t.linear.x,  t.linear.y,  t.linear.z,
                               t.angular.x, t.angular.y, t.angular.z};
  };
  auto refuse = [&] { return DataError(m.getTopic() + " is " + m.getDataType()); };
  if (c.type == CommandType::Twist) {
    auto t = instantiateBounded<geometry_msgs::Twist>(m);
    if (!t) throw refuse();
    return twist(*t);
  }
  if (c.type == CommandType::TwistStamped) {
    auto t = instantiateBounded<geometry_msgs::TwistStamped>(m);
    if (!t) throw refuse();
    return twist(t->twist);
  }
  auto a = instantiateBounded<std_msgs::Float64MultiArray>(m);
  if (!a) throw refuse();
  if (static_cast<int>(a->data.size()) != c.slots)
    throw DataError(m.getTopic() + " command " + std::to_string(index) + " has " +
                    std::to_string(a->data.size()) + " values, the robot file says size " +
                    std::to_string(c.slots));
  return a->data;
}

// The times commands are paired by, one per frame: when it was taken (its header stamp),
// so that a command the bag received before the frame it answers (two connections to the
// recorder, no order between them) still pairs with that frame. Stamps count only where
// they agree with the bag's clock: set, in order, none after its frame's receipt, and the
// median frame received within 0.5 s of its stamp (a latched frame may be older);
// otherwise (unset stamps, another host's clock) the bag's receive times.
std::vector<ros::Time> framePairingTimes(rosbag::Bag& bag, const BagTopics& topics) {
  std::vector<ros::Time> received, stamps;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.image))) {
    received.push_back(m.getTime());
    if (topics.compressed) {
      if (auto img = instantiateBounded<sensor_msgs::CompressedImage>(m))
        stamps.push_back(img->header.stamp);
    } else if (auto img = m.instantiate<ImageView>()) {
      stamps.push_back(img->stamp);
    }
  }
  if (received.empty()) throw DataError("no frames on " + topics.image);
  if (stamps.size() != received.size()) return received;  // unreadable: readFrame says why
  std::vector<double> lags;
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    lags.push_back((received[i] - stamps[i]).toSec());
    if (stamps[i].isZero() || lags.back() < -0.01 || (i > 0 && stamps[i] < stamps[i - 1]))
      return received;
  }
  std::nth_element(lags.begin(), lags.begin() + lags.size() / 2, lags.end());
  return lags[lags.size() / 2] <= 0.5 ? stamps : received;
}

// One episode whose actions are a robot's commands (see TopicChoice::command). Commands
// carry no observation stamp, so they are paired by time: each command with the latest
// frame taken before the bag received it (framePairingTimes); of several, the last counts
// (what the robot executed when the next frame came); a frame with none keeps the one before
// (a robot executes its last command until told otherwise). The episode runs from the first frame
// with a command to the frame after the last one; frames before and after are left out.
EpisodeContents readCommandEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const CommandMapping& mapping, const EpisodeExpectation& expect,
                                   const FrameDest& dest) {
  EpisodeContents out;
  out.info.source = FOREIGN_SOURCE;
  out.info.topics = topics.text();
  const std::vector<ros::Time> frame_times = framePairingTimes(bag, topics);
  std::vector<std::optional<std::vector<float>>> command_of(frame_times.size());
  int index = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.action))) {
    std::string error;
    const auto action = mapping.toAction(commandSlots(m, mapping, index), &error);
    if (!action)
      throw DataError(topics.action + " command " + std::to_string(index) + ": " + error);
    ++index;
    const auto after = std::upper_bound(frame_times.begin(), frame_times.end(), m.getTime());
    if (after != frame_times.begin()) command_of[after - frame_times.begin() - 1] = *action;
  }
  std::size_t first = 0;
  while (first < command_of.size() && !command_of[first]) ++first;
  if (first == command_of.size())
    throw DataError(index == 0
                        ? "no commands on " + topics.action
                        : "no command on " + topics.action + " after a frame on " + topics.image +
                              " (paired by the frames' stamps or the time "
                              "the bag received them)");
  std::size_t last = command_of.size() - 1;
  while (!command_of[last]) --last;
  // The frame the last command led to; a bag that ends first loses that command.
  const std::size_t end = std::min(last + 1, frame_times.size() - 1);

  std::map<std::uint64_t, ssosil_msgs::EpisodeStatus::ConstPtr> statuses;
  if (!topics.status.empty())
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.status)))
      if (auto st = instantiateBounded<ssosil_msgs::EpisodeStatus>(m))
        statuses[st->header.stamp.toNSec()] = st;
  ssosil_msgs::EpisodeStatus::ConstPtr status;
  const std::vector<float>* held = nullptr;
  std::size_t i = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.image))) {
    if (i < first || i > end) {
      ++i;
      continue;
    }
    const FrameRead f = readFrame(m, topics.compressed, static_cast<int>(i));
    const auto st = statuses.find(f.stamp.toNSec());
    if (st != statuses.end()) {
      if (status && st->second->episode != status->episode)
        throw DataError("frames of episodes " + std::to_string(status->episode) + " and " +
                        std::to_string(st->second->episode) + " (by " + topics.status +
                        "): record one episode per bag");
      status = st->second;
    }
    checkFrameSize(out, f, expect);
    const std::size_t frame_bytes = static_cast<std::size_t>(f.width) * f.height * 3;
    if (std::uint8_t* to = dest(static_cast<std::size_t>(out.num_images), frame_bytes))
      copyRgb(f, to);
    ++out.num_images;
    if (i < end) {
      if (command_of[i]) held = &*command_of[i];
      ActionRead a;
      a.discrete = mapping.discrete();
      a.dim = mapping.actionDim();
      a.values = *held;
      appendAction(out, a);
    }
    ++i;
  }
  if (out.num_actions == 0)
    throw DataError("empty episode (" + std::to_string(out.num_images) +
                    " frame(s): the only command came after the last frame)");
  EpisodeInfoFields& info = out.info;
  info.steps = static_cast<std::uint32_t>(out.num_actions);
  info.image_width = static_cast<std::uint32_t>(out.width);
  info.image_height = static_cast<std::uint32_t>(out.height);
  if (status) {
    takeStatus(info, *status);
  } else {
    info.env = out.discrete ? "pinpad" : "pointmass";
  }
  checkEpisode(out, expect);
  return out;
}

}  // namespace

EpisodeContents readForeignEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const EpisodeExpectation& expect, const FrameDest& dest,
                                   bool require_actions, const TopicChoice& choice) {
  if (topics.command) return readCommandEpisode(bag, topics, *choice.command, expect, dest);
  if (topics.action.empty() && require_actions)
    throw DataError("no ssosil_msgs/Action topic (topics read: " + topics.text() +
                    "): a bag without actions can condition a policy but is no training demo");
  EpisodeContents out;
  out.info.source = FOREIGN_SOURCE;
  out.info.topics = topics.text();

  std::map<std::uint64_t, ActionRead> answers;  // by the stamp of the frame answered
  if (!topics.action.empty()) {
    int index = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.action))) {
      auto act = instantiateBounded<ssosil_msgs::Action>(m);
      if (!act) throw DataError(topics.action + " is " + m.getDataType());
      ActionRead a = readAction(*act, index++);
      // The first answer counts: a repeated one (an action sent again) was not applied.
      answers.emplace(act->header.stamp.toNSec(), std::move(a));
    }
  }
  std::map<std::uint64_t, ssosil_msgs::EpisodeStatus::ConstPtr> statuses;
  if (!topics.status.empty())
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.status)))
      if (auto st = instantiateBounded<ssosil_msgs::EpisodeStatus>(m))
        statuses[st->header.stamp.toNSec()] = st;  // the latest status of an observation
  auto statusOf = [&](const ros::Time& stamp) -> ssosil_msgs::EpisodeStatus::ConstPtr {
    const auto it = statuses.find(stamp.toNSec());
    return it == statuses.end() ? nullptr : it->second;
  };
  // Without actions, the demo is the bag's last episode (by status).
  const bool by_answers = !answers.empty();
  const std::uint64_t last_episode = statuses.empty() ? 0 : statuses.rbegin()->second->episode;

  enum class Phase { Before, In, After } phase = by_answers ? Phase::Before : Phase::In;
  ssosil_msgs::EpisodeStatus::ConstPtr status;  // of the last frame kept that has one
  bool last_answered = false;
  int index = -1;
  int last_kept = -1;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.image))) {
    ++index;
    const FrameRead f = readFrame(m, topics.compressed, index);
    const auto answer = answers.find(f.stamp.toNSec());
    const bool answered = answer != answers.end();
    const auto st = statusOf(f.stamp);
    // Left out: frames of an earlier episode, and frames before the first answered one
    // (e.g. a latched frame of an earlier state).
    if (!by_answers && st && st->episode != last_episode) continue;
    if (phase == Phase::Before && !answered) continue;
    if (phase == Phase::After) {
      if (answered)
        throw DataError("image " + std::to_string(index) + " is answered by an action, image " +
                        std::to_string(last_kept) +
                        " before it was not (lost actions, or more than one episode: record "
                        "one episode per bag)");
      continue;
    }
    phase = Phase::In;
    if (st && status && st->episode != status->episode)
      throw DataError("frames of episodes " + std::to_string(status->episode) + " and " +
                      std::to_string(st->episode) + " (by " + topics.status +
                      "): record one episode per bag");
    if (st) status = st;
    checkFrameSize(out, f, expect);
    const std::size_t frame_bytes = static_cast<std::size_t>(f.width) * f.height * 3;
    if (std::uint8_t* to = dest(static_cast<std::size_t>(out.num_images), frame_bytes))
      copyRgb(f, to);
    ++out.num_images;
    last_answered = answered;
    last_kept = index;
    if (by_answers && !answered) {
      phase = Phase::After;  // the episode's last observation
      continue;
    }
    if (by_answers) appendAction(out, answer->second);
  }
  if (last_answered && out.num_actions > 0) {
    // The bag ends before the observation the last action led to: that action is no step.
    --out.num_actions;
    out.actions.resize(out.actions.size() - static_cast<std::size_t>(out.action_dim));
  }
  if (out.num_images == 0)
    throw DataError(index < 0 ? "no frames on " + topics.image
                              : "no frame on " + topics.image + " is answered by an action on " +
                                    topics.action + " (matched by header stamp)");
  if (require_actions && out.num_actions == 0)
    throw DataError("empty episode (" + std::to_string(out.num_images) +
                    " frame(s), no action answering one)");

  EpisodeInfoFields& info = out.info;
  info.steps = static_cast<std::uint32_t>(by_answers ? out.num_actions : out.num_images - 1);
  info.image_width = static_cast<std::uint32_t>(out.width);
  info.image_height = static_cast<std::uint32_t>(out.height);
  if (status) {
    takeStatus(info, *status);
  } else if (out.num_actions > 0) {
    // Only the benchmark envs are known, one by each action type.
    info.env = out.discrete ? "pinpad" : "pointmass";
  }
  checkEpisode(out, expect);
  return out;
}

}  // namespace detail
}  // namespace ssosil_learning
