#include "bag_messages.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include <sensor_msgs/CompressedImage.h>
#include <ssosil_demo_bag/bounded_message.h>

#include "ssosil_learning/data/compressed_frame.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace detail {
namespace {

using ssosil_demo_bag::instantiateBounded;

// Colour encodings a frame may have and the conversion of each to rgb8 (-1: none needed);
// anything else (mono, 16-bit, Bayer, YUV) is refused.
struct Encoding {
  int channels = 0;  // 0: not a colour encoding this reader takes
  int to_rgb = -1;
};

Encoding encodingOf(const std::string& name) {
  if (name == "rgb8") return {3, -1};
  if (name == "bgr8") return {3, cv::COLOR_BGR2RGB};
  if (name == "rgba8") return {4, cv::COLOR_RGBA2RGB};
  if (name == "bgra8") return {4, cv::COLOR_BGRA2RGB};
  return {};
}

}  // namespace

FrameRead readFrame(const rosbag::MessageInstance& m, bool compressed, int index) {
  auto at = [&] { return "image " + std::to_string(index); };
  FrameRead f;
  if (compressed) {
    auto img = instantiateBounded<sensor_msgs::CompressedImage>(m);
    if (!img)
      throw DataError(m.getTopic() + " is " + m.getDataType() + ", expected sensor_msgs/Image");
    f.stamp = img->header.stamp;
    try {
      f.pixels = decodeCompressedFrame(img->data.data(), img->data.size());
    } catch (const DataError& e) {
      throw DataError(at() + " (" + img->format + ") " + e.what());
    }
    f.width = f.pixels.cols;
    f.height = f.pixels.rows;
    f.to_rgb = cv::COLOR_BGR2RGB;
    return f;
  }
  auto img = m.instantiate<ImageView>();
  if (!img)
    throw DataError(m.getTopic() + " is " + m.getDataType() + ", expected sensor_msgs/Image");
  const Encoding enc = encodingOf(img->encoding);
  if (enc.channels == 0)
    throw DataError(at() + " has encoding '" + img->encoding +
                    "', expected a colour image (rgb8, bgr8, rgba8 or bgra8)");
  f.stamp = img->stamp;
  f.width = static_cast<int>(img->width);
  f.height = static_cast<int>(img->height);
  if (f.width <= 0 || f.height <= 0)
    throw DataError(at() + " is empty (" + sizeText(f.width, f.height) + ")");
  const std::size_t row = static_cast<std::size_t>(img->width) * enc.channels;
  if (img->step < row || img->data_size != static_cast<std::size_t>(img->step) * img->height)
    throw DataError(at() + " has step " + std::to_string(img->step) + " and " +
                    std::to_string(img->data_size) + " data bytes, expected " +
                    std::to_string(row) + " and " + std::to_string(row * img->height));
  // Valid until the next read from the bag (see ImageView): copied by the caller at once.
  f.pixels = cv::Mat(f.height, f.width, CV_8UC(enc.channels), const_cast<std::uint8_t*>(img->data),
                     img->step);
  f.to_rgb = enc.to_rgb;
  return f;
}

void copyRgb(const FrameRead& f, std::uint8_t* to) {
  cv::Mat out(f.height, f.width, CV_8UC3, to);
  if (f.to_rgb < 0)
    f.pixels.copyTo(out);
  else
    cv::cvtColor(f.pixels, out, f.to_rgb);
}

ActionRead readAction(const ssosil_msgs::Action& act, int index) {
  auto at = [&] { return "action " + std::to_string(index); };
  ActionRead a;
  if (act.type == ssosil_msgs::Action::TYPE_CONTINUOUS) {
    a.dim = static_cast<int>(act.continuous.size());
    if (a.dim == 0) throw DataError(at() + " is continuous with no values");
    for (float v : act.continuous) {
      if (!std::isfinite(v))
        throw DataError(at() + " has a " + (std::isnan(v) ? "NaN" : "non-finite") + " value");
      a.values.push_back(v);
    }
  } else if (act.type == ssosil_msgs::Action::TYPE_DISCRETE) {
    a.discrete = true;
    a.dim = 1;
    if (act.discrete < 0 || act.discrete > 4)
      throw DataError(at() + " is discrete " + std::to_string(act.discrete) + ", expected 0..4");
    a.values.push_back(static_cast<float>(act.discrete));
  } else {
    throw DataError(at() + " has unknown type " + std::to_string(act.type));
  }
  return a;
}

void appendAction(EpisodeContents& out, const ActionRead& a) {
  if (out.num_actions == 0) {
    out.discrete = a.discrete;
    out.action_dim = a.dim;
  } else if (a.discrete != out.discrete || a.dim != out.action_dim) {
    throw DataError("action " + std::to_string(out.num_actions) +
                    " changes the action type or dimension within the episode");
  }
  out.actions.insert(out.actions.end(), a.values.begin(), a.values.end());
  ++out.num_actions;
}

void takeStatus(EpisodeInfoFields& info, const ssosil_msgs::EpisodeStatus& status) {
  info.env = status.env;
  info.task_id = status.task_id;
  info.task_name = status.task_name;
  info.seed = status.seed;
  info.success = status.success;
  info.max_steps = status.max_steps;
  info.success_hold_steps = static_cast<std::int32_t>(status.success_hold_steps);
}

void checkFrameSize(EpisodeContents& out, const FrameRead& f, const EpisodeExpectation& expect) {
  auto at = [&] { return "image " + std::to_string(out.num_images); };
  if (out.num_images == 0) {
    if (expect.known && (f.width != expect.width || f.height != expect.height))
      throw DatasetMismatch("image size " + sizeText(f.width, f.height) +
                            " differs from the dataset's " + sizeText(expect.width, expect.height) +
                            " (" + expect.first_file + ")");
    out.width = f.width;
    out.height = f.height;
  } else if (f.width != out.width || f.height != out.height) {
    throw DataError(at() + " is " + sizeText(f.width, f.height) + ", image 0 is " +
                    sizeText(out.width, out.height));
  }
}

void checkEpisode(const EpisodeContents& out, const EpisodeExpectation& expect) {
  if (expect.known && !expect.env.empty() && !out.info.env.empty() && out.info.env != expect.env)
    throw DatasetMismatch("env '" + out.info.env + "' differs from the dataset's '" + expect.env +
                          "' (" + expect.first_file + ")");
  if (out.num_actions > 0 && ((out.info.env == "pointmass" && out.discrete) ||
                              (out.info.env == "pinpad" && !out.discrete)))
    throw DataError("env '" + out.info.env + "' with " +
                    (out.discrete ? "discrete" : "continuous") + " actions");
  if (expect.known && out.num_actions > 0 && expect.action_dim > 0 &&
      (out.discrete != expect.discrete || out.action_dim != expect.action_dim))
    throw DatasetMismatch(std::string("actions are ") + (out.discrete ? "discrete" : "continuous") +
                          " with " + std::to_string(out.action_dim) +
                          " value(s); the dataset's are " +
                          (expect.discrete ? "discrete" : "continuous") + " with " +
                          std::to_string(expect.action_dim) + " (" + expect.first_file + ")");
}

}  // namespace detail
}  // namespace ssosil_learning
