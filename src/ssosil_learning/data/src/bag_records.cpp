#include "bag_records.h"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <rosbag/exceptions.h>

namespace ssosil_learning {
namespace detail {
namespace {

constexpr char MAGIC[] = "#ROSBAG V2.0\n";
constexpr std::size_t MAGIC_BYTES = sizeof(MAGIC) - 1;
// Record ops (the rosbag 2.0 format).
constexpr std::uint8_t OP_MESSAGE = 0x02;
constexpr std::uint8_t OP_BAG_HEADER = 0x03;
constexpr std::uint8_t OP_INDEX = 0x04;
constexpr std::uint8_t OP_CHUNK = 0x05;
constexpr std::uint8_t OP_CHUNK_INFO = 0x06;
constexpr std::uint8_t OP_CONNECTION = 0x07;   // its data is a header too: topic, type, ...
constexpr std::size_t INDEX_ENTRY_BYTES = 12;  // time (8), offset in the chunk (4)
// The most a compressed byte can expand to (LZ4's format limit; bzip2's worst case is
// ~46000), plus room for a format's own headers.
constexpr std::uint64_t LZ4_RATIO = 255;
constexpr std::uint64_t BZ2_RATIO = 46000;
constexpr std::uint64_t SLACK_BYTES = 4096;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw rosbag::BagFormatException("not a whole bag: the record at " + where + " " + what +
                                   " (truncated or corrupt)");
}

std::string atByte(std::uint64_t at) { return "byte " + std::to_string(at); }

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

// A record header: <len><name>=<value>..., every field within the header.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::uint64_t n, const std::string& where) : where_(where) {
    for (std::uint64_t i = 0; i < n;) {
      if (n - i < 4) fail(where, "has a header field cut short");
      const std::uint64_t len = u32(p + i);
      if (len > n - i - 4)
        fail(where, "has a header field of " + std::to_string(len) + " bytes in a header of " +
                        std::to_string(n));
      const std::string field(reinterpret_cast<const char*>(p + i + 4), len);
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) fail(where, "has a header field without '='");
      values_[field.substr(0, eq)] = field.substr(eq + 1);
      i += 4 + len;
    }
  }

  template <typename T>
  T get(const char* name) const {
    const auto it = values_.find(name);
    if (it == values_.end() || it->second.size() != sizeof(T))
      fail(where_,
           std::string("has no ") + std::to_string(sizeof(T)) + "-byte field '" + name + "'");
    T out;
    std::memcpy(&out, it->second.data(), sizeof(T));
    return out;
  }
  std::string text(const char* name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? std::string() : it->second;
  }

 private:
  std::string where_;
  std::map<std::string, std::string> values_;
};

// The message records' offsets in a chunk's uncompressed bytes, every record whole.
std::set<std::uint32_t> chunkMessages(const std::vector<std::uint8_t>& bytes,
                                      std::uint64_t chunk_at) {
  std::set<std::uint32_t> messages;
  const std::uint64_t n = bytes.size();
  for (std::uint64_t at = 0; at < n;) {
    const std::string where =
        "offset " + std::to_string(at) + " of the chunk at " + atByte(chunk_at);
    if (n - at < 4) fail(where, "is cut short");
    const std::uint64_t header_len = u32(&bytes[at]);
    if (header_len > n - at - 4 || n - at - 4 - header_len < 4)
      fail(where, "runs past the end of its chunk");
    const std::uint64_t data_len = u32(&bytes[at + 4 + header_len]);
    if (data_len > n - at - 8 - header_len) fail(where, "runs past the end of its chunk");
    const std::uint8_t op = Fields(&bytes[at + 4], header_len, where).get<std::uint8_t>("op");
    if (op == OP_MESSAGE) messages.insert(static_cast<std::uint32_t>(at));
    if (op == OP_CONNECTION) Fields(&bytes[at + 8 + header_len], data_len, where);
    at += 8 + header_len + data_len;
  }
  return messages;
}

std::vector<std::uint8_t> unpack(std::vector<std::uint8_t>& packed, const std::string& compression,
                                 std::uint64_t size, std::uint64_t at) {
  if (compression == "none") return packed;
  std::vector<std::uint8_t> out(size);
  unsigned int out_size = static_cast<unsigned int>(size);
  const bool ok =
      compression == "lz4"
          ? roslz4_buffToBuffDecompress(reinterpret_cast<char*>(packed.data()),
                                        static_cast<unsigned int>(packed.size()),
                                        reinterpret_cast<char*>(out.data()), &out_size) == ROSLZ4_OK
          : compression == "bz2" &&
                BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &out_size,
                                           reinterpret_cast<char*>(packed.data()),
                                           static_cast<unsigned int>(packed.size()), 0, 0) == BZ_OK;
  if (!ok || out_size != size)
    fail(atByte(at), "is a chunk (" + compression + ") that does not unpack to its " +
                         std::to_string(size) + " bytes");
  return out;
}

}  // namespace

void checkBagRecords(const std::string& path, bool messages) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // rosbag names the problem (missing, unreadable)
  // rosbag takes any first line "#ROS<name> V<major>.<minor>" (<name> into a 100-byte
  // buffer, unchecked) as that version and reads records after it; this project's bags, and
  // every bag since ROS Box Turtle, begin with exactly MAGIC.
  char magic[MAGIC_BYTES] = {};
  in.read(magic, MAGIC_BYTES);
  if (std::memcmp(magic, MAGIC, MAGIC_BYTES) != 0) {
    std::string begins;
    for (std::streamsize i = 0; i < in.gcount(); ++i)
      begins += std::isprint(static_cast<unsigned char>(magic[i])) ? magic[i] : '?';
    throw rosbag::BagFormatException("not a rosbag 2.0 file (it begins '" + begins +
                                     "'; `rosbag fix` converts older bags)");
  }
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());

  auto read = [&](std::uint64_t at, std::uint64_t n) {
    std::vector<std::uint8_t> bytes(n);
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n));
    return bytes;
  };
  std::set<std::uint64_t> records, chunks;
  std::vector<std::uint64_t> chunk_positions;
  std::uint64_t index_pos = 0;
  std::uint64_t last_chunk = 0;
  std::set<std::uint32_t> last_messages;  // of the chunk before, which index records follow
  for (std::uint64_t at = MAGIC_BYTES; at < size;) {
    const std::string where = atByte(at);
    if (size - at < 4) fail(where, "is cut short");
    const std::uint64_t header_len = u32(read(at, 4).data());
    if (header_len > size - at - 4)
      fail(where, "claims a header of " + std::to_string(header_len) + " bytes, the file ends " +
                      std::to_string(size - at - 4) + " bytes later");
    const std::vector<std::uint8_t> header = read(at + 4, header_len);
    if (size - at - 4 - header_len < 4) fail(where, "is cut short");
    const std::uint64_t data_at = at + 8 + header_len;
    const std::uint64_t data_len = u32(read(data_at - 4, 4).data());
    if (data_len > size - data_at)
      fail(where, "claims " + std::to_string(data_len) + " bytes of data, the file ends " +
                      std::to_string(size - data_at) + " bytes later");
    const Fields fields(header.data(), header_len, where);
    const std::uint8_t op = fields.get<std::uint8_t>("op");
    if (op == OP_BAG_HEADER) {
      index_pos = fields.get<std::uint64_t>("index_pos");
    } else if (op == OP_CHUNK) {
      const std::string compression = fields.text("compression");
      const std::uint64_t unpacked = fields.get<std::uint32_t>("size");
      const std::uint64_t most = compression == "none"  ? data_len
                                 : compression == "lz4" ? LZ4_RATIO * data_len + SLACK_BYTES
                                                        : BZ2_RATIO * data_len + SLACK_BYTES;
      if (unpacked > most)
        fail(where, "is a chunk of " + std::to_string(data_len) + " bytes (" + compression +
                        ") that claims to hold " + std::to_string(unpacked));
      chunks.insert(at);
      last_chunk = at;
      if (messages) {
        std::vector<std::uint8_t> packed = read(data_at, data_len);
        last_messages = chunkMessages(unpack(packed, compression, unpacked, at), at);
      }
    } else if (op == OP_INDEX && messages) {
      const std::uint64_t count = fields.get<std::uint32_t>("count");
      if (fields.get<std::uint32_t>("ver") != 1 || data_len != count * INDEX_ENTRY_BYTES)
        fail(where, "is an index of " + std::to_string(count) + " entries in " +
                        std::to_string(data_len) + " bytes");
      const std::vector<std::uint8_t> entries = read(data_at, data_len);
      for (std::uint64_t e = 0; e < count; ++e)
        if (!last_messages.count(u32(&entries[e * INDEX_ENTRY_BYTES + 8])))
          fail(where, "indexes a message at offset " +
                          std::to_string(u32(&entries[e * INDEX_ENTRY_BYTES + 8])) +
                          " of the chunk at " + atByte(last_chunk) + ", where none starts");
    } else if (op == OP_CHUNK_INFO) {
      chunk_positions.push_back(fields.get<std::uint64_t>("chunk_pos"));
    } else if (op == OP_CONNECTION) {
      Fields(read(data_at, data_len).data(), data_len, where);
    }
    records.insert(at);
    at = data_at + data_len;
  }
  // 0: an unindexed bag, which rosbag refuses itself; the file's end: an empty index.
  if (index_pos != 0 && index_pos != size && !records.count(index_pos))
    fail(atByte(MAGIC_BYTES),
         "puts the index at byte " + std::to_string(index_pos) + ", where no record starts");
  for (const std::uint64_t pos : chunk_positions)
    if (!chunks.count(pos))
      fail(atByte(pos), "is named as a chunk by the index, but no chunk starts there");
}

}  // namespace detail
}  // namespace ssosil_learning
