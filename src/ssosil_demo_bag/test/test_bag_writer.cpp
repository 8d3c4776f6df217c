// Unit tests of the demo-bag format library: what the writer writes reads back through the
// readers' calls, in every schema of the episode info; the digest's order rules; the
// writer's file handling.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include "ssosil_demo_bag/bag_writer.h"
#include "ssosil_demo_bag/episode_digest.h"
#include "ssosil_demo_bag/episode_info.h"
#include "ssosil_demo_bag/format.h"

namespace ssosil_demo_bag {
namespace {

namespace fs = std::filesystem;

ros::Time bagTime(int k) { return EPISODE_START + ros::Duration(0.1 * k); }

ssosil_msgs::EpisodeStatus makeStatus(std::uint32_t step, bool done) {
  ssosil_msgs::EpisodeStatus s;
  s.env = "pointmass";
  s.episode = 1;
  s.task_id = 3;
  s.step = step;
  s.done = done;
  return s;
}

sensor_msgs::Image makeImage(int k) {
  sensor_msgs::Image image;
  image.width = 4;
  image.height = 2;
  image.encoding = "rgb8";
  image.step = 12;
  image.data.assign(24, static_cast<std::uint8_t>(10 + k));
  return image;
}

ssosil_msgs::Action makeAction(int k) {
  ssosil_msgs::Action a;
  a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
  a.continuous = {0.1f * k, -0.2f * k};
  return a;
}

ssosil_msgs::EpisodeInfo makeInfo() {
  ssosil_msgs::EpisodeInfo info;
  info.env = "pointmass";
  info.task_id = 3;
  info.task_name = "red cube";
  info.seed = 42;
  info.success = true;
  info.steps = 2;
  info.image_width = 4;
  info.image_height = 2;
  info.source = "expert";
  info.max_steps = 50;
  info.success_hold_steps = 10;
  return info;
}

class BagWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() /
            ("ssosil_demo_bag_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A two-step episode, its info in `schema`; returns the bag's path.
  std::string writeEpisode(const std::string& name, InfoSchema schema = InfoSchema::CURRENT,
                           const std::string& compression = "lz4") {
    BagWriter writer(dir_, compression);
    writer.open(name);
    writer.start(1 << 20);
    for (int k = 0; k <= 2; ++k) {
      writer.writeStatus(bagTime(k), makeStatus(k, k == 2));
      writer.writeImage(bagTime(k), makeImage(k));
      if (k < 2) writer.writeAction(bagTime(k), makeAction(k));
    }
    info_ = makeInfo();
    writer.writeInfo(bagTime(2), info_, schema);
    return writer.finalize();
  }

  std::string dir_;
  ssosil_msgs::EpisodeInfo info_;  // as the last writeEpisode wrote it
};

TEST_F(BagWriterTest, AnEpisodeReadsBackWithItsInfoAndDigest) {
  const std::string path = writeEpisode("pointmass_task03_seed000042");
  EXPECT_EQ(path, dir_ + "/pointmass_task03_seed000042.bag");
  EXPECT_FALSE(fs::exists(path + ".active"));

  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<ros::Time, std::set<std::string>> topics;  // by bag time (rosbag orders ties freely)
  EpisodeDigest digest;  // computed as a reader does, from what the bag holds
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    topics[m.getTime()].insert(m.getTopic());
    if (auto im = m.instantiate<sensor_msgs::Image>())
      digest.addImage(m.getTime().toNSec(), im->width, im->height, im->data.data(),
                      im->data.size());
    if (auto a = m.instantiate<ssosil_msgs::Action>()) digest.addAction(m.getTime().toNSec(), *a);
  }
  const std::map<ros::Time, std::set<std::string>> expected{
      {bagTime(0), {STATUS_TOPIC, IMAGE_TOPIC, ACTION_TOPIC}},
      {bagTime(1), {STATUS_TOPIC, IMAGE_TOPIC, ACTION_TOPIC}},
      {bagTime(2), {STATUS_TOPIC, IMAGE_TOPIC, EPISODE_INFO_TOPIC}}};
  EXPECT_EQ(topics, expected);

  const RecordedInfo read = readEpisodeInfo(bag);
  EXPECT_EQ(read.schema, InfoSchema::CURRENT);
  EXPECT_EQ(read.info.task_name, "red cube");
  EXPECT_EQ(read.info.success_hold_steps, 10u);
  EXPECT_EQ(read.info.content_digest, digest.text());
  EXPECT_EQ(read.info.content_digest, info_.content_digest);  // the caller's copy is set too
  EXPECT_EQ(read.info.content_digest.rfind(EpisodeDigest::PREFIX, 0), 0u);

  // The info's connection is latched, so `rosbag play` latches it; the others are not.
  for (const rosbag::ConnectionInfo* c : rosbag::View(bag).getConnections()) {
    ASSERT_TRUE(c->header) << c->topic;
    const auto latching = c->header->find("latching");
    const bool latched = latching != c->header->end() && latching->second == "1";
    EXPECT_EQ(latched, c->topic == EPISODE_INFO_TOPIC) << c->topic;
  }
}

TEST_F(BagWriterTest, EarlierSchemasReadBackWithTheFieldsTheyHad) {
  for (InfoSchema schema : {InfoSchema::BEFORE_RULE, InfoSchema::BEFORE_DIGEST}) {
    const std::string path =
        writeEpisode("schema" + std::to_string(static_cast<int>(schema)), schema);
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(EPISODE_INFO_TOPIC));
    ASSERT_EQ(view.size(), 1u);
    // Every schema was written under the current type name; the md5 tells them apart.
    EXPECT_EQ(view.begin()->getDataType(), "ssosil_msgs/EpisodeInfo");
    EXPECT_NE(view.begin()->getMD5Sum(), ros::message_traits::md5sum<ssosil_msgs::EpisodeInfo>());
    const RecordedInfo read = decodeEpisodeInfo(*view.begin());
    EXPECT_EQ(read.schema, schema);
    EXPECT_EQ(read.info.env, "pointmass");
    EXPECT_EQ(read.info.seed, 42u);
    EXPECT_EQ(read.info.steps, 2u);
    EXPECT_EQ(read.info.source, "expert");
    EXPECT_EQ(read.info.content_digest, "");  // no schema before the current had it
    EXPECT_EQ(read.info.max_steps, schema == InfoSchema::BEFORE_RULE ? 0u : 50u);
    EXPECT_EQ(read.info.success_hold_steps, schema == InfoSchema::BEFORE_RULE ? 0u : 10u);
  }
}

TEST_F(BagWriterTest, AnotherTypeOnTheInfoTopicOrNoInfoIsAFormatError) {
  BagWriter writer(dir_, "none");
  writer.open("foreign");
  writer.start(1 << 20);
  writer.writeImage(bagTime(0), makeImage(0));
  std_msgs::String text;
  text.data = "not an episode info";
  writer.write(EPISODE_INFO_TOPIC, bagTime(0), text);
  const std::string foreign = writer.finalize();
  {
    rosbag::Bag bag(foreign, rosbag::bagmode::Read);
    try {
      readEpisodeInfo(bag);
      FAIL() << "a std_msgs/String was taken for an episode info";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("std_msgs/String"), std::string::npos) << e.what();
    }
  }
  writer.open("no_info");
  writer.start(1 << 20);
  writer.writeImage(bagTime(0), makeImage(0));
  rosbag::Bag bag(writer.finalize(), rosbag::bagmode::Read);
  try {
    readEpisodeInfo(bag);
    FAIL() << "a bag without an episode info read as one";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), std::string("missing topic ") + EPISODE_INFO_TOPIC);
  }
}

TEST_F(BagWriterTest, DigestFollowsBagTimeAndContentNotArrivalOrInterleaving) {
  EpisodeDigest a, b;
  a.addImage(bagTime(0).toNSec(), 4, 2, makeImage(0).data.data(), 24);
  a.addAction(bagTime(0).toNSec(), makeAction(0));
  a.addImage(bagTime(1).toNSec(), 4, 2, makeImage(1).data.data(), 24);
  // Same messages: actions first, images in the other order.
  b.addAction(bagTime(0).toNSec(), makeAction(0));
  b.addImage(bagTime(1).toNSec(), 4, 2, makeImage(1).data.data(), 24);
  b.addImage(bagTime(0).toNSec(), 4, 2, makeImage(0).data.data(), 24);
  EXPECT_EQ(a.text(), b.text());
  EXPECT_EQ(a.numImages(), 2u);
  EXPECT_EQ(a.text().size(), std::string(EpisodeDigest::PREFIX).size() + 32);

  EpisodeDigest flipped = a;  // one pixel differs
  std::vector<std::uint8_t> pixels = makeImage(1).data;
  pixels[5] ^= 1;
  EpisodeDigest c;
  c.addImage(bagTime(0).toNSec(), 4, 2, makeImage(0).data.data(), 24);
  c.addAction(bagTime(0).toNSec(), makeAction(0));
  c.addImage(bagTime(1).toNSec(), 4, 2, pixels.data(), pixels.size());
  EXPECT_NE(c.text(), a.text());
  flipped.addAction(bagTime(1).toNSec(), makeAction(1));  // one more action
  EXPECT_NE(flipped.text(), a.text());
  EpisodeDigest resized;  // the same bytes as another size
  resized.addImage(bagTime(0).toNSec(), 2, 4, makeImage(0).data.data(), 24);
  resized.addAction(bagTime(0).toNSec(), makeAction(0));
  resized.addImage(bagTime(1).toNSec(), 4, 2, makeImage(1).data.data(), 24);
  EXPECT_NE(resized.text(), a.text());
}

TEST_F(BagWriterTest, TakenNamesGetNumberedAndAnAbortLeavesNothing) {
  std::vector<std::string> paths;
  for (int i = 0; i < 3; ++i) paths.push_back(writeEpisode("demo"));
  EXPECT_EQ(paths[0], dir_ + "/demo.bag");
  EXPECT_EQ(paths[1], dir_ + "/demo_dup1.bag");
  EXPECT_EQ(paths[2], dir_ + "/demo_dup2.bag");

  BagWriter writer(dir_, "bz2");
  writer.open("aborted");
  EXPECT_TRUE(writer.isOpen());
  EXPECT_EQ(writer.activePath(), dir_ + "/aborted.bag.active");
  writer.start(1 << 20);
  writer.writeImage(bagTime(0), makeImage(0));
  writer.abort();
  EXPECT_FALSE(writer.isOpen());
  EXPECT_FALSE(fs::exists(dir_ + "/aborted.bag.active"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file();
  EXPECT_EQ(files, 3u);
}

TEST_F(BagWriterTest, MisuseIsRefused) {
  EXPECT_THROW(BagWriter(dir_, "zip"), std::invalid_argument);
  BagWriter writer(dir_, "lz4");
  EXPECT_THROW(writer.start(1 << 20), std::logic_error);  // before open
  writer.open("early");
  EXPECT_THROW(writer.writeImage(bagTime(0), makeImage(0)), std::logic_error);  // before start
  EXPECT_THROW(writer.finalize(), std::logic_error);
  writer.abort();
  EXPECT_FALSE(fs::exists(dir_ + "/early.bag.active"));
  // An output directory that cannot be created.
  BagWriter blocked("/proc/ssosil_no_such_dir", "lz4");
  EXPECT_THROW(blocked.open("x"), std::runtime_error);
}

}  // namespace
}  // namespace ssosil_demo_bag

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
