#include "ssosil_learning/ros_glue/policy_ros_port.h"

#include <chrono>
#include <utility>

#include "ssosil_learning/ros_glue/policy_status.h"

namespace ssosil_learning {

PolicyRosPort::PolicyRosPort(ros::NodeHandle& nh, PolicyNodeOptions options)
    : nh_(nh), sim_nh_(nh, options.sim_ns), options_(std::move(options)) {
  status_pub_ =
      ros::NodeHandle(nh, "policy").advertise<ssosil_msgs::PolicyStatus>("status", 10, true);
}

void PolicyRosPort::connect(PolicySession& session) {
  session_ = &session;
  if (session.cameraMode()) {
    if (session.runner()) commandsFor(*session.runner());
    camera_ = std::make_unique<CameraInput>(
        nh_, session.cameraTopic(), options_.image_transport, [this, &session](bool ok) {
          ok ? session.onCameraFrame() : session.onCameraRefused(camera_->lastError());
        });
    return;
  }
  sim_ = std::make_unique<SimClient>(
      sim_nh_,
      [&session](const SimClient::Status::ConstPtr& s) {
        session.onSimStatus(SimClient::observationOf(*s));
      },
      [&session](const SimClient::Image::ConstPtr& image, const SimClient::Status::ConstPtr&) {
        session.onSimFrame(SimClient::frameOf(*image));
      });
  if (options_.episodes > 0) reset_ = ssosil_msgs::ResetClient(sim_nh_);
}

std::string PolicyRosPort::actingOn() const {
  if (camera_)
    return "camera " + camera_->topic() + ", commands " + commandText() +
           " between policy/start and policy/stop";
  return "sim topics under '" + sim_nh_.getNamespace() + "'";
}

double PolicyRosPort::now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void PolicyRosPort::log(LogLevel level, const std::string& text) {
  using ros::console::levels::Level;
  const Level levels[] = {Level::Debug, Level::Info, Level::Warn, Level::Error};
  ROS_LOG(levels[static_cast<int>(level)], ROSCONSOLE_DEFAULT_NAME, "policy: %s", text.c_str());
}

void PolicyRosPort::publishStatus(const PolicySessionStatus& status) {
  ssosil_msgs::PolicyStatus m = toPolicyStatusMsg(status);
  m.header.stamp = ros::Time::now();
  if (commands_) {
    m.command_topic = commands_->topic();
    m.command_type = commands_->typeName();
  }
  status_pub_.publish(m);
}

void PolicyRosPort::sendAction(const SimObservation& observation, const PolicyAction& action) {
  last_action_ = SimClient::actionFor(observation, action);
  sim_->send(last_action_);
}

void PolicyRosPort::resendAction() {
  if (last_action_) sim_->send(last_action_, 0.0);
}

bool PolicyRosPort::resetReady(std::string* waiting_for) {
  *waiting_for = reset_.name();
  return reset_.exists();
}

PolicySessionPort::ResetResult PolicyRosPort::reset(int task_id, std::uint32_t seed) {
  ssosil_msgs::Reset srv;
  srv.request.task_id = task_id;
  srv.request.seed = seed;
  ResetResult r;
  r.ok = reset_.call(srv, &r.error);
  r.episode = srv.response.episode;
  r.task_name = srv.response.task_name;
  return r;
}

CameraFrameView PolicyRosPort::cameraFrame() {
  const CameraFrame& f = camera_->latest();
  return {f.rgb.data(), f.width, f.height, f.arrival};
}

void PolicyRosPort::commandsFor(const PolicyRunner& runner) {
  const bool discrete = runner.discrete();
  const int dim = runner.actionDim();
  if (commands_ && discrete == commands_discrete_ && dim == commands_dim_) return;
  const auto& robot = session_->robot();
  commands_ = std::make_unique<CommandPublisher>(
      nh_, robot ? std::optional<CommandMapping>(robot->command) : std::nullopt,
      options_.action_topic, discrete, dim);
  commands_discrete_ = discrete;
  commands_dim_ = dim;
}

std::string PolicyRosPort::commandText() const {
  if (!commands_) return "(after a checkpoint is loaded)";
  return commands_->typeName() + " on " + commands_->topic();
}

std_msgs::Header PolicyRosPort::commandHeader(std::uint32_t seq) const {
  std_msgs::Header h = camera_ ? camera_->latest().header : std_msgs::Header();
  h.seq = seq;
  return h;
}

bool PolicyRosPort::sendCommand(const PolicyAction& action, std::uint32_t seq) {
  return commands_->publish(action, commandHeader(seq));
}

bool PolicyRosPort::sendZero(std::uint32_t seq) {
  if (!commands_) return false;
  commands_->publishZero(commandHeader(seq));
  return true;
}

}  // namespace ssosil_learning
