#pragma once

#include <string>

namespace ssosil_demo_bag {

// Checks the record layout of a rosbag 2.0 file before rosbag reads it. rosbag trusts the
// file: it allocates whatever a length field claims (up to 4 GiB per record; on a host
// without memory overcommit that fails unchecked), and it parses record headers and index
// offsets without bounds checks (ros::Header::parse reads up to 1 MB past a header whose
// field lengths lie). Checked: every record's lengths and header fields end within the file
// or its chunk, the index position and each chunk position name a record, a chunk's
// uncompressed size is one its compression can produce; with `messages` also what rosbag
// reads when it reads messages: each chunk decompresses to its size and holds whole records,
// and every index entry points at a message record of its chunk. Throws
// rosbag::BagFormatException, as rosbag does for an unreadable bag, naming the byte offset,
// also for a file that does not begin as a rosbag 2.0 file does.
void checkBagRecords(const std::string& path, bool messages);

}  // namespace ssosil_demo_bag
