#include "ssosil_demo_bag/bag_records.h"

#include <bzlib.h>
#include <fcntl.h>
#include <lz4frame.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <rosbag/exceptions.h>

namespace ssosil_demo_bag {
namespace {

constexpr char MAGIC[] = "#ROSBAG V2.0\n";
constexpr std::size_t MAGIC_BYTES = sizeof(MAGIC) - 1;
// Record ops (the rosbag 2.0 format).
constexpr std::uint8_t OP_MESSAGE = 0x02;
constexpr std::uint8_t OP_BAG_HEADER = 0x03;
constexpr std::uint8_t OP_INDEX = 0x04;
constexpr std::uint8_t OP_CHUNK = 0x05;
constexpr std::uint8_t OP_CHUNK_INFO = 0x06;
constexpr std::uint8_t OP_CONNECTION = 0x07;       // its data is a header too: topic, type, ...
constexpr std::size_t INDEX_ENTRY_BYTES = 12;      // time (8), offset in the chunk (4)
constexpr std::size_t CHUNK_INFO_ENTRY_BYTES = 8;  // connection (4), its messages (4)
// The most a compressed byte can expand to (LZ4's format limit; bzip2's worst case is
// ~46000), plus room for a format's own headers.
constexpr std::uint64_t LZ4_RATIO = 255;
constexpr std::uint64_t BZ2_RATIO = 46000;
constexpr std::uint64_t SLACK_BYTES = 4096;

// Where a record is: a byte of the file, or an offset in the chunk at a byte of the file.
// Formatted only for an error, since a bag holds thousands of records.
struct Where {
  std::uint64_t at = 0;
  std::uint64_t chunk_at = NO_CHUNK;
  static constexpr std::uint64_t NO_CHUNK = ~std::uint64_t{0};
  std::string text() const {
    return chunk_at == NO_CHUNK ? "byte " + std::to_string(at)
                                : "offset " + std::to_string(at) + " of the chunk at byte " +
                                      std::to_string(chunk_at);
  }
};

[[noreturn]] void fail(const Where& where, const std::string& what) {
  throw rosbag::BagFormatException("not a whole bag: the record at " + where.text() + " " + what +
                                   " (truncated or corrupt)");
}

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

// A record header: <len><name>=<value>..., every field within the header.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::uint64_t n, const Where& where) : where_(where) {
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
  Where where_;
  std::map<std::string, std::string> values_;
};

// The message records' offsets in a chunk's uncompressed bytes, every record whole.
std::set<std::uint32_t> chunkMessages(const std::uint8_t* bytes, std::uint64_t n,
                                      std::uint64_t chunk_at) {
  std::set<std::uint32_t> messages;
  for (std::uint64_t at = 0; at < n;) {
    const Where where{at, chunk_at};
    if (n - at < 4) fail(where, "is cut short");
    const std::uint64_t header_len = u32(bytes + at);
    if (header_len > n - at - 4 || n - at - 4 - header_len < 4)
      fail(where, "runs past the end of its chunk");
    const std::uint64_t data_len = u32(bytes + at + 4 + header_len);
    if (data_len > n - at - 8 - header_len) fail(where, "runs past the end of its chunk");
    const std::uint8_t op = Fields(bytes + at + 4, header_len, where).get<std::uint8_t>("op");
    if (op == OP_MESSAGE) messages.insert(static_cast<std::uint32_t>(at));
    if (op == OP_CONNECTION) Fields(bytes + at + 8 + header_len, data_len, where);
    at += 8 + header_len + data_len;
  }
  return messages;
}

// A chunk's uncompressed bytes: `packed` itself, or unpacked into `out` (kept by the caller's
// thread: a fresh buffer per bag costs page faults).
std::pair<const std::uint8_t*, std::uint64_t> unpack(const std::uint8_t* packed,
                                                     std::uint64_t packed_size,
                                                     std::vector<std::uint8_t>& out,
                                                     const std::string& compression,
                                                     std::uint64_t size, std::uint64_t at) {
  if (compression == "none") return {packed, packed_size};
  out.resize(size);
  unsigned int out_size = static_cast<unsigned int>(size);
  // Neither library writes to its input.
  char* in = const_cast<char*>(reinterpret_cast<const char*>(packed));
  bool ok = false;
  if (compression == "lz4") {
    // rosbag's lz4 chunks are LZ4 frames. Their checksums are rosbag's to verify when it reads
    // the chunk; the layout is what needs checking first.
    thread_local const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> dctx(
        [] {
          LZ4F_dctx* ctx = nullptr;
          LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
          return ctx;
        }(),
        &LZ4F_freeDecompressionContext);
    LZ4F_resetDecompressionContext(dctx.get());
    LZ4F_decompressOptions_t options = {};
    options.skipChecksums = 1;
    std::size_t written = size, consumed = packed_size;
    const std::size_t rest =
        LZ4F_decompress(dctx.get(), out.data(), &written, in, &consumed, &options);
    ok = !LZ4F_isError(rest) && rest == 0 && consumed == packed_size;
    out_size = static_cast<unsigned int>(written);
  } else if (compression == "bz2") {
    ok = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &out_size, in,
                                    static_cast<unsigned int>(packed_size), 0, 0) == BZ_OK;
  }
  if (!ok || out_size != size)
    fail(Where{at}, "is a chunk (" + compression + ") that does not unpack to its " +
                        std::to_string(size) + " bytes");
  return {out.data(), size};
}

// The file's bytes for the walk, read where they lie without a system call per record: a
// small file read whole into a buffer the thread keeps, a large one mapped read-only.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st;
    if (fd_ < 0 || ::fstat(fd_, &st) != 0) return;
    size_ = static_cast<std::uint64_t>(st.st_size);
    if (size_ <= READ_WHOLE_BYTES) {
      thread_local std::vector<std::uint8_t> buffer;
      buffer.resize(size_);
      std::uint64_t got = 0;
      while (got < size_) {
        const ssize_t n = ::pread(fd_, buffer.data() + got, size_ - got, static_cast<off_t>(got));
        if (n <= 0) break;
        got += static_cast<std::uint64_t>(n);
      }
      size_ = got;
      data_ = buffer.data();
    } else {
      void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
      if (p != MAP_FAILED) mapped_ = data_ = static_cast<const std::uint8_t*>(p);
    }
  }
  ~FileBytes() {
    if (mapped_) ::munmap(const_cast<std::uint8_t*>(mapped_), size_);
    if (fd_ >= 0) ::close(fd_);
  }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  bool opened() const { return fd_ >= 0; }
  const std::uint8_t* data() const { return data_; }
  std::uint64_t size() const { return data_ ? size_ : 0; }

 private:
  static constexpr std::uint64_t READ_WHOLE_BYTES = 16u << 20;
  int fd_ = -1;
  const std::uint8_t* data_ = nullptr;
  const std::uint8_t* mapped_ = nullptr;
  std::uint64_t size_ = 0;
};

}  // namespace

void checkBagRecords(const std::string& path, bool messages) {
  const FileBytes file(path);
  if (!file.opened()) return;  // rosbag names the problem (missing, unreadable)
  const std::uint8_t* bag = file.data();
  const std::uint64_t size = file.size();
  // rosbag takes any first line "#ROS<name> V<major>.<minor>" (<name> into a 100-byte
  // buffer, unchecked) as that version and reads records after it; this project's bags, and
  // every bag since ROS Box Turtle, begin with exactly MAGIC.
  if (size < MAGIC_BYTES || std::memcmp(bag, MAGIC, MAGIC_BYTES) != 0) {
    std::string begins;
    for (std::uint64_t i = 0; i < std::min<std::uint64_t>(size, MAGIC_BYTES); ++i)
      begins += std::isprint(bag[i]) ? static_cast<char>(bag[i]) : '?';
    throw rosbag::BagFormatException("not a rosbag 2.0 file (it begins '" + begins +
                                     "'; `rosbag fix` converts older bags)");
  }

  thread_local std::vector<std::uint8_t> unpacked_bytes;
  std::set<std::uint64_t> records, chunks;
  std::vector<std::uint64_t> chunk_positions;
  std::uint64_t index_pos = 0;
  std::uint64_t last_chunk = 0;
  std::set<std::uint32_t> last_messages;  // of the chunk before, which index records follow
  // rosbag reads the index records after the connections of the index section and looks
  // each one's connection up unchecked (a null dereference for an unknown one).
  std::set<std::uint32_t> index_connections;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> index_records;  // (at, conn)
  for (std::uint64_t at = MAGIC_BYTES; at < size;) {
    const Where where{at};
    if (size - at < 4) fail(where, "is cut short");
    const std::uint64_t header_len = u32(bag + at);
    if (header_len > size - at - 4)
      fail(where, "claims a header of " + std::to_string(header_len) + " bytes, the file ends " +
                      std::to_string(size - at - 4) + " bytes later");
    if (size - at - 4 - header_len < 4) fail(where, "is cut short");
    const std::uint64_t data_at = at + 8 + header_len;
    const std::uint64_t data_len = u32(bag + data_at - 4);
    if (data_len > size - data_at)
      fail(where, "claims " + std::to_string(data_len) + " bytes of data, the file ends " +
                      std::to_string(size - data_at) + " bytes later");
    const std::uint8_t* data = bag + data_at;
    const Fields fields(bag + at + 4, header_len, where);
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
        const auto bytes = unpack(data, data_len, unpacked_bytes, compression, unpacked, at);
        last_messages = chunkMessages(bytes.first, bytes.second, at);
      }
    } else if (op == OP_INDEX) {
      index_records.emplace_back(at, fields.get<std::uint32_t>("conn"));
      // rosbag reads `count` entries, not the record's data: any other count leaves it
      // reading the next record's header from the middle of this one's data.
      const std::uint64_t count = fields.get<std::uint32_t>("count");
      if (fields.get<std::uint32_t>("ver") != 1 || data_len != count * INDEX_ENTRY_BYTES)
        fail(where, "is an index of " + std::to_string(count) + " entries in " +
                        std::to_string(data_len) + " bytes");
    }
    if (op == OP_INDEX && messages) {
      const std::uint64_t count = data_len / INDEX_ENTRY_BYTES;
      for (std::uint64_t e = 0; e < count; ++e) {
        const std::uint32_t offset = u32(data + e * INDEX_ENTRY_BYTES + 8);
        if (!last_messages.count(offset))
          fail(where, "indexes a message at offset " + std::to_string(offset) +
                          " of the chunk at byte " + std::to_string(last_chunk) +
                          ", where none starts");
      }
    } else if (op == OP_CHUNK_INFO) {
      chunk_positions.push_back(fields.get<std::uint64_t>("chunk_pos"));
      // As for an index: rosbag reads `count` (connection, messages) pairs.
      const std::uint64_t count = fields.get<std::uint32_t>("count");
      if (fields.get<std::uint32_t>("ver") != 1 || data_len != count * CHUNK_INFO_ENTRY_BYTES)
        fail(where, "is a chunk info of " + std::to_string(count) + " connections in " +
                        std::to_string(data_len) + " bytes");
    } else if (op == OP_CONNECTION) {
      Fields(data, data_len, where);
      if (index_pos != 0 && at >= index_pos)
        index_connections.insert(fields.get<std::uint32_t>("conn"));
    }
    records.insert(at);
    at = data_at + data_len;
  }
  // 0: an unindexed bag, which rosbag refuses itself; the file's end: an empty index.
  if (index_pos != 0 && index_pos != size && !records.count(index_pos))
    fail(Where{MAGIC_BYTES},
         "puts the index at byte " + std::to_string(index_pos) + ", where no record starts");
  for (const std::uint64_t pos : chunk_positions)
    if (!chunks.count(pos))
      fail(Where{pos}, "is named as a chunk by the index, but no chunk starts there");
  for (const auto& [at, conn] : index_records)
    if (index_pos != 0 && !index_connections.count(conn))
      fail(Where{at}, "indexes messages of connection " + std::to_string(conn) +
                          ", which the bag's index does not define");
}

}  // namespace ssosil_demo_bag
