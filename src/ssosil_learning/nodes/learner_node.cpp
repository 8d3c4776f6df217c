// learner_node: runs the pipeline (teacher -> relabel -> student rounds, pipeline.h) on a demo
// dataset in a worker thread, publishing progress on `progress` and in the log, and serves
// `relabel` (ssosil_msgs/Relabel) once no training runs.
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <ros/ros.h>
#include <ssosil_msgs/Relabel.h>
#include <ssosil_msgs/TrainingProgress.h>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/ground_truth.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/pipeline/run_labels.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/relabel/retrieval_report.h"
#include "ssosil_learning/ros_glue/learner_params.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

class LearnerNode {
 public:
  LearnerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : options_(loadLearnerNodeOptions(pnh)) {
    // "data/x/../runs" from the launch default reads better as "data/runs".
    options_.run_dir = fs::weakly_canonical(options_.run_dir).string();
    config_ = loadExperimentConfig(options_.config);
    config_.dataset_dir = options_.dataset;
    if (options_.seed >= 0) config_.seed = static_cast<unsigned>(options_.seed);
    if (!options_.env.empty()) config_.env = options_.env;
    if (options_.threads > 0) config_.threads = options_.threads;
    for (const std::string& o : options_.overrides) applyOverride(config_, o);
    config_.plot_script = "";  // the trainer finds scripts/plot_losses.py
    pipeline_options_ = options_.pipeline;
    pipeline_options_.dir = options_.run_dir;
    pipeline_options_.validate();
    git_commit_ = sourceGitCommit();
    // A data-parallel learner's other workers report on their own ~progress.
    progress_pub_ = (options_.distributed.rank == 0 ? nh : pnh)
                        .advertise<ssosil_msgs::TrainingProgress>("progress", 10, true);
    // Only worker 0 relabels (the other workers of a data-parallel learner only train).
    if (options_.distributed.rank == 0)
      relabel_srv_ = nh.advertiseService("relabel", &LearnerNode::onRelabel, this);
    publishPhase("loading");
    worker_ = std::thread([this] { work(); });
  }

  ~LearnerNode() {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
  }

  bool finished() const { return finished_; }
  bool failed() const { return failed_; }

 private:
  // The labels file: given, made here (worker 0) or waited for (run_labels.h).
  std::string labelsFile(const DemoDataset& dataset) {
    RunLabels r;
    r.given = options_.labels;
    r.run_dir = options_.run_dir;
    r.split.seed = static_cast<std::uint32_t>(options_.split_seed);
    r.split.labelled_fraction = options_.labelled_fraction;
    r.split.held_out_tasks = options_.held_out_tasks;
    r.rank = options_.distributed.rank;
    r.timeout_s = options_.distributed.timeout_s;
    return runLabelsFile(
        r, dataset, [this] { return stop_.load(); },
        [](const std::string& line) { ROS_INFO("learner: %s", line.c_str()); });
  }

  void work() {
    try {
      // The run dir is made only once the dataset and labels are known good, so a mistyped
      // dataset:= leaves nothing behind (the run_dir default is derived from it).
      auto dataset = std::make_shared<const DemoDataset>(DemoDataset::load(options_.dataset));
      ROS_INFO("learner: %zu demos of %s (%dx%d) from %s", dataset->numEpisodes(),
               dataset->env().c_str(), dataset->imageWidth(), dataset->imageHeight(),
               options_.dataset.c_str());
      config_.labels_file = labelsFile(*dataset);
      const LabelSet labels = LabelSet::load(config_.labels_file);
      {
        std::lock_guard<std::mutex> lock(state_mutex_);
        dataset_ = dataset;
        labels_ = std::make_unique<LabelSet>(labels);
      }
      PipelineHooks hooks;
      hooks.log = [](const std::string& line) { ROS_INFO("learner: %s", line.c_str()); };
      hooks.git_commit = git_commit_;
      hooks.distributed = options_.distributed;
      Pipeline pipeline(config_, pipeline_options_, dataset, labels, hooks);
      ProgressThrottle throttle(options_.progress_period);
      const PipelineResult result = pipeline.run([&](const PipelineProgress& p) {
        phase_ = p.phase;
        if (p.event == "step" && p.metrics) {
          if (throttle.due(*p.metrics)) {
            publish(*p.metrics, p.phase);
            ROS_INFO("learner: %s", formatMetrics(*p.metrics).c_str());
          }
        } else {
          if (!p.message.empty()) ROS_INFO("learner: %s", p.message.c_str());
          publishPhase(p.phase, p.message);
        }
        return !stop_ && ros::ok();
      });
      if (!result.complete) {
        ROS_WARN("learner: stopped; the same launch resumes from %s", options_.run_dir.c_str());
        phase_ = "stopped";
      } else {
        ROS_INFO("learner: pipeline complete in %.1f s; summary %s", result.seconds,
                 result.summary_file.c_str());
        phase_ = "report";
        if (options_.report && options_.distributed.rank == 0) writeReport(pipeline.dataset());
        phase_ = "done";
      }
      publishPhase(phase_);
    } catch (const std::exception& e) {
      ROS_ERROR("learner: FAILED: %s", e.what());
      failed_ = true;
      phase_ = "failed";
      publishPhase("failed", e.what());
    }
    training_ = false;
    finished_ = true;
    if (!failed_ && !options_.exit_when_done)
      ROS_INFO("learner: ready for 'rosservice call %s'", relabel_srv_.getService().c_str());
  }

  // TR table and t-SNE picture of every trained encoder (evaluation-only ground truth).
  void writeReport(const DemoDataset& dataset) {
    try {
      const std::vector<int> tasks = readTrueTasks(dataset);
      RetrievalReportOptions ro;
      ro.out_dir = reportDir(options_.run_dir);
      ro.ks = pipeline_options_.report_ks;
      ro.threads = config_.threads;
      ro.git_commit = git_commit_;
      const RetrievalReport r =
          writeRetrievalReport(pipelineReportEntries(options_.run_dir), dataset, tasks, ro);
      ROS_INFO("learner: retrieval report %s%s", r.markdown_file.c_str(),
               r.tsne_error.empty() ? "" : (" (" + r.tsne_error + ")").c_str());
    } catch (const std::exception& e) {
      ROS_WARN("learner: no retrieval report: %s", e.what());
    }
  }

  bool onRelabel(ssosil_msgs::Relabel::Request& req, ssosil_msgs::Relabel::Response& res) {
    res.success = false;
    res.tr_score = -1.0f;
    if (training_) {
      res.message = "refused: the learner is busy (phase '" + phase_.get() +
                    "'); call relabel when the pipeline has finished (launch with "
                    "exit_when_done:=false to keep the node up)";
      ROS_WARN("learner: relabel %s", res.message.c_str());
      return true;
    }
    std::unique_lock<std::mutex> busy(relabel_mutex_, std::try_to_lock);
    if (!busy.owns_lock()) {
      res.message = "refused: another relabel is running";
      return true;
    }
    std::shared_ptr<const DemoDataset> dataset;
    LabelSet labels;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      if (!dataset_ || !labels_) {
        res.message = "refused: no dataset is loaded (" + phase_.get() + ")";
        return true;
      }
      dataset = dataset_;
      labels = *labels_;
    }
    try {
      RelabelRequest request;
      static_cast<RelabelSettings&>(request) = pipeline_options_;
      request.k = req.k;
      request.label_clusters = 0;  // the service pairs only
      request.round = req.round == 0 ? nextRound() : req.round;
      request.threads = config_.threads;
      request.out_dir = relabelDir(options_.run_dir, request.round);
      request.teacher_checkpoint = relabellingRunDir(options_.run_dir, request.round);
      request.report_ks = pipeline_options_.report_ks;
      if (req.round < 0) throw ConfigError("round must be >= 0, got " + std::to_string(req.round));
      RelabelHooks hooks;
      hooks.log = [](const std::string& line) { ROS_INFO("learner: %s", line.c_str()); };
      hooks.git_commit = git_commit_;
      const RelabelResult r = relabel(request, *dataset, labels, hooks);
      res.success = true;
      res.round = r.round;
      res.num_demos = static_cast<std::uint32_t>(r.num_demos);
      res.num_unlabelled = static_cast<std::uint32_t>(r.num_unlabelled);
      res.num_pairs = static_cast<std::uint32_t>(r.num_pairs);
      res.tr_score = static_cast<float>(r.tr_score);
      res.teacher_checkpoint = r.teacher_checkpoint;
      res.files = r.files;
      res.seconds = static_cast<float>(r.seconds);
      res.message = "round " + std::to_string(r.round) + ": " + std::to_string(r.num_pairs) +
                    " pseudo-pairs for " + std::to_string(r.num_unlabelled) +
                    " unlabelled demos into " + r.dir;
      ROS_INFO("learner: relabel %s (TR@%d %.3f, %.2f s)", res.message.c_str(), r.k, r.tr_score,
               r.seconds);
    } catch (const std::exception& e) {
      res.message = std::string("refused: ") + e.what();
      ROS_WARN("learner: relabel %s", res.message.c_str());
    }
    return true;
  }

  // The round after the latest trained encoder: 1 + the number of finished students.
  int nextRound() const {
    int r = 1;
    while (hasCheckpoint(relabellingRunDir(options_.run_dir, r + 1))) ++r;
    return r;
  }

  void publish(const StepMetrics& m, const std::string& phase) {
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

  void publishPhase(const std::string& phase, const std::string& message = "") {
    ssosil_msgs::TrainingProgress msg;
    msg.header.stamp = ros::Time::now();
    msg.phase = phase;
    msg.message = message;
    progress_pub_.publish(msg);
  }

  // A string readable from the service thread while the worker changes it.
  class SharedString {
   public:
    SharedString& operator=(const std::string& s) {
      std::lock_guard<std::mutex> lock(m_);
      s_ = s;
      return *this;
    }
    std::string get() const {
      std::lock_guard<std::mutex> lock(m_);
      return s_;
    }
    operator std::string() const { return get(); }

   private:
    mutable std::mutex m_;
    std::string s_ = "loading";
  };

  LearnerNodeOptions options_;
  ExperimentConfig config_;
  PipelineOptions pipeline_options_;
  std::string git_commit_;
  ros::Publisher progress_pub_;
  ros::ServiceServer relabel_srv_;
  std::mutex state_mutex_;  // dataset_, labels_
  std::shared_ptr<const DemoDataset> dataset_;
  std::unique_ptr<LabelSet> labels_;
  std::mutex relabel_mutex_;
  SharedString phase_;
  std::atomic<bool> training_{true};  // loading or running the pipeline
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
    // Service calls (a relabel takes seconds) run here, not in the training thread.
    while (ros::ok() && !(exit_when_done && node.finished())) {
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
    return node.failed() ? 1 : 0;
  } catch (const std::exception& e) {
    ROS_FATAL("learner_node: %s", e.what());
    return 1;
  }
}
