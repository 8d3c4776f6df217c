#pragma once
// The one-shot policy as policy_node runs it, without ROS: one checkpoint and its
// conditioning (demo bags, demos played on topics; a demo that comes during an episode
// waits for its end), and the two ways of acting:
// - lockstep with a sim: each observation answered once; the action sent again when the sim
//   does not answer for ~stuck_timeout; episodes of its own (~episodes: reset, count, stop);
// - camera mode (a robot, no sim): between start() and stop() the latest frame is acted on
//   as CameraPacer says; a zero command on stop, lost frames, actions without a command.
// set_demo and load_checkpoint are refused while an episode runs (lockstep: after this
// session acted in the sim's episode and before its status says done; camera: between start
// and stop). The node translates messages and services into these calls and implements the
// port.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/policy/camera_pacer.h"
#include "ssosil_learning/policy/policy_options.h"
#include "ssosil_learning/policy/policy_runner.h"

namespace ssosil_learning {

// The sim's status of one observation.
struct SimObservation {
  std::uint64_t episode = 0;  // 0: no episode yet
  std::uint32_t step = 0;
  bool done = false;
  bool success = false;
  int task_id = -1;
  std::string task_name;
  std::uint32_t seed = 0;
  std::string env;
  std::uint64_t stamp_ns = 0;  // shared by the observation's status and image
};

// The sim's image of one observation; rgb is empty unless the image was packed rgb8.
struct SimFrame {
  std::uint64_t stamp_ns = 0;
  std::string encoding;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

// The robot camera's latest frame (valid until the next callback round).
struct CameraFrameView {
  const std::uint8_t* rgb = nullptr;
  int width = 0;
  int height = 0;
  double arrival = 0.0;  // s on the port's clock
};

// What policy/status reports.
struct PolicySessionStatus {
  bool loaded = false;
  std::string checkpoint;
  std::string env;
  bool conditioned = false;
  std::string demo_source;
  int demo_task_id = -1;
  std::uint32_t demo_frames = 0;
  std::vector<float> embedding;
  std::string demo_pending;
  std::uint32_t observations_unanswered = 0;
  std::uint32_t conditionings = 0;
  bool episode_running = false;
  std::uint64_t episode = 0;
  std::uint32_t step = 0;
  std::uint32_t actions = 0;
  bool sim_stuck = false;
  std::string mode;  // lockstep or camera
  // Camera mode only.
  std::uint32_t frames = 0;
  std::uint32_t frames_dropped = 0;
  bool frames_lost = false;
  std::uint32_t zero_commands = 0;
  float latency_ms_p50 = 0.0f;
  float latency_ms_p99 = 0.0f;
  std::string last_error;
};

enum class LogLevel { Debug, Info, Warn, Error };

class PolicySessionPort {
 public:
  virtual ~PolicySessionPort() = default;
  virtual double now() = 0;  // s on a steady clock
  virtual void log(LogLevel level, const std::string& text) = 0;
  virtual void publishStatus(const PolicySessionStatus& status) = 0;
  // Lockstep: the answer to `observation`; resendAction() sends the last one again.
  virtual void sendAction(const SimObservation& observation, const PolicyAction& action) = 0;
  virtual void resendAction() = 0;
  // Own episodes: false with *waiting_for when the sim's reset service is not there yet.
  virtual bool resetReady(std::string* waiting_for) = 0;
  struct ResetResult {
    bool ok = false;
    std::uint64_t episode = 0;
    std::string task_name;
    std::string error;
  };
  virtual ResetResult reset(int task_id, std::uint32_t seed) = 0;
  // Camera mode: the frame to act on, and the robot's commands (header seq `seq`). The
  // command publisher fits the checkpoint's action space: commandsFor is called after each
  // checkpoint load. sendCommand is false for an action without a command (NaN, inf, an
  // index without a move), for which a zero command went out; sendZero is false when there
  // is no publisher yet.
  virtual CameraFrameView cameraFrame() = 0;
  virtual std::string subscribedCameraTopic() const = 0;  // with its transport's suffix
  virtual void commandsFor(const PolicyRunner& runner) = 0;
  virtual std::string commandText() const = 0;
  virtual bool sendCommand(const PolicyAction& action, std::uint32_t seq) = 0;
  virtual bool sendZero(std::uint32_t seq) = 0;
};

struct ServiceOutcome {
  bool success = false;
  std::string message;
};

struct CheckpointOutcome : ServiceOutcome {
  std::string env;
  int step = 0;
  bool conditioned = false;
};

struct DemoOutcome : ServiceOutcome {
  std::uint32_t demos = 0;
  int task_id = -1;
  std::uint32_t frames = 0;
};

class PolicySession {
 public:
  // Loads options.robot, options.checkpoint and options.demos (each may be empty); throws
  // ConfigError, CheckpointError or DemoError for a bad one. Publishes nothing yet.
  PolicySession(PolicyNodeOptions options, PolicySessionPort& port);

  const PolicyNodeOptions& options() const { return options_; }
  const std::optional<RobotConfig>& robot() const { return robot_; }
  const PolicyRunner* runner() const { return runner_.get(); }
  bool cameraMode() const { return options_.cameraMode(); }
  // Camera mode: options.camera_topic, else the robot file's image_topic (ConfigError if none).
  std::string cameraTopic() const;
  // "checkpoint DIR (ENV, step N)" or what to call to load one.
  std::string describeModel() const;
  // ~episodes were run and ~exit_when_done asks to stop.
  bool finished() const { return finished_; }
  bool episodeRunning() const;
  const std::string& lastError() const { return last_error_; }

  // Services; refusals keep the current checkpoint and conditioning.
  CheckpointOutcome loadCheckpoint(const std::string& path);
  DemoOutcome setDemos(const std::vector<std::string>& bag_paths);
  ServiceOutcome start();
  ServiceOutcome stop();

  // A demo played on topics: conditioned on now, or when the running episode ends; says what
  // happened. refuseDemo: one the gatherer refused.
  std::string offerDemo(RecordedDemo demo);
  std::string refuseDemo(const std::string& why);

  void onSimStatus(const SimObservation& status);
  void onSimFrame(SimFrame frame);
  void onCameraFrame();
  void onCameraRefused(const std::string& why);

  // Camera mode, after each callback round: acts on the latest frame when due.
  void driveCamera();
  // Periodic: a stuck sim, own episodes, the heartbeat status.
  void tick();
  // Shutdown: a robot this session drove gets a zero command.
  void stopRobot();

  PolicySessionStatus status() const;
  void publishStatus();

 private:
  std::unique_ptr<PolicyRunner> makeRunner(const std::string& checkpoint) const;
  void logConditioned(const DemoSummary& s);
  // A demo set: counted, logged, the status published, a waiting observation answered.
  void onConditioned(const DemoSummary& s);
  // At most once per `period` s per site (a name for the call).
  void logThrottled(LogLevel level, const std::string& site, double period,
                    const std::string& text);
  std::string runningText() const;
  std::string applyDemo(const RecordedDemo& demo);
  void applyPendingDemo();
  void maybeAct();
  void startOwnEpisode();
  void onOwnEpisodeDone(const SimObservation& st);
  void sendZero(const char* why);

  PolicyNodeOptions options_;
  PolicySessionPort& port_;
  std::optional<RobotConfig> robot_;
  std::unique_ptr<PolicyRunner> runner_;
  std::optional<RecordedDemo> pending_demo_;
  std::uint32_t conditionings_ = 0;
  std::string last_error_;
  std::uint32_t actions_ = 0;
  double last_status_ = 0.0;
  std::map<std::string, double> last_logged_;  // site -> when last logged

  // Lockstep.
  std::optional<SimObservation> sim_status_;
  std::optional<SimFrame> frame_;
  std::pair<std::uint64_t, std::uint32_t> unanswered_{0, 0};  // the last observation counted
  std::uint32_t observations_unanswered_ = 0;
  std::uint64_t episode_ = 0;
  long last_step_ = -1;
  long answered_step_ = -1;
  bool acted_in_episode_ = false;
  bool episode_done_ = false;
  bool awaiting_answer_ = false;
  bool sim_stuck_ = false;
  double action_time_ = 0.0;

  // Own episodes.
  std::uint32_t next_seed_ = 0;
  int started_ = 0;
  std::uint64_t own_episode_ = 0;
  int own_done_ = 0;
  int own_successes_ = 0;
  bool finished_ = false;

  // Camera mode.
  std::unique_ptr<CameraPacer> pacer_;
  bool camera_used_ = false;  // started once: the robot may be moving
  std::string camera_error_;
  std::uint32_t zero_commands_ = 0;
};

}  // namespace ssosil_learning
