// teleop_node: drive the sim from the keyboard, through the same <sim_ns>/action topic the
// expert and the policy use, in the sim's lockstep mode: every action answers the
// observation of its EpisodeStatus (observation_seq = its step, stamp = its stamp).
// Pointmass: one action per observation at ~rate Hz, the force of the keys held; pinpad:
// one move per key press. r starts a new episode, q quits.
#include <memory>
#include <string>

#include <ros/ros.h>
#include <ssosil_msgs/Reset.h>

#include "ros_glue/key_source.h"
#include "ros_glue/params.h"
#include "ros_glue/teleop_sim.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/scene_spec.h"
#include "ssosil_sim/teleop_session.h"

namespace ssosil_sim {

using teleop::Key;

class TeleopNode {
 public:
  TeleopNode(ros::NodeHandle& nh, const TeleopOptions& options)
      : options_(options),
        sim_(ros::NodeHandle(nh, options.sim_ns),
             [this](const ssosil_msgs::EpisodeStatus& s) { onStatus(s); }),
        scene_(options.env == "scene" ? loadSceneSpec(options.scene) : SceneSpec()),
        env_name_(options.env == "scene" ? scene_.name : options.env),
        session_(teleop::TeleopMapping(teleop::KeyBindings::forEnv(options.env, scene_),
                                       options.hold_seconds, options.force)),
        next_seed_(static_cast<std::uint32_t>(options.seed)) {
    keys_ = std::make_unique<KeySource>(nh, options_.key_source, [this](Key k) { handleKey(k); });
  }

  // Waits for the sim (and the recorder) and starts the first episode; throws ConfigError
  // when that cannot be done (no sim, a task the sim does not know).
  void start() {
    sim_.waitUntilReady(env_name_, options_.wait_for_recorder);
    std::string error;
    if (!startEpisode(&error))
      throw ConfigError("~task " + std::to_string(options_.task) + ": " + error);
    act_timer_ = sim_.handle().createWallTimer(ros::WallDuration(1.0 / options_.rate),
                                               [this](const ros::WallTimerEvent&) { act(); });
  }

  int exitCode() const { return exit_code_; }

 private:
  static double now() { return ros::SteadyTime::now().toSec(); }

  bool startEpisode(std::string* error) {
    ssosil_msgs::Reset::Response reset;
    if (!sim_.reset(options_.task, next_seed_, &reset, error)) return false;
    episode_ = reset.episode;
    session_.startEpisode(episode_);
    ROS_INFO("teleop: %s episode %lu, task %d '%s', seed %u. %s", env_name_.c_str(),
             static_cast<unsigned long>(episode_), options_.task, reset.task_name.c_str(),
             next_seed_, session_.helpLine(options_.env).c_str());
    ++next_seed_;
    return true;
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

  void onStatus(const ssosil_msgs::EpisodeStatus& msg) {
    if (msg.env != env_name_) {
      ROS_FATAL("teleop_node: ~env is %s but the sim in %s runs %s", env_name_.c_str(),
                sim_.handle().getNamespace().c_str(), msg.env.c_str());
      exit_code_ = 1;
      ros::shutdown();
      return;
    }
    const auto result =
        session_.observe({msg.episode, msg.step, msg.done != 0, msg.header.stamp.toNSec()});
    if (result == teleop::TeleopSession::StatusResult::ENDED) {
      ROS_INFO("teleop: episode %lu over after %u steps: %s. r: next episode (seed %u), q: quit",
               static_cast<unsigned long>(episode_), msg.step, msg.success ? "SUCCESS" : "failure",
               next_seed_);
      return;
    }
    // Pinpad moves queued while the sim stepped are taken one per observation.
    if (result == teleop::TeleopSession::StatusResult::ONGOING && session_.discrete()) act();
  }

  // Answers the current observation once, if there is one and an action for it.
  void act() {
    // An action published before the sim's subscription is up would be lost and, in
    // lockstep, stall the episode; the timer tries again.
    if (!sim_.connected()) return;
    if (const auto answer = session_.next(now())) sim_.send(*answer);
  }

  TeleopOptions options_;
  TeleopSim sim_;
  SceneSpec scene_;       // env scene: its task file; empty for the built-ins
  std::string env_name_;  // what the sim must run: pointmass, pinpad or the scene's name
  teleop::TeleopSession session_;
  std::unique_ptr<KeySource> keys_;
  std::uint32_t next_seed_;
  std::uint64_t episode_ = 0;
  int exit_code_ = 0;

  ros::WallTimer act_timer_;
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
