#include "ssosil_learning/eval/rollout_video.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

constexpr int MIN_PANEL_HEIGHT = 192;
constexpr int CAPTION_HEIGHT = 22;

// One panel: the frame scaled by an integer factor (nearest, so pixels stay sharp), its
// caption below; rgb in, bgr out (OpenCV's order).
void drawPanel(const std::vector<std::uint8_t>* frame, int w, int h, int scale,
               const std::string& caption, cv::Mat out) {
  out.setTo(cv::Scalar(32, 32, 32));
  if (frame) {
    const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame->data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, out(cv::Rect(0, 0, w * scale, h * scale)), cv::Size(w * scale, h * scale), 0, 0,
               cv::INTER_NEAREST);
  }
  // The caption shrinks to fit the panel (a 16-pixel frame makes a 192-pixel panel).
  double font = 0.45;
  int baseline = 0;
  while (font > 0.25 &&
         cv::getTextSize(caption, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).width >
             w * scale - 8)
    font -= 0.05;
  cv::putText(out, caption, cv::Point(4, h * scale + CAPTION_HEIGHT - 6), cv::FONT_HERSHEY_SIMPLEX,
              font, cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
}

}  // namespace

RolloutVideo::RolloutVideo(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw DataError("rollout video: bad frame size " + std::to_string(width) + "x" +
                    std::to_string(height));
}

void RolloutVideo::addDemoFrame(const std::uint8_t* rgb) {
  demo_.emplace_back(rgb, rgb + static_cast<std::size_t>(width_) * height_ * 3);
}

void RolloutVideo::addFrame(const std::uint8_t* rgb) {
  rollout_.emplace_back(rgb, rgb + static_cast<std::size_t>(width_) * height_ * 3);
}

int RolloutVideo::numFrames() const {
  return static_cast<int>(std::max(demo_.size(), rollout_.size()));
}

void RolloutVideo::write(const std::string& path, const std::string& caption, double fps) const {
  if (rollout_.empty()) throw DataError("rollout video " + path + ": no frames");
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const int scale = std::max(1, (MIN_PANEL_HEIGHT + height_ - 1) / height_);
  const int pw = width_ * scale, ph = height_ * scale + CAPTION_HEIGHT;
  // Even sizes: VP8 encoders round odd ones.
  const cv::Size size(2 * pw + (2 * pw) % 2, ph + ph % 2);
  // Written under a temporary name and renamed, so a page never links half a video.
  const std::string tmp = path + ".part.webm";
  cv::VideoWriter writer(tmp, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('V', 'P', '8', '0'), fps,
                         size);
  if (!writer.isOpened()) throw DataError("cannot write rollout video " + path);
  cv::Mat canvas(size, CV_8UC3);
  for (int t = 0; t < numFrames(); ++t) {
    auto pick = [&](const std::vector<std::vector<std::uint8_t>>& v) {
      return v.empty() ? nullptr : &v[std::min<std::size_t>(t, v.size() - 1)];
    };
    canvas.setTo(cv::Scalar(0, 0, 0));
    drawPanel(pick(demo_), width_, height_, scale, demo_.empty() ? "no demo" : "demo",
              canvas(cv::Rect(0, 0, pw, ph)));
    drawPanel(pick(rollout_), width_, height_, scale, caption, canvas(cv::Rect(pw, 0, pw, ph)));
    writer.write(canvas);
  }
  writer.release();
  // VideoWriter reports no failed write (a full disk): an empty file is one.
  if (std::filesystem::file_size(tmp, ec) == 0 || ec) {
    std::filesystem::remove(tmp, ec);
    throw DataError("cannot write rollout video " + path + " (nothing was written)");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw DataError("cannot write rollout video " + path + ": " + ec.message());
  }
}

bool VideoQuota::open(const std::string& group) const {
  if (per_outcome_ <= 0) return false;
  for (bool outcome : {true, false}) {
    const auto it = taken_.find({group, outcome});
    if (it == taken_.end() || it->second < per_outcome_) return true;
  }
  return false;
}

bool VideoQuota::take(const std::string& group, bool success) {
  int& n = taken_[{group, success}];
  if (n >= per_outcome_) return false;
  ++n;
  return true;
}

std::string videoFileName(const EvalTrial& t, bool success) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%s_seed%d_trial%03d_task%02d_%s.webm", t.group.c_str(), t.seed,
                t.index, t.task_id, success ? "success" : "failure");
  return buf;
}

}  // namespace ssosil_learning
