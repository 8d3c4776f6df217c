#pragma once

#include <memory>
#include <string>

namespace ssosil_sim {
namespace teleop {

// Key bytes from a terminal or stdin. A terminal is switched to non-canonical mode without
// echo (keys arrive as pressed, not per line) and restored when this object is destroyed,
// or on SIGTERM / SIGHUP, whose handlers restore it and then let the signal end the process
// as before. (roscpp's SIGINT handler only requests a shutdown, which ends in the
// destructor.) Only one may exist at a time.
class TerminalInput {
 public:
  // "tty": the controlling terminal (/dev/tty); a process without one (roslaunch starts every
  // node in a session of its own) uses the terminal on stdin instead. "stdin": fd 0, a
  // terminal or not (a pipe, a file). Throws std::runtime_error saying why neither works.
  static std::unique_ptr<TerminalInput> open(const std::string& source);
  ~TerminalInput();
  TerminalInput(const TerminalInput&) = delete;
  TerminalInput& operator=(const TerminalInput&) = delete;

  // Appends the bytes available now, without blocking. Returns false once the input has
  // ended (end of a pipe or file, a terminal hung up).
  bool readAvailable(std::string* bytes);

  // What is read, for messages: "/dev/tty", "the terminal on stdin", "stdin".
  const std::string& description() const { return description_; }

 private:
  TerminalInput(int fd, bool owns_fd, std::string description);

  int fd_;
  bool owns_fd_;
  bool is_terminal_;
  std::string description_;
};

}  // namespace teleop
}  // namespace ssosil_sim
