// The labelling page's files, read back: its data, the frame strips, and what it refuses.
// (test/browser/test_label_page.py opens the page in a real browser.)

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bag_fixtures.h"
#include "label_page_data.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/label/label_page.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

using test::TempDir;

// Demos of 4x4 frames, demo e's frame t all of grey level 10 e + 40 t; demo 3 has 20 frames.
DemoDataset tinyDataset() {
  std::vector<DemoEpisode> eps;
  std::vector<std::uint8_t> frames;
  for (int e = 0; e < 4; ++e) {
    DemoEpisode ep;
    ep.file = "demo_" + std::to_string(e) + ".bag";
    ep.num_frames = e == 3 ? 20 : 3;
    for (int t = 0; t < ep.num_frames; ++t)
      frames.insert(frames.end(), 4 * 4 * 3, static_cast<std::uint8_t>(10 * e + 10 * t));
    eps.push_back(ep);
  }
  std::size_t actions = 0;
  for (const DemoEpisode& ep : eps) actions += ep.num_frames - 1;
  return DemoDataset::fromMemory("scene", 4, 4, 2, false, eps, frames,
                                 std::vector<float>(actions * 2, 0.0f));
}

LabelPageRequest requestFor(const TempDir& dir) {
  LabelPageRequest r;
  r.out_dir = dir.file("page");
  r.clusters.count = 2;
  r.clusters.cluster = {1, 0, 0, 1};
  r.clusters.sizes = {2, 2};
  r.grouping = "a test";
  r.proposed = {2, 0};
  r.proposal = "clusters";
  r.thumb = 16;
  r.max_frames = 8;
  r.demos.resize(4);
  r.demos[1].task = "reach_red";
  r.demos[1].source = "teleop";
  r.demos[1].success = 1;
  r.demos[2].pseudo_task = "reach_red";
  r.demos[2].confidence = 0.25f;
  r.task_names = {"reach_red", "</script><b>"};
  return r;
}

TEST(LabelPage, WritesThePageItsScriptAndAStripPerDemo) {
  TempDir dir;
  const DemoDataset ds = tinyDataset();
  const LabelPageSummary s = writeLabelPage(ds, requestFor(dir));
  EXPECT_EQ(s.page, dir.file("page/index.html"));
  EXPECT_EQ(s.demos, 4u);
  EXPECT_FALSE(std::filesystem::exists(s.page + ".tmp"));
  EXPECT_NE(test::readBinary(dir.file("page/label_demos.js")).find("function labelsFile"),
            std::string::npos);

  const nlohmann::json data = test::labelPageData(s.page);
  ASSERT_EQ(data["demos"].size(), 4u);
  EXPECT_EQ(data["env"], "scene");
  EXPECT_EQ(data["fingerprint"], ds.fingerprint());
  EXPECT_EQ(data["proposed"], (std::vector<int>{2, 0}));
  EXPECT_EQ(data["clusters"], (std::vector<int>{2, 2}));
  // A name that would end the script element reads back whole.
  EXPECT_EQ(data["task_names"][1], "</script><b>");
  const nlohmann::json& d1 = data["demos"][1];
  EXPECT_EQ(d1["file"], "demo_1.bag");
  EXPECT_EQ(d1["task"], "reach_red");
  EXPECT_EQ(d1["source"], "teleop");
  EXPECT_EQ(d1["success"], 1);
  EXPECT_EQ(d1["cluster"], 0);
  EXPECT_EQ(d1["steps"], 2);
  EXPECT_FALSE(d1.contains("pseudo_task"));
  EXPECT_EQ(data["demos"][2]["pseudo_task"], "reach_red");
  EXPECT_EQ(data["demos"][0]["success"], -1);

  // Demo 0's strip: its 3 frames, 16 px each, in order of grey level.
  const cv::Mat strip0 = cv::imread(dir.file("page/frames/00000.jpg"));
  ASSERT_FALSE(strip0.empty());
  EXPECT_EQ(strip0.cols, 3 * 16);
  EXPECT_EQ(strip0.rows, 16);
  for (int t = 0; t < 3; ++t) EXPECT_NEAR(strip0.at<cv::Vec3b>(8, 16 * t + 8)[0], 10 * t, 3) << t;
  // Demo 3's 20 frames: 8 shown, the first and the last among them.
  EXPECT_EQ(data["demos"][3]["frames"], 8);
  const cv::Mat strip3 = cv::imread(dir.file("page/frames/00003.jpg"));
  EXPECT_EQ(strip3.cols, 8 * 16);
  EXPECT_NEAR(strip3.at<cv::Vec3b>(8, 8)[0], 30, 3);
  EXPECT_NEAR(strip3.at<cv::Vec3b>(8, 7 * 16 + 8)[0], 30 + 190, 3);
}

TEST(LabelPage, RefusesWhatItCannotShow) {
  TempDir dir;
  const DemoDataset ds = tinyDataset();
  auto error = [&](const LabelPageRequest& r, const DemoDataset& d) -> std::string {
    try {
      writeLabelPage(d, r);
    } catch (const LearningError& e) {
      return e.what();
    }
    return "";
  };
  const DemoDataset empty =
      DemoDataset::fromMemory("scene", 4, 4, 2, false, {}, {}, std::vector<float>());
  EXPECT_NE(error(requestFor(dir), empty).find("no demos to label"), std::string::npos);

  LabelPageRequest r = requestFor(dir);
  r.clusters.cluster.pop_back();
  EXPECT_NE(error(r, ds).find("clusters of 3 demos for 4"), std::string::npos);
  r = requestFor(dir);
  r.proposed = {4};
  EXPECT_NE(error(r, ds).find("proposed demo 4 of 4"), std::string::npos);
  r = requestFor(dir);
  r.demos.resize(2);
  EXPECT_NE(error(r, ds).find("2 demo entries for 4 demos"), std::string::npos);

  // A file where the page's directory should be.
  test::writeBinary(dir.file("taken"), "x");
  r = requestFor(dir);
  r.out_dir = dir.file("taken");
  EXPECT_NE(error(r, ds).find("cannot create the page's directory"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("page/index.html")));
}

}  // namespace
}  // namespace ssosil_learning
