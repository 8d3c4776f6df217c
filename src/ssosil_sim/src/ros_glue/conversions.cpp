#include "ros_glue/conversions.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

namespace ssosil_sim {

void toImageMsg(const Image& image, sensor_msgs::Image& msg) {
  if (image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("image of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " holds " +
                                std::to_string(image.rgb.size()) + " bytes, not w * h * 3");
  // The cv::Mat only views the pixels; toImageMsg copies them into the message.
  const cv::Mat view(image.height, image.width, CV_8UC3,
                     const_cast<std::uint8_t*>(image.rgb.data()));
  const std_msgs::Header header = msg.header;
  cv_bridge::CvImage(header, sensor_msgs::image_encodings::RGB8, view).toImageMsg(msg);
}

sensor_msgs::CameraInfo makeCameraInfo(int width, int height, double fovy_deg) {
  sensor_msgs::CameraInfo info;
  info.width = static_cast<std::uint32_t>(width);
  info.height = static_cast<std::uint32_t>(height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  const double f = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  const double cx = 0.5 * width;
  const double cy = 0.5 * height;
  info.K = {f, 0, cx, 0, f, cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {f, 0, cx, 0, 0, f, cy, 0, 0, 0, 1, 0};
  return info;
}

bool fromActionMsg(const ssosil_msgs::Action& msg, Action& action, std::string* error) {
  if (msg.type == ssosil_msgs::Action::TYPE_CONTINUOUS) {
    action.type = ActionType::Continuous;
    action.continuous.assign(msg.continuous.begin(), msg.continuous.end());
    return true;
  }
  if (msg.type == ssosil_msgs::Action::TYPE_DISCRETE) {
    action.type = ActionType::Discrete;
    action.discrete = msg.discrete;
    return true;
  }
  if (error) *error = "unknown action type " + std::to_string(msg.type);
  return false;
}

ssosil_msgs::Action toActionMsg(const Action& action, std::uint32_t observation_seq) {
  ssosil_msgs::Action msg;
  msg.observation_seq = observation_seq;
  if (action.type == ActionType::Continuous) {
    msg.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
    msg.continuous.assign(action.continuous.begin(), action.continuous.end());
  } else {
    msg.type = ssosil_msgs::Action::TYPE_DISCRETE;
    msg.discrete = action.discrete;
  }
  return msg;
}

ssosil_msgs::EpisodeStatus toStatusMsg(const SimStatus& s) {
  ssosil_msgs::EpisodeStatus m;
  m.header.stamp.fromNSec(s.stamp_ns);
  m.env = s.env;
  m.episode = s.episode;
  m.task_id = s.task_id;
  m.task_name = s.task_name;
  m.seed = s.seed;
  m.step = s.step;
  m.max_steps = s.max_steps;
  m.success_hold_steps = s.success_hold_steps;
  m.success_radius = s.success_radius;
  m.done = s.done;
  m.success = s.success;
  m.rejected_actions = s.rejected_actions;
  m.clamped_actions = s.clamped_actions;
  return m;
}

void toSimStateMsg(const EnvState& state, const std::string& env, std::uint64_t episode,
                   ssosil_msgs::SimState& msg) {
  msg.env = env;
  msg.episode = episode;
  msg.task_id = state.task_id;
  msg.seed = state.seed;
  msg.step = static_cast<std::uint32_t>(state.step);
  msg.done = state.done;
  msg.agent_position.x = state.agent_position.x;
  msg.agent_position.y = state.agent_position.y;
  msg.agent_position.z = 0.0;
  msg.agent_velocity.x = state.agent_velocity.x;
  msg.agent_velocity.y = state.agent_velocity.y;
  msg.agent_velocity.z = 0.0;
  msg.object_positions.resize(state.object_positions.size());
  for (std::size_t i = 0; i < state.object_positions.size(); ++i) {
    msg.object_positions[i].x = state.object_positions[i].x;
    msg.object_positions[i].y = state.object_positions[i].y;
    msg.object_positions[i].z = 0.0;
  }
  msg.object_ids.assign(state.object_ids.begin(), state.object_ids.end());
  msg.pads_pressed.assign(state.pads_pressed.begin(), state.pads_pressed.end());
  msg.goal_position.x = state.goal_position.x;
  msg.goal_position.y = state.goal_position.y;
  msg.goal_position.z = state.goal_position.z;
  msg.goals_reached = state.goals_reached;
  msg.joint_positions = state.joint_positions;
  msg.joint_velocities = state.joint_velocities;
}

EnvState toEnvState(const ssosil_msgs::SimState& msg) {
  EnvState state;
  state.task_id = msg.task_id;
  state.seed = msg.seed;
  state.step = static_cast<int>(msg.step);
  state.done = msg.done;
  state.agent_position = {msg.agent_position.x, msg.agent_position.y};
  state.agent_velocity = {msg.agent_velocity.x, msg.agent_velocity.y};
  for (const auto& p : msg.object_positions) state.object_positions.push_back({p.x, p.y});
  state.object_ids.assign(msg.object_ids.begin(), msg.object_ids.end());
  state.pads_pressed.assign(msg.pads_pressed.begin(), msg.pads_pressed.end());
  state.goal_position = {msg.goal_position.x, msg.goal_position.y, msg.goal_position.z};
  state.goals_reached = msg.goals_reached;
  state.joint_positions = msg.joint_positions;
  state.joint_velocities = msg.joint_velocities;
  return state;
}

geometry_msgs::TransformStamped toAgentTransform(const EnvState& state,
                                                 const std::string& world_frame,
                                                 const std::string& agent_frame) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = world_frame;
  t.child_frame_id = agent_frame;
  t.transform.translation.x = state.agent_position.x;
  t.transform.translation.y = state.agent_position.y;
  t.transform.translation.z = 0.0;
  t.transform.rotation.w = 1.0;
  return t;
}

ssosil_msgs::CollectionSummary toSummaryMsg(const CollectionTally& tally,
                                            const CollectionPlan& plan, int worker, int workers,
                                            double seconds) {
  ssosil_msgs::CollectionSummary s;
  s.worker = static_cast<std::uint32_t>(worker);
  s.workers = static_cast<std::uint32_t>(workers);
  s.recorded = tally.recorded;
  s.expert_successes = tally.demo_successes;
  s.already_recorded = static_cast<std::uint32_t>(plan.already_recorded);
  s.retried = tally.retried;
  s.failed = tally.failed;
  s.steps = tally.steps;
  s.retried_episodes = tally.retried_episodes;
  s.failed_episodes = tally.failed_episodes;
  s.seconds = seconds;
  return s;
}

}  // namespace ssosil_sim
