#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

using test::TempDir;

// `per_task[t]` demos of task t, 1x1 frames, named d<task>_<k>.bag; tasks returned in order.
DemoDataset makeDataset(const std::vector<int>& per_task, std::vector<int>* tasks) {
  std::vector<DemoEpisode> eps;
  tasks->clear();
  for (int t = 0; t < static_cast<int>(per_task.size()); ++t)
    for (int k = 0; k < per_task[t]; ++k) {
      DemoEpisode e;
      char name[32];
      std::snprintf(name, sizeof(name), "d%02d_%03d.bag", t, k);
      e.file = name;
      e.num_frames = 2;
      eps.push_back(e);
      tasks->push_back(t);
    }
  const std::size_t n = eps.size();
  return DemoDataset::fromMemory("pointmass", 1, 1, 2, false, eps,
                                 std::vector<std::uint8_t>(n * 2 * 3, 0),
                                 std::vector<float>(n * 2, 0.0f));
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const LearningError& e) {
    return e.what();
  }
  return "";
}

LabelSet sampleLabels() {
  LabelSet ls;
  ls.env = "pointmass";
  ls.dataset_fingerprint = "0123456789012345";  // all digits: must stay text
  ls.seed = 7;
  ls.labelled_fraction = 0.15;
  ls.held_out_tasks = {9, 8};
  ls.labelled = {{"a.bag", 3}, {"b.bag", 3}};
  ls.unlabelled = {"c.bag", "d.bag"};
  ls.validation = {{"e.bag", 3}};
  ls.held_out = {{"f.bag", 9}};
  return ls;
}

void expectEqual(const std::vector<LabelledDemo>& a, const std::vector<LabelledDemo>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].file, b[i].file);
    EXPECT_EQ(a[i].task_id, b[i].task_id);
  }
}

void expectEqual(const LabelSet& a, const LabelSet& b) {
  EXPECT_EQ(a.env, b.env);
  EXPECT_EQ(a.dataset_fingerprint, b.dataset_fingerprint);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.labelled_fraction, b.labelled_fraction);
  EXPECT_EQ(a.held_out_tasks, b.held_out_tasks);
  EXPECT_EQ(a.task_names, b.task_names);
  expectEqual(a.labelled, b.labelled);
  EXPECT_EQ(a.unlabelled, b.unlabelled);
  expectEqual(a.validation, b.validation);
  expectEqual(a.held_out, b.held_out);
}

TEST(LabelSet, SaveLoadRoundTrip) {
  TempDir dir;
  const LabelSet ls = sampleLabels();
  const std::string path = dir.file("labels.yaml");
  ls.save(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  expectEqual(LabelSet::load(path), ls);
  // Overwriting goes through the same temporary + rename.
  LabelSet other = ls;
  other.unlabelled.clear();
  other.labelled_fraction = 1.0 / 3.0;
  other.save(path);
  expectEqual(LabelSet::load(path), other);
}

TEST(LabelSet, UnknownKeysAreRefusedByName) {
  TempDir dir;
  const std::string path = dir.file("labels.yaml");
  { std::ofstream(path) << "env: pointmass\nlabeled: []\n"; }
  const std::string msg = errorOf([&] { LabelSet::load(path); });
  EXPECT_NE(msg.find("unknown key 'labeled'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;

  { std::ofstream(path) << "labelled: [{file: a.bag, task: 1, tsk: 2}]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("unknown key 'tsk'"), std::string::npos);
}

TEST(LabelSet, BadFilesAreDataErrors) {
  TempDir dir;
  const std::string path = dir.file("labels.yaml");
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find(path), std::string::npos);
  { std::ofstream(path) << "labelled: [{file: a.bag, task: [1, 2]}]\n"; }
  EXPECT_NE(
      errorOf([&] { LabelSet::load(path); }).find("labelled[0].task must be a task id or name"),
      std::string::npos);
  { std::ofstream(path) << "seed: {a: 1\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("not valid YAML"), std::string::npos);
  { std::ofstream(path) << "- a\n- b\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("must be a YAML map"), std::string::npos);
  EXPECT_THROW(sampleLabels().save(dir.file("no/such/dir/labels.yaml")), DataError);
}

// yaml-cpp reads other bytes as they are and writes them back as U+FFFD: a file that is not
// UTF-8 would change when saved again.
TEST(LabelSet, TextThatWouldChangeWhenSavedIsRefusedByKey) {
  TempDir dir;
  const std::string path = dir.file("labels.yaml");
  {
    std::ofstream(path) << "dataset_fingerprint: 1\xb7\xb7"
                           "f2\nlabelled: []\n";
  }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("dataset_fingerprint is not UTF-8 text"),
            std::string::npos);
  { std::ofstream(path) << "unlabelled: [caf\xc3.bag]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("is not UTF-8 text"), std::string::npos);
  // An empty list entry, which yaml-cpp reads as the name "null", and a control character,
  // which YAML's line folding does not keep.
  { std::ofstream(path) << "unlabelled: [a.bag,, b.bag]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("unlabelled[1] must be a file name"),
            std::string::npos);
  { std::ofstream(path) << "labelled: [{file: , task: 1}]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("labelled[0].file must be a file name"),
            std::string::npos);
  { std::ofstream(path) << "unlabelled: [\"a\\rb.bag\"]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("unlabelled[0] holds a control character"),
            std::string::npos);
  // Well-formed UTF-8, four-byte forms included, is kept as written.
  { std::ofstream(path) << "unlabelled: [caf\xc3\xa9_\xf0\x9f\xa4\x96.bag]\n"; }
  EXPECT_EQ(LabelSet::load(path).unlabelled.at(0), "caf\xc3\xa9_\xf0\x9f\xa4\x96.bag");
}

TEST(LabelSet, ValidateAcceptsAGoodSet) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset({3, 3}, &tasks);
  LabelSet ls;
  ls.env = "pointmass";
  ls.labelled = {{"d00_000.bag", 0}, {"d00_001.bag", 0}, {"d01_000.bag", 1}, {"d01_001.bag", 1}};
  ls.unlabelled = {"d00_002.bag"};
  ls.validation = {{"d01_002.bag", 1}};
  EXPECT_NO_THROW(ls.validate(ds, 2));
}

TEST(LabelSet, TasksWithoutALabelledPairAreAllowedAndNamed) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset({3, 3, 3, 3}, &tasks);
  LabelSet ls;
  ls.labelled = {{"d00_000.bag", 0}, {"d00_001.bag", 0}, {"d01_000.bag", 1}};
  ls.unlabelled = {"d01_001.bag", "d02_000.bag"};
  ls.held_out_tasks = {3};
  ls.held_out = {{"d03_000.bag", 3}};
  EXPECT_NO_THROW(ls.validate(ds, 4));
  // Task 1 has one labelled demo, task 2 none; held-out task 3 is no training task.
  EXPECT_EQ(ls.unpairedTasks(4), (std::vector<int>{1, 2}));
  EXPECT_EQ(ls.unpairedText(4), "task 1 (1 labelled), task 2 (0 labelled)");
  ls.labelled.push_back({"d01_001.bag", 1});
  ls.unlabelled = {"d02_000.bag"};
  EXPECT_EQ(ls.unpairedTasks(4), (std::vector<int>{2}));
  // Every task held out (a file for evaluation only): nothing to pair, nothing refused.
  LabelSet eval_only;
  eval_only.held_out_tasks = {0, 1, 2, 3};
  eval_only.held_out = {{"d00_000.bag", 0}, {"d03_000.bag", 3}};
  EXPECT_NO_THROW(eval_only.validate(ds, 4));
}

TEST(LabelSet, ValidateErrorsNameFileOrTask) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset({3, 3}, &tasks);
  LabelSet good;
  good.labelled = {{"d00_000.bag", 0}, {"d00_001.bag", 0}, {"d01_000.bag", 1}, {"d01_001.bag", 1}};

  auto fails = [&](LabelSet ls, int num_tasks, const std::string& expected) {
    const std::string msg = errorOf([&] { ls.validate(ds, num_tasks); });
    EXPECT_NE(msg.find(expected), std::string::npos)
        << "'" << msg << "' lacks '" << expected << "'";
  };
  {  // a bag the dataset does not have
    LabelSet ls = good;
    ls.unlabelled = {"gone.bag"};
    fails(ls, 2, "gone.bag");
  }
  {  // unknown task
    LabelSet ls = good;
    ls.validation = {{"d00_002.bag", 12}};
    fails(ls, 2, "task 12");
  }
  {  // no training task with a labelled pair
    LabelSet ls = good;
    ls.labelled = {good.labelled.front(), good.labelled.back()};
    fails(ls, 2, "no training task has 2 labelled demos");
  }
  {  // duplicate in one section
    LabelSet ls = good;
    ls.labelled.push_back({"d00_000.bag", 0});
    fails(ls, 2, "d00_000.bag: listed twice in 'labelled'");
  }
  {  // one file in two sections
    LabelSet ls = good;
    ls.unlabelled = {"d01_000.bag"};
    fails(ls, 2, "d01_000.bag: listed in both 'labelled' and 'unlabelled'");
  }
  {  // a held-out task among the training labels
    LabelSet ls = good;
    ls.held_out_tasks = {1};
    fails(ls, 2, "held-out task 1");
  }
  {  // held_out section with a training task
    LabelSet ls = good;
    ls.held_out = {{"d00_002.bag", 0}};
    fails(ls, 2, "d00_002.bag: in 'held_out' with task 0");
  }
  {  // held-out task out of range
    LabelSet ls = good;
    ls.held_out_tasks = {5};
    fails(ls, 2, "held-out task 5");
  }
  {  // env mismatch
    LabelSet ls = good;
    ls.env = "pinpad";
    fails(ls, 2, "env 'pinpad'");
  }
}

std::map<int, std::array<int, 4>> countsPerTask(const LabelSet& ls, const DemoDataset& ds,
                                                const std::vector<int>& tasks) {
  std::map<int, std::array<int, 4>> c;  // labelled, unlabelled, validation, held_out
  for (const auto& d : ls.labelled) ++c[d.task_id][0];
  for (const auto& f : ls.unlabelled) ++c[tasks[ds.findEpisode(f)]][1];
  for (const auto& d : ls.validation) ++c[d.task_id][2];
  for (const auto& d : ls.held_out) ++c[d.task_id][3];
  return c;
}

TEST(MakeSplit, StratifiedPerTaskWithHeldOutTask) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset(std::vector<int>(10, 20), &tasks);
  SplitOptions o;
  o.seed = 3;
  o.labelled_fraction = 0.15;
  o.validation_fraction = 0.1;
  o.held_out_tasks = {9};
  const LabelSet ls = makeSplit(ds, tasks, 10, o);
  EXPECT_EQ(ls.env, "pointmass");
  EXPECT_EQ(ls.dataset_fingerprint, ds.fingerprint());
  EXPECT_EQ(ls.seed, 3u);
  EXPECT_EQ(ls.held_out_tasks, std::vector<int>{9});

  // n = 20: validation round(2.0) = 2; of 18 left, labelled max(2, round(2.7)) = 3.
  const auto c = countsPerTask(ls, ds, tasks);
  for (int t = 0; t < 9; ++t) {
    EXPECT_EQ(c.at(t)[0], 3) << "task " << t;
    EXPECT_EQ(c.at(t)[1], 15) << "task " << t;
    EXPECT_EQ(c.at(t)[2], 2) << "task " << t;
    EXPECT_EQ(c.at(t)[3], 0) << "task " << t;
  }
  EXPECT_EQ(c.at(9)[0] + c.at(9)[1] + c.at(9)[2], 0);
  EXPECT_EQ(c.at(9)[3], 20);

  // Every episode in exactly one section, and the labels carry the true task.
  std::set<std::string> seen;
  for (const auto& d : ls.labelled) {
    EXPECT_TRUE(seen.insert(d.file).second);
    EXPECT_EQ(d.task_id, tasks[ds.findEpisode(d.file)]);
  }
  for (const auto& f : ls.unlabelled) EXPECT_TRUE(seen.insert(f).second);
  for (const auto& d : ls.validation) EXPECT_TRUE(seen.insert(d.file).second);
  for (const auto& d : ls.held_out) EXPECT_TRUE(seen.insert(d.file).second);
  EXPECT_EQ(seen.size(), ds.numEpisodes());
  EXPECT_NO_THROW(ls.validate(ds, 10));
}

TEST(MakeSplit, DeterministicPerSeedAndSeedsDiffer) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset(std::vector<int>(10, 30), &tasks);
  SplitOptions o;
  o.labelled_fraction = 0.3;
  o.seed = 0;
  const LabelSet a = makeSplit(ds, tasks, 10, o);
  const LabelSet b = makeSplit(ds, tasks, 10, o);
  expectEqual(a, b);
  o.seed = 1;
  const LabelSet c = makeSplit(ds, tasks, 10, o);
  std::vector<std::string> fa, fc;
  for (const auto& d : a.labelled) fa.push_back(d.file);
  for (const auto& d : c.labelled) fc.push_back(d.file);
  EXPECT_EQ(fa.size(), fc.size());
  EXPECT_NE(fa, fc);
}

TEST(MakeSplit, OneTaskDoesNotMoveAnother) {
  // Per-task seeding: more demos of task 1 leave task 0's split as it was.
  std::vector<int> ta, tb;
  const DemoDataset a = makeDataset({10, 10}, &ta);
  const DemoDataset b = makeDataset({10, 14}, &tb);
  SplitOptions o;
  o.labelled_fraction = 0.5;
  const LabelSet sa = makeSplit(a, ta, 2, o), sb = makeSplit(b, tb, 2, o);
  std::vector<std::string> la, lb;
  for (const auto& d : sa.labelled)
    if (d.task_id == 0) la.push_back(d.file);
  for (const auto& d : sb.labelled)
    if (d.task_id == 0) lb.push_back(d.file);
  EXPECT_EQ(la, lb);
}

TEST(MakeSplit, SmallTasksAndFullLabels) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset({2, 3, 5}, &tasks);
  SplitOptions o;
  o.labelled_fraction = 1.0;
  o.validation_fraction = 0.1;
  const LabelSet ls = makeSplit(ds, tasks, 3, o);
  const auto c = countsPerTask(ls, ds, tasks);
  // n = 2: no validation (a pair must remain); n = 3 and 5: at least 1 validation demo.
  EXPECT_EQ(c.at(0)[0], 2);
  EXPECT_EQ(c.at(0)[2], 0);
  EXPECT_EQ(c.at(1)[0], 2);
  EXPECT_EQ(c.at(1)[2], 1);
  EXPECT_EQ(c.at(2)[0], 4);
  EXPECT_EQ(c.at(2)[2], 1);
  EXPECT_TRUE(ls.unlabelled.empty());

  o.validation_fraction = 0.0;
  o.labelled_fraction = 0.01;  // still a labelled pair per task
  const auto c0 = countsPerTask(makeSplit(ds, tasks, 3, o), ds, tasks);
  EXPECT_EQ(c0.at(2)[0], 2);
  EXPECT_EQ(c0.at(2)[1], 3);
  EXPECT_EQ(c0.at(2)[2], 0);
}

TEST(MakeSplit, RefusesBadInput) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset({1, 4}, &tasks);
  SplitOptions o;
  EXPECT_NE(errorOf([&] { makeSplit(ds, tasks, 2, o); }).find("training task 0 has 1 demo"),
            std::string::npos);
  o.held_out_tasks = {0};
  EXPECT_NO_THROW(makeSplit(ds, tasks, 2, o));
  o.held_out_tasks = {2};
  EXPECT_THROW(makeSplit(ds, tasks, 2, o), ConfigError);
  o.held_out_tasks = {0};
  o.labelled_fraction = 0.0;
  EXPECT_THROW(makeSplit(ds, tasks, 2, o), ConfigError);
  o.labelled_fraction = 0.5;
  o.validation_fraction = 1.0;
  EXPECT_THROW(makeSplit(ds, tasks, 2, o), ConfigError);
  o.validation_fraction = 0.1;
  EXPECT_THROW(makeSplit(ds, {0, 1}, 2, o), DataError);  // wrong length
  std::vector<int> bad = tasks;
  bad[0] = 7;
  EXPECT_NE(errorOf([&] { makeSplit(ds, bad, 2, o); }).find("d00_000.bag: task 7"),
            std::string::npos);
}

TEST(MakeSplit, SavedSplitValidatesAfterReload) {
  TempDir dir;
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset(std::vector<int>(10, 12), &tasks);
  SplitOptions o;
  o.labelled_fraction = 0.15;
  o.held_out_tasks = {8, 9};
  const LabelSet ls = makeSplit(ds, tasks, 10, o);
  ls.save(dir.file("labels.yaml"));
  const LabelSet back = LabelSet::load(dir.file("labels.yaml"));
  expectEqual(back, ls);
  EXPECT_NO_THROW(back.validate(ds, 10));
}

// A user's own demos are labelled with task names (the labelling page writes them).
TEST(LabelSet, TaskNamesWithoutAListAreTheTasksSorted) {
  TempDir dir;
  const std::string path = dir.file("labels.yaml");
  {
    std::ofstream(path) << "env: scene\nheld_out_tasks: [reach_blue]\n"
                           "labelled: [{file: a.bag, task: reach_red}, {file: b.bag, task: "
                           "push_cube}, {file: c.bag, task: reach_red}]\n"
                           "held_out: [{file: d.bag, task: reach_blue}]\n";
  }
  const LabelSet ls = LabelSet::load(path);
  EXPECT_EQ(ls.task_names, (std::vector<std::string>{"push_cube", "reach_blue", "reach_red"}));
  EXPECT_EQ(ls.held_out_tasks, std::vector<int>{1});
  expectEqual(ls.labelled, {{"a.bag", 2}, {"b.bag", 0}, {"c.bag", 2}});
  expectEqual(ls.held_out, {{"d.bag", 1}});
  EXPECT_EQ(numTasksForLabels("scene", ls), 3);
  EXPECT_EQ(ls.taskText(2), "task 2 (reach_red)");

  // Saved by name, with the list, and read back as the same tasks.
  ls.save(dir.file("again.yaml"));
  const std::string saved = test::readBinary(dir.file("again.yaml"));
  EXPECT_NE(saved.find("tasks: [push_cube, reach_blue, reach_red]"), std::string::npos) << saved;
  EXPECT_NE(saved.find("task: reach_red"), std::string::npos) << saved;
  expectEqual(LabelSet::load(dir.file("again.yaml")), ls);
}

TEST(LabelSet, ATasksListFixesTheIdsAndRefusesOtherNames) {
  TempDir dir;
  const std::string path = dir.file("labels.yaml");
  {
    std::ofstream(path) << "tasks: [reach_red, push_cube]\n"
                           "labelled: [{file: a.bag, task: push_cube}, {file: b.bag, task: 0}]\n";
  }
  const LabelSet ls = LabelSet::load(path);
  expectEqual(ls.labelled, {{"a.bag", 1}, {"b.bag", 0}});  // ids are still accepted

  { std::ofstream(path) << "tasks: [reach_red]\nlabelled: [{file: a.bag, task: reach_rde}]\n"; }
  const std::string msg = errorOf([&] { LabelSet::load(path); });
  EXPECT_NE(msg.find("labelled[0].task: unknown task 'reach_rde' (the file's tasks: reach_red)"),
            std::string::npos)
      << msg;
}

TEST(LabelSet, OneTaskSpeltTwoWaysIsRefused) {
  TempDir dir;
  const std::string path = dir.file("labels.yaml");
  for (const std::string other : {"red_cube", "Red  Cube", "red cube "}) {
    {
      std::ofstream(path) << "labelled: [{file: a.bag, task: Red cube}, {file: b.bag, task: '"
                          << other << "'}]\n";
    }
    const std::string msg = errorOf([&] { LabelSet::load(path); });
    EXPECT_NE(msg.find("differ only by case, spaces or underscores"), std::string::npos)
        << other << ": " << msg;
  }
  { std::ofstream(path) << "tasks: [a, b, a]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("'a' and 'a' are listed twice"),
            std::string::npos);
  { std::ofstream(path) << "labelled: [{file: a.bag, task: '__'}]\n"; }
  EXPECT_NE(errorOf([&] { LabelSet::load(path); }).find("has no letter or digit"),
            std::string::npos);
}

TEST(LabelSet, ValidateNamesATasksName) {
  std::vector<int> tasks;
  const DemoDataset ds = makeDataset({3, 3}, &tasks);
  LabelSet ls;
  ls.task_names = {"reach_red", "reach_blue"};
  ls.labelled = {{"d00_000.bag", 0}, {"d01_000.bag", 1}};
  EXPECT_NE(errorOf([&] { ls.validate(ds, 2); })
                .find("no labelled pair to train on (task 0 (reach_red) (1 labelled), task 1 "
                      "(reach_blue) (1 labelled)"),
            std::string::npos);
  ls.task_names.push_back("push");
  EXPECT_NE(errorOf([&] { ls.validate(ds, 2); }).find("3 task names for an env of 2 tasks"),
            std::string::npos);
}

TEST(Labels, NumTasksForEnv) {
  EXPECT_EQ(numTasksForEnv("pointmass"), 10);
  EXPECT_EQ(numTasksForEnv("pinpad"), 30);
  EXPECT_NE(errorOf([] { numTasksForEnv("cartpole"); }).find("cartpole"), std::string::npos);
}

TEST(Labels, NumTasksForLabelsIsTheEnvsCountOrTheLabelsLargestIdPlusOne) {
  LabelSet labels;
  labels.labelled = {{"a.bag", 3}, {"b.bag", 7}};
  EXPECT_EQ(numTasksForLabels("pointmass", labels), 10);
  EXPECT_EQ(numTasksForLabels("pinpad", labels), 30);
  EXPECT_EQ(numTasksForLabels("synthetic", labels), 8);
  EXPECT_EQ(numTasksForLabels("synthetic", LabelSet()), 0);
  // Named tasks are the file's own, even for a built-in env.
  labels.task_names = {"a", "b", "c", "d", "e", "f", "g", "h"};
  EXPECT_EQ(numTasksForLabels("pointmass", labels), 8);
}

}  // namespace
}  // namespace ssosil_learning
