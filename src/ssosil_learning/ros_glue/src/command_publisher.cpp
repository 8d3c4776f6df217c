#include "ssosil_learning/ros_glue/command_publisher.h"

#include <cmath>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <ssosil_msgs/Action.h>
#include <std_msgs/Float64MultiArray.h>

namespace ssosil_learning {

namespace {

geometry_msgs::Twist toTwist(const std::vector<double>& v) {
  geometry_msgs::Twist t;
  t.linear.x = v[0];
  t.linear.y = v[1];
  t.linear.z = v[2];
  t.angular.x = v[3];
  t.angular.y = v[4];
  t.angular.z = v[5];
  return t;
}

}  // namespace

CommandPublisher::CommandPublisher(ros::NodeHandle& nh,
                                   const std::optional<CommandMapping>& mapping,
                                   const std::string& action_topic, bool discrete_actions,
                                   int action_dim)
    : mapping_(mapping), discrete_(discrete_actions), action_dim_(action_dim) {
  if (!mapping_) {
    pub_ = nh.advertise<ssosil_msgs::Action>(action_topic, 10);
  } else if (mapping_->type == CommandType::Twist) {
    pub_ = nh.advertise<geometry_msgs::Twist>(mapping_->topic, 10);
  } else if (mapping_->type == CommandType::TwistStamped) {
    pub_ = nh.advertise<geometry_msgs::TwistStamped>(mapping_->topic, 10);
  } else {
    pub_ = nh.advertise<std_msgs::Float64MultiArray>(mapping_->topic, 10);
  }
}

std::string CommandPublisher::typeName() const {
  return mapping_ ? mapping_->type_name : std::string("ssosil_msgs/Action");
}

bool CommandPublisher::publish(const PolicyAction& action, const std_msgs::Header& header) {
  if (!mapping_) {
    bool finite = true;
    for (float v : action.continuous) finite = finite && std::isfinite(v);
    if (!finite) {
      publishZero(header);
      return false;
    }
    ssosil_msgs::Action msg;
    msg.header = header;
    msg.observation_seq = header.seq;
    msg.type =
        discrete_ ? ssosil_msgs::Action::TYPE_DISCRETE : ssosil_msgs::Action::TYPE_CONTINUOUS;
    msg.continuous = action.continuous;
    msg.discrete = action.index;
    pub_.publish(msg);
    return true;
  }
  const float index = static_cast<float>(action.index);
  const auto values = mapping_->toCommand(discrete_ ? &index : action.continuous.data());
  if (!values) {
    publishZero(header);
    return false;
  }
  publishValues(*values, header);
  return true;
}

void CommandPublisher::publishZero(const std_msgs::Header& header) {
  if (!mapping_) {
    ssosil_msgs::Action msg;
    msg.header = header;
    msg.observation_seq = header.seq;
    msg.type =
        discrete_ ? ssosil_msgs::Action::TYPE_DISCRETE : ssosil_msgs::Action::TYPE_CONTINUOUS;
    if (!discrete_) msg.continuous.assign(static_cast<std::size_t>(action_dim_), 0.f);
    pub_.publish(msg);
    return;
  }
  publishValues(mapping_->zeroCommand(), header);
}

void CommandPublisher::publishValues(const std::vector<double>& values,
                                     const std_msgs::Header& header) {
  if (mapping_->type == CommandType::Twist) {
    pub_.publish(toTwist(values));
  } else if (mapping_->type == CommandType::TwistStamped) {
    geometry_msgs::TwistStamped msg;
    msg.header = header;
    msg.twist = toTwist(values);
    pub_.publish(msg);
  } else {
    std_msgs::Float64MultiArray msg;
    msg.data = values;
    pub_.publish(msg);
  }
}

}  // namespace ssosil_learning
