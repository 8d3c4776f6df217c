#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/episode_strip.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

using test::FixtureEpisode;
using test::TempDir;
using test::writeDemoBag;

FixtureEpisode episode(std::uint32_t seed, int task, int steps) {
  FixtureEpisode e;
  e.seed = seed;
  e.task_id = task;
  e.steps = steps;
  return e;
}

// Three good bags written out of name order, so the test also sees the sort.
std::vector<FixtureEpisode> writeGoodDataset(const TempDir& dir) {
  std::vector<FixtureEpisode> eps = {episode(3, 1, 4), episode(1, 0, 6), episode(2, 2, 3)};
  writeDemoBag(dir.file("c.bag"), eps[0]);
  writeDemoBag(dir.file("a.bag"), eps[1]);
  writeDemoBag(dir.file("b.bag"), eps[2]);
  return {eps[1], eps[2], eps[0]};  // a, b, c
}

// The DataError message of loading `dir`, or "" when it loaded.
std::string loadError(const std::string& dir, const DatasetLoadOptions& o = {}) {
  try {
    DemoDataset::load(dir, o);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(DemoDataset, LoadsGoodDatasetExactly) {
  TempDir dir;
  const auto eps = writeGoodDataset(dir);
  const DemoDataset ds = DemoDataset::load(dir.path());
  ASSERT_EQ(ds.numEpisodes(), 3u);
  EXPECT_EQ(ds.env(), "pointmass");
  EXPECT_EQ(ds.imageWidth(), 8);
  EXPECT_EQ(ds.imageHeight(), 8);
  EXPECT_EQ(ds.actionDim(), 2);
  EXPECT_FALSE(ds.discreteActions());
  EXPECT_EQ(ds.episode(0).file, "a.bag");
  EXPECT_EQ(ds.episode(1).file, "b.bag");
  EXPECT_EQ(ds.episode(2).file, "c.bag");
  EXPECT_TRUE(ds.skipped().empty());
  for (std::size_t i = 0; i < ds.numEpisodes(); ++i) EXPECT_TRUE(ds.episode(i).verified) << i;

  std::size_t frames = 0;
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const DemoEpisode& ep = ds.episode(i);
    EXPECT_EQ(ep.seed, eps[i].seed);
    EXPECT_EQ(ep.num_frames, eps[i].steps + 1);
    EXPECT_EQ(ep.numSteps(), eps[i].steps);
    EXPECT_EQ(ep.first_frame, frames);
    EXPECT_GT(ep.file_bytes, 0u);
    frames += ep.num_frames;

    const std::vector<std::uint8_t> want_frames = test::fixtureFrames(eps[i]);
    ASSERT_EQ(want_frames.size(), ep.num_frames * ds.frameBytes());
    EXPECT_EQ(0, std::memcmp(ds.frame(i, 0), want_frames.data(), want_frames.size()));
    const std::vector<float> want_actions = test::fixtureActions(eps[i]);
    ASSERT_EQ(want_actions.size(), static_cast<std::size_t>(ep.numSteps() * 2));
    EXPECT_EQ(
        0, std::memcmp(ds.action(i, 0), want_actions.data(), want_actions.size() * sizeof(float)));
    // Last frame and last action, through the per-step accessors.
    EXPECT_EQ(ds.frame(i, ep.num_frames - 1)[5], test::fixturePixel(ep.seed, ep.num_frames - 1, 5));
    EXPECT_EQ(ds.action(i, ep.numSteps() - 1)[1],
              test::fixtureAction(ep.seed, ep.numSteps() - 1, 1));
  }
  EXPECT_EQ(ds.totalFrames(), frames);
  EXPECT_EQ(ds.findEpisode("b.bag"), 1);
  EXPECT_EQ(ds.findEpisode("nope.bag"), -1);
  EXPECT_THROW(ds.frame(0, 7), std::out_of_range);
  EXPECT_THROW(ds.action(0, 6), std::out_of_range);
}

TEST(DemoDataset, PixelBytesAccounting) {
  TempDir dir;
  const auto eps = writeGoodDataset(dir);
  const DemoDataset ds = DemoDataset::load(dir.path());
  const std::size_t frames = (6 + 1) + (3 + 1) + (4 + 1);
  EXPECT_EQ(ds.totalFrames(), frames);
  EXPECT_EQ(ds.frameBytes(), 8u * 8u * 3u);
  EXPECT_EQ(ds.pixelBytes(), frames * ds.frameBytes());
  // Reserved once from the index counts: no growth slack.
  EXPECT_LE(static_cast<double>(ds.pixelCapacityBytes()), 1.3 * ds.pixelBytes());
  EXPECT_EQ(ds.totalActions(), 6u + 3u + 4u);

  DatasetLoadOptions no_frames;
  no_frames.keep_frames = false;
  const DemoDataset light = DemoDataset::load(dir.path(), no_frames);
  EXPECT_EQ(light.pixelBytes(), 0u);
  EXPECT_EQ(light.totalFrames(), frames);
  EXPECT_EQ(light.fingerprint(), ds.fingerprint());
  EXPECT_THROW(light.frame(0, 0), DataError);
}

TEST(DemoDataset, ReadsDiscretePinpadActions) {
  TempDir dir;
  FixtureEpisode e = episode(4, 7, 9);
  e.env = "pinpad";
  e.width = e.height = 16;
  writeDemoBag(dir.file("p.bag"), e);
  const DemoDataset ds = DemoDataset::load(dir.path());
  EXPECT_EQ(ds.env(), "pinpad");
  EXPECT_TRUE(ds.discreteActions());
  EXPECT_EQ(ds.actionDim(), 1);
  EXPECT_EQ(ds.numActionClasses(), 5);
  for (int t = 0; t < 9; ++t)
    EXPECT_EQ(*ds.action(0, t), static_cast<float>(test::fixtureDiscreteAction(4, t)));
}

TEST(DemoDataset, ReadsEveryCompression) {
  TempDir dir;
  std::vector<FixtureEpisode> eps;
  const char* kinds[] = {"lz4", "bz2", "none"};
  for (int k = 0; k < 3; ++k) {
    eps.push_back(episode(10 + k, k, 5));
    eps.back().compression = kinds[k];
    writeDemoBag(dir.file(std::string("e") + std::to_string(k) + ".bag"), eps.back());
  }
  const DemoDataset ds = DemoDataset::load(dir.path());
  ASSERT_EQ(ds.numEpisodes(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto want = test::fixtureFrames(eps[i]);
    EXPECT_EQ(0, std::memcmp(ds.frame(i, 0), want.data(), want.size())) << kinds[i];
  }
}

TEST(DemoDataset, IgnoresActiveBagsAndOtherFiles) {
  TempDir dir;
  writeGoodDataset(dir);
  test::writeRandomBytes(dir.file("d.bag.active"), 1000);  // still being recorded
  writeDemoBag(dir.file("e.bag.active"), episode(9, 0, 3));
  { std::ofstream(dir.file("index.csv")) << "file,env\n"; }
  { std::ofstream(dir.file("labels_15_seed0.yaml")) << "env: pointmass\n"; }
  const DemoDataset ds = DemoDataset::load(dir.path());
  EXPECT_EQ(ds.numEpisodes(), 3u);
  EXPECT_EQ(ds.findEpisode("e.bag.active"), -1);
}

TEST(DemoDataset, OnlyFiles) {
  TempDir dir;
  writeGoodDataset(dir);
  DatasetLoadOptions o;
  o.only_files = {"c.bag", "a.bag"};
  const DemoDataset ds = DemoDataset::load(dir.path(), o);
  ASSERT_EQ(ds.numEpisodes(), 2u);
  EXPECT_EQ(ds.episode(0).file, "a.bag");
  EXPECT_EQ(ds.episode(1).file, "c.bag");
  o.only_files = {"missing.bag"};
  EXPECT_NE(loadError(dir.path(), o).find("missing.bag"), std::string::npos);
}

TEST(DemoDataset, MissingOrEmptyDirectory) {
  TempDir dir;
  EXPECT_NE(loadError(dir.file("nope")).find("not a directory"), std::string::npos);
  EXPECT_NE(loadError(dir.path()).find("no .bag files"), std::string::npos);
}

// One broken bag beside a good one: load fails naming it; with skip_invalid it is listed.
struct BadCase {
  const char* name;
  std::function<void(const std::string& path)> write;
  const char* problem;  // expected in the message
  bool mixed = false;   // a valid bag of another dataset: refused even when skipping
};

class BadBag : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadBag, IsRefusedNamingTheFileOrSkipped) {
  const BadCase& c = GetParam();
  TempDir dir;
  writeDemoBag(dir.file("a_good.bag"), episode(1, 0, 5));
  const std::string bad = std::string("z_") + c.name + ".bag";
  c.write(dir.file(bad));

  const std::string msg = loadError(dir.path());
  ASSERT_FALSE(msg.empty()) << c.name << " loaded";
  EXPECT_NE(msg.find(bad), std::string::npos) << msg;
  EXPECT_NE(msg.find(c.problem), std::string::npos) << msg;

  DatasetLoadOptions skip;
  skip.skip_invalid = true;
  if (c.mixed) {
    const std::string mixed = loadError(dir.path(), skip);
    EXPECT_NE(mixed.find("mixes datasets: 1 of 2 bags differ from a_good.bag"), std::string::npos)
        << mixed;
    EXPECT_NE(mixed.find(msg.substr(msg.find(bad + ": "))), std::string::npos) << mixed;
    return;
  }
  const DemoDataset ds = DemoDataset::load(dir.path(), skip);
  ASSERT_EQ(ds.numEpisodes(), 1u);
  EXPECT_EQ(ds.episode(0).file, "a_good.bag");
  ASSERT_EQ(ds.skipped().size(), 1u);
  EXPECT_EQ(ds.skipped()[0].rfind(bad + ": ", 0), 0u) << ds.skipped()[0];
  EXPECT_NE(ds.skipped()[0].find(c.problem), std::string::npos);
  // The good bag's data is intact (a rolled-back partial episode would shift it).
  const auto want = test::fixtureFrames(episode(1, 0, 5));
  EXPECT_EQ(ds.pixelBytes(), want.size());
  EXPECT_EQ(0, std::memcmp(ds.frame(0, 0), want.data(), want.size()));
  EXPECT_EQ(ds.totalActions(), 5u);
}

FixtureEpisode with(std::function<void(FixtureEpisode&)> f) {
  FixtureEpisode e = episode(2, 1, 5);
  f(e);
  return e;
}

const BadCase BAD_CASES[] = {
    {"truncated",
     [](const std::string& p) {
       writeDemoBag(p, episode(2, 1, 20));
       test::truncateFile(p, 0.5);
     },
     "cannot read bag"},
    {"not_a_bag", [](const std::string& p) { test::writeRandomBytes(p, 4096); }, "cannot read bag"},
    {"empty_file", [](const std::string& p) { std::ofstream{p}; }, "cannot read bag"},
    {"no_images",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.write_images = false; }));
     },
     "missing topic /image"},
    {"no_actions",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.write_actions = false; }));
     },
     "missing topic /action"},
    {"no_info_no_actions",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) {
                      e.write_info = false;
                      e.write_actions = false;
                    }));
     },
     "no ssosil_msgs/Action topic (topics read: /image, /status)"},
    {"extra_image",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.extra_images = 1; }));
     },
     "7 images for 5 actions"},
    {"info_steps",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.info_steps = 9; }));
     },
     "episode_info says 9 steps"},
    {"mono8",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.encoding = "mono8"; }));
     },
     "encoding 'mono8', expected a colour image"},
    {"image_size",
     [](const std::string& p) { writeDemoBag(p, with([](FixtureEpisode& e) { e.width = 16; })); },
     "image size 16x8 differs", true},
    {"env",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.env = "pinpad"; }));
     },
     "env 'pinpad' differs", true},
    {"empty_episode",
     [](const std::string& p) { writeDemoBag(p, with([](FixtureEpisode& e) { e.steps = 0; })); },
     "empty episode"},
    {"corrupt_image",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.corrupt_image_at = 2; }));
     },
     "content digest mismatch: the frames or actions are not the ones recorded"},
    {"nan_action",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.nan_action_at = 3; }));
     },
     "action 3 has a NaN"},
    {"action_dim",
     [](const std::string& p) {
       writeDemoBag(p, with([](FixtureEpisode& e) { e.action_dim = 3; }));
     },
     "continuous with 3 value(s); the dataset's are continuous with 2", true},
};

INSTANTIATE_TEST_SUITE_P(AllProblems, BadBag, ::testing::ValuesIn(BAD_CASES),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(DemoDataset, FirstValidBagSetsTheStandard) {
  // A broken first bag (by name) must not fix image size or env for the rest.
  TempDir dir;
  FixtureEpisode odd = episode(1, 0, 4);
  odd.width = 32;
  odd.nan_action_at = 2;
  writeDemoBag(dir.file("a.bag"), odd);
  writeDemoBag(dir.file("b.bag"), episode(2, 0, 4));
  writeDemoBag(dir.file("c.bag"), episode(3, 0, 4));
  DatasetLoadOptions skip;
  skip.skip_invalid = true;
  const DemoDataset ds = DemoDataset::load(dir.path(), skip);
  EXPECT_EQ(ds.numEpisodes(), 2u);
  EXPECT_EQ(ds.imageWidth(), 8);
  ASSERT_EQ(ds.skipped().size(), 1u);
  EXPECT_LE(static_cast<double>(ds.pixelCapacityBytes()), 1.3 * ds.pixelBytes());
}

TEST(DemoDataset, ThreadCountDoesNotChangeTheResult) {
  // Broken bags between good ones: found by the index (no /action) and by the data (NaN);
  // the later good bags' frames are moved down over the holes.
  TempDir dir;
  std::vector<FixtureEpisode> good;
  for (int k = 0; k < 9; ++k) {
    const std::string name = "e" + std::to_string(k) + ".bag";
    FixtureEpisode e = episode(20 + k, k % 3, 3 + k);
    if (k == 2) e.write_actions = false;
    if (k == 4 || k == 5) e.nan_action_at = 1;
    writeDemoBag(dir.file(name), e);
    if (k != 2 && k != 4 && k != 5) good.push_back(e);
  }
  DatasetLoadOptions o;
  o.num_threads = 1;
  EXPECT_NE(loadError(dir.path(), o).find("e2.bag"), std::string::npos);
  o.num_threads = 3;
  EXPECT_NE(loadError(dir.path(), o).find("e2.bag"), std::string::npos);

  o.skip_invalid = true;
  std::vector<DemoDataset> loaded;
  for (int threads : {1, 2, 3, 8}) {
    o.num_threads = threads;
    loaded.push_back(DemoDataset::load(dir.path(), o));
  }
  for (const DemoDataset& ds : loaded) {
    ASSERT_EQ(ds.numEpisodes(), good.size());
    EXPECT_EQ(ds.skipped(), loaded[0].skipped());
    EXPECT_EQ(ds.fingerprint(), loaded[0].fingerprint());
    for (std::size_t i = 0; i < good.size(); ++i) {
      const auto frames = test::fixtureFrames(good[i]);
      EXPECT_EQ(0, std::memcmp(ds.frame(i, 0), frames.data(), frames.size())) << i;
      const auto actions = test::fixtureActions(good[i]);
      EXPECT_EQ(0, std::memcmp(ds.action(i, 0), actions.data(), actions.size() * sizeof(float)));
    }
  }
  ASSERT_EQ(loaded[0].skipped().size(), 3u);
  EXPECT_EQ(loaded[0].skipped()[0].rfind("e2.bag: missing topic /action", 0), 0u);
  EXPECT_EQ(loaded[0].skipped()[1].rfind("e4.bag: action 1 has a NaN", 0), 0u);
  EXPECT_EQ(loaded[0].skipped()[2].rfind("e5.bag: ", 0), 0u);
}

TEST(DemoDataset, CopiesAreDeep) {
  TempDir dir;
  writeGoodDataset(dir);
  const DemoDataset ds = DemoDataset::load(dir.path());
  DemoDataset copy = ds;
  EXPECT_NE(copy.frame(0, 0), ds.frame(0, 0));
  EXPECT_EQ(0, std::memcmp(copy.frame(0, 0), ds.frame(0, 0), ds.pixelBytes()));
  EXPECT_EQ(copy.fingerprint(), ds.fingerprint());
  EXPECT_EQ(copy.findEpisode("c.bag"), 2);
  DemoDataset moved = std::move(copy);
  EXPECT_EQ(moved.numEpisodes(), 3u);
  DemoDataset empty;
  EXPECT_EQ(empty.numEpisodes(), 0u);
  EXPECT_EQ(empty.totalFrames(), 0u);
  empty = ds;
  EXPECT_EQ(empty.pixelBytes(), ds.pixelBytes());
}

TEST(DemoDataset, AllInvalidIsAnError) {
  TempDir dir;
  test::writeRandomBytes(dir.file("x.bag"), 100);
  DatasetLoadOptions skip;
  skip.skip_invalid = true;
  const std::string msg = loadError(dir.path(), skip);
  EXPECT_NE(msg.find("no valid demo bags (1 skipped: x.bag: cannot read bag"), std::string::npos)
      << msg;
}

TEST(DemoDataset, MixedDirectoryIsRefusedWhateverComesFirst) {
  // The minority pinpad bag sorts first: it would have fixed the dataset and the majority
  // would have been skipped as broken.
  TempDir dir;
  FixtureEpisode odd = episode(1, 0, 4);
  odd.env = "pinpad";
  writeDemoBag(dir.file("a.bag"), odd);
  writeDemoBag(dir.file("b.bag"), episode(2, 0, 4));
  writeDemoBag(dir.file("c.bag"), episode(3, 1, 4));
  for (bool skip_invalid : {false, true}) {
    DatasetLoadOptions o;
    o.skip_invalid = skip_invalid;
    const std::string msg = loadError(dir.path(), o);
    EXPECT_NE(msg.find("env 'pointmass' differs from the dataset's 'pinpad' (a.bag)"),
              std::string::npos)
        << msg;
    if (skip_invalid) {
      EXPECT_NE(msg.find("2 of 3 bags differ from a.bag (pinpad, 8x8)"), std::string::npos) << msg;
      EXPECT_NE(msg.find("b.bag: env"), std::string::npos) << msg;
      EXPECT_NE(msg.find("c.bag: env"), std::string::npos) << msg;
    }
  }
}

TEST(DemoDataset, FingerprintStableAndSensitive) {
  TempDir dir;
  writeGoodDataset(dir);
  const std::string fp = DemoDataset::load(dir.path()).fingerprint();
  EXPECT_EQ(fp.size(), 16u);
  EXPECT_EQ(DemoDataset::load(dir.path()).fingerprint(), fp);

  // Same name, same length, other actions.
  writeDemoBag(dir.file("b.bag"), episode(5, 2, 3));
  const std::string fp2 = DemoDataset::load(dir.path()).fingerprint();
  EXPECT_NE(fp2, fp);
  // Other length.
  writeDemoBag(dir.file("b.bag"), episode(5, 2, 4));
  const std::string fp3 = DemoDataset::load(dir.path()).fingerprint();
  EXPECT_NE(fp3, fp2);
  // An added bag; and removing it again restores the fingerprint.
  writeDemoBag(dir.file("d.bag"), episode(6, 2, 4));
  EXPECT_NE(DemoDataset::load(dir.path()).fingerprint(), fp3);
  std::filesystem::remove(dir.file("d.bag"));
  EXPECT_EQ(DemoDataset::load(dir.path()).fingerprint(), fp3);
  // A renamed bag.
  std::filesystem::rename(dir.file("c.bag"), dir.file("c2.bag"));
  EXPECT_NE(DemoDataset::load(dir.path()).fingerprint(), fp3);
}

TEST(DemoDataset, FromMemory) {
  std::vector<DemoEpisode> eps(2);
  eps[0].file = "m0.bag";
  eps[0].num_frames = 3;
  eps[1].file = "m1.bag";
  eps[1].num_frames = 2;
  const std::size_t fb = 4 * 2 * 3;
  std::vector<std::uint8_t> frames(5 * fb);
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = static_cast<std::uint8_t>(i);
  std::vector<float> actions = {0, 1, 2};
  const DemoDataset ds = DemoDataset::fromMemory("pinpad", 4, 2, 1, true, eps, frames, actions);
  EXPECT_EQ(ds.numEpisodes(), 2u);
  EXPECT_EQ(ds.episode(1).first_frame, 3u);
  EXPECT_EQ(ds.episode(1).first_action, 2u);
  EXPECT_EQ(ds.frame(1, 0)[0], static_cast<std::uint8_t>(3 * fb));
  EXPECT_EQ(*ds.action(1, 0), 2.0f);
  EXPECT_EQ(ds.totalFrames(), 5u);
  EXPECT_EQ(ds.findEpisode("m1.bag"), 1);
  EXPECT_FALSE(ds.fingerprint().empty());
  EXPECT_THROW(DemoDataset::fromMemory("pinpad", 4, 2, 1, true, eps, {}, actions), DataError);
  EXPECT_THROW(DemoDataset::fromMemory("pinpad", 4, 2, 1, true, eps, frames, {0}), DataError);
  eps[1].file = "m0.bag";
  EXPECT_THROW(DemoDataset::fromMemory("pinpad", 4, 2, 1, true, eps, frames, actions), DataError);
  EXPECT_THROW(readTrueTasks(ds), DataError);  // no bags behind it
}

TEST(DemoDataset, RecordsEachDemosSuccessRuleAndReadsOlderBags) {
  // Bags recorded before the episode info carried the success rule still load; their
  // pointmass episodes are marked as recorded under the earlier rule (-1).
  test::TempDir tmp;
  FixtureEpisode e;
  e.task_id = 1;
  e.seed = 1;
  writeDemoBag(tmp.file("pointmass_task01_seed000001.bag"), e);
  e.seed = 2;
  e.info_version = 1;
  writeDemoBag(tmp.file("pointmass_task01_seed000002.bag"), e);
  e.seed = 3;
  e.info_version = 2;  // the success rule, no content digest
  writeDemoBag(tmp.file("pointmass_task01_seed000003.bag"), e);
  const DemoDataset ds = DemoDataset::load(tmp.path());
  ASSERT_EQ(ds.numEpisodes(), 3u);
  EXPECT_EQ(ds.episode(0).success_hold_steps, 10);
  EXPECT_EQ(ds.episode(1).success_hold_steps, -1);
  EXPECT_EQ(ds.episode(2).success_hold_steps, 10);
  EXPECT_EQ(readTrueTasks(ds), (std::vector<int>{1, 1, 1}));
  // Only the current bags carry a content digest; the older ones load unverified.
  EXPECT_TRUE(ds.episode(0).verified);
  EXPECT_FALSE(ds.episode(1).verified);
  EXPECT_FALSE(ds.episode(2).verified);
}

TEST(DemoDataset, AByteChangedAfterRecordingIsRefused) {
  // One pixel byte flipped in the file of an uncompressed bag: rosbag reads it without
  // complaint, the content digest does not match.
  TempDir dir;
  FixtureEpisode e = episode(4, 1, 6);
  e.compression = "none";
  writeDemoBag(dir.file("a.bag"), e);
  ASSERT_TRUE(DemoDataset::load(dir.path()).episode(0).verified);
  std::string bytes = test::readBinary(dir.file("a.bag"));
  const std::vector<std::uint8_t> frames = test::fixtureFrames(e);
  const std::size_t fb = frames.size() / 7;
  const std::size_t at = bytes.find(std::string(frames.begin() + 3 * fb, frames.begin() + 4 * fb));
  ASSERT_NE(at, std::string::npos) << "image 3 not found in the bag file";
  bytes[at + 5] = static_cast<char>(bytes[at + 5] ^ 0x01);
  test::writeBinary(dir.file("a.bag"), bytes);
  const std::string msg = loadError(dir.path());
  EXPECT_NE(msg.find("a.bag: content digest mismatch"), std::string::npos) << msg;
}

// A scene env's tasks are the ones its bags record, by their names; the built-ins keep ids.
TEST(GroundTruth, ASceneDatasetsTasksAreNamedByItsBags) {
  TempDir dir;
  const char* const names[] = {"reach_red_box", "reach_blue_disc", "reach_green_bar"};
  int n = 0;
  for (int task : {2, 0, 2, 1}) {
    FixtureEpisode e;
    e.env = "reacher";
    e.task_id = task;
    e.task_name = names[task];
    e.seed = static_cast<std::uint32_t>(n);
    writeDemoBag(dir.file("e" + std::to_string(n++) + ".bag"), e);
  }
  const DemoDataset ds = DemoDataset::load(dir.path());
  const DatasetTasks tasks = datasetTasks(ds, readEpisodeTruth(ds));
  EXPECT_EQ(tasks.num_tasks, 3);
  EXPECT_EQ(tasks.names,
            (std::vector<std::string>{"reach_red_box", "reach_blue_disc", "reach_green_bar"}));

  // One task, two names: the bags disagree, which is refused naming the task.
  FixtureEpisode odd;
  odd.env = "reacher";
  odd.task_id = 1;
  odd.task_name = "reach_blue_box";
  odd.seed = 99;
  writeDemoBag(dir.file("odd.bag"), odd);
  const DemoDataset with_odd = DemoDataset::load(dir.path());
  try {
    datasetTasks(with_odd, readEpisodeTruth(with_odd));
    FAIL() << "two names for task 1 accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("task 1 is named"), std::string::npos) << e.what();
  }

  TempDir builtin;
  writeGoodDataset(builtin);
  const DemoDataset pm = DemoDataset::load(builtin.path());
  const DatasetTasks pm_tasks = datasetTasks(pm, readEpisodeTruth(pm));
  EXPECT_EQ(pm_tasks.num_tasks, 10);
  EXPECT_TRUE(pm_tasks.names.empty());
}

TEST(GroundTruth, ReadsTasksFromEpisodeInfo) {
  TempDir dir;
  writeGoodDataset(dir);  // a: task 0, b: task 2, c: task 1
  const DemoDataset ds = DemoDataset::load(dir.path());
  EXPECT_EQ(readTrueTasks(ds), (std::vector<int>{0, 2, 1}));
  const auto truth = readEpisodeTruth(ds);
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_EQ(truth[1].task_name, "task2");
  EXPECT_TRUE(truth[1].success);
  EXPECT_EQ(truth[1].source, "expert");
  // One bag given by path (the oracle's demo) reads the same.
  const EpisodeTruth b = readBagTruth(dir.file("b.bag"));
  EXPECT_EQ(b.task_id, 2);
  EXPECT_EQ(b.task_name, "task2");
  std::filesystem::remove(dir.file("b.bag"));
  try {
    readBagTruth(dir.file("b.bag"));
    FAIL() << "no error for a removed bag";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("b.bag"), std::string::npos) << e.what();
  }
  try {
    readTrueTasks(ds);
    FAIL() << "no error for a removed bag";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("b.bag"), std::string::npos);
  }
}

TEST(EpisodeStrip, WritesPngOfTheRightSize) {
  TempDir dir;
  writeGoodDataset(dir);
  const DemoDataset ds = DemoDataset::load(dir.path());
  EpisodeStripOptions o;
  o.scale = 2;
  o.every = 4;  // a.bag has 7 frames: 0, 4 and the last (6)
  o.gap = 1;
  const std::string png = dir.file("strip.png");
  writeEpisodeStrip(ds, 0, png, o);
  std::ifstream f(png, std::ios::binary);
  unsigned char head[24] = {};
  f.read(reinterpret_cast<char*>(head), sizeof(head));
  ASSERT_TRUE(f.good());
  EXPECT_EQ(0, std::memcmp(head, "\x89PNG", 4));
  auto be32 = [&](int off) {
    return (head[off] << 24) | (head[off + 1] << 16) | (head[off + 2] << 8) | head[off + 3];
  };
  EXPECT_EQ(be32(16), 3 * 16 + 2);  // IHDR width
  EXPECT_EQ(be32(20), 16);          // IHDR height
  EXPECT_THROW(writeEpisodeStrip(ds, 5, png, o), DataError);
}

}  // namespace
}  // namespace ssosil_learning
