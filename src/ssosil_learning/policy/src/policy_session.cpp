// PolicySession: the checkpoint, its conditioning, the status and the periodic checks. The
// two ways of acting are in policy_session_acting.cpp.
#include "ssosil_learning/policy/policy_session.h"

#include <random>
#include <utility>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

PolicySession::PolicySession(PolicyNodeOptions options, PolicySessionPort& port)
    : options_(std::move(options)), port_(port) {
  if (!options_.robot.empty()) robot_ = loadRobotConfig(options_.robot);
  if (!options_.checkpoint.empty()) runner_ = makeRunner(options_.checkpoint);
  if (!options_.demos.empty()) {
    if (!runner_) throw ConfigError("~demo needs ~checkpoint");
    const DemoSummary s = runner_->setDemosFromBags(options_.demos, options_.demo_image_topic);
    ++conditionings_;
    logConditioned(s);
  }
  next_seed_ = options_.seed >= 0 ? static_cast<std::uint32_t>(options_.seed)
                                  : static_cast<std::uint32_t>(std::random_device{}());
  if (cameraMode()) pacer_ = std::make_unique<CameraPacer>(options_.rate, options_.frame_timeout);
}

std::string PolicySession::cameraTopic() const {
  if (!options_.camera_topic.empty()) return options_.camera_topic;
  if (robot_ && !robot_->image_topic.empty()) return robot_->image_topic;
  throw ConfigError("camera mode needs ~camera_topic or an image_topic in the robot file " +
                    options_.robot);
}

std::string PolicySession::describeModel() const {
  if (!runner_) return "no checkpoint yet (call policy/load_checkpoint)";
  return "checkpoint " + runner_->checkpointDir() + " (" + runner_->env() + ", step " +
         std::to_string(runner_->step()) + ")";
}

std::unique_ptr<PolicyRunner> PolicySession::makeRunner(const std::string& checkpoint) const {
  PolicyRunnerConfig c;
  c.checkpoint = checkpoint;
  c.env = options_.env;
  c.threads = options_.threads;
  c.precision = options_.precision;
  c.image_width = options_.image_width;
  c.image_height = options_.image_height;
  auto runner = std::make_unique<PolicyRunner>(c);
  if (robot_)
    robot_->command.checkModel(runner->actionDim(), runner->discrete(), runner->actionClasses(),
                               "checkpoint " + runner->checkpointDir());
  return runner;
}

bool PolicySession::episodeRunning() const {
  return pacer_ ? pacer_->running() : acted_in_episode_ && !episode_done_;
}

std::string PolicySession::runningText() const {
  return "an episode is running (episode " + std::to_string(episode_) + ", step " +
         std::to_string(last_step_) +
         "); demos and checkpoints change only between episodes "
         "(after the sim's status says done). Previous conditioning kept";
}

void PolicySession::logThrottled(LogLevel level, const std::string& site, double period,
                                 const std::string& text) {
  const double now = port_.now();
  const auto it = last_logged_.find(site);
  if (it != last_logged_.end() && now - it->second < period) return;
  last_logged_[site] = now;
  port_.log(level, text);
}

void PolicySession::logConditioned(const DemoSummary& s) {
  const std::string task = s.task_id >= 0
                               ? "task " + std::to_string(s.task_id) + " '" + s.task_name + "'"
                               : std::string("task unknown");
  port_.log(LogLevel::Info,
            "conditioned on " + s.source + " (" + task + ", " + std::to_string(s.num_frames) +
                " frames of " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                (s.verified ? ", content digest verified" : ", content digest not checked") + ")");
}

void PolicySession::onConditioned(const DemoSummary& s) {
  ++conditionings_;
  last_error_.clear();
  logConditioned(s);
  publishStatus();
  maybeAct();  // an episode waiting at its first observation starts now
}

// --- checkpoints and demos ---------------------------------------------------------------------

CheckpointOutcome PolicySession::loadCheckpoint(const std::string& path) {
  CheckpointOutcome res;
  try {
    if (episodeRunning()) throw CheckpointError(runningText());
    auto next = makeRunner(resolvePath(options_.base_dir, path));
    std::string note;
    if (runner_ && runner_->conditioned()) {
      try {
        next->setDemos(runner_->demoRecordings());
        ++conditionings_;
        note = "; still conditioned on " + next->demo().source;
      } catch (const DemoError& e) {
        note = std::string("; now unconditioned: the current demo does not fit (") + e.what() + ")";
      }
    }
    runner_ = std::move(next);
    runner_->resetEpisode();
    if (pacer_) port_.commandsFor(*runner_);
    res.success = true;
    res.message = "loaded " + runner_->checkpointDir() + note;
    res.env = runner_->env();
    res.step = runner_->step();
    res.conditioned = runner_->conditioned();
    last_error_.clear();
    port_.log(LogLevel::Info, res.message);
    publishStatus();
    maybeAct();
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    res.conditioned = runner_ && runner_->conditioned();
    last_error_ = e.what();
    port_.log(LogLevel::Warn, std::string("load_checkpoint refused: ") + e.what());
    publishStatus();
  }
  return res;
}

DemoOutcome PolicySession::setDemos(const std::vector<std::string>& bag_paths) {
  DemoOutcome res;
  try {
    if (!runner_) throw ConfigError("no checkpoint loaded (call policy/load_checkpoint first)");
    if (episodeRunning()) throw DemoError(runningText());
    std::vector<std::string> bags;
    for (const auto& p : bag_paths) bags.push_back(resolvePath(options_.base_dir, p));
    if (bags.empty()) throw DemoError("set_demo: give bag_path or bag_paths");
    const DemoSummary s = runner_->setDemosFromBags(bags, options_.demo_image_topic);
    onConditioned(s);
    res.success = true;
    res.message = "conditioned on " + s.source;
    res.demos = static_cast<std::uint32_t>(std::max<std::size_t>(1, s.parts.size()));
    res.task_id = s.task_id;
    res.frames = static_cast<std::uint32_t>(s.num_frames);
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    last_error_ = e.what();
    port_.log(LogLevel::Warn, std::string("set_demo refused: ") + e.what());
    publishStatus();
  }
  return res;
}

std::string PolicySession::offerDemo(RecordedDemo demo) {
  if (episodeRunning()) {
    port_.log(LogLevel::Info, "demo from " + demo.source + " (" + std::to_string(demo.num_frames) +
                                  " frames) takes effect when episode " + std::to_string(episode_) +
                                  " ends");
    pending_demo_ = std::move(demo);
    last_error_.clear();
    publishStatus();
    return "demo of " + std::to_string(pending_demo_->num_frames) +
           " frames takes effect when episode " + std::to_string(episode_) + " ends";
  }
  return applyDemo(demo);
}

std::string PolicySession::applyDemo(const RecordedDemo& demo) {
  try {
    if (!runner_) throw ConfigError("no checkpoint loaded: demo from " + demo.source + " dropped");
    const DemoSummary s = runner_->setDemo(demo);
    onConditioned(s);
    return "conditioned on " + s.source + " (" + std::to_string(s.num_frames) + " frames)";
  } catch (const std::exception& e) {
    return refuseDemo(e.what());
  }
}

std::string PolicySession::refuseDemo(const std::string& why) {
  last_error_ = why;
  logThrottled(LogLevel::Error, "demo_refused", 1.0, "played demo refused: " + why);
  publishStatus();
  return why;
}

void PolicySession::applyPendingDemo() {
  if (!pending_demo_) return;
  const RecordedDemo demo = std::move(*pending_demo_);
  pending_demo_.reset();
  applyDemo(demo);
}

// --- status and periodic checks ----------------------------------------------------------------

void PolicySession::tick() {
  const double now = port_.now();
  if (awaiting_answer_ && !sim_stuck_ && now - action_time_ > options_.stuck_timeout) {
    sim_stuck_ = true;
    port_.log(LogLevel::Warn,
              "no new observation " + formatFixed(options_.stuck_timeout, 1) +
                  " s after the action for step " + std::to_string(answered_step_) +
                  " of episode " + std::to_string(episode_) +
                  " (is the sim in lockstep and running? did it reject the action? see its "
                  "status); sending the action once more");
    port_.resendAction();
    publishStatus();
  }
  startOwnEpisode();
  if (now - last_status_ >= options_.status_period) publishStatus();
}

PolicySessionStatus PolicySession::status() const {
  PolicySessionStatus s;
  s.loaded = static_cast<bool>(runner_);
  if (runner_) {
    s.checkpoint = runner_->checkpointDir();
    s.env = runner_->env();
    s.conditioned = runner_->conditioned();
    if (s.conditioned) {
      const DemoSummary d = runner_->demo();
      s.demo_source = d.source;
      s.demo_task_id = d.task_id;
      s.demo_frames = static_cast<std::uint32_t>(d.num_frames);
      s.embedding = runner_->embedding();
    }
  }
  if (!s.conditioned) s.demo_task_id = -1;
  if (pending_demo_) s.demo_pending = pending_demo_->source;
  s.observations_unanswered = observations_unanswered_;
  s.conditionings = conditionings_;
  s.episode_running = episodeRunning();
  s.episode = episode_;
  s.step = answered_step_ >= 0 ? static_cast<std::uint32_t>(answered_step_) : 0;
  s.actions = actions_;
  s.sim_stuck = sim_stuck_;
  s.mode = pacer_ ? "camera" : "lockstep";
  if (pacer_) {
    s.frames = static_cast<std::uint32_t>(pacer_->received());
    s.frames_dropped = static_cast<std::uint32_t>(pacer_->dropped());
    s.frames_lost = pacer_->lost();
    s.zero_commands = zero_commands_;
    s.latency_ms_p50 = static_cast<float>(1e3 * pacer_->latencyPercentile(0.5));
    s.latency_ms_p99 = static_cast<float>(1e3 * pacer_->latencyPercentile(0.99));
  }
  s.last_error = last_error_;
  return s;
}

void PolicySession::publishStatus() {
  port_.publishStatus(status());
  last_status_ = port_.now();
}

}  // namespace ssosil_learning
