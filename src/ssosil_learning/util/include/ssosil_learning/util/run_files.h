#pragma once

// The run files every phase writes (configs, checkpoints' meta, relabel.yaml, pipeline.yaml,
// evaluation results, reports): atomic writes, directories swapped in whole, provenance
// stamps, number formatting, and the helper scripts the writers run for their plots.

#include <chrono>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace ssosil_learning {

// UTC now, ISO 8601 ("2024-05-01T12:00:00Z").
std::string utcNow();

// Seconds of the steady clock since `t0`.
double secondsSince(std::chrono::steady_clock::time_point t0);

// `git -C dir rev-parse HEAD` (+ "-dirty" when src/ or scripts/ have uncommitted changes),
// or "unknown".
std::string currentGitCommit(const std::string& dir = ".");
// currentGitCommit of the source tree these libraries were built from, wherever the process
// runs (roslaunch starts nodes in ~/.ros; a dataset may live outside any repository).
std::string sourceGitCommit();

// (exit status as pclose returns it, stdout) of a shell command.
std::pair<int, std::string> runCommand(const std::string& command);
// `s` in single quotes for a POSIX shell.
std::string shellQuote(const std::string& s);

// A helper script of this package (scripts/<name>): `configured` if set ("none": no script,
// ""), else the first of ./scripts/<name>, the source tree's, the install space's
// share/ssosil_learning/scripts/<name>; "" if none exists.
std::string findScript(const std::string& configured, const std::string& name);

// Writes `bytes` to `path` (created or truncated) with every write checked; on failure
// removes the file and throws LearningError with the system's reason ("No space left on
// device").
void writeFileChecked(const std::string& path, const std::string& bytes);

// Writes `text` to `path` through `path`.tmp.<pid> and a rename. Throws LearningError.
void writeFileAtomically(const std::string& path, const std::string& text);

// A fresh staging directory beside `final_dir` (`<final_dir>.tmp.<pid>`), after removing the
// staging directories that killed runs left behind. Throws LearningError.
std::string makeStagingDir(const std::string& final_dir);

// Replaces `final_dir` by `staging_dir` in one step where the file system can
// (renameat2 RENAME_EXCHANGE, then the old contents are removed); elsewhere by two renames,
// the old directory parked at `<final_dir>.old.<pid>` in between (recoverDir puts it back
// if a kill struck there). Throws LearningError; then `final_dir` is as it was.
void commitDir(const std::string& staging_dir, const std::string& final_dir);

// If `final_dir` is missing but a parked `<final_dir>.old.*` exists, renames it back.
void recoverDir(const std::string& final_dir);

// Removes `<final_dir>.tmp.*` and `<final_dir>.old.*` siblings (after recoverDir).
void removeStaleSiblings(const std::string& final_dir);

// `path` made absolute and normal (as recorded in result files); `path` itself if that fails.
std::string absolutePath(const std::string& path);

// Shortest text that reads back as the same double.
std::string formatDouble(double v);
// With `decimals` digits after the point ("%.*f"), for log lines.
std::string formatFixed(double v, int decimals);
// The same, appended to a buffer (large CSV files are built in memory, then written once).
void appendFloat(std::string& out, float v);
void appendInt(std::string& out, long long v);

// A large text file (pseudo-pairs, embeddings: millions of lines) written in 1 MiB blocks
// that the caller builds in buffer() with the append* functions.
class BlockWriter {
 public:
  explicit BlockWriter(const std::string& path);
  std::string& buffer() { return buf_; }
  // Writes the buffer once it holds a block; call after each line.
  void flushIfFull();
  // Writes the rest; throws LearningError naming the file when any write failed.
  void close();

 private:
  std::string path_;
  std::ofstream out_;
  std::string buf_;
};

// CSV: a field quoted only when it must be; one line split into fields (quotes honoured).
std::string csvField(const std::string& s);
std::vector<std::string> parseCsvLine(const std::string& line);

}  // namespace ssosil_learning
