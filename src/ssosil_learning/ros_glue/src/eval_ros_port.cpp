#include "ssosil_learning/ros_glue/eval_ros_port.h"

#include <cmath>

#include <ssosil_msgs/Reset.h>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

// Pointmass: agent, target and distractor. A scene: the effector, the current goal and the
// nearest other object. Pinpad: none.
std::optional<PointmassPositions> positionsOf(const ssosil_msgs::SimState& s) {
  if (s.env == "pinpad" || s.object_positions.size() < 2) return std::nullopt;
  PointmassPositions p;
  p.agent_x = s.agent_position.x;
  p.agent_y = s.agent_position.y;
  if (s.env == "pointmass") {
    p.target_x = s.object_positions[0].x;
    p.target_y = s.object_positions[0].y;
    p.distractor_x = s.object_positions[1].x;
    p.distractor_y = s.object_positions[1].y;
    return p;
  }
  p.target_x = s.goal_position.x;
  p.target_y = s.goal_position.y;
  double nearest = INFINITY;
  for (const auto& o : s.object_positions) {
    if (std::hypot(o.x - p.target_x, o.y - p.target_y) < 1e-6) continue;  // the goal
    const double d = std::hypot(o.x - p.agent_x, o.y - p.agent_y);
    if (d >= nearest) continue;
    nearest = d;
    p.distractor_x = o.x;
    p.distractor_y = o.y;
  }
  if (!std::isfinite(nearest)) return std::nullopt;
  return p;
}

}  // namespace

EvalRosPort::EvalRosPort(ros::NodeHandle& nh, const EvalConfig& config) : config_(config) {
  ros::NodeHandle sim(nh, config_.sim_ns);
  sim_ = std::make_unique<SimClient>(
      sim, [this](const SimClient::Status::ConstPtr& s) { keep(status_, s); },
      [this](const SimClient::Image::ConstPtr& image, const SimClient::Status::ConstPtr&) {
        keep(image_, image);
      });
  state_sub_ = sim.subscribe<ssosil_msgs::SimState>(
      "state", 20, [this](const ssosil_msgs::SimState::ConstPtr& s) { keep(state_, s); },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  reset_ = ssosil_msgs::ResetClient(sim);
}

EvalPort::ActionSpace EvalRosPort::connect() {
  if (!reset_.waitForService(30.0))
    throw LearningError("the sim's reset service " + reset_.name() + " did not appear in 30 s");
  if (!sim_->waitForSubscriber(10.0))
    throw LearningError("the sim does not subscribe to " + sim_->actionPublisher().getTopic());
  // The random baseline acts in the sim's own action space (a scene file's may be anything).
  const ros::NodeHandle sim(config_.sim_ns);
  ActionSpace space;
  std::string action_type;
  if (sim.getParam("action_type", action_type) && sim.getParam("action_dim", space.dim)) {
    space.discrete = action_type == "discrete";
  } else {  // a sim that does not say: the built-ins' spaces
    space.discrete = config_.env == "pinpad";
    space.dim = space.discrete ? 5 : 2;
  }
  return space;
}

bool EvalRosPort::reset(const EvalTrial& trial, std::string* error) {
  ssosil_msgs::Reset srv;
  srv.request.task_id = trial.task_id;
  srv.request.task_name = trial.task_name;
  srv.request.seed = trial.reset_seed;
  if (!reset_.call(srv, error)) return false;
  episode_ = srv.response.episode;
  return true;
}

bool EvalRosPort::observe(std::uint32_t step, Clock::time_point deadline, TrialObservation* out) {
  std::unique_lock<std::mutex> lock(mutex_);
  // A sim that publishes its state (ours does, before the status of each observation) is
  // waited for, so the final distances are those of the last observation.
  const bool with_state = state_ != nullptr;
  const bool ready = cv_.wait_until(lock, deadline, [&] {
    return status_ && status_->episode == episode_ &&
           (!with_state || state_->header.stamp == status_->header.stamp) &&
           (status_->done ||
            (status_->step == step && image_ && image_->header.stamp == status_->header.stamp));
  });
  if (!ready || !ros::ok()) return false;
  status_seen_ = status_;
  image_seen_ = image_ && image_->header.stamp == status_->header.stamp &&
                        image_->encoding == "rgb8" &&
                        image_->data.size() >= 3ull * image_->width * image_->height
                    ? image_
                    : nullptr;
  const SimClient::Status& s = *status_seen_;
  *out = TrialObservation();
  out->env = s.env;
  out->step = s.step;
  out->done = s.done;
  out->success = s.success;
  out->rule = {static_cast<int>(s.max_steps), static_cast<int>(s.success_hold_steps),
               s.success_radius};
  if (image_seen_) {
    out->rgb = image_seen_->data.data();
    out->width = static_cast<int>(image_seen_->width);
    out->height = static_cast<int>(image_seen_->height);
  }
  if (state_ && state_->header.stamp == s.header.stamp) out->positions = positionsOf(*state_);
  return true;
}

void EvalRosPort::act(const PolicyAction& a) {
  sim_->send(SimClient::actionFor(*status_seen_, a), 0.0);
}

bool EvalRosPort::interrupted() const { return !ros::ok(); }
void EvalRosPort::info(const std::string& text) { ROS_INFO("evaluator: %s", text.c_str()); }
void EvalRosPort::warn(const std::string& text) { ROS_WARN("evaluator: %s", text.c_str()); }

}  // namespace ssosil_learning
