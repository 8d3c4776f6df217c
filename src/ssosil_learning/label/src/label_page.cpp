#include "ssosil_learning/label/label_page.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "label_page_assets.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

namespace fs = std::filesystem;

// The frames of an episode the animation shows: all, or max_frames spread evenly with the
// first and the last.
std::vector<int> shownFrames(int num_frames, int max_frames) {
  std::vector<int> out;
  if (num_frames <= max_frames) {
    for (int t = 0; t < num_frames; ++t) out.push_back(t);
    return out;
  }
  for (int k = 0; k < max_frames; ++k)
    out.push_back(static_cast<int>(
        std::lround(static_cast<double>(k) * (num_frames - 1) / (max_frames - 1))));
  return out;
}

std::uint64_t writeStrip(const DemoDataset& dataset, std::size_t e, const std::vector<int>& frames,
                         int thumb, const std::string& path) {
  cv::Mat strip(thumb, thumb * static_cast<int>(frames.size()), CV_8UC3);
  const bool shrink = dataset.imageWidth() > thumb || dataset.imageHeight() > thumb;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const cv::Mat rgb(dataset.imageHeight(), dataset.imageWidth(), CV_8UC3,
                      const_cast<std::uint8_t*>(dataset.frame(e, frames[k])));
    cv::Mat cell = strip(cv::Rect(static_cast<int>(k) * thumb, 0, thumb, thumb));
    cv::Mat sized;
    cv::resize(rgb, sized, cell.size(), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_NEAREST);
    cv::cvtColor(sized, cell, cv::COLOR_RGB2BGR);
  }
  if (!cv::imwrite(path, strip, {cv::IMWRITE_JPEG_QUALITY, 90}))
    throw DataError(path + ": cannot write the demo's frames");
  return fs::file_size(path);
}

std::string htmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if (c == '{')
      out += "&#123;";  // so no placeholder comes in with the text
    else
      out += c;
  }
  return out;
}

// JSON inside <script>: "</" would end the element, so it is written as "<\/" (the same
// string to JSON).
std::string scriptSafe(const std::string& json) {
  std::string out;
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

// Every `what` in the template (which must hold one) becomes `with`.
void fillIn(std::string& text, const std::string& what, const std::string& with) {
  std::size_t at = text.find(what);
  if (at == std::string::npos) throw LearningError("label page template lacks " + what);
  for (; at != std::string::npos; at = text.find(what, at + with.size()))
    text.replace(at, what.size(), with);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::out | std::ios::trunc | std::ios::binary);
  f << text;
  f.close();
  if (!f) throw DataError(path + ": cannot write");
}

void checkRequest(const DemoDataset& dataset, const LabelPageRequest& r) {
  const std::size_t n = dataset.numEpisodes();
  if (n == 0) throw DataError(dataset.dir() + ": no demos to label");
  if (!r.demos.empty() && r.demos.size() != n)
    throw ConfigError("label page: " + std::to_string(r.demos.size()) + " demo entries for " +
                      std::to_string(n) + " demos");
  if (r.clusters.cluster.size() != n)
    throw ConfigError("label page: clusters of " + std::to_string(r.clusters.cluster.size()) +
                      " demos for " + std::to_string(n));
  for (const std::size_t p : r.proposed)
    if (p >= n)
      throw ConfigError("label page: proposed demo " + std::to_string(p) + " of " +
                        std::to_string(n));
  if (r.thumb < 8 || r.thumb > 512)
    throw ConfigError("label page: thumb " + std::to_string(r.thumb) + " outside [8, 512]");
  if (r.max_frames < 2)
    throw ConfigError("label page: max_frames " + std::to_string(r.max_frames) + " < 2");
}

}  // namespace

LabelPageSummary writeLabelPage(const DemoDataset& dataset, const LabelPageRequest& request) {
  checkRequest(dataset, request);
  const fs::path out(request.out_dir);
  std::error_code ec;
  fs::create_directories(out / "frames", ec);
  if (ec)
    throw DataError(request.out_dir + ": cannot create the page's directory: " + ec.message());

  LabelPageSummary summary;
  summary.page = (out / "index.html").string();
  summary.demos = dataset.numEpisodes();
  nlohmann::json demos = nlohmann::json::array();
  for (std::size_t e = 0; e < dataset.numEpisodes(); ++e) {
    const DemoEpisode& ep = dataset.episode(e);
    char name[32];
    std::snprintf(name, sizeof(name), "frames/%05zu.jpg", e);
    const std::vector<int> frames = shownFrames(ep.num_frames, request.max_frames);
    summary.frame_bytes += writeStrip(dataset, e, frames, request.thumb, (out / name).string());
    const LabelPageDemo known = request.demos.empty() ? LabelPageDemo{} : request.demos[e];
    nlohmann::json d = {{"file", ep.file},
                        {"strip", name},
                        {"frames", frames.size()},
                        {"steps", ep.numSteps()},
                        {"source", known.source},
                        {"success", known.success},
                        {"cluster", request.clusters.cluster[e]},
                        {"task", known.task}};
    if (!known.pseudo_task.empty()) {
      d["pseudo_task"] = known.pseudo_task;
      d["confidence"] = known.confidence;
    }
    demos.push_back(std::move(d));
  }
  const nlohmann::json data = {{"dataset", dataset.dir()},
                               {"env", dataset.env()},
                               {"fingerprint", dataset.fingerprint()},
                               {"seed", request.seed},
                               {"thumb", request.thumb},
                               {"grouping", request.grouping},
                               {"clusters", request.clusters.sizes},
                               {"proposal", request.proposal},
                               {"proposed", request.proposed},
                               {"task_names", request.task_names},
                               {"demos", std::move(demos)}};

  writeText((out / "label_demos.js").string(), detail::LABEL_PAGE_SCRIPT);
  std::string html = detail::LABEL_PAGE_HTML;
  fillIn(html, "{{TITLE}}", htmlEscaped(dataset.dir()));
  fillIn(html, "{{DATA}}",
         scriptSafe(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  const std::string tmp = summary.page + ".tmp";
  writeText(tmp, html);
  fs::rename(tmp, summary.page, ec);
  if (ec) throw DataError(summary.page + ": cannot rename " + tmp + " into place: " + ec.message());
  return summary;
}

}  // namespace ssosil_learning
