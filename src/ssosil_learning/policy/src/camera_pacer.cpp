#include "ssosil_learning/policy/camera_pacer.h"

#include <algorithm>
#include <cmath>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

CameraPacer::CameraPacer(double rate, double frame_timeout)
    : period_(rate > 0 ? 1.0 / rate : 0.0), frame_timeout_(frame_timeout) {
  if (!(rate >= 0) || !std::isfinite(rate))
    throw ConfigError("~rate must be >= 0 (0: every frame)");
  if (!(frame_timeout > 0)) throw ConfigError("~frame_timeout must be > 0");
}

void CameraPacer::start(double now) {
  running_ = true;
  // The current view is acted on at once; an older frame is not (the camera may have
  // stopped before the start).
  pending_ = received_ > 0 && now - last_frame_ < frame_timeout_;
  lost_ = false;
  started_ = now;
  next_act_ = now;
}

void CameraPacer::stop() {
  running_ = false;
  lost_ = false;
}

void CameraPacer::onFrame(double now) {
  ++received_;
  if (running_ && pending_) ++dropped_;
  pending_ = true;
  last_frame_ = now;
  lost_ = false;
}

bool CameraPacer::shouldAct(double now) {
  if (!running_ || !pending_) return false;
  if (period_ > 0) {
    if (now < next_act_) return false;
    // The next act one period later, or now when the camera fell behind the rate.
    next_act_ = std::max(next_act_ + period_, now);
  }
  pending_ = false;
  ++acted_;
  return true;
}

bool CameraPacer::framesLost(double now) {
  if (!running_ || lost_) return false;
  const double since = last_frame_ > started_ ? last_frame_ : started_;
  if (now - since < frame_timeout_) return false;
  lost_ = true;
  return true;
}

void CameraPacer::recordLatency(double seconds) {
  if (latencies_.size() < LATENCY_WINDOW) {
    latencies_.push_back(seconds);
  } else {
    latencies_[next_latency_] = seconds;
    next_latency_ = (next_latency_ + 1) % LATENCY_WINDOW;
  }
}

double CameraPacer::latencyPercentile(double q) const {
  if (latencies_.empty()) return 0.0;
  std::vector<double> sorted = latencies_;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  const std::size_t index = k == 0 ? 0 : std::min(k, sorted.size()) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(index), sorted.end());
  return sorted[index];
}

}  // namespace ssosil_learning
