#include "ssosil_learning/util/run_files.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

// Siblings of `final_dir` named `<name><marker><anything>`.
std::vector<fs::path> siblings(const fs::path& final_dir, const std::string& marker) {
  std::vector<fs::path> out;
  const fs::path parent = final_dir.parent_path().empty() ? fs::path(".") : final_dir.parent_path();
  const std::string prefix = final_dir.filename().string() + marker;
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) return out;
  for (const auto& entry : fs::directory_iterator(parent, ec))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) out.push_back(entry.path());
  return out;
}

}  // namespace

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream os;
  os << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return os.str();
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::pair<int, std::string> runCommand(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) output += buf.data();
  return {::pclose(pipe), output};
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string sourceGitCommit() {
  return currentGitCommit(std::filesystem::path(__FILE__).parent_path().string());
}

std::string currentGitCommit(const std::string& dir) {
  const auto [status, out] =
      runCommand("git -C " + shellQuote(dir) + " rev-parse HEAD 2>/dev/null");
  std::string commit = out.substr(0, out.find_first_of("\r\n"));
  if (status != 0 || commit.size() < 7) return "unknown";
  // Uncommitted changes to the code (not to results or data) would make the commit claim
  // code that did not run.
  const auto changed = runCommand("git -C " + shellQuote(dir) +
                                  " diff --quiet HEAD -- ':/src' ':/scripts' 2>/dev/null");
  if (WIFEXITED(changed.first) && WEXITSTATUS(changed.first) == 1) commit += "-dirty";
  return commit;
}

std::string findScript(const std::string& configured, const std::string& name) {
  if (configured == "none") return "";
  if (!configured.empty()) return configured;
  std::vector<fs::path> candidates = {
      fs::current_path() / "scripts" / name,
      // this source tree: <pkg>/util/src/run_files.cpp
      fs::path(__FILE__).parent_path().parent_path().parent_path() / "scripts" / name};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)  // installed: <prefix>/lib/ssosil_learning/<tool> -> <prefix>/share/ssosil_learning
    candidates.push_back(exe.parent_path().parent_path().parent_path() / "share" /
                         "ssosil_learning" / "scripts" / name);
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) return c.string();
  return "";
}

void writeFileChecked(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw LearningError("cannot create " + path + ": " + std::strerror(errno));
  std::size_t done = 0;
  int err = 0;
  while (done < bytes.size() && err == 0) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0)
      done += static_cast<std::size_t>(n);
    else if (n == 0)
      err = ENOSPC;  // no progress: a full device that does not say so
    else if (errno != EINTR)
      err = errno;
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(path.c_str());
    throw LearningError("cannot write " + path + ": " + std::strerror(err));
  }
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  writeFileChecked(tmp, text);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw LearningError("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

std::string makeStagingDir(const std::string& final_dir) {
  removeStaleSiblings(final_dir);
  const fs::path staging = final_dir + ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec || !fs::is_directory(staging))
    throw LearningError("cannot create " + staging.string() + ": " + ec.message());
  return staging.string();
}

void commitDir(const std::string& staging_dir, const std::string& final_dir) {
  std::error_code ec;
  if (!fs::exists(final_dir, ec)) {
    fs::rename(staging_dir, final_dir, ec);
    if (ec)
      throw LearningError("cannot rename " + staging_dir + " to " + final_dir + ": " +
                          ec.message());
    return;
  }
  // Swap the two directories atomically: a kill leaves one complete version in place.
  if (::renameat2(AT_FDCWD, staging_dir.c_str(), AT_FDCWD, final_dir.c_str(), RENAME_EXCHANGE) ==
      0) {
    fs::remove_all(staging_dir, ec);  // now holds the previous contents
    return;
  }
  // No RENAME_EXCHANGE here (EINVAL/ENOSYS on some file systems): park the old one aside.
  const std::string parked = final_dir + ".old." + std::to_string(::getpid());
  fs::remove_all(parked, ec);
  fs::rename(final_dir, parked, ec);
  if (ec) throw LearningError("cannot move " + final_dir + " aside: " + ec.message());
  fs::rename(staging_dir, final_dir, ec);
  if (ec) {
    std::error_code ec2;
    fs::rename(parked, final_dir, ec2);
    throw LearningError("cannot rename " + staging_dir + " to " + final_dir + ": " + ec.message());
  }
  fs::remove_all(parked, ec);
}

void recoverDir(const std::string& final_dir) {
  std::error_code ec;
  if (fs::exists(final_dir, ec)) return;
  for (const fs::path& parked : siblings(final_dir, ".old.")) {
    fs::rename(parked, final_dir, ec);
    if (!ec) return;
  }
}

void removeStaleSiblings(const std::string& final_dir) {
  recoverDir(final_dir);
  std::error_code ec;
  for (const fs::path& p : siblings(final_dir, ".tmp.")) fs::remove_all(p, ec);
  for (const fs::path& p : siblings(final_dir, ".old.")) fs::remove_all(p, ec);
}

std::string absolutePath(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

std::string formatDouble(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);  // shortest round trip
  return std::string(buf, r.ptr);
}

std::string formatFixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void appendFloat(std::string& out, float v) {
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

BlockWriter::BlockWriter(const std::string& path) : path_(path), out_(path, std::ios::binary) {}

void BlockWriter::flushIfFull() {
  if (buf_.size() < (1u << 20)) return;
  out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  buf_.clear();
}

void BlockWriter::close() {
  out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  buf_.clear();
  out_.flush();
  if (!out_) throw LearningError("cannot write " + path_);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> parseCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace ssosil_learning
