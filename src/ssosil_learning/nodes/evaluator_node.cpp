// evaluator_node: closed-loop evaluation of a one-shot policy against sim_node. Per seed,
// `trials` episodes on training tasks and as many on held-out tasks: each is conditioned on a
// demo never used in training (the labels file's validation / held_out sections), resets the
// sim with a fresh seed and runs in lockstep until the episode ends. Writes results.md,
// summary.csv, trials.csv and results.json to ~out, then exits (0 when every episode ran).
//
// The evaluator owns the policy (PolicyRunner) rather than calling policy_node's set_demo:
// one ROS hop less per step, and no set_demo / episode-running hand-shake per trial. It
// drives the sim exactly as policy_node does (image and status paired by stamp, the action
// answering observation_seq = status.step with the observation's stamp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/SimState.h>
#include <ssosil_msgs/reset_client.h>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/ground_truth.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/policy/evaluation.h"
#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/policy/rollout_video.h"
#include "ssosil_learning/ros_glue/policy_params.h"
#include "ssosil_learning/ros_glue/sim_client.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace {

using Clock = std::chrono::steady_clock;

// Pointmass: agent, target and distractor. A scene: the effector, the current goal and the
// nearest other object. Pinpad: none.
void notePositions(TrialResult& r, const ssosil_msgs::SimState& s) {
  if (s.env == "pinpad" || s.object_positions.size() < 2) return;
  PointmassPositions p;
  p.agent_x = s.agent_position.x;
  p.agent_y = s.agent_position.y;
  if (s.env == "pointmass") {
    p.target_x = s.object_positions[0].x;
    p.target_y = s.object_positions[0].y;
    p.distractor_x = s.object_positions[1].x;
    p.distractor_y = s.object_positions[1].y;
  } else {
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
    if (!std::isfinite(nearest)) return;
  }
  notePositions(r, p);
}

}  // namespace

class EvaluatorNode {
 public:
  EvaluatorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : config_(loadEvalConfig(pnh)) {
    ros::NodeHandle sim(nh, config_.sim_ns);
    sim_ = std::make_unique<SimClient>(
        sim, [this](const SimClient::Status::ConstPtr& s) { onStatus(s); },
        [this](const SimClient::Image::ConstPtr& image, const SimClient::Status::ConstPtr&) {
          onImage(image);
        });
    state_sub_ = sim.subscribe("state", 20, &EvaluatorNode::onState, this,
                               ros::TransportHints().tcpNoDelay());
    reset_ = ssosil_msgs::ResetClient(sim);
  }

  // Runs the whole evaluation; throws on set-up errors (labels, dataset, checkpoint, sim).
  int run() {
    const auto t0 = Clock::now();
    EvalReport report;
    report.config = config_;
    report.started = utcNow();
    report.git_commit = sourceGitCommit();

    const LabelSet labels = LabelSet::load(config_.labels_file);
    if (!labels.env.empty() && labels.env != config_.env)
      throw ConfigError("~env is '" + config_.env + "' but labels file " + config_.labels_file +
                        " is for '" + labels.env + "'");
    report.dataset_fingerprint = labels.dataset_fingerprint;
    DemoDataset demos;
    const LabelSet conditioning = conditioningLabels(labels, demos);
    // Trials start from no situation of a training demo nor of a conditioning demo.
    std::set<std::uint32_t> avoid = demoSeedsOfLabels(labels);
    for (std::uint32_t s : demoSeedsOfLabels(conditioning)) avoid.insert(s);

    waitForSim();

    Checkpoints checkpoints;
    for (std::size_t si = 0; si < config_.seeds.size(); ++si) {
      const int seed = config_.seeds[si];
      if (config_.policy == "checkpoint")
        checkpoints.use(config_.checkpointFor(si), seed, labels, config_, report);
      // Videos of the first seed's trials only: one seed shows what the rollouts look like.
      VideoQuota videos(si == 0 ? config_.videos : 0);
      runSeed(seed, planTrials(conditioning, config_.trials, seed, avoid, config_.demos_per_trial),
              checkpoints.runner.get(), demos, videos, report);
    }
    report.checkpoint_step = joined(checkpoints.steps);
    report.checkpoint_fingerprint = joined(checkpoints.fingerprints);
    report.rule = rule_;
    report.seeds = aggregate(config_, report.trials, rule_);
    if (const int other = trialsWithOtherDemoRule(report))
      ROS_WARN(
          "evaluator: %d trials were conditioned on demos recorded under another success "
          "hold than the sim's %d steps",
          other, rule_.hold_steps);
    report.compute_seconds = secondsSince(t0);
    for (const std::string& path : writeEvalReport(report))
      ROS_INFO("evaluator: wrote %s", path.c_str());
    ROS_INFO("evaluator: all seeds: train %s, held_out %s",
             successText(report.pooledTrain()).c_str(),
             successText(report.pooledHeldOut()).c_str());
    std::cout << formatMarkdown(report) << std::flush;
    int failed = 0;
    for (const auto& t : report.trials) failed += t.error.empty() ? 0 : 1;
    if (failed > 0) ROS_WARN("evaluator: %d episodes did not run to their end", failed);
    return failed > 0 ? 1 : 0;
  }

 private:
  // The policy of each seed's checkpoint, loaded when it changes, and what the report says
  // of the checkpoints used.
  struct Checkpoints {
    std::unique_ptr<PolicyRunner> runner;
    std::string loaded;
    std::vector<std::string> steps, fingerprints;

    void use(const std::string& checkpoint, int seed, const LabelSet& labels,
             const EvalConfig& config, EvalReport& report) {
      if (checkpoint == loaded) return;
      PolicyRunnerConfig rc;
      rc.checkpoint = checkpoint;
      rc.env = config.env;
      rc.threads = config.threads;
      rc.precision = config.precision;
      runner = std::make_unique<PolicyRunner>(rc);
      loaded = checkpoint;
      report.oracle = runner->isOracle();
      const CheckpointSummary cs = runner->checkpoint();
      steps.push_back(cs.dir + "@" + std::to_string(cs.step));
      if (!cs.dataset_fingerprint.empty() &&
          std::find(fingerprints.begin(), fingerprints.end(), cs.dataset_fingerprint) ==
              fingerprints.end())
        fingerprints.push_back(cs.dataset_fingerprint);
      if (!labels.dataset_fingerprint.empty() && !cs.dataset_fingerprint.empty() &&
          labels.dataset_fingerprint != cs.dataset_fingerprint)
        ROS_WARN("evaluator: checkpoint %s was trained on dataset %s, the labels file is of %s",
                 cs.dir.c_str(), cs.dataset_fingerprint.c_str(),
                 labels.dataset_fingerprint.c_str());
      ROS_INFO("evaluator: seed %d: checkpoint %s (step %ld, %d threads)", seed, cs.dir.c_str(),
               static_cast<long>(cs.step), runner->numThreads());
    }
  };

  static std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
    return out;
  }

  // The labels whose validation and held_out demos condition the trials, with those demos
  // loaded into `demos`: the labels' own, or with ~demos every demo of that directory that
  // shows its task.
  LabelSet conditioningLabels(const LabelSet& labels, DemoDataset& demos) const {
    if (config_.demos_dir.empty()) {
      demos = loadConditioningDemos(labels);
      return labels;
    }
    demos = DemoDataset::load(config_.demos_dir);
    if (demos.env() != config_.env)
      throw DataError("demos " + config_.demos_dir + " are '" + demos.env() + "', ~env is '" +
                      config_.env + "'");
    std::vector<std::string> files;
    for (std::size_t i = 0; i < demos.numEpisodes(); ++i) files.push_back(demos.episode(i).file);
    std::vector<std::string> left_out;
    LabelSet conditioning = conditioningFrom(labels, files, readEpisodeTruth(demos), &left_out);
    for (std::size_t i = 0; i < left_out.size() && i < 5; ++i)
      ROS_WARN("evaluator: not conditioning on %s", left_out[i].c_str());
    ROS_INFO(
        "evaluator: %zu training-task and %zu held-out conditioning demos from %s (%zu left "
        "out)",
        conditioning.validation.size(), conditioning.held_out.size(), config_.demos_dir.c_str(),
        left_out.size());
    return conditioning;
  }

  // Only the demos kept out of training are read (and only for the one-shot policy).
  DemoDataset loadConditioningDemos(const LabelSet& labels) const {
    if (config_.policy != "checkpoint") return DemoDataset();
    DatasetLoadOptions options;
    for (const auto& d : labels.validation) options.only_files.push_back(d.file);
    for (const auto& d : labels.held_out) options.only_files.push_back(d.file);
    if (options.only_files.empty())
      throw DataError("labels file " + config_.labels_file +
                      " has no validation or held-out demos to condition on");
    DemoDataset demos = DemoDataset::load(config_.dataset_dir, options);
    if (demos.env() != config_.env)
      throw DataError("dataset " + config_.dataset_dir + " is '" + demos.env() + "', ~env is '" +
                      config_.env + "'");
    ROS_INFO("evaluator: %zu conditioning demos from %s", demos.numEpisodes(),
             config_.dataset_dir.c_str());
    return demos;
  }

  void runSeed(int seed, const std::vector<EvalTrial>& plan, PolicyRunner* runner,
               const DemoDataset& demos, VideoQuota& videos, EvalReport& report) {
    const auto seed_t0 = Clock::now();
    auto last_log = Clock::now();
    std::map<std::string, GroupRate> so_far;
    std::size_t done = 0;
    for (const EvalTrial& trial : plan) {
      if (!ros::ok()) throw LearningError("interrupted");
      std::unique_ptr<RolloutVideo> video;
      if (videos.open(trial.group)) video = videoFor(trial, runner, demos);
      TrialResult r = runTrial(trial, runner, demos, video.get());
      if (video && r.error.empty() && videos.take(trial.group, r.success))
        writeVideo(*video, trial, r, report);
      report.total_steps += r.steps;
      GroupRate& g = so_far[trial.group];
      g.successes += r.success ? 1 : 0;
      g.trials += 1;
      if (!r.error.empty())
        ROS_WARN("evaluator: seed %d %s trial %d (task %d): %s", seed, trial.group.c_str(),
                 trial.index, trial.task_id, r.error.c_str());
      report.trials.push_back(std::move(r));
      ++done;
      if (secondsSince(last_log) > 10.0) {
        last_log = Clock::now();
        ROS_INFO("evaluator: seed %d: %zu/%zu trials, %s", seed, done, plan.size(),
                 progressText(so_far).c_str());
      }
    }
    ROS_INFO("evaluator: seed %d done in %.1f s: %s", seed, secondsSince(seed_t0),
             progressText(so_far).c_str());
  }

  // A video of the trial, with its conditioning demo's frames (none for the random policy).
  static std::unique_ptr<RolloutVideo> videoFor(const EvalTrial& trial, PolicyRunner* runner,
                                                const DemoDataset& demos) {
    auto video = std::make_unique<RolloutVideo>(demos.imageWidth(), demos.imageHeight());
    const long e = demos.findEpisode(trial.demo_file);
    if (runner && e >= 0)
      for (int t = 0; t < demos.episode(static_cast<std::size_t>(e)).num_frames; ++t)
        video->addDemoFrame(demos.frame(static_cast<std::size_t>(e), t));
    return video;
  }

  // A video that cannot be written is a warning: the evaluation's results matter more.
  void writeVideo(const RolloutVideo& video, const EvalTrial& trial, const TrialResult& r,
                  EvalReport& report) {
    const std::string name = "videos/" + videoFileName(trial, r.success);
    const std::string caption = "task " + std::to_string(trial.task_id) + ": " +
                                (r.success ? "success at step " + std::to_string(r.success_step)
                                           : "failure (" + std::to_string(r.steps) + " steps)");
    try {
      video.write(config_.out_dir + "/" + name, caption, 10.0);
      report.videos.push_back(name);
    } catch (const std::exception& e) {
      ROS_WARN("evaluator: %s", e.what());
    }
  }

  static std::string progressText(const std::map<std::string, GroupRate>& so_far) {
    std::string out;
    for (const auto& [group, g] : so_far)
      out += (out.empty() ? "" : ", ") + group + " " + successText(g);
    return out;
  }

  // The image of an observation whose status has come (paired by stamp).
  void onImage(const sensor_msgs::Image::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      image_ = msg;
    }
    cv_.notify_all();
  }

  // The sim's privileged state: only for the trial's distance columns, never a policy input.
  void onState(const ssosil_msgs::SimState::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      state_ = msg;
    }
    cv_.notify_all();
  }

  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      status_ = msg;
    }
    cv_.notify_all();
  }

  void waitForSim() {
    if (!reset_.waitForService(30.0))
      throw LearningError("the sim's reset service " + reset_.name() + " did not appear in 30 s");
    if (!sim_->waitForSubscriber(10.0))
      throw LearningError("the sim does not subscribe to " + sim_->actionPublisher().getTopic());
    // The random baseline acts in the sim's own action space (a scene file's may be anything).
    const ros::NodeHandle sim(config_.sim_ns);
    std::string action_type;
    if (sim.getParam("action_type", action_type) && sim.getParam("action_dim", action_dim_)) {
      discrete_actions_ = action_type == "discrete";
    } else {  // a sim that does not say: the built-ins' spaces
      discrete_actions_ = config_.env == "pinpad";
      action_dim_ = discrete_actions_ ? 5 : 2;
    }
  }

  // By name where the labels name their tasks (the sim finds the id), else by id.
  bool reset(int task, const std::string& task_name, std::uint32_t seed, std::uint64_t* episode,
             std::string* error) {
    ssosil_msgs::Reset srv;
    srv.request.task_id = task;
    srv.request.task_name = task_name;
    srv.request.seed = seed;
    if (!reset_.call(srv, error)) return false;
    *episode = srv.response.episode;
    return true;
  }

  TrialResult runTrial(const EvalTrial& trial, PolicyRunner* runner, const DemoDataset& demos,
                       RolloutVideo* video) {
    TrialResult r;
    r.trial = trial;
    const auto t0 = Clock::now();
    std::unique_ptr<RandomPolicy> random;
    try {
      if (runner) {
        std::vector<std::string> files = {trial.demo_file};
        files.insert(files.end(), trial.more_demo_files.begin(), trial.more_demo_files.end());
        std::vector<std::size_t> episodes;
        for (const auto& f : files) {
          const long e = demos.findEpisode(f);
          if (e < 0) throw DataError("demo " + f + " is not in the dataset");
          episodes.push_back(static_cast<std::size_t>(e));
        }
        runner->setDemos(demos, episodes);
        r.demo_success_hold_steps = demos.episode(episodes[0]).success_hold_steps;
        runner->resetEpisode();
      } else {
        random = std::make_unique<RandomPolicy>(discrete_actions_, action_dim_,
                                                trial.reset_seed ^ 0x9e3779b9u);
      }
    } catch (const std::exception& e) {
      r.error = e.what();
      return r;
    }
    std::uint64_t episode = 0;
    if (!reset(trial.task_id, trial.task_name, trial.reset_seed, &episode, &r.error)) return r;

    const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(config_.episode_timeout));
    std::uint32_t expected_step = 0;
    while (true) {
      sensor_msgs::Image::ConstPtr image;
      ssosil_msgs::EpisodeStatus::ConstPtr status;
      ssosil_msgs::SimState::ConstPtr state;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // A sim that publishes its state (ours does, before the status of each observation)
        // is waited for, so the final distances are those of the last observation.
        const bool with_state = state_ != nullptr;
        const bool ready = cv_.wait_until(lock, deadline, [&] {
          return status_ && status_->episode == episode &&
                 (!with_state || state_->header.stamp == status_->header.stamp) &&
                 (status_->done || (status_->step == expected_step && image_ &&
                                    image_->header.stamp == status_->header.stamp));
        });
        if (!ready || !ros::ok()) {
          r.error = "timeout at step " + std::to_string(expected_step) + " after " +
                    std::to_string(config_.episode_timeout) + " s";
          r.steps = static_cast<int>(expected_step);
          r.seconds = secondsSince(t0);
          return r;
        }
        image = image_;
        status = status_;
        if (state_ && state_->header.stamp == status->header.stamp) state = state_;
      }
      if (state) notePositions(r, *state);
      if (video && image && image->header.stamp == status->header.stamp &&
          static_cast<int>(image->width) == video->width() &&
          static_cast<int>(image->height) == video->height() && image->encoding == "rgb8" &&
          image->data.size() >= static_cast<std::size_t>(video->width()) * video->height() * 3)
        video->addFrame(image->data.data());
      if (status->success && r.success_step == 0) r.success_step = static_cast<int>(status->step);
      if (status->done) {
        noteRule(*status);  // once per trial: every status carries the rule
        r.success = status->success;
        r.steps = static_cast<int>(status->step);
        break;
      }
      if (status->env != config_.env) {
        r.error = "the sim runs '" + status->env + "', ~env is '" + config_.env + "'";
        return r;
      }
      PolicyAction a;
      if (runner) {
        a = runner->act(image->data.data(), static_cast<int>(image->width),
                        static_cast<int>(image->height));
        if (!a) {
          r.error = "act failed at step " + std::to_string(status->step) + ": " + a.error;
          r.steps = static_cast<int>(status->step);
          r.seconds = secondsSince(t0);
          return r;
        }
      } else if (random->isDiscrete()) {
        a.discrete = true;
        a.index = random->discrete();
      } else {
        a.continuous = random->continuous();
      }
      sim_->send(SimClient::actionFor(*status, a), 0.0);
      expected_step = status->step + 1;
    }
    r.seconds = secondsSince(t0);
    return r;
  }

  // The sim's success rule, as its status reports it; a change mid-evaluation is an error.
  void noteRule(const ssosil_msgs::EpisodeStatus& status) {
    SuccessRule rule;
    rule.max_steps = static_cast<int>(status.max_steps);
    rule.hold_steps = static_cast<int>(status.success_hold_steps);
    rule.radius = status.success_radius;
    if (rule_.max_steps == 0) {
      rule_ = rule;
    } else if (rule.max_steps != rule_.max_steps || rule.hold_steps != rule_.hold_steps ||
               rule.radius != rule_.radius) {
      throw LearningError("the sim's success rule changed during the evaluation");
    }
  }

  EvalConfig config_;
  SuccessRule rule_;
  std::unique_ptr<SimClient> sim_;
  ros::Subscriber state_sub_;
  ssosil_msgs::ResetClient reset_;

  std::mutex mutex_;
  std::condition_variable cv_;
  sensor_msgs::Image::ConstPtr image_;
  ssosil_msgs::EpisodeStatus::ConstPtr status_;
  ssosil_msgs::SimState::ConstPtr state_;
  bool discrete_actions_ = false;  // the sim's action space (waitForSim)
  int action_dim_ = 2;             // continuous: values per action; discrete: moves
};

}  // namespace ssosil_learning

int main(int argc, char** argv) {
  ros::init(argc, argv, "evaluator_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  // Callbacks on one spinner thread; the policy runs on this (main) thread.
  ros::AsyncSpinner spinner(1);
  spinner.start();
  try {
    ssosil_learning::EvaluatorNode node(nh, pnh);
    const int rc = node.run();
    spinner.stop();
    return rc;
  } catch (const std::exception& e) {
    ROS_FATAL("evaluator_node: %s", e.what());
    spinner.stop();
    return 1;
  }
}
