// sim_node: one benchmark environment behind ROS topics and a reset service.
#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/SimState.h>
#include <tf2_ros/transform_broadcaster.h>

#include "ros_glue/conversions.h"
#include "ros_glue/params.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : env_config_(loadEnvConfig(pnh)), options_(loadSimNodeOptions(pnh)), image_transport_(nh) {
    env_ = makeEnv(env_config_);
    nh.param("/use_sim_time", use_sim_time_, false);
    sim_time_ = ros::Time(1.0);  // rosbag needs stamps >= ros::TIME_MIN
    camera_info_ = makeCameraInfo(env_->imageWidth(), env_->imageHeight(), env_->cameraFovyDeg());
    camera_info_.header.frame_id = options_.camera_frame;

    // image_transport offers `image` in every transport whose plugin is installed, beside
    // `camera_info`. Each new subscriber gets the last observation at once, so a node
    // connecting while the sim waits in lockstep still gets it. image_transport cannot latch
    // (it publishes only to transports that have subscribers, so nothing is kept for a later
    // one): the connect callbacks do what latching does for the other topics.
    camera_pub_ = image_transport_.advertiseCamera(
        "image", 100,
        [this](const image_transport::SingleSubscriberPublisher& pub) {
          if (last_image_) pub.publish(*last_image_);
        },
        image_transport::SubscriberStatusCallback(),
        [this](const ros::SingleSubscriberPublisher& pub) {
          if (last_camera_info_) pub.publish(*last_camera_info_);
        });
    state_pub_ = nh.advertise<ssosil_msgs::SimState>("state", 100, true);
    status_pub_ = nh.advertise<ssosil_msgs::EpisodeStatus>("status", 100, true);
    applied_pub_ = nh.advertise<ssosil_msgs::Action>("action_applied", 100);
    if (use_sim_time_) clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
    action_sub_ =
        nh.subscribe("action", 100, &SimNode::onAction, this, ros::TransportHints().tcpNoDelay());
    nh.setParam("num_tasks", env_->numTasks());
    std::vector<std::string> task_names;
    for (int t = 0; t < env_->numTasks(); ++t) task_names.push_back(env_->taskName(t));
    nh.setParam("task_names", task_names);
    nh.setParam("action_type",
                env_->actionType() == ActionType::Discrete ? "discrete" : "continuous");
    nh.setParam("action_dim", env_->actionDim());
    nh.setParam("env", env_->name());  // clients check it before they reset
    reset_srv_ = nh.advertiseService("reset", &SimNode::onReset, this);
    if (options_.mode == "free_running")
      timer_ = nh.createWallTimer(ros::WallDuration(1.0 / options_.rate), &SimNode::onTimer, this);
    if (use_sim_time_) publishClock();
    if (options_.initial_task >= 0) {
      std::string error;
      if (!reset(options_.initial_task, static_cast<std::uint32_t>(options_.initial_seed), &error))
        throw ConfigError("~initial_task: " + error);
    }
    ROS_INFO("sim_node: env %s (%d tasks, %dx%d images, %d steps max), %s mode, sim time %s",
             env_->name().c_str(), env_->numTasks(), env_->imageWidth(), env_->imageHeight(),
             env_->maxSteps(), options_.mode.c_str(), use_sim_time_ ? "on" : "off");
  }

 private:
  bool reset(int task_id, std::uint32_t seed, std::string* error) {
    try {
      const std::string task_name = env_->taskName(task_id);
      env_->reset(task_id, seed);
      task_name_ = task_name;
    } catch (const SimError& e) {
      *error = e.what();
      return false;
    }
    ++episode_;
    seed_ = seed;
    latest_action_.reset();
    advanceClock();
    publishObservation();
    return true;
  }

  bool onReset(ssosil_msgs::Reset::Request& req, ssosil_msgs::Reset::Response& res) {
    try {
      std::string error;
      int task_id = req.task_id;
      if (!req.task_name.empty()) {
        task_id = -1;
        for (int t = 0; t < env_->numTasks() && task_id < 0; ++t)
          if (env_->taskName(t) == req.task_name) task_id = t;
        if (task_id < 0) {
          res.success = false;
          res.message = "unknown task '" + req.task_name + "' (the names are in ~task_names)";
          ROS_WARN("reset refused: %s", res.message.c_str());
          return true;
        }
      }
      res.success = reset(task_id, req.seed, &error);
      res.message = res.success ? "episode " + std::to_string(episode_) + ": " + task_name_ : error;
      res.episode = episode_;
      res.task_name = res.success ? task_name_ : "";
      if (!res.success) ROS_WARN("reset refused: %s", error.c_str());
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
    }
    return true;
  }

  void onAction(const ssosil_msgs::Action::ConstPtr& msg) {
    if (episode_ == 0 || env_->done()) {
      reject("no episode running (call reset first)");
      return;
    }
    Action action;
    std::string error;
    if (!fromActionMsg(*msg, action, &error)) {
      reject(error);
      return;
    }
    if (options_.mode == "free_running") {
      latest_action_ = action;  // applied at the next tick
      return;
    }
    const auto step = static_cast<std::uint32_t>(env_->state().step);
    if (msg->observation_seq != step) {
      reject("stale action for observation " + std::to_string(msg->observation_seq) +
             ", current is " + std::to_string(step));
      return;
    }
    apply(action, msg->header.stamp);
  }

  void onTimer(const ros::WallTimerEvent&) {
    if (episode_ == 0 || env_->done()) return;
    Action action = latest_action_ ? *latest_action_
                    : env_->actionType() == ActionType::Continuous
                        ? Action::makeContinuous(0.f, 0.f)
                        : Action::makeDiscrete(0);
    apply(action, stamp_);
  }

  void apply(const Action& action, const ros::Time& observation_stamp) {
    const auto step = static_cast<std::uint32_t>(env_->state().step);
    const ActionCheck check = env_->step(action);
    if (check == ActionCheck::Rejected) {
      reject("invalid action for " + env_->name() +
             " (wrong type or dimension, NaN/inf, or "
             "index out of range)");
      return;
    }
    if (check == ActionCheck::Clamped) {
      ++clamped_;
      ROS_WARN_THROTTLE(1.0, "action out of [-1, 1] clamped (%u so far)", clamped_);
    }
    ssosil_msgs::Action applied = toActionMsg(action, step);
    if (check == ActionCheck::Clamped)
      for (float& v : applied.continuous) v = std::max(-1.f, std::min(1.f, v));
    applied.header.stamp = observation_stamp;
    applied_pub_.publish(applied);
    advanceClock();
    publishObservation();
  }

  void reject(const std::string& why) {
    ++rejected_;
    ROS_WARN_THROTTLE(1.0, "action rejected: %s (%u rejected so far)", why.c_str(), rejected_);
    if (episode_ > 0) status_pub_.publish(makeStatus());
  }

  void advanceClock() {
    // Sim time only moves forward, across resets too, so tf and controllers never see
    // time jump back.
    sim_time_ += ros::Duration(env_->stepSeconds());
    if (use_sim_time_) publishClock();
  }

  void publishClock() {
    rosgraph_msgs::Clock clock;
    clock.clock = sim_time_;
    clock_pub_.publish(clock);
  }

  ssosil_msgs::EpisodeStatus makeStatus() const {
    const EnvState state = env_->state();
    ssosil_msgs::EpisodeStatus status;
    status.header.stamp = stamp_;
    status.env = env_->name();
    status.episode = episode_;
    status.task_id = state.task_id;
    status.task_name = task_name_;
    status.seed = seed_;
    status.step = static_cast<std::uint32_t>(state.step);
    status.max_steps = static_cast<std::uint32_t>(env_->maxSteps());
    status.success_hold_steps = static_cast<std::uint32_t>(env_->successHoldSteps());
    status.success_radius = static_cast<float>(env_->successRadius());
    status.done = state.done;
    status.success = state.success;
    status.rejected_actions = rejected_;
    status.clamped_actions = clamped_;
    return status;
  }

  void publishObservation() {
    // Every message of one observation carries the same, unique stamp. In lockstep the
    // simulated time is the observation's time with or without /use_sim_time, so stamps do
    // not depend on how fast the clients answer (parallel collection has no shared /clock).
    stamp_ = use_sim_time_ || options_.mode == "lockstep" ? sim_time_ : ros::Time::now();
    const EnvState state = env_->state();

    // The state goes out before the frame renders: a client that acts on the state (the
    // expert) answers meanwhile (bench/sim_bench.sh: reacher 0.52 -> 0.71 of the raw loop).
    // A render thread of the env's own, to step while the frame renders, measured no faster.
    auto sim_state = boost::make_shared<ssosil_msgs::SimState>();
    toSimStateMsg(state, env_->name(), episode_, *sim_state);
    sim_state->header.stamp = stamp_;
    sim_state->header.frame_id = options_.world_frame;
    state_pub_.publish(sim_state);

    auto image = boost::make_shared<sensor_msgs::Image>();
    toImageMsg(env_->image(), *image);
    image->header.stamp = stamp_;
    image->header.frame_id = options_.camera_frame;
    image->header.seq = static_cast<std::uint32_t>(state.step);
    auto camera_info = boost::make_shared<sensor_msgs::CameraInfo>(camera_info_);
    camera_info->header.stamp = stamp_;
    last_image_ = image;
    last_camera_info_ = camera_info;
    camera_pub_.publish(image, camera_info);

    geometry_msgs::TransformStamped tf =
        toAgentTransform(state, options_.world_frame, options_.agent_frame);
    tf.header.stamp = stamp_;
    tf_broadcaster_.sendTransform(tf);

    status_pub_.publish(makeStatus());
  }

  EnvConfig env_config_;
  SimNodeOptions options_;
  std::unique_ptr<Env> env_;
  bool use_sim_time_ = false;
  ros::Time sim_time_;
  ros::Time stamp_;
  std::uint64_t episode_ = 0;
  std::uint32_t seed_ = 0;
  std::string task_name_;
  std::uint32_t rejected_ = 0;
  std::uint32_t clamped_ = 0;
  std::optional<Action> latest_action_;
  sensor_msgs::CameraInfo camera_info_;

  image_transport::ImageTransport image_transport_;
  image_transport::CameraPublisher camera_pub_;
  sensor_msgs::ImageConstPtr last_image_;  // for subscribers that connect later
  sensor_msgs::CameraInfoConstPtr last_camera_info_;
  ros::Publisher state_pub_, status_pub_, applied_pub_, clock_pub_;
  ros::Subscriber action_sub_;
  ros::ServiceServer reset_srv_;
  ros::WallTimer timer_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_sim::SimNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
