// label_demos as a user runs it: the page of a 300-demo directory in a real browser (Debian's
// chromium through scripts/tests/label_page_browser.py), every animation playing, names typed
// and saved into a labels file the tools accept; and what the tool and the page refuse.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "bag_fixtures.h"
#include "label_page_data.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {
namespace {

using test::FixtureEpisode;
using test::TempDir;

struct ToolRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

ToolRun run(const std::string& command) {
  const auto [status, output] = runCommand(command + " 2>&1");
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

ToolRun labelDemos(const std::string& args) { return run(std::string(LABEL_DEMOS) + " " + args); }

// Demo i of task i % 3, named demo_<i>.bag, in a user's own env.
void writeDemos(const TempDir& dir, int count) {
  std::filesystem::create_directories(dir.file("demos"));
  for (int i = 0; i < count; ++i) {
    FixtureEpisode e;
    e.env = "scene";
    e.seed = static_cast<std::uint32_t>(i);
    e.task_id = i % 3;
    e.steps = 6;
    e.compression = "none";
    char name[32];
    std::snprintf(name, sizeof(name), "demo_%03d.bag", i);
    test::writeDemoBag(dir.file("demos/") + name, e);
  }
}

// What the browser saw and did (label_page_browser.py's JSON).
nlohmann::json browse(const TempDir& dir, const std::string& page, const nlohmann::json& names) {
  std::filesystem::create_directories(dir.file("downloads"));
  std::ofstream(dir.file("names.json")) << names.dump();
  const ToolRun r = run("/usr/bin/python3 " + std::string(LABEL_PAGE_BROWSER) + " " + page + " " +
                        dir.file("downloads") + " " + dir.file("names.json"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::size_t at = r.output.rfind("{\"script_ran\"");
  if (at == std::string::npos) {
    ADD_FAILURE() << r.output;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(r.output.substr(at));
}

TEST(LabelDemos, APageOf300DemosPlaysAndSavesALabelsFileTheToolsAccept) {
  TempDir dir;
  writeDemos(dir, 300);
  const ToolRun made = labelDemos("--dataset " + dir.file("demos") + " --out " + dir.file("page") +
                                  " --clusters 3 --propose 6 --strategy farthest --thumb 16");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_NE(made.output.find("300 demos in 3 clusters"), std::string::npos) << made.output;
  const std::string page = dir.file("page/index.html");
  const nlohmann::json data = test::labelPageData(page);

  // Two demos typed per task (one spelt with capitals and a space), and the rest of the
  // largest cluster named at once.
  const nlohmann::json names = {{"demos",
                                 {{"demo_000.bag", "Reach Red"},
                                  {"demo_003.bag", "reach_red"},
                                  {"demo_001.bag", "push_cube"},
                                  {"demo_004.bag", "push_cube"}}},
                                {"clusters", {{"0", "stack"}}}};
  const nlohmann::json seen = browse(dir, page, names);
  EXPECT_TRUE(seen["script_ran"].get<bool>());
  EXPECT_EQ(seen["demos"], 300);
  EXPECT_EQ(seen["proposed"], data["proposed"]);
  EXPECT_EQ(seen["proposed"].size(), 6u);
  // The same proposal for scripts, by file, best first.
  const YAML::Node proposals = YAML::LoadFile(dir.file("page/proposed.yaml"));
  EXPECT_EQ(proposals["strategy"].as<std::string>(), "farthest");
  ASSERT_EQ(proposals["proposed"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(proposals["proposed"][i].as<std::string>(),
              data["demos"][data["proposed"][i].get<std::size_t>()]["file"].get<std::string>());
  EXPECT_EQ(seen["loaded"], 300) << seen.dump();
  EXPECT_EQ(seen["played"], 300) << seen.dump();
  EXPECT_EQ(seen["missing"], "");
  ASSERT_TRUE(seen["saved"].is_string()) << seen.dump();

  const std::string saved = seen["saved"];
  const ToolRun checked = labelDemos("--dataset " + dir.file("demos") + " --check " + saved);
  EXPECT_EQ(checked.exit_code, 0) << checked.output << test::readBinary(saved);
  EXPECT_NE(checked.output.find("valid for"), std::string::npos) << checked.output;
  const LabelSet labels = LabelSet::load(saved);
  const std::set<std::string> tasks(labels.task_names.begin(), labels.task_names.end());
  EXPECT_EQ(tasks, (std::set<std::string>{"push_cube", "reach_red", "stack"}));
  // The four typed, and every demo of cluster 0 shown there (the proposed ones are shown
  // first, on their own).
  std::set<std::string> want{"demo_000.bag", "demo_001.bag", "demo_003.bag", "demo_004.bag"};
  const std::set<int> proposed(data["proposed"].begin(), data["proposed"].end());
  for (std::size_t i = 0; i < data["demos"].size(); ++i)
    if (data["demos"][i]["cluster"] == 0 && !proposed.count(static_cast<int>(i)))
      want.insert(data["demos"][i]["file"].get<std::string>());
  std::set<std::string> got;
  for (const LabelledDemo& d : labels.labelled) got.insert(d.file);
  EXPECT_EQ(got, want);
  EXPECT_EQ(labels.labelled.size() + labels.unlabelled.size(), 300u);
  EXPECT_DOUBLE_EQ(labels.labelled_fraction, labels.labelled.size() / 300.0);
  for (const LabelledDemo& d : labels.labelled) {
    if (d.file == "demo_000.bag") {
      EXPECT_EQ(labels.task_names[d.task_id], "reach_red");  // typed "Reach Red"
    }
  }

  // The page again, from those labels: the named demos filled in, every other one with a
  // guessed task; accepting every guess labels the whole directory.
  const ToolRun again = labelDemos("--dataset " + dir.file("demos") + " --out " +
                                   dir.file("page2") + " --labels " + saved + " --thumb 16");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const nlohmann::json data2 = test::labelPageData(dir.file("page2/index.html"));
  for (const auto& d : data2["demos"]) {
    const bool named = got.count(d["file"].get<std::string>()) > 0;
    EXPECT_EQ(d["task"] != "", named) << d.dump();
    EXPECT_EQ(d.contains("pseudo_task"), !named) << d.dump();
    if (!named) {
      EXPECT_TRUE(tasks.count(d["pseudo_task"].get<std::string>())) << d.dump();
    }
  }
  std::filesystem::remove_all(dir.file("downloads"));
  const nlohmann::json all = browse(dir, dir.file("page2/index.html"), {{"accept_guesses", 0}});
  ASSERT_TRUE(all["saved"].is_string()) << all.dump();
  EXPECT_EQ(LabelSet::load(all["saved"]).labelled.size(), 300u);

  // The tool refuses what the page could not have offered.
  LabelSet foreign = labels;
  foreign.labelled.push_back({"demo_999.bag", 0});
  foreign.save(dir.file("foreign.yaml"));
  const ToolRun refused =
      labelDemos("--dataset " + dir.file("demos") + " --check " + dir.file("foreign.yaml"));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("demo_999.bag: listed in 'labelled' but not in the dataset"),
            std::string::npos)
      << refused.output;
  // A task left with one labelled demo (written by hand, not by the page) is valid and named.
  LabelSet lonely = labels;
  const auto second_push =
      std::find_if(lonely.labelled.begin(), lonely.labelled.end(),
                   [](const LabelledDemo& d) { return d.file == "demo_004.bag"; });
  ASSERT_NE(second_push, lonely.labelled.end());
  const int push = second_push->task_id;
  lonely.unlabelled.push_back(second_push->file);
  lonely.labelled.erase(second_push);
  lonely.save(dir.file("lonely.yaml"));
  const ToolRun warned =
      labelDemos("--dataset " + dir.file("demos") + " --check " + dir.file("lonely.yaml"));
  EXPECT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_NE(warned.output.find("warning: no labelled pair for " + lonely.taskText(push) +
                               " (1 labelled)"),
            std::string::npos)
      << warned.output;
}

TEST(LabelDemos, APageSaysWhatIsMissingAndRefusesATaskWithoutAPair) {
  TempDir dir;
  writeDemos(dir, 12);
  ASSERT_EQ(labelDemos("--dataset " + dir.file("demos") + " --out " + dir.file("page")).exit_code,
            0);
  const std::string page = dir.file("page/index.html");
  std::filesystem::remove(dir.file("page/frames/00005.jpg"));
  const nlohmann::json seen = browse(dir, page, {{"demos", {{"demo_002.bag", "lonely"}}}});
  EXPECT_EQ(seen["loaded"], 11) << seen.dump();
  EXPECT_NE(seen["missing"].get<std::string>().find("frames/00005.jpg"), std::string::npos)
      << seen.dump();
  EXPECT_NE(
      seen["status"].get<std::string>().find("not saved: task(s) lonely have one labelled demo"),
      std::string::npos)
      << seen.dump();
  EXPECT_TRUE(seen["saved"].is_null());

  std::filesystem::remove(dir.file("page/label_demos.js"));
  EXPECT_FALSE(browse(dir, page, nlohmann::json::object())["script_ran"].get<bool>());
}

TEST(LabelDemos, RefusesAProposalLargerThanTheUnlabelledDemosAndADirectoryWithoutDemos) {
  TempDir dir;
  writeDemos(dir, 12);
  const ToolRun big = labelDemos("--dataset " + dir.file("demos") + " --propose 13");
  EXPECT_EQ(big.exit_code, 1);
  EXPECT_NE(big.output.find("13 demos asked for, 12 unlabelled"), std::string::npos) << big.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("demos/label_page/index.html")));

  std::filesystem::create_directories(dir.file("empty"));
  const ToolRun empty = labelDemos("--dataset " + dir.file("empty"));
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.output.find("no .bag files"), std::string::npos) << empty.output;
}

}  // namespace
}  // namespace ssosil_learning
