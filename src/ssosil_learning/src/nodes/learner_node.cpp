// learner_node: trains the teacher on the labelled split of a demo dataset, publishing
// progress on `progress` and in the log.
#include <atomic>
#include <filesystem>
#include <memory>
#include <thread>

#include <ros/ros.h>
#include <ssosil_msgs/TrainingProgress.h>

#include "ros_glue/learner_params.h"
#include "ssosil_learning/demo_dataset.h"
#include "ssosil_learning/errors.h"
#include "ssosil_learning/ground_truth.h"
#include "ssosil_learning/labels.h"
#include "ssosil_learning/trainer.h"
#include "ssosil_learning/trainer_config.h"

namespace ssosil_learning {

class LearnerNode {
 public:
  LearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : options_(loadLearnerNodeOptions(pnh)) {
    // "data/x/../runs" from the launch default reads better as "data/runs".
    options_.run_dir = std::filesystem::weakly_canonical(options_.run_dir).string();
    config_ = loadTrainerConfig(options_.config);
    config_.dataset_dir = options_.dataset;
    config_.run_dir = options_.run_dir;
    if (options_.steps > 0) config_.steps = options_.steps;
    if (options_.seed >= 0) config_.seed = static_cast<unsigned>(options_.seed);
    for (const std::string& o : options_.overrides) applyOverride(config_, o);
    config_.plot_script = "";  // the trainer finds scripts/plot_losses.py
    progress_pub_ = nh.advertise<ssosil_msgs::TrainingProgress>("progress", 10, true);
    worker_ = std::thread([this] { train(); });
  }

  ~LearnerNode() {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
  }

  bool finished() const { return finished_; }
  bool failed() const { return failed_; }

 private:
  // The labels file, made here (the act of labelling reads the true tasks) when none given.
  std::string labelsFile(const DemoDataset& dataset) {
    if (!options_.labels.empty()) return options_.labels;
    const std::string path = options_.run_dir + "/labels.yaml";
    if (std::filesystem::exists(path)) return path;  // made by an earlier, resumed run
    SplitOptions split;
    split.seed = static_cast<std::uint32_t>(options_.split_seed);
    split.labelled_fraction = options_.labelled_fraction;
    split.held_out_tasks = options_.held_out_tasks;
    const LabelSet labels =
        makeSplit(dataset, readTrueTasks(dataset), envNumTasks(dataset.env()), split);
    labels.save(path);
    ROS_INFO("learner: split %zu labelled, %zu unlabelled, %zu validation, %zu held-out demos "
             "-> %s", labels.labelled.size(), labels.unlabelled.size(),
             labels.validation.size(), labels.held_out.size(), path.c_str());
    return path;
  }

  void train() {
    try {
      std::filesystem::create_directories(options_.run_dir);
      auto dataset = std::make_shared<DemoDataset>(DemoDataset::load(options_.dataset));
      ROS_INFO("learner: %zu demos of %s (%dx%d) from %s", dataset->numEpisodes(),
               dataset->env().c_str(), dataset->imageWidth(), dataset->imageHeight(),
               options_.dataset.c_str());
      config_.labels_file = labelsFile(*dataset);
      const LabelSet labels = LabelSet::load(config_.labels_file);
      TrainerHooks hooks;
      hooks.log = [](const std::string& line) { ROS_INFO("learner: %s", line.c_str()); };
      hooks.git_commit = currentGitCommit(options_.dataset);
      Trainer trainer(config_, dataset, labels, hooks);
      ros::WallTime last = ros::WallTime(0);
      trainer.run([&](const StepMetrics& m) {
        const ros::WallTime now = ros::WallTime::now();
        if ((now - last).toSec() >= options_.progress_period || m.step == m.total_steps) {
          publish(m);
          ROS_INFO("learner: %s", formatMetrics(m).c_str());
          last = now;
        }
        return !stop_ && ros::ok();
      });
      ROS_INFO("learner: %s finished at step %ld, checkpoints in %s", config_.phase.c_str(),
               static_cast<long>(trainer.currentStep()), options_.run_dir.c_str());
      StepMetrics done;
      done.phase = "done";
      done.step = done.total_steps = trainer.currentStep();
      publish(done);
    } catch (const std::exception& e) {
      ROS_ERROR("learner: %s", e.what());
      failed_ = true;
    }
    finished_ = true;
  }

  void publish(const StepMetrics& m) {
    ssosil_msgs::TrainingProgress msg;
    msg.header.stamp = ros::Time::now();
    msg.phase = m.phase;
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

  LearnerNodeOptions options_;
  TrainerConfig config_;
  ros::Publisher progress_pub_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> failed_{false};
  std::thread worker_;
};

}  // namespace ssosil_learning

int main(int argc, char** argv) {
  ros::init(argc, argv, "learner_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_learning::LearnerNode node(nh, pnh);
    bool exit_when_done = true;
    pnh.param("exit_when_done", exit_when_done, exit_when_done);
    while (ros::ok() && !(exit_when_done && node.finished())) {
      ros::spinOnce();
      ros::WallDuration(0.1).sleep();
    }
    return node.failed() ? 1 : 0;
  } catch (const std::exception& e) {
    ROS_FATAL("learner_node: %s", e.what());
    return 1;
  }
}
