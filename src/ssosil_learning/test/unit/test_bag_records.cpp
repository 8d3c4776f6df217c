// Bags whose record lengths or positions cannot be true are refused before rosbag allocates
// what they claim (up to 4 GiB), with the byte offset of the bad record.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include <rosbag/exceptions.h>

#include "bag_fixtures.h"
#include "ssosil_learning/data/bag_reader.h"

namespace ssosil_learning {
namespace {

using test::FixtureEpisode;
using test::TempDir;

std::uint32_t u32At(const std::string& bytes, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, sizeof(v));
  return v;
}

void putAt(std::string& bytes, std::size_t at, const void* value, std::size_t n) {
  std::memcpy(&bytes[at], value, n);
}

// Where the first record after the bag header (the chunk) starts.
std::size_t chunkRecord(const std::string& bytes) {
  const std::size_t header = 13;  // after "#ROSBAG V2.0\n"
  const std::uint32_t header_len = u32At(bytes, header);
  return header + 8 + header_len + u32At(bytes, header + 4 + header_len);
}

// The value of a record header field `name=` after `from`.
std::size_t fieldValue(const std::string& bytes, const std::string& name, std::size_t from = 0) {
  const std::size_t at = bytes.find(name + "=", from);
  EXPECT_NE(at, std::string::npos) << name;
  return at + name.size() + 1;
}

class BagRecords : public ::testing::Test {
 protected:
  std::string write(const std::string& compression) {
    FixtureEpisode e;
    e.compression = compression;
    test::writeDemoBag(dir_.file("demo.bag"), e);
    return test::readBinary(dir_.file("demo.bag"));
  }
  // The error reading `bytes` as a bag (counting its messages from the index, or reading
  // them); "" when it was read.
  std::string refusal(const std::string& bytes, bool read_messages = false) {
    test::writeBinary(dir_.file("demo.bag"), bytes);
    detail::BagReader reader;
    try {
      if (read_messages)
        reader.readEpisodeInfo(dir_.file("demo.bag"));
      else
        reader.countMessages(dir_.file("demo.bag"));
    } catch (const rosbag::BagFormatException& e) {
      return e.what();
    }
    return "";
  }
  TempDir dir_;
};

TEST_F(BagRecords, AWholeBagIsRead) {
  for (const std::string compression : {"none", "lz4", "bz2"}) {
    EXPECT_EQ(refusal(write(compression)), "") << compression;
    EXPECT_EQ(refusal(write(compression), true), "") << compression;
  }
}

TEST_F(BagRecords, ARecordLongerThanTheFileIsRefused) {
  std::string bytes = write("none");
  const std::size_t chunk = chunkRecord(bytes);
  const std::uint32_t huge = 0xfffffff0u;
  putAt(bytes, chunk + 4 + u32At(bytes, chunk), &huge, sizeof(huge));
  const std::string why = refusal(bytes);
  EXPECT_NE(why.find("the record at byte " + std::to_string(chunk) + " claims 4294967280 bytes"),
            std::string::npos)
      << why;
}

TEST_F(BagRecords, AHeaderLongerThanTheFileIsRefused) {
  std::string bytes = write("none");
  const std::uint32_t huge = 0x7fffffffu;
  putAt(bytes, 13, &huge, sizeof(huge));
  EXPECT_NE(refusal(bytes).find("the record at byte 13 claims a header of 2147483647 bytes"),
            std::string::npos);
}

TEST_F(BagRecords, AnIndexPositionInsideARecordIsRefused) {
  std::string bytes = write("none");
  const std::uint64_t inside = chunkRecord(bytes) + 7;
  putAt(bytes, fieldValue(bytes, "index_pos"), &inside, sizeof(inside));
  EXPECT_NE(refusal(bytes).find("puts the index at byte " + std::to_string(inside) +
                                ", where no record starts"),
            std::string::npos);
}

TEST_F(BagRecords, AChunkClaimingMoreThanItsCompressionCanHoldIsRefused) {
  for (const std::string compression : {"none", "lz4"}) {
    std::string bytes = write(compression);
    const std::size_t chunk = chunkRecord(bytes);
    const std::uint32_t huge = 0xf0000000u;
    putAt(bytes, fieldValue(bytes, "size", chunk), &huge, sizeof(huge));
    EXPECT_NE(refusal(bytes).find("(" + compression + ") that claims to hold 4026531840"),
              std::string::npos)
        << compression;
  }
}

// ros::Header::parse, which rosbag parses record headers with, reads a field of up to 1 MB
// past the end of its header.
TEST_F(BagRecords, AHeaderFieldLongerThanItsHeaderIsRefused) {
  std::string bytes = write("none");
  const std::uint32_t field_len = 0x000f0000u;
  putAt(bytes, 13 + 4, &field_len, sizeof(field_len));  // the bag header's first field
  EXPECT_NE(refusal(bytes).find("has a header field of 983040 bytes in a header of"),
            std::string::npos);
}

// rosbag reads a message at the chunk offset an index entry names, unchecked.
TEST_F(BagRecords, AnIndexEntryThatNamesNoMessageIsRefusedWhenMessagesAreRead) {
  for (const std::string compression : {"none", "lz4"}) {
    std::string bytes = write(compression);
    const std::size_t chunk = chunkRecord(bytes);
    const std::size_t index =
        chunk + 8 + u32At(bytes, chunk) + u32At(bytes, chunk + 4 + u32At(bytes, chunk));
    const std::size_t first_offset = index + 8 + u32At(bytes, index) + 8;
    const std::uint32_t inside = u32At(bytes, first_offset) + 3;
    putAt(bytes, first_offset, &inside, sizeof(inside));
    EXPECT_EQ(refusal(bytes), "") << "the counts need no message";
    EXPECT_NE(refusal(bytes, true).find("indexes a message at offset " + std::to_string(inside)),
              std::string::npos)
        << compression;
  }
}

// rosbag reads as many entries as an index record's or a chunk info's `count` says, not its
// data, and then the next record's header from wherever that left it (an over-read in
// ros::Header::parse), even when it only opens the bag to count its messages.
TEST_F(BagRecords, ACountThatDisagreesWithItsRecordsDataIsRefused) {
  const std::string bytes = write("none");
  const std::size_t chunk = chunkRecord(bytes);
  const std::size_t index =
      chunk + 8 + u32At(bytes, chunk) + u32At(bytes, chunk + 4 + u32At(bytes, chunk));
  const std::size_t index_count = fieldValue(bytes, "count", index);
  const std::size_t info_count = fieldValue(bytes, "count", fieldValue(bytes, "chunk_pos", index));
  ASSERT_GT(u32At(bytes, index_count), 1u);
  ASSERT_GT(info_count, index_count);
  for (const std::size_t at : {index_count, info_count}) {
    for (const std::int64_t delta : {-1, 1}) {
      std::string changed = bytes;
      const std::uint32_t count = static_cast<std::uint32_t>(u32At(bytes, at) + delta);
      putAt(changed, at, &count, sizeof(count));
      const std::string why = refusal(changed);
      const std::string what = at == index_count ? "is an index of " : "is a chunk info of ";
      EXPECT_NE(why.find(what + std::to_string(count) + " "), std::string::npos)
          << why << " (count " << count << ")";
    }
  }
}

TEST_F(BagRecords, AChunkThatDoesNotUnpackToItsSizeIsRefusedWhenMessagesAreRead) {
  std::string bytes = write("lz4");
  const std::size_t chunk = chunkRecord(bytes);
  const std::size_t size_at = fieldValue(bytes, "size", chunk);
  const std::uint32_t smaller = u32At(bytes, size_at) - 1;
  putAt(bytes, size_at, &smaller, sizeof(smaller));
  EXPECT_NE(refusal(bytes, true).find("is a chunk (lz4) that does not unpack to its"),
            std::string::npos);
}

// roscpp's deserializer resizes an array to its length prefix before it finds the message
// too short: 1.3 G elements for a frame of a 16 KB bag.
TEST_F(BagRecords, AnArrayLongerThanItsMessageIsRefusedBeforeItIsAllocated) {
  FixtureEpisode e;
  e.compression = "none";
  e.compressed = true;  // PNG frames, as sensor_msgs/CompressedImage
  e.write_info = false;
  e.image_topic = "/camera/image_raw/compressed";
  test::writeDemoBag(dir_.file("demo.bag"), e);
  std::string bytes = test::readBinary(dir_.file("demo.bag"));
  const std::size_t png = bytes.find("\x89PNG");
  ASSERT_NE(png, std::string::npos);
  const std::uint32_t claimed = 0x50000000u;
  putAt(bytes, png - 4, &claimed, sizeof(claimed));  // the data array's length prefix
  test::writeBinary(dir_.file("demo.bag"), bytes);
  detail::BagReader reader;
  try {
    reader.readEpisodeInfo(dir_.file("demo.bag"));
    ADD_FAILURE() << "read";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("an array of 1342177280 elements in the"),
              std::string::npos)
        << e.what();
  }
}

// rosbag reads any "#ROS<name> V2.0" line as version 2.0, <name> into a 100-byte buffer.
TEST_F(BagRecords, AFileThatDoesNotBeginAsARosbag2FileIsRefused) {
  std::string bytes = write("none");
  bytes[4] = 'C';
  EXPECT_NE(refusal(bytes).find("not a rosbag 2.0 file (it begins '#ROSCAG V2.0?'"),
            std::string::npos);
  EXPECT_NE(refusal("#ROS" + std::string(300, 'x') + " V2.0\n").find("not a rosbag 2.0 file"),
            std::string::npos);
}

TEST_F(BagRecords, ACutBagIsRefusedAtItsLastRecord) {
  std::string bytes = write("lz4");
  bytes.resize(bytes.size() - 3);
  EXPECT_NE(refusal(bytes).find("not a whole bag: the record at byte "), std::string::npos);
}

}  // namespace
}  // namespace ssosil_learning
