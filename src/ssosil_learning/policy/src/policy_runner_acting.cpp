// PolicyRunner's acting: an observation into the frame stack, a forward pass, the action.
#include "policy_runner_impl.h"

#include <torch/torch.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <mutex>

namespace ssosil_learning {

using runner_detail::initTorchThreadsOnce;
using runner_detail::sizeText;

// [1, 3k, S, S] float in [0, 1] from the stack slots: the channels TensorBuilder::gather
// gives training states (3 * frame + rgb, oldest frame first).
torch::Tensor PolicyRunner::Impl::stateTensor() {
  auto raw = torch::from_blob(frames.data(), {1, stack, image_size, image_size, 3}, torch::kUInt8);
  return raw.permute({0, 1, 4, 2, 3})
      .reshape({1, 3 * stack, image_size, image_size})
      .to(torch::kFloat)
      .div_(255.0);
}

torch::Tensor PolicyRunner::Impl::forward(const torch::Tensor& state) {
  torch::NoGradGuard no_grad;
  return model->act(state, z);
}

void PolicyRunner::resetEpisode() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->seen = 0;
}

PolicyAction PolicyRunner::act(const std::uint8_t* rgb, int w, int h) {
  Impl& im = *impl_;
  PolicyAction out;
  out.discrete = im.meta.io.discrete;
  std::lock_guard<std::mutex> lock(im.mutex);
  if (!im.conditioned) {
    out.error = "not conditioned: set a demo first";
    return out;
  }
  if (!rgb || w <= 0 || h <= 0) {
    out.error = "empty observation";
    return out;
  }
  if (im.input_w > 0 ? (w != im.input_w || h != im.input_h) : w != h) {
    out.error = "observation is " + sizeText(w, h) + ", this policy takes " +
                (im.input_w > 0 ? sizeText(im.input_w, im.input_h) : std::string("square frames"));
    return out;
  }
  initTorchThreadsOnce();
  const std::size_t sb = im.slotBytes();
  const std::uint8_t* frame = rgb;
  if (w != im.image_size || h != im.image_size) {
    // As FrameStore resizes the training frames.
    im.resized.resize(sb);
    const cv::Mat in(h, w, CV_8UC3, const_cast<std::uint8_t*>(rgb));
    cv::Mat resized(im.image_size, im.image_size, CV_8UC3, im.resized.data());
    cv::resize(in, resized, resized.size(), 0, 0, cv::INTER_AREA);
    frame = im.resized.data();
  }
  // Slots hold frames t-k+1 .. t, oldest first; frame 0 fills every slot at the start.
  if (im.seen == 0) {
    for (int i = 0; i < im.stack; ++i) std::memcpy(im.frames.data() + i * sb, frame, sb);
  } else {
    if (im.stack > 1) std::memmove(im.frames.data(), im.frames.data() + sb, (im.stack - 1) * sb);
    std::memcpy(im.frames.data() + (im.stack - 1) * sb, frame, sb);
  }
  out.frame = im.seen++;
  try {
    im.last_state = im.stateTensor();
    const auto y = im.forward(im.last_state).to(torch::kFloat).contiguous();
    const float* p = y.data_ptr<float>();
    const int64_t n = y.numel();
    for (int64_t i = 0; i < n; ++i) {
      if (!std::isfinite(p[i])) {
        out.error = "the model produced a non-finite output";
        return out;
      }
    }
    if (out.discrete) {
      int best = 0;
      for (int64_t i = 1; i < n; ++i)
        if (p[i] > p[best]) best = static_cast<int>(i);
      out.index = best;
    } else {
      out.continuous.resize(n);
      for (int64_t i = 0; i < n; ++i) out.continuous[i] = std::max(-1.0f, std::min(1.0f, p[i]));
    }
  } catch (const c10::Error& e) {
    out.error = std::string("forward pass failed: ") + e.what_without_backtrace();
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace ssosil_learning
