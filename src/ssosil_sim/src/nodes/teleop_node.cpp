// teleop_node: drive the sim from the keyboard, through the same <sim_ns>/action topic the
// expert and the policy use, in the sim's lockstep mode: every action answers the
// observation of its EpisodeStatus (observation_seq = its step, stamp = its stamp).
// Pointmass: one action per observation at ~rate Hz, the force of the keys held; pinpad:
// one move per key press. r starts a new episode, q quits.
#include <memory>
#include <optional>
#include <string>

#include <ros/ros.h>
#include <ros/topic.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/RecorderReady.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/reset_client.h>
#include <std_msgs/String.h>

#include "ros_glue/conversions.h"
#include "ros_glue/params.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/scene_spec.h"
#include "ssosil_sim/teleop_keys.h"
#include "ssosil_sim/teleop_mapping.h"
#include "ssosil_sim/teleop_session.h"
#include "teleop/terminal_input.h"

namespace ssosil_sim {

using teleop::Key;

class TeleopNode {
 public:
  TeleopNode(ros::NodeHandle& nh, const TeleopOptions& options)
      : options_(options),
        sim_(nh, options.sim_ns),
        scene_(options.env == "scene" ? loadSceneSpec(options.scene) : SceneSpec()),
        env_name_(options.env == "scene" ? scene_.name : options.env),
        session_(teleop::TeleopMapping(teleop::KeyBindings::forEnv(options.env, scene_),
                                       options.hold_seconds, options.force)),
        next_seed_(static_cast<std::uint32_t>(options.seed)) {
    if (options_.key_source == "topic") {
      keys_sub_ = nh.subscribe("teleop/keys", 100, &TeleopNode::onKeyText, this);
    } else {
      input_ = teleop::TerminalInput::open(options_.key_source);
      ROS_INFO("teleop: reading keys from %s", input_->description().c_str());
      key_timer_ = nh.createWallTimer(ros::WallDuration(0.01), &TeleopNode::onKeyTimer, this);
    }
    action_pub_ = sim_.advertise<ssosil_msgs::Action>("action", 100);
    status_sub_ = sim_.subscribe("status", 100, &TeleopNode::onStatus, this,
                                 ros::TransportHints().tcpNoDelay());
    reset_ = ssosil_msgs::ResetClient(sim_);
  }

  // Waits for the sim (and the recorder) and starts the first episode; throws ConfigError
  // when that cannot be done (no sim, a task the sim does not know).
  void start() {
    if (!reset_.waitForService(30.0))
      throw ConfigError("no reset service at " + reset_.name() + " after 30 s (is the sim up?)");
    // sim_node sets `env` in its namespace before it offers `reset`.
    std::string sim_env;
    if (sim_.getParam("env", sim_env) && sim_env != env_name_)
      throw ConfigError("~env is " + env_name_ + " but the sim in " + sim_.getNamespace() +
                        " runs " + sim_env);
    if (options_.wait_for_recorder && !ros::topic::waitForMessage<ssosil_msgs::RecorderReady>(
                                          "recorder_ready", sim_, ros::Duration(30.0)))
      throw ConfigError("no recorder on " + sim_.resolveName("recorder_ready") + " after 30 s");
    std::string error;
    if (!startEpisode(&error))
      throw ConfigError("~task " + std::to_string(options_.task) + ": " + error);
    act_timer_ =
        sim_.createWallTimer(ros::WallDuration(1.0 / options_.rate), &TeleopNode::onActTimer, this);
  }

  int exitCode() const { return exit_code_; }

 private:
  static double now() { return ros::SteadyTime::now().toSec(); }

  bool startEpisode(std::string* error) {
    ssosil_msgs::Reset srv;
    srv.request.task_id = options_.task;
    srv.request.seed = next_seed_;
    if (!reset_.call(srv, error)) return false;
    episode_ = srv.response.episode;
    session_.startEpisode(episode_);
    ROS_INFO("teleop: %s episode %lu, task %d '%s', seed %u. %s", env_name_.c_str(),
             static_cast<unsigned long>(episode_), options_.task, srv.response.task_name.c_str(),
             next_seed_, session_.helpLine(options_.env).c_str());
    ++next_seed_;
    return true;
  }

  void onKeyText(const std_msgs::String::ConstPtr& msg) {
    try {
      for (Key key : teleop::parseKeyText(msg->data)) handleKey(key);
    } catch (const std::invalid_argument& e) {
      ROS_ERROR("teleop: message '%s' on %s ignored: %s", msg->data.c_str(),
                keys_sub_.getTopic().c_str(), e.what());
    }
  }

  void onKeyTimer(const ros::WallTimerEvent&) {
    std::string bytes;
    const bool open = input_->readAvailable(&bytes);
    for (Key key : decoder_.feed(bytes)) handleKey(key);
    if (!open) {
      ROS_WARN("teleop: %s ended; no more keys (Ctrl-C quits)", input_->description().c_str());
      key_timer_.stop();
    }
  }

  void handleKey(Key key) {
    if (!ros::ok()) return;
    switch (session_.press(key, now())) {
      case teleop::TeleopSession::KeyResult::QUIT:
        ROS_INFO("teleop: quit");
        ros::shutdown();
        return;
      case teleop::TeleopSession::KeyResult::NEW_EPISODE: {
        std::string error;
        if (!startEpisode(&error)) ROS_ERROR("teleop: new episode refused: %s", error.c_str());
        return;
      }
      case teleop::TeleopSession::KeyResult::OVER:
        ROS_INFO_THROTTLE(2.0, "teleop: the episode is over; r starts a new one, q quits");
        return;
      case teleop::TeleopSession::KeyResult::DROPPED:
        ROS_WARN_THROTTLE(1.0, "teleop: %zu moves already waiting; %s dropped",
                          session_.queuedMoves(), teleop::keyName(key).c_str());
        return;
      case teleop::TeleopSession::KeyResult::TAKEN:
        if (session_.discrete()) act();
        return;
    }
  }

  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) {
    if (msg->env != env_name_) {
      ROS_FATAL("teleop_node: ~env is %s but the sim in %s runs %s", env_name_.c_str(),
                sim_.getNamespace().c_str(), msg->env.c_str());
      exit_code_ = 1;
      ros::shutdown();
      return;
    }
    const auto result =
        session_.observe({msg->episode, msg->step, msg->done != 0, msg->header.stamp.toNSec()});
    if (result == teleop::TeleopSession::StatusResult::ENDED) {
      ROS_INFO("teleop: episode %lu over after %u steps: %s. r: next episode (seed %u), q: quit",
               static_cast<unsigned long>(episode_), msg->step,
               msg->success ? "SUCCESS" : "failure", next_seed_);
      return;
    }
    // Pinpad moves queued while the sim stepped are taken one per observation.
    if (result == teleop::TeleopSession::StatusResult::ONGOING && session_.discrete()) act();
  }

  void onActTimer(const ros::WallTimerEvent&) { act(); }

  // Answers the current observation once, if there is one and an action for it.
  void act() {
    // An action published before the sim's subscription is up would be lost and, in
    // lockstep, stall the episode; the timer tries again.
    if (action_pub_.getNumSubscribers() == 0) return;
    const std::optional<teleop::TeleopSession::Answer> answer = session_.next(now());
    if (!answer) return;
    auto msg = boost::make_shared<ssosil_msgs::Action>(toActionMsg(answer->action, answer->step));
    msg->header.stamp.fromNSec(answer->stamp_ns);
    action_pub_.publish(msg);
  }

  TeleopOptions options_;
  ros::NodeHandle sim_;
  SceneSpec scene_;       // env scene: its task file; empty for the built-ins
  std::string env_name_;  // what the sim must run: pointmass, pinpad or the scene's name
  teleop::TeleopSession session_;
  teleop::KeyDecoder decoder_;
  std::unique_ptr<teleop::TerminalInput> input_;
  std::uint32_t next_seed_;
  std::uint64_t episode_ = 0;
  int exit_code_ = 0;

  ros::Publisher action_pub_;
  ros::Subscriber status_sub_, keys_sub_;
  ssosil_msgs::ResetClient reset_;
  ros::WallTimer key_timer_, act_timer_;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "teleop_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_sim::TeleopNode node(nh, ssosil_sim::loadTeleopOptions(pnh));
    node.start();
    ros::spin();
    return node.exitCode();
  } catch (const std::exception& e) {
    ROS_FATAL("teleop_node: %s", e.what());
    return 1;
  }
}
