#pragma once

#include <set>
#include <string>
#include <vector>

#include <ssosil_msgs/EpisodeInfo.h>

namespace ssosil_sim {

// The directory a recorder writes: one `<env>_task<TT>_seed<SSSSSS>.bag` per episode, the
// one being written as `<name>.bag.active` (locked by its writer), and `index.csv` with one
// line per complete bag.

// Creates `dir` and its missing parents; throws std::runtime_error naming the one that fails.
void makeDirs(const std::string& dir);
// Why `dir` could not be created (its nearest existing ancestor is not a writable
// directory), or "" when it exists or could be; creates nothing.
std::string uncreatableDirReason(const std::string& dir);

// `<env>_task<TT>_seed<SSSSSS>`, the name of an episode's bag without `.bag`.
std::string episodeBaseName(const std::string& env, int task_id, std::uint32_t seed);

// `<out_dir>/index.csv`, open and exclusively locked (flock) for the object's lifetime:
// recorders of parallel workers share it. A recorder holds it from before it renames a bag
// until the bag's line is written, so recoverDatasetDir never finds a live recorder's bag
// renamed but not indexed.
class DatasetIndex {
 public:
  explicit DatasetIndex(const std::string& out_dir);  // throws std::runtime_error
  ~DatasetIndex();
  DatasetIndex(const DatasetIndex&) = delete;
  DatasetIndex& operator=(const DatasetIndex&) = delete;

  // The file names of the index's lines.
  std::set<std::string> files() const;
  // Appends the line of the bag `file` (a name in the directory) holding `info`, with the
  // header when the index is new; one write, cut back if it fell short (a full disk), so the
  // index never holds half a line. Throws std::runtime_error.
  void append(const std::string& file, const ssosil_msgs::EpisodeInfo& info);

 private:
  std::string path_;
  int fd_ = -1;
};

struct DirRecovery {
  std::vector<std::string> removed;  // partial bags (`.bag.active`) no live writer held
  std::vector<std::string> indexed;  // complete bags that index.csv lacked, now listed
  std::vector<ssosil_msgs::EpisodeInfo> recorded;  // env, task_id, seed of every episode bag
};

// Brings `out_dir` back to a consistent state after a recorder was killed: removes the
// partial bags that no running writer holds, and lists in index.csv the complete bags that
// were renamed but not yet indexed. Safe beside other recorders writing into the same
// directory. A missing directory is an empty dataset.
DirRecovery recoverDatasetDir(const std::string& out_dir);

}  // namespace ssosil_sim
