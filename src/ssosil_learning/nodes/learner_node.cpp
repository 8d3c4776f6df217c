// learner_node: the learner (Learner, learner.h: teacher -> relabel -> student rounds on a
// demo dataset) in a worker thread, publishing progress on `progress` and in the log, and
// serving `relabel` (ssosil_msgs/Relabel) once no training runs.
#include <thread>

#include <ros/ros.h>
#include <ssosil_msgs/Relabel.h>
#include <ssosil_msgs/TrainingProgress.h>

#include "ssosil_learning/pipeline/learner.h"
#include "ssosil_learning/ros_glue/learner_params.h"

namespace ssosil_learning {

class LearnerNode : public LearnerPort {
 public:
  LearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : learner_(loadLearnerNodeOptions(pnh), *this) {
    const bool worker0 = learner_.options().distributed.rank == 0;
    // A data-parallel learner's other workers report on their own ~progress, and only
    // worker 0 relabels (the others only train).
    progress_pub_ =
        (worker0 ? nh : pnh).advertise<ssosil_msgs::TrainingProgress>("progress", 10, true);
    if (worker0) relabel_srv_ = nh.advertiseService("relabel", &LearnerNode::onRelabel, this);
    worker_ = std::thread([this] {
      learner_.run();
      if (!learner_.failed() && !learner_.options().exit_when_done)
        ROS_INFO("learner: ready for 'rosservice call %s'", relabel_srv_.getService().c_str());
    });
  }

  ~LearnerNode() override {
    learner_.stop();
    if (worker_.joinable()) worker_.join();
  }

  const Learner& learner() const { return learner_; }

  void info(const std::string& text) override { ROS_INFO("learner: %s", text.c_str()); }
  void warn(const std::string& text) override { ROS_WARN("learner: %s", text.c_str()); }
  void error(const std::string& text) override { ROS_ERROR("learner: %s", text.c_str()); }
  bool keepGoing() override { return ros::ok(); }

  void progress(const StepMetrics& m, const std::string& phase) override {
    ssosil_msgs::TrainingProgress msg;
    msg.header.stamp = ros::Time::now();
    msg.phase = phase;
    msg.step = static_cast<std::uint32_t>(m.step);
    msg.total_steps = static_cast<std::uint32_t>(m.total_steps);
    msg.loss = static_cast<float>(m.total_loss);
    for (const auto& [name, value] : m.losses) {
      msg.loss_names.push_back(name);
      msg.loss_values.push_back(static_cast<float>(value));
    }
    msg.iterations_per_second = static_cast<float>(m.it_per_s);
    msg.eta_seconds = static_cast<float>(m.eta_seconds);
    progress_pub_.publish(msg);
  }

  void phase(const std::string& phase, const std::string& message) override {
    ssosil_msgs::TrainingProgress msg;
    msg.header.stamp = ros::Time::now();
    msg.phase = phase;
    msg.message = message;
    progress_pub_.publish(msg);
  }

 private:
  bool onRelabel(ssosil_msgs::Relabel::Request& req, ssosil_msgs::Relabel::Response& res) {
    const LearnerRelabel r = learner_.relabel(req.k, req.round);
    res.success = r.success;
    res.message = r.message;
    res.tr_score = -1.0f;
    if (!r.success) return true;
    res.round = r.result.round;
    res.num_demos = static_cast<std::uint32_t>(r.result.num_demos);
    res.num_unlabelled = static_cast<std::uint32_t>(r.result.num_unlabelled);
    res.num_pairs = static_cast<std::uint32_t>(r.result.num_pairs);
    res.tr_score = static_cast<float>(r.result.tr_score);
    res.teacher_checkpoint = r.result.teacher_checkpoint;
    res.files = r.result.files;
    res.seconds = static_cast<float>(r.result.seconds);
    return true;
  }

  Learner learner_;
  ros::Publisher progress_pub_;
  ros::ServiceServer relabel_srv_;
  std::thread worker_;
};

}  // namespace ssosil_learning

int main(int argc, char** argv) {
  ros::init(argc, argv, "learner_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_learning::LearnerNode node(nh, pnh);
    // Workers other than 0 serve nothing once trained.
    const ssosil_learning::LearnerNodeOptions& o = node.learner().options();
    const bool exit_when_done = o.exit_when_done || o.distributed.rank != 0;
    // Service calls (a relabel takes seconds) run here, not in the training thread.
    while (ros::ok() && !(exit_when_done && node.learner().finished())) {
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
    return node.learner().failed() ? 1 : 0;
  } catch (const std::exception& e) {
    ROS_FATAL("learner_node: %s", e.what());
    return 1;
  }
}
