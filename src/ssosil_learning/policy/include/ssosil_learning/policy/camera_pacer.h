#pragma once

#include <cstdint>
#include <vector>

namespace ssosil_learning {

// When a policy driving a robot from its camera acts, free-running (no sim, no lockstep).
// ROS-free: the node reports frames and asks, with times on one steady clock (seconds).
//
// Between start() and stop() (an episode) the policy acts on the latest frame: on every frame
// (rate 0) or at most `rate` times a second, starting with the frame current at start()
// (one younger than `frame_timeout`). A frame replaced before it was acted on is
// dropped and counted: frames that come faster than the model acts are never queued. No
// frame for `frame_timeout` while running means the camera stopped: framesLost() says so
// once (the node then sends a zero command) until frames come again.
class CameraPacer {
 public:
  // Throws ConfigError unless rate >= 0 and frame_timeout > 0.
  CameraPacer(double rate, double frame_timeout);

  void start(double now);
  void stop();
  bool running() const { return running_; }

  void onFrame(double now);
  // Whether to act now on the latest frame; true consumes it.
  bool shouldAct(double now);
  // True once per outage: running, and no frame since `frame_timeout` (or since start).
  bool framesLost(double now);
  bool lost() const { return lost_; }

  std::uint64_t received() const { return received_; }
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t acted() const { return acted_; }

  // Seconds from a frame's arrival to its command's publication, over the last
  // LATENCY_WINDOW actions; percentile(q) for q in [0, 1], 0 before the first.
  static constexpr std::size_t LATENCY_WINDOW = 1000;
  void recordLatency(double seconds);
  double latencyPercentile(double q) const;

 private:
  double period_;  // 0: every frame
  double frame_timeout_;
  bool running_ = false;
  bool pending_ = false;  // the latest frame was not acted on yet
  bool lost_ = false;
  double last_frame_ = 0.0;
  double next_act_ = 0.0;
  double started_ = 0.0;
  std::uint64_t received_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t acted_ = 0;
  std::vector<double> latencies_;  // ring buffer
  std::size_t next_latency_ = 0;
};

}  // namespace ssosil_learning
