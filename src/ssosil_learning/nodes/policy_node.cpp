// policy_node: the one-shot policy. Loads a checkpoint, is conditioned on one demo (a bag
// path in ~demo or the set_demo service, or a bag played with `rosbag play --prefix /demo`)
// and then answers every observation of the sim in lockstep.
//
// Topics and services (relative, so ns= and <remap> work):
//   <sim_ns>/image, <sim_ns>/status (sub)  observation and its step (paired by stamp)
//   <sim_ns>/action (pub)                  observation_seq = status.step, stamp = image stamp
//   <sim_ns>/reset (client)                only with ~episodes > 0 (policy.launch)
//   <demo_topic_prefix>/image, /image/compressed, /episode_info (sub)   a demo played with
//       rosbag play: a bag of our recorder (`rosbag play -p /demo BAG`) or any image bag
//       (`rosbag play BAG /camera/image:=/demo/image`), which takes effect when its frames
//       stop for ~demo_gap s or on policy/finish_demo
//   policy/set_demo (srv, ssosil_msgs/SetDemo)  a bag path (our recorder's or any image bag;
//       ~demo_image_topic picks the topic of a bag with several)
//   policy/finish_demo (srv, std_srvs/Trigger)  the played frames so far are the demo
//   policy/load_checkpoint (srv, ssosil_msgs/LoadCheckpoint)
//   policy/status (pub, ssosil_msgs/PolicyStatus, latched)
//
// Camera mode (~robot or ~camera_topic: a robot, no sim), instead of the sim's topics:
//   <camera_topic> (sub, sensor_msgs/Image; with ~image_transport compressed,
//                   <camera_topic>/compressed, sensor_msgs/CompressedImage)
//   the robot file's command topic (pub, its type), or ~action_topic (ssosil_msgs/Action)
//   policy/start, policy/stop (srv, std_srvs/Trigger)  an episode runs from start to stop:
//       the policy acts on the latest frame (on each, or at most ~rate Hz), never before
//       start. A zero command goes out on stop, when frames stop for ~frame_timeout, for an
//       action without a command (NaN), and on shutdown.
//
// Documented behaviour: set_demo and load_checkpoint are refused (success false, everything
// kept) while an episode runs, i.e. after this node acted in the sim's current episode and
// before its status says done (camera mode: between start and stop). A demo played on
// topics during an episode waits and takes effect when the episode ends.
#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <random>
#include <utility>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/LoadCheckpoint.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/SetDemo.h>
#include <ssosil_msgs/reset_client.h>
#include <std_srvs/Trigger.h>

#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/policy/camera_pacer.h"
#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/ros_glue/camera_input.h"
#include "ssosil_learning/ros_glue/command_publisher.h"
#include "ssosil_learning/ros_glue/demo_gatherer.h"
#include "ssosil_learning/ros_glue/policy_params.h"
#include "ssosil_learning/ros_glue/sim_client.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

double wallNow() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string joinNs(const std::string& ns, const std::string& name) {
  return ns.empty() ? name : (ns.back() == '/' ? ns + name : ns + "/" + name);
}

}  // namespace

class PolicyNode {
 public:
  PolicyNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : options_(loadPolicyNodeOptions(pnh)),
        gatherer_("topic " + options_.demo_topic_prefix, options_.demo_gap, options_.demo_timeout) {
    // A bad ~checkpoint, ~demo or ~robot is a startup error (main logs it and exits 1).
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

    ros::NodeHandle sim(nh, options_.sim_ns);
    ros::NodeHandle policy(nh, "policy");
    status_pub_ = policy.advertise<ssosil_msgs::PolicyStatus>("status", 10, true);
    if (options_.cameraMode()) {
      setUpCamera(nh, policy);
    } else {
      sim_ = std::make_unique<SimClient>(
          sim, [this](const SimClient::Status::ConstPtr& s) { onStatus(s); },
          [this](const SimClient::Image::ConstPtr& image, const SimClient::Status::ConstPtr&) {
            image_ = image;
            maybeAct();
          });
    }
    // Large queues: rosbag play may publish a whole demo faster than it is handled.
    demo_image_sub_ = nh.subscribe(joinNs(options_.demo_topic_prefix, "image"), 2000,
                                   &PolicyNode::onDemoImage, this);
    demo_compressed_sub_ = nh.subscribe(joinNs(options_.demo_topic_prefix, "image/compressed"),
                                        2000, &PolicyNode::onDemoCompressedImage, this);
    demo_info_sub_ = nh.subscribe(joinNs(options_.demo_topic_prefix, "episode_info"), 10,
                                  &PolicyNode::onDemoInfo, this);
    set_demo_srv_ = policy.advertiseService("set_demo", &PolicyNode::onSetDemo, this);
    finish_demo_srv_ = policy.advertiseService("finish_demo", &PolicyNode::onFinishDemo, this);
    load_srv_ = policy.advertiseService("load_checkpoint", &PolicyNode::onLoadCheckpoint, this);
    if (options_.episodes > 0) reset_ = ssosil_msgs::ResetClient(sim);
    timer_ = nh.createWallTimer(ros::WallDuration(0.05), &PolicyNode::onTimer, this);
    publishStatus();
    const std::string acting = camera_ ? "camera " + camera_->topic() + ", commands " +
                                             commandText() + " between policy/start and policy/stop"
                                       : "sim topics under '" + sim.getNamespace() + "'";
    ROS_INFO("policy: %s; %s, demos played on %s/{image,episode_info}",
             runner_ ? ("checkpoint " + runner_->checkpointDir() + " (" + runner_->env() +
                        ", step " + std::to_string(runner_->step()) + ")")
                           .c_str()
                     : "no checkpoint yet (call policy/load_checkpoint)",
             acting.c_str(), options_.demo_topic_prefix.c_str());
  }

  bool finished() const { return finished_; }

  // After each round of callbacks: camera mode acts on the latest frame here, so frames that
  // came together are acted on once (the others dropped and counted).
  void afterCallbacks() {
    if (camera_) driveCamera(wallNow());
  }

  // Shutdown: a robot driven by this node is told to stop.
  void stopRobot() {
    if (!commands_ || !camera_used_) return;
    sendZero("shutdown");
  }

 private:
  std::unique_ptr<PolicyRunner> makeRunner(const std::string& checkpoint) const {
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

  bool episodeRunning() const {
    return camera_ ? pacer_->running() : acted_in_episode_ && !episode_done_;
  }

  // --- camera mode ---------------------------------------------------------------------------

  void setUpCamera(ros::NodeHandle& nh, ros::NodeHandle& policy) {
    const std::string topic = !options_.camera_topic.empty() ? options_.camera_topic
                              : robot_                       ? robot_->image_topic
                                                             : "";
    if (topic.empty())
      throw ConfigError("camera mode needs ~camera_topic or an image_topic in the robot file " +
                        options_.robot);
    pacer_ = std::make_unique<CameraPacer>(options_.rate, options_.frame_timeout);
    nh_ = nh;
    makeCommands();
    camera_ = std::make_unique<CameraInput>(nh, topic, options_.image_transport, [this](bool ok) {
      if (ok) {
        pacer_->onFrame(wallNow());
        camera_error_.clear();
        return;
      }
      // Not a frame: refused, and counted by the pacer as no frame (lost frames stop the
      // robot after ~frame_timeout).
      if (camera_error_ != camera_->lastError()) {
        camera_error_ = camera_->lastError();
        last_error_ = camera_error_;
        ROS_ERROR("policy: frame refused: %s", camera_error_.c_str());
        publishStatus();
      }
    });
    start_srv_ = policy.advertiseService("start", &PolicyNode::onStart, this);
    stop_srv_ = policy.advertiseService("stop", &PolicyNode::onStop, this);
  }

  // The command publisher fits the checkpoint's action space (ssosil_msgs/Action without a
  // robot file), so it is made again when another checkpoint is loaded.
  void makeCommands() {
    if (!runner_) return;
    const bool discrete = runner_->discrete();
    const int dim = runner_->actionDim();
    if (commands_ && discrete == commands_discrete_ && dim == commands_dim_) return;
    commands_ = std::make_unique<CommandPublisher>(
        nh_, robot_ ? std::optional<CommandMapping>(robot_->command) : std::nullopt,
        options_.action_topic, discrete, dim);
    commands_discrete_ = discrete;
    commands_dim_ = dim;
  }

  std::string commandText() const {
    if (!commands_) return "(after a checkpoint is loaded)";
    return commands_->typeName() + " on " + commands_->topic();
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    if (!runner_ || !runner_->conditioned()) {
      res.success = false;
      res.message = !runner_ ? "no checkpoint loaded (call policy/load_checkpoint first)"
                             : "not conditioned on a demo (call policy/set_demo first)";
      ROS_WARN("policy: start refused: %s", res.message.c_str());
      return true;
    }
    if (pacer_->running()) {
      res.success = true;
      res.message = "already driving (episode " + std::to_string(episode_) + ")";
      return true;
    }
    runner_->resetEpisode();
    pacer_->start(wallNow());
    ++episode_;
    answered_step_ = -1;
    camera_used_ = true;
    res.success = true;
    res.message = "episode " + std::to_string(episode_) + ": acting on " + camera_->topic() +
                  ", commands " + commandText();
    ROS_INFO("policy: %s", res.message.c_str());
    publishStatus();
    return true;
  }

  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    const bool was = pacer_->running();
    pacer_->stop();
    if (commands_) sendZero("stop");
    res.success = true;
    res.message = was ? "episode " + std::to_string(episode_) + " stopped after " +
                            std::to_string(answered_step_ + 1) + " actions; zero command sent"
                      : "not driving; zero command sent";
    ROS_INFO("policy: %s", res.message.c_str());
    applyPendingDemo();
    publishStatus();
    return true;
  }

  std_msgs::Header commandHeader() const {
    std_msgs::Header h = camera_->latest().header;
    h.seq = static_cast<std::uint32_t>(std::max(0L, answered_step_));
    return h;
  }

  void sendZero(const char* why) {
    commands_->publishZero(commandHeader());
    ++zero_commands_;
    ROS_DEBUG("policy: zero command (%s)", why);
  }

  void driveCamera(double now) {
    if (pacer_->framesLost(now)) {
      sendZero("frames lost");
      ROS_WARN(
          "policy: no frame on %s for %.2f s while driving: zero command sent; acting "
          "again when frames come",
          camera_->topic().c_str(), options_.frame_timeout);
      publishStatus();
    }
    if (!pacer_->shouldAct(now)) return;
    const CameraFrame& f = camera_->latest();
    ++answered_step_;
    const PolicyAction a = runner_->act(f.rgb.data(), f.width, f.height);
    ++actions_;
    if (!a) {
      last_error_ = a.error;
      ROS_ERROR_THROTTLE(5.0, "policy: cannot act on %s: %s; zero command sent",
                         camera_->topic().c_str(), a.error.c_str());
      sendZero("act failed");
      return;
    }
    const bool sent = commands_->publish(a, commandHeader());
    pacer_->recordLatency(wallNow() - f.arrival);
    if (!sent) {
      ++zero_commands_;
      last_error_ = "action without a command (NaN, inf or an index without a move) for frame " +
                    std::to_string(answered_step_) + ": zero command sent instead";
      ROS_ERROR_THROTTLE(1.0, "policy: %s", last_error_.c_str());
    }
    if (!acted_in_episode_) {
      acted_in_episode_ = true;
      publishStatus();
    }
  }

  std::string runningText() const {
    return "an episode is running (episode " + std::to_string(episode_) + ", step " +
           std::to_string(last_step_) +
           "); demos and checkpoints change only between episodes "
           "(after the sim's status says done). Previous conditioning kept";
  }

  // --- the sim ---------------------------------------------------------------------------

  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) {
    if (msg->episode != episode_) {
      // A new episode (the sim was reset): the frame stack starts again.
      episode_ = msg->episode;
      acted_in_episode_ = false;
      episode_done_ = false;
      answered_step_ = -1;
      if (runner_) runner_->resetEpisode();
      // A demo that waited for an episode the sim abandoned (reset before done) applies now,
      // before this episode's first action.
      applyPendingDemo();
      publishStatus();
    }
    const bool new_observation = static_cast<long>(msg->step) != last_step_ || !sim_status_;
    sim_status_ = msg;
    last_step_ = msg->step;
    if (new_observation) {
      awaiting_answer_ = false;
      if (sim_stuck_) {
        sim_stuck_ = false;
        ROS_INFO("policy: the sim answers again (episode %lu, step %u)",
                 static_cast<unsigned long>(msg->episode), msg->step);
        publishStatus();
      }
    }
    if (msg->done && !episode_done_) {
      episode_done_ = true;
      if (acted_in_episode_) {
        ROS_INFO("policy: episode %lu done: task %d '%s' seed %u: %s after %u steps",
                 static_cast<unsigned long>(msg->episode), msg->task_id, msg->task_name.c_str(),
                 msg->seed, msg->success ? "SUCCESS" : "FAILURE", msg->step);
        if (own_episode_ == msg->episode) onOwnEpisodeDone(*msg);
      }
      applyPendingDemo();
      publishStatus();
    }
    maybeAct();
  }

  void maybeAct() {
    if (!image_ || !sim_status_) return;
    const ssosil_msgs::EpisodeStatus& st = *sim_status_;
    // The image paired with the latest status (the step comes from the status).
    if (image_->header.stamp != st.header.stamp || st.done || st.episode == 0) return;
    if (!runner_ || !runner_->conditioned()) {
      // Counted once per observation, so that a caller can tell it came and was not answered.
      if (unanswered_ != std::make_pair(st.episode, st.step)) {
        unanswered_ = {st.episode, st.step};
        ++observations_unanswered_;
        publishStatus();
      }
      return;
    }
    if (static_cast<long>(st.step) == answered_step_) return;
    if (st.env != runner_->env()) {
      ROS_ERROR_THROTTLE(5.0, "policy: the sim runs '%s', the checkpoint is for '%s': not acting",
                         st.env.c_str(), runner_->env().c_str());
      return;
    }
    if (image_->encoding != "rgb8" || image_->step != image_->width * 3 ||
        image_->data.size() != static_cast<std::size_t>(image_->step) * image_->height) {
      ROS_ERROR_THROTTLE(5.0, "policy: sim image is not packed rgb8 (%s): not acting",
                         image_->encoding.c_str());
      return;
    }
    const PolicyAction a = runner_->act(image_->data.data(), static_cast<int>(image_->width),
                                        static_cast<int>(image_->height));
    if (!a) {
      last_error_ = a.error;
      ROS_ERROR_THROTTLE(5.0, "policy: cannot act on step %u: %s", st.step, a.error.c_str());
      return;
    }
    const ssosil_msgs::Action::Ptr msg = SimClient::actionFor(st, a);
    sim_->send(msg);
    last_action_ = msg;
    answered_step_ = st.step;
    ++actions_;
    awaiting_answer_ = true;
    action_wall_ = wallNow();
    if (!acted_in_episode_) {
      acted_in_episode_ = true;
      publishStatus();
    }
  }

  // --- demos -------------------------------------------------------------------------------

  static void logConditioned(const DemoSummary& s) {
    const std::string task = s.task_id >= 0
                                 ? "task " + std::to_string(s.task_id) + " '" + s.task_name + "'"
                                 : std::string("task unknown");
    ROS_INFO("policy: conditioned on %s (%s, %d frames of %dx%d%s)", s.source.c_str(), task.c_str(),
             s.num_frames, s.width, s.height,
             s.verified ? ", content digest verified" : ", content digest not checked");
  }

  // Conditions on `demo` (bag path or gathered). Throws DemoError.
  DemoSummary condition(const std::function<DemoSummary()>& set) {
    const DemoSummary s = set();
    ++conditionings_;
    last_error_.clear();
    logConditioned(s);
    publishStatus();
    maybeAct();  // an episode waiting at its first observation starts now
    return s;
  }

  bool onSetDemo(ssosil_msgs::SetDemo::Request& req, ssosil_msgs::SetDemo::Response& res) {
    try {
      if (!runner_) throw ConfigError("no checkpoint loaded (call policy/load_checkpoint first)");
      if (episodeRunning()) throw DemoError(runningText());
      std::vector<std::string> bags;
      if (!req.bag_path.empty()) bags.push_back(resolvePath(options_.base_dir, req.bag_path));
      for (const auto& p : req.bag_paths) bags.push_back(resolvePath(options_.base_dir, p));
      if (bags.empty()) throw DemoError("set_demo: give bag_path or bag_paths");
      const DemoSummary s =
          condition([&] { return runner_->setDemosFromBags(bags, options_.demo_image_topic); });
      res.success = true;
      res.message = "conditioned on " + s.source;
      res.demos = static_cast<std::uint32_t>(std::max<std::size_t>(1, s.parts.size()));
      res.task_id = s.task_id;
      res.frames = static_cast<std::uint32_t>(s.num_frames);
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      last_error_ = e.what();
      ROS_WARN("policy: set_demo refused: %s", e.what());
      publishStatus();
    }
    return true;
  }

  void onDemoImage(const sensor_msgs::Image::ConstPtr& msg) {
    handleGathered(gatherer_.addImage(*msg, wallNow()));
  }

  void onDemoCompressedImage(const sensor_msgs::CompressedImage::ConstPtr& msg) {
    handleGathered(gatherer_.addCompressedImage(*msg, wallNow()));
  }

  void onDemoInfo(const ssosil_msgs::EpisodeInfo::ConstPtr& msg) {
    handleGathered(gatherer_.addInfo(*msg, wallNow()));
  }

  bool onFinishDemo(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    auto outcome = gatherer_.finish();
    if (!outcome) {
      res.success = false;
      res.message = "no demo frames played on " + options_.demo_topic_prefix +
                    "/image since the last demo; previous conditioning kept";
      return true;
    }
    res.message = handleGathered(std::move(outcome));
    res.success = last_error_.empty();
    return true;
  }

  // Conditions on (or queues, during an episode) a gathered demo; says what happened.
  std::string handleGathered(std::optional<DemoGatherer::Outcome> outcome) {
    if (!outcome) return "";
    if (!outcome->error.empty()) {
      refuseGathered(outcome->error);
      return outcome->error;
    }
    if (episodeRunning()) {
      ROS_INFO("policy: demo from %s (%d frames) takes effect when episode %lu ends",
               outcome->demo.source.c_str(), outcome->demo.num_frames,
               static_cast<unsigned long>(episode_));
      pending_demo_ = std::move(outcome->demo);
      last_error_.clear();
      publishStatus();
      return "demo of " + std::to_string(pending_demo_->num_frames) +
             " frames takes effect when episode " + std::to_string(episode_) + " ends";
    }
    return applyGathered(outcome->demo);
  }

  std::string applyGathered(const RecordedDemo& demo) {
    try {
      if (!runner_)
        throw ConfigError("no checkpoint loaded: demo from " + demo.source + " dropped");
      const DemoSummary s = condition([&] { return runner_->setDemo(demo); });
      return "conditioned on " + s.source + " (" + std::to_string(s.num_frames) + " frames)";
    } catch (const std::exception& e) {
      refuseGathered(e.what());
      return e.what();
    }
  }

  void refuseGathered(const std::string& why) {
    last_error_ = why;
    ROS_ERROR_THROTTLE(1.0, "policy: played demo refused: %s", why.c_str());
    publishStatus();
  }

  void applyPendingDemo() {
    if (!pending_demo_) return;
    const RecordedDemo demo = std::move(*pending_demo_);
    pending_demo_.reset();
    applyGathered(demo);
  }

  // --- checkpoints ---------------------------------------------------------------------------

  bool onLoadCheckpoint(ssosil_msgs::LoadCheckpoint::Request& req,
                        ssosil_msgs::LoadCheckpoint::Response& res) {
    try {
      if (episodeRunning()) throw CheckpointError(runningText());
      auto next = makeRunner(resolvePath(options_.base_dir, req.checkpoint));
      std::string note;
      if (runner_ && runner_->conditioned()) {
        try {
          next->setDemos(runner_->demoRecordings());
          ++conditionings_;
          note = "; still conditioned on " + next->demo().source;
        } catch (const DemoError& e) {
          note =
              std::string("; now unconditioned: the current demo does not fit (") + e.what() + ")";
        }
      }
      runner_ = std::move(next);
      runner_->resetEpisode();
      if (camera_) makeCommands();
      res.success = true;
      res.message = "loaded " + runner_->checkpointDir() + note;
      res.env = runner_->env();
      res.step = runner_->step();
      res.conditioned = runner_->conditioned();
      last_error_.clear();
      ROS_INFO("policy: %s", res.message.c_str());
      publishStatus();
      maybeAct();
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      res.conditioned = runner_ && runner_->conditioned();
      last_error_ = e.what();
      ROS_WARN("policy: load_checkpoint refused: %s", e.what());
      publishStatus();
    }
    return true;
  }

  // --- episodes this node starts (policy.launch) ---------------------------------------------

  void startOwnEpisode() {
    if (options_.episodes == 0 || started_ >= options_.episodes || episodeRunning() || !runner_ ||
        !runner_->conditioned())
      return;
    // The previous own episode must have been seen to end (its status may still be on the
    // way after the reset call returned).
    if (own_episode_ != 0 && !(episode_ >= own_episode_ && episode_done_)) return;
    if (!reset_.exists()) {
      ROS_INFO_THROTTLE(5.0, "policy: waiting for %s", reset_.name().c_str());
      return;
    }
    const int task = options_.task >= 0 ? options_.task : runner_->demo().task_id;
    if (task < 0) {
      ROS_ERROR_THROTTLE(5.0, "policy: the demo has no task id: set ~task");
      return;
    }
    ssosil_msgs::Reset srv;
    srv.request.task_id = task;
    srv.request.seed = next_seed_;
    std::string error;
    if (!reset_.call(srv, &error)) {
      ROS_ERROR_THROTTLE(5.0, "policy: reset (task %d, seed %u) failed: %s", task, next_seed_,
                         error.c_str());
      return;
    }
    ++started_;
    own_episode_ = srv.response.episode;
    ROS_INFO("policy: episode %lu: task %d '%s', seed %u (run it again with seed:=%u)",
             static_cast<unsigned long>(own_episode_), task, srv.response.task_name.c_str(),
             next_seed_, next_seed_);
    ++next_seed_;
  }

  void onOwnEpisodeDone(const ssosil_msgs::EpisodeStatus& st) {
    ++own_done_;
    own_successes_ += st.success ? 1 : 0;
    if (own_done_ >= options_.episodes) {
      ROS_INFO("policy: %d of %d episodes succeeded", own_successes_, own_done_);
      if (options_.exit_when_done) finished_ = true;
    }
  }

  // --- timer: stuck sim, late demo frames, heartbeat, own episodes -------------------------

  void onTimer(const ros::WallTimerEvent&) {
    const double now = wallNow();
    handleGathered(gatherer_.poll(now));
    if (awaiting_answer_ && !sim_stuck_ && now - action_wall_ > options_.stuck_timeout) {
      sim_stuck_ = true;
      ROS_WARN(
          "policy: no new observation %.1f s after the action for step %ld of episode %lu "
          "(is the sim in lockstep and running? did it reject the action? see its status); "
          "sending the action once more",
          options_.stuck_timeout, answered_step_, static_cast<unsigned long>(episode_));
      if (last_action_) sim_->send(last_action_, 0.0);
      publishStatus();
    }
    startOwnEpisode();
    if (now - last_status_wall_ >= options_.status_period) publishStatus();
  }

  void publishStatus() {
    ssosil_msgs::PolicyStatus s;
    s.header.stamp = ros::Time::now();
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
    s.mode = camera_ ? "camera" : "lockstep";
    if (camera_) {
      s.frames = static_cast<std::uint32_t>(pacer_->received());
      s.frames_dropped = static_cast<std::uint32_t>(pacer_->dropped());
      s.frames_lost = pacer_->lost();
      s.zero_commands = zero_commands_;
      s.latency_ms_p50 = static_cast<float>(1e3 * pacer_->latencyPercentile(0.5));
      s.latency_ms_p99 = static_cast<float>(1e3 * pacer_->latencyPercentile(0.99));
      if (commands_) {
        s.command_topic = commands_->topic();
        s.command_type = commands_->typeName();
      }
    }
    s.last_error = last_error_;
    status_pub_.publish(s);
    last_status_wall_ = wallNow();
  }

  PolicyNodeOptions options_;
  std::optional<RobotConfig> robot_;
  std::unique_ptr<PolicyRunner> runner_;
  DemoGatherer gatherer_;
  std::optional<RecordedDemo> pending_demo_;
  std::pair<std::uint64_t, std::uint32_t> unanswered_{0, 0};  // the last observation counted
  std::uint32_t observations_unanswered_ = 0;

  ros::Publisher status_pub_;
  std::unique_ptr<SimClient> sim_;
  ros::Subscriber demo_image_sub_, demo_compressed_sub_, demo_info_sub_;
  ros::ServiceServer set_demo_srv_, finish_demo_srv_, load_srv_;
  ssosil_msgs::ResetClient reset_;
  ros::WallTimer timer_;

  ros::NodeHandle nh_;
  std::unique_ptr<CameraPacer> pacer_;
  std::unique_ptr<CameraInput> camera_;
  std::unique_ptr<CommandPublisher> commands_;
  bool commands_discrete_ = false;
  int commands_dim_ = 0;
  bool camera_used_ = false;  // started once: the robot may be moving
  std::string camera_error_;
  std::uint32_t zero_commands_ = 0;
  ros::ServiceServer start_srv_, stop_srv_;

  sensor_msgs::Image::ConstPtr image_;
  ssosil_msgs::EpisodeStatus::ConstPtr sim_status_;
  ssosil_msgs::Action::ConstPtr last_action_;
  std::uint64_t episode_ = 0;
  long last_step_ = -1;
  long answered_step_ = -1;
  bool acted_in_episode_ = false;
  bool episode_done_ = false;
  bool awaiting_answer_ = false;
  bool sim_stuck_ = false;
  double action_wall_ = 0.0;
  double last_status_wall_ = 0.0;
  std::uint32_t conditionings_ = 0;
  std::uint32_t actions_ = 0;
  std::string last_error_;

  std::uint32_t next_seed_ = 0;
  int started_ = 0;
  std::uint64_t own_episode_ = 0;
  int own_done_ = 0;
  int own_successes_ = 0;
  bool finished_ = false;
};

}  // namespace ssosil_learning

namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

void onSigint(int) { g_stop_requested = 1; }

}  // namespace

int main(int argc, char** argv) {
  // Our own SIGINT handler: on Ctrl-C (and roslaunch's shutdown) the node still has its
  // connections and tells a robot it drives to stop before it goes.
  ros::init(argc, argv, "policy_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSigint);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_learning::PolicyNode node(nh, pnh);
    // One callback thread: observations, demos, services and the timer never overlap, and
    // torch's threads plus this one stay within the two cores.
    while (ros::ok() && !node.finished() && !g_stop_requested) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
      node.afterCallbacks();
    }
    node.stopRobot();
    ros::WallDuration(0.2).sleep();  // the zero command leaves before the connections close
    ros::shutdown();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL("policy_node: %s", e.what());
    return 1;
  }
}
