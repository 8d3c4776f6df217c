// Unit tests of EpisodeRecorder and the dataset directory's recovery (no
// master, no ros::init): messages are fed by hand in the orders the sim's separate topics can
// deliver them.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <ros/time.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <ssosil_demo_bag/episode_digest.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_testing/node_test.h>
#include <ssosil_testing/small_disk.h>

#include "ros_glue/dataset_dir.h"
#include "ros_glue/episode_recorder.h"

namespace ssosil_sim {
namespace {

namespace fs = std::filesystem;
using Result = EpisodeRecorder::Result;

constexpr int TASK = 3;
constexpr std::uint32_t SEED = 42;
const char* BASE_NAME = "pointmass_task03_seed000042";

// Stamp of observation `k` (sim time counted across episodes, as sim_node does).
ros::Time stampOf(int k) { return ros::Time().fromNSec(10'000'000'000ull + 100'000'000ull * k); }
// Its time in the bag of an episode whose first observation is `k0`.
ros::Time bagTimeOf(int k, int k0) {
  return ssosil_demo_bag::EPISODE_START + (stampOf(k) - stampOf(k0));
}

ssosil_msgs::EpisodeStatus makeStatus(std::uint64_t episode, std::uint32_t step, int k,
                                      bool done = false) {
  ssosil_msgs::EpisodeStatus s;
  s.header.stamp = stampOf(k);
  s.env = "pointmass";
  s.episode = episode;
  s.task_id = TASK;
  s.task_name = "go to the red ball";
  s.seed = SEED;
  s.step = step;
  s.max_steps = 50;
  s.done = done;
  s.success = done;
  return s;
}

sensor_msgs::Image makeImage(int k) {
  sensor_msgs::Image image;
  image.header.stamp = stampOf(k);
  image.width = 4;
  image.height = 4;
  image.encoding = "rgb8";
  image.step = 12;
  image.data.assign(48, static_cast<std::uint8_t>(k));
  return image;
}

// The applied action answering observation `k` (stamped with that observation's stamp).
ssosil_msgs::Action makeAction(std::uint32_t seq, int k) {
  ssosil_msgs::Action a;
  a.header.stamp = stampOf(k);
  a.observation_seq = seq;
  a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
  a.continuous = {0.1f * k, -0.05f * k};
  return a;
}

std::size_t countMessages(const std::string& path, const std::string& topic) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  return view.size();
}

std::vector<ros::Time> imageStamps(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery(ssosil_demo_bag::IMAGE_TOPIC));
  std::vector<ros::Time> stamps;
  for (const rosbag::MessageInstance& m : view)
    stamps.push_back(m.instantiate<sensor_msgs::Image>()->header.stamp);
  return stamps;
}

std::vector<std::string> namesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The data lines of `dir`/index.csv (without the header).
std::vector<std::string> indexLinesIn(const std::string& dir) {
  std::ifstream in(dir + "/index.csv");
  std::vector<std::string> lines;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  return lines;
}

class EpisodeRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/ssosil_test_episode_recorder_XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    out_dir_ = dir;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(out_dir_, ec);
  }

  std::vector<std::string> files() const { return namesIn(out_dir_); }
  std::size_t countFilesEndingWith(const std::string& suffix) const {
    std::size_t n = 0;
    for (const std::string& name : files()) n += endsWith(name, suffix) ? 1 : 0;
    return n;
  }
  std::vector<std::string> indexDataLines() const { return indexLinesIn(out_dir_); }

  // Feeds a whole episode of `steps` steps whose first observation is `k0`, in sim order.
  std::optional<Result> recordEpisode(EpisodeRecorder& recorder, std::uint64_t episode,
                                      std::uint32_t steps, int k0) {
    std::optional<Result> result;
    auto keep = [&](std::optional<Result> r) {
      if (r) {
        EXPECT_FALSE(result) << "two results for one episode";
        result = r;
      }
    };
    for (std::uint32_t i = 0; i <= steps; ++i) {
      if (i > 0) keep(recorder.addAction(makeAction(i - 1, k0 + static_cast<int>(i) - 1)));
      keep(recorder.addImage(makeImage(k0 + static_cast<int>(i))));
      keep(recorder.addStatus(makeStatus(episode, i, k0 + static_cast<int>(i), i == steps)));
    }
    return result;
  }

  std::string out_dir_;
};

TEST_F(EpisodeRecorderTest, OutOfOrderMessagesGiveACompleteBag) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  // Three steps; stamps t0..t3. Images and actions come before the status that opens the
  // episode or announces their step; the last image comes after the final (done) status.
  std::vector<std::optional<Result>> results;
  results.push_back(recorder.addAction(makeAction(0, 0)));  // before the episode opens
  results.push_back(recorder.addImage(makeImage(0)));
  results.push_back(recorder.addStatus(makeStatus(1, 0, 0)));
  EXPECT_TRUE(recorder.recording());
  results.push_back(recorder.addAction(makeAction(1, 1)));
  results.push_back(recorder.addImage(makeImage(1)));
  results.push_back(recorder.addAction(makeAction(2, 2)));  // before the image and status of 2
  results.push_back(recorder.addStatus(makeStatus(1, 1, 1)));
  results.push_back(recorder.addImage(makeImage(3)));  // final image before its status
  results.push_back(recorder.addStatus(makeStatus(1, 2, 2)));
  results.push_back(recorder.addStatus(makeStatus(1, 3, 3, true)));
  for (const auto& r : results) EXPECT_FALSE(r) << "finished before image 2 arrived";
  EXPECT_EQ(countFilesEndingWith(".bag"), 0u);

  const std::optional<Result> result = recorder.addImage(makeImage(2));
  ASSERT_TRUE(result);
  EXPECT_FALSE(recorder.recording());
  EXPECT_EQ(result->path, out_dir_ + "/" + BASE_NAME + ".bag");
  EXPECT_EQ(result->info.env, "pointmass");
  EXPECT_EQ(result->info.task_id, TASK);
  EXPECT_EQ(result->info.seed, SEED);
  EXPECT_EQ(result->info.steps, 3u);
  EXPECT_TRUE(result->info.success);
  EXPECT_EQ(result->info.image_width, 4u);
  EXPECT_EQ(result->info.image_height, 4u);

  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::IMAGE_TOPIC), 4u);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::ACTION_TOPIC), 3u);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::STATUS_TOPIC), 4u);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::EPISODE_INFO_TOPIC), 1u);
  const std::vector<ros::Time> stamps = imageStamps(result->path);
  ASSERT_EQ(stamps.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(stamps[k], bagTimeOf(k, 0));
  EXPECT_EQ(countFilesEndingWith(".active"), 0u);
  EXPECT_EQ(indexDataLines().size(), 1u);
  EXPECT_EQ(recorder.episodesWritten(), 1u);

  // The content digest is that of the bag's messages in bag order (image 3 came before
  // image 2), as a reader computes it.
  ssosil_demo_bag::EpisodeDigest digest;
  {
    rosbag::Bag bag(result->path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{
                               ssosil_demo_bag::IMAGE_TOPIC, ssosil_demo_bag::ACTION_TOPIC}));
    for (const rosbag::MessageInstance& m : view) {
      if (auto im = m.instantiate<sensor_msgs::Image>())
        digest.addImage(m.getTime().toNSec(), im->width, im->height, im->data.data(),
                        im->data.size());
      if (auto a = m.instantiate<ssosil_msgs::Action>()) digest.addAction(m.getTime().toNSec(), *a);
    }
  }
  EXPECT_EQ(digest.numImages(), 4u);
  EXPECT_EQ(result->info.content_digest, digest.text());
  EXPECT_EQ(result->info.content_digest.rfind("xxh3-128:", 0), 0u);
  EXPECT_EQ(result->info.content_digest.size(), 9u + 32u);
  // Any other content gives another digest.
  ssosil_demo_bag::EpisodeDigest other = digest;
  other.addAction(0, makeAction(0, 0));
  EXPECT_NE(other.text(), digest.text());
}

TEST_F(EpisodeRecorderTest, NextEpisodeImageIsNotMixedIn) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  // Episode 1: two steps, t0..t2; its last action comes after episode 2's first image (t3).
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 0, 0)));
  EXPECT_FALSE(recorder.addImage(makeImage(0)));
  EXPECT_FALSE(recorder.addAction(makeAction(0, 0)));
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 1, 1)));
  EXPECT_FALSE(recorder.addImage(makeImage(1)));
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 2, 2, true)));
  EXPECT_FALSE(recorder.addImage(makeImage(2)));
  EXPECT_FALSE(recorder.addImage(makeImage(3)));  // episode 2, step 0
  const std::optional<Result> first = recorder.addAction(makeAction(1, 1));
  ASSERT_TRUE(first);
  EXPECT_EQ(first->info.steps, 2u);
  EXPECT_EQ(countMessages(first->path, ssosil_demo_bag::IMAGE_TOPIC), 3u);
  EXPECT_EQ(countMessages(first->path, ssosil_demo_bag::ACTION_TOPIC), 2u);
  const std::vector<ros::Time> first_stamps = imageStamps(first->path);
  ASSERT_EQ(first_stamps.size(), 3u);
  EXPECT_EQ(first_stamps.back(), bagTimeOf(2, 0));

  // Episode 2 (one step, t3..t4) picks up the image that waited.
  EXPECT_FALSE(recorder.addStatus(makeStatus(2, 0, 3)));
  EXPECT_FALSE(recorder.addAction(makeAction(0, 3)));
  EXPECT_FALSE(recorder.addStatus(makeStatus(2, 1, 4, true)));
  const std::optional<Result> second = recorder.addImage(makeImage(4));
  ASSERT_TRUE(second);
  EXPECT_NE(second->path, first->path);
  EXPECT_EQ(second->info.steps, 1u);
  const std::vector<ros::Time> second_stamps = imageStamps(second->path);
  ASSERT_EQ(second_stamps.size(), 2u);
  EXPECT_EQ(second_stamps[0], bagTimeOf(3, 3));
  EXPECT_EQ(second_stamps[1], bagTimeOf(4, 3));
  EXPECT_EQ(countMessages(second->path, ssosil_demo_bag::ACTION_TOPIC), 1u);
  EXPECT_EQ(indexDataLines().size(), 2u);
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST_F(EpisodeRecorderTest, BagDependsOnlyOnTheEpisode) {
  // The same episode recorded by a fresh recorder from a fresh sim, and by one whose sim ran
  // other episodes first (later stamps, episode counter, rejected and clamped counts so far)
  // and whose topics interleaved differently: the two bags are byte-identical.
  const fs::path fresh_dir = fs::path(out_dir_) / "fresh", busy_dir = fs::path(out_dir_) / "busy";
  EpisodeRecorder fresh(fresh_dir, "lz4");
  const std::optional<Result> a = recordEpisode(fresh, 1, 3, 0);
  ASSERT_TRUE(a);

  EpisodeRecorder busy(busy_dir, "lz4");
  const int k0 = 57;
  auto status = [&](std::uint32_t step, bool done = false) {
    ssosil_msgs::EpisodeStatus s = makeStatus(9, step, k0 + static_cast<int>(step), done);
    s.header.seq = 1000 + step;
    s.rejected_actions = 4;
    s.clamped_actions = 2;
    return s;
  };
  auto image = [&](int i) {
    sensor_msgs::Image im = makeImage(k0 + i);
    im.data.assign(48, static_cast<std::uint8_t>(i));  // the content of step i
    im.header.seq = 500 + i;
    return im;
  };
  auto action = [&](int i) {
    ssosil_msgs::Action act = makeAction(i, k0 + i);
    act.continuous = makeAction(i, i).continuous;
    act.header.seq = 700 + i;
    return act;
  };
  std::optional<Result> b;
  auto take = [&](std::optional<Result> r) {
    if (r) b = r;
  };
  take(busy.addImage(image(0)));  // before the status that opens the episode
  take(busy.addStatus(status(0)));
  take(busy.addAction(action(0)));
  take(busy.addAction(action(1)));  // before the status of its step
  take(busy.addStatus(status(1)));
  take(busy.addImage(image(1)));
  take(busy.addImage(image(2)));
  take(busy.addStatus(status(2)));
  take(busy.addStatus(status(3, true)));
  take(busy.addAction(action(2)));
  EXPECT_FALSE(b);
  take(busy.addImage(image(3)));
  ASSERT_TRUE(b);

  EXPECT_EQ(a->info.content_digest, b->info.content_digest);
  EXPECT_EQ(fileBytes(a->path), fileBytes(b->path));
  rosbag::Bag bag(b->path, rosbag::bagmode::Read);
  std::uint32_t seq = 0;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(ssosil_demo_bag::STATUS_TOPIC))) {
    const auto s = m.instantiate<ssosil_msgs::EpisodeStatus>();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->episode, 1u);
    EXPECT_EQ(s->header.seq, seq);
    EXPECT_EQ(s->header.stamp, bagTimeOf(k0 + static_cast<int>(seq), k0));
    EXPECT_EQ(s->rejected_actions, 0u) << "counted from the episode's start";
    EXPECT_EQ(s->clamped_actions, 0u);
    ++seq;
  }
  EXPECT_EQ(seq, 4u);
}

TEST_F(EpisodeRecorderTest, AbortOpenEpisodeRemovesPartialBag) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 0, 0)));
  EXPECT_FALSE(recorder.addImage(makeImage(0)));
  EXPECT_FALSE(recorder.addAction(makeAction(0, 0)));
  ASSERT_TRUE(recorder.recording());
  EXPECT_TRUE(fs::exists(out_dir_ + "/" + BASE_NAME + ".bag.active"));

  recorder.abortOpenEpisode();
  EXPECT_FALSE(recorder.recording());
  EXPECT_TRUE(files().empty()) << "left: " << files().front();
  EXPECT_EQ(recorder.episodesWritten(), 0u);
  recorder.abortOpenEpisode();  // nothing open: no-op
}

TEST_F(EpisodeRecorderTest, ResetMidEpisodeKeepsTheNextEpisodeWhole) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 0, 0)));
  EXPECT_FALSE(recorder.addImage(makeImage(0)));
  // A new episode starts before episode 1 ended: episode 1 is no demo, and the first image
  // of episode 2, which the sim publishes before its status, must not go into episode 1.
  const std::optional<Result> result = recordEpisode(recorder, 2, 2, 1);
  ASSERT_TRUE(result);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::IMAGE_TOPIC), 3u);
  EXPECT_EQ(countFilesEndingWith(".bag"), 1u);
  EXPECT_EQ(countFilesEndingWith(".active"), 0u);
}

TEST_F(EpisodeRecorderTest, TakenNameGetsDupSuffix) {
  EpisodeRecorder recorder(out_dir_, "none");
  const std::optional<Result> first = recordEpisode(recorder, 1, 2, 0);
  const std::optional<Result> second = recordEpisode(recorder, 2, 2, 3);  // same task and seed
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->path, out_dir_ + "/" + BASE_NAME + ".bag");
  EXPECT_EQ(second->path, out_dir_ + "/" + BASE_NAME + "_dup1.bag");
  EXPECT_TRUE(fs::exists(first->path));
  EXPECT_TRUE(fs::exists(second->path));
  EXPECT_EQ(countMessages(first->path, ssosil_demo_bag::IMAGE_TOPIC), 3u);
  EXPECT_EQ(countMessages(second->path, ssosil_demo_bag::IMAGE_TOPIC), 3u);
  const std::vector<std::string> lines = indexDataLines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].rfind(std::string(BASE_NAME) + "_dup1.bag,", 0), 0u) << lines[1];
}

TEST_F(EpisodeRecorderTest, EpisodeInfoConnectionIsLatched) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  const std::optional<Result> result = recordEpisode(recorder, 1, 1, 0);
  ASSERT_TRUE(result);
  rosbag::Bag bag(result->path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  bool saw_info = false, saw_image = false;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) {
    ASSERT_TRUE(c->header) << c->topic;
    const auto latching = c->header->find("latching");
    const bool latched = latching != c->header->end() && latching->second == "1";
    if (c->topic == ssosil_demo_bag::EPISODE_INFO_TOPIC) {
      saw_info = true;
      EXPECT_TRUE(latched);
      EXPECT_EQ(c->datatype, "ssosil_msgs/EpisodeInfo");
    } else {
      EXPECT_FALSE(latched) << c->topic;
      saw_image = saw_image || c->topic == ssosil_demo_bag::IMAGE_TOPIC;
    }
  }
  EXPECT_TRUE(saw_info);
  EXPECT_TRUE(saw_image);
  rosbag::View info_view(bag, rosbag::TopicQuery(ssosil_demo_bag::EPISODE_INFO_TOPIC));
  ASSERT_EQ(info_view.size(), 1u);
  const auto info = info_view.begin()->instantiate<ssosil_msgs::EpisodeInfo>();
  ASSERT_TRUE(info);
  EXPECT_EQ(info->steps, 1u);
  EXPECT_EQ(info->seed, SEED);
}

TEST_F(EpisodeRecorderTest, DropStaleDropsIncompleteFinishedEpisode) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 0, 0)));
  EXPECT_FALSE(recorder.addImage(makeImage(0)));
  EXPECT_FALSE(recorder.addAction(makeAction(0, 0)));
  EXPECT_FALSE(recorder.dropStale(0.0)) << "an episode still running is never stale";
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 1, 1, true)));  // done; image 1 never comes
  EXPECT_FALSE(recorder.dropStale(3600.0)) << "dropped before its timeout";
  EXPECT_TRUE(recorder.recording());

  const std::optional<EpisodeRecorder::Dropped> dropped = recorder.dropStale(0.0);
  ASSERT_TRUE(dropped);
  EXPECT_NE(dropped->reason.find("incomplete"), std::string::npos) << dropped->reason;
  EXPECT_NE(dropped->reason.find("1/2 images"), std::string::npos) << dropped->reason;
  // It names the episode, so a collector can record it again.
  EXPECT_EQ(dropped->info.task_id, TASK);
  EXPECT_EQ(dropped->info.seed, SEED);
  EXPECT_FALSE(recorder.recording());
  EXPECT_TRUE(files().empty()) << "left: " << files().front();
  EXPECT_FALSE(recorder.dropStale(0.0));  // nothing left to drop
  // The missing image arriving late starts nothing.
  EXPECT_FALSE(recorder.addImage(makeImage(1)));
  EXPECT_TRUE(files().empty());
  EXPECT_EQ(recorder.episodesWritten(), 0u);
}

// Under load a subscriber can be handed a latched message twice, and the sim re-publishes an
// observation's status when it rejects an action: the bag is the one of the clean stream,
// byte for byte, and the episode completes (an extra action used to keep it from ever
// matching `steps` actions, and it was dropped).
TEST_F(EpisodeRecorderTest, RepeatedMessagesOfAnObservationAreRecordedOnce) {
  const fs::path clean_dir = fs::path(out_dir_) / "clean";
  const fs::path repeated_dir = fs::path(out_dir_) / "repeated";
  fs::create_directories(clean_dir);
  fs::create_directories(repeated_dir);
  EpisodeRecorder clean(clean_dir.string(), "lz4");
  const std::optional<Result> clean_result = recordEpisode(clean, 1, 3, 0);
  ASSERT_TRUE(clean_result);

  EpisodeRecorder repeated(repeated_dir.string(), "lz4");
  std::optional<Result> result;
  auto keep = [&](std::optional<Result> r) {
    if (r) {
      EXPECT_FALSE(result) << "two results for one episode";
      result = r;
    }
  };
  for (std::uint32_t i = 0; i <= 3; ++i) {
    const int k = static_cast<int>(i);
    if (i > 0) {
      keep(repeated.addAction(makeAction(i - 1, k - 1)));
      if (i == 1) keep(repeated.addAction(makeAction(i - 1, k - 1)));  // the label sent twice
    }
    keep(repeated.addImage(makeImage(k)));
    if (i == 2) keep(repeated.addImage(makeImage(k)));  // a latched image delivered twice
    keep(repeated.addStatus(makeStatus(1, i, k, i == 3)));
    ssosil_msgs::EpisodeStatus republished = makeStatus(1, i, k, i == 3);
    republished.rejected_actions = 1;  // the sim rejected a stale action at this observation
    if (i == 1) keep(repeated.addStatus(republished));
  }
  ASSERT_TRUE(result) << "the episode completes";
  EXPECT_EQ(repeated.repeatsDropped(), 3u);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::ACTION_TOPIC), 3u);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::IMAGE_TOPIC), 4u);
  EXPECT_EQ(countMessages(result->path, ssosil_demo_bag::STATUS_TOPIC), 4u);
  const std::string clean_bytes = fileBytes(clean_result->path);
  EXPECT_FALSE(clean_bytes.empty());
  EXPECT_TRUE(clean_bytes == fileBytes(result->path)) << "the bag differs from the clean stream's";
  EXPECT_EQ(result->info.content_digest, clean_result->info.content_digest);
}

// A recorder killed mid-episode leaves `<name>.bag.active`; recovery removes it, but not the
// partial bag a running recorder holds (parallel workers share the directory).
TEST_F(EpisodeRecorderTest, RecoveryRemovesOnlyAbandonedPartialBags) {
  EpisodeRecorder recorder(out_dir_, "lz4");
  EXPECT_FALSE(recorder.addStatus(makeStatus(1, 0, 0)));
  ASSERT_TRUE(recorder.recording());
  const std::string abandoned = "pointmass_task01_seed000007.bag.active";
  { std::ofstream(out_dir_ + "/" + abandoned) << "#ROSBAG V2.0\n"; }

  const DirRecovery r = recoverDatasetDir(out_dir_);
  EXPECT_EQ(r.removed, std::vector<std::string>{abandoned});
  EXPECT_TRUE(r.indexed.empty());
  EXPECT_TRUE(r.recorded.empty());
  EXPECT_TRUE(fs::exists(out_dir_ + "/" + BASE_NAME + ".bag.active")) << "a live writer's bag";

  // The live episode still completes.
  std::optional<Result> result;
  for (std::uint32_t i = 1; i <= 2 && !result; ++i) {
    EXPECT_FALSE(recorder.addImage(makeImage(static_cast<int>(i) - 1)));
    EXPECT_FALSE(recorder.addAction(makeAction(i - 1, static_cast<int>(i) - 1)));
    result = recorder.addStatus(makeStatus(1, i, static_cast<int>(i), i == 2));
  }
  if (!result) result = recorder.addImage(makeImage(2));
  ASSERT_TRUE(result);
  EXPECT_EQ(namesIn(out_dir_),
            (std::vector<std::string>{"index.csv", std::string(BASE_NAME) + ".bag"}));
}

// Killed between the rename and the index line: the bag is complete, recovery indexes it
// with the line the recorder would have written.
TEST_F(EpisodeRecorderTest, RecoveryIndexesACompleteBagTheIndexLacks) {
  {
    EpisodeRecorder recorder(out_dir_, "lz4");
    ASSERT_TRUE(recordEpisode(recorder, 1, 3, 0));
  }
  const std::vector<std::string> lines = indexDataLines();
  ASSERT_EQ(lines.size(), 1u);
  std::string header;
  std::getline(std::ifstream(out_dir_ + "/index.csv"), header);
  { std::ofstream(out_dir_ + "/index.csv", std::ios::trunc) << header << "\n"; }

  const DirRecovery r = recoverDatasetDir(out_dir_);
  EXPECT_EQ(r.indexed, std::vector<std::string>{std::string(BASE_NAME) + ".bag"});
  EXPECT_EQ(indexDataLines(), lines);
  ASSERT_EQ(r.recorded.size(), 1u);
  EXPECT_EQ(r.recorded[0].env, "pointmass");
  EXPECT_EQ(r.recorded[0].task_id, TASK);
  EXPECT_EQ(r.recorded[0].seed, SEED);

  const DirRecovery again = recoverDatasetDir(out_dir_);  // nothing left to do
  EXPECT_TRUE(again.indexed.empty() && again.removed.empty());
  EXPECT_EQ(indexDataLines(), lines);
}

// Whether a process or thread is blocked waiting for a flock on `path` (/proc/locks lists
// waiters with "->"), within 10 s.
bool waitForLockWaiter(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  const std::string inode = ":" + std::to_string(st.st_ino) + " ";
  return ssosil_testing::waitUntil(
      [&] {
        std::ifstream locks("/proc/locks");
        for (std::string line; std::getline(locks, line);)
          if (line.find("->") != std::string::npos && line.find("FLOCK") != std::string::npos &&
              line.find(inode) != std::string::npos)
            return true;
        return false;
      },
      10.0);
}

// A recorder holds the index from before its rename until its line is written: a recovery
// started meanwhile (another worker's recorder starting up) waits, and then finds the bag
// indexed, instead of indexing it a second time.
TEST_F(EpisodeRecorderTest, RecoveryWaitsForARecorderFinalizingABag) {
  std::optional<Result> result;
  {
    EpisodeRecorder recorder(out_dir_, "lz4");
    result = recordEpisode(recorder, 1, 2, 0);
  }
  ASSERT_TRUE(result);
  const std::string file = std::string(BASE_NAME) + ".bag";
  const std::string line = indexDataLines().at(0);
  std::string header;
  std::getline(std::ifstream(out_dir_ + "/index.csv"), header);
  { std::ofstream(out_dir_ + "/index.csv", std::ios::trunc) << header << "\n"; }

  DirRecovery r;
  std::thread recovery;
  {
    DatasetIndex held(out_dir_);  // the recorder, between its rename and its line
    recovery = std::thread([&] { r = recoverDatasetDir(out_dir_); });
    const bool waited = waitForLockWaiter(out_dir_ + "/index.csv");
    held.append(file, result->info);
    EXPECT_TRUE(waited) << "the recovery never waited for the index lock";
  }
  recovery.join();
  EXPECT_TRUE(r.indexed.empty());
  EXPECT_EQ(indexDataLines(), std::vector<std::string>{line});
}

// Only bags named for an episode count as recorded: a `_dup` and a stock bag without an
// episode info are neither listed nor indexed.
TEST_F(EpisodeRecorderTest, RecoveryListsOnlyEpisodeBags) {
  {
    EpisodeRecorder recorder(out_dir_, "none");
    ASSERT_TRUE(recordEpisode(recorder, 1, 2, 0));
    ASSERT_TRUE(recordEpisode(recorder, 2, 2, 3));  // the same seed again: `_dup1`
  }
  {
    rosbag::Bag stock(out_dir_ + "/pointmass_task05_seed000009.bag", rosbag::bagmode::Write);
    stock.write(ssosil_demo_bag::IMAGE_TOPIC, ros::Time(1.0), makeImage(0));
  }
  const DirRecovery r = recoverDatasetDir(out_dir_);
  EXPECT_TRUE(r.indexed.empty());
  ASSERT_EQ(r.recorded.size(), 1u);
  EXPECT_EQ(r.recorded[0].seed, SEED);
  EXPECT_EQ(indexDataLines().size(), 2u);
  EXPECT_TRUE(recoverDatasetDir(out_dir_ + "/missing").recorded.empty());
}

// A full disk: the episode being written fails with a WriteError, its partial bag is gone,
// every earlier bag stays complete and indexed, the index holds no half line, and after
// space is freed recovery leaves a consistent directory.
TEST_F(EpisodeRecorderTest, FullDiskFailsTheEpisodeAndKeepsEarlierBags) {
  ssosil_testing::SmallDisk disk(1024 * 1024);
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const std::string dir = disk.path() + "/demos";
  EpisodeRecorder recorder(dir, "lz4");
  ASSERT_TRUE(recordEpisode(recorder, 1, 5, 0));
  const std::string first = dir + "/" + BASE_NAME + ".bag";
  const std::string first_bytes = fileBytes(first);
  {  // Fill the rest, leaving a few pages.
    std::ofstream filler(disk.path() + "/filler", std::ios::binary);
    const std::string block(4096, 'x');
    const std::uintmax_t keep = 3 * 4096;
    while (fs::space(disk.path()).available > keep) filler << block << std::flush;
  }
  std::string error;
  std::size_t written = 1;
  for (std::uint64_t e = 2; e < 200 && error.empty(); ++e) {
    try {
      if (recordEpisode(recorder, e, 20, static_cast<int>(e) * 100)) ++written;
    } catch (const EpisodeRecorder::WriteError& err) {
      error = err.what();
    }
  }
  ASSERT_FALSE(error.empty()) << "the disk never filled up";
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_FALSE(recorder.recording());
  for (const std::string& name : namesIn(dir)) EXPECT_FALSE(endsWith(name, ".active")) << name;
  EXPECT_EQ(fileBytes(first), first_bytes);
  std::string index_text = fileBytes(dir + "/index.csv");
  ASSERT_FALSE(index_text.empty());
  EXPECT_EQ(index_text.back(), '\n') << "half a line in index.csv";

  fs::remove(disk.path() + "/filler");
  recoverDatasetDir(dir);
  std::size_t bags = 0;
  for (const std::string& name : namesIn(dir)) {
    if (!endsWith(name, ".bag")) continue;
    ++bags;
    EXPECT_EQ(countMessages(dir + "/" + name, ssosil_demo_bag::EPISODE_INFO_TOPIC), 1u) << name;
  }
  // When the index line was what failed, that episode's bag is complete and now indexed.
  const bool bag_complete = error.find("complete but not yet indexed") != std::string::npos;
  EXPECT_EQ(bags, written + (bag_complete ? 1 : 0));
  EXPECT_EQ(indexLinesIn(dir).size(), bags);
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
