#include "teleop/terminal_input.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ssosil_sim {
namespace teleop {
namespace {

// What the signal handlers restore; set while a terminal is in non-canonical mode.
volatile sig_atomic_t g_restore_fd = -1;
struct termios g_saved;
struct sigaction g_old_term, g_old_hup;

void restoreTerminal() {
  if (g_restore_fd >= 0) ::tcsetattr(g_restore_fd, TCSANOW, &g_saved);
}

extern "C" void onFatalSignal(int sig) {
  restoreTerminal();  // tcsetattr is async-signal-safe
  ::sigaction(sig, sig == SIGTERM ? &g_old_term : &g_old_hup, nullptr);
  ::raise(sig);
}

std::string errnoText() { return std::strerror(errno); }

}  // namespace

std::unique_ptr<TerminalInput> TerminalInput::open(const std::string& source) {
  if (source == "stdin")
    return std::unique_ptr<TerminalInput>(new TerminalInput(STDIN_FILENO, false, "stdin"));
  if (source != "tty") throw std::runtime_error("unknown key source '" + source + "'");
  // O_NOCTTY: never make the terminal ours by opening it.
  const int fd = ::open("/dev/tty", O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd >= 0) return std::unique_ptr<TerminalInput>(new TerminalInput(fd, true, "/dev/tty"));
  const std::string tty_error = errnoText();
  if (::isatty(STDIN_FILENO))
    return std::unique_ptr<TerminalInput>(
        new TerminalInput(STDIN_FILENO, false, "the terminal on stdin"));
  throw std::runtime_error("no terminal to read keys from (/dev/tty: " + tty_error +
                           "; stdin is not a terminal)");
}

TerminalInput::TerminalInput(int fd, bool owns_fd, std::string description)
    : fd_(fd), owns_fd_(owns_fd), is_terminal_(::isatty(fd)), description_(std::move(description)) {
  if (!is_terminal_) return;
  struct termios raw;
  if (::tcgetattr(fd_, &g_saved) != 0) {
    const std::string why = errnoText();
    if (owns_fd_) ::close(fd_);
    throw std::runtime_error("cannot read the settings of " + description_ + ": " + why);
  }
  raw = g_saved;
  // Keys as pressed, no echo; signals (Ctrl-C) and output processing stay as they were.
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  g_restore_fd = fd_;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sa.sa_handler = onFatalSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGTERM, &sa, &g_old_term);
  ::sigaction(SIGHUP, &sa, &g_old_hup);
  if (::tcsetattr(fd_, TCSANOW, &raw) != 0) {
    const std::string why = errnoText();
    g_restore_fd = -1;
    ::sigaction(SIGTERM, &g_old_term, nullptr);
    ::sigaction(SIGHUP, &g_old_hup, nullptr);
    if (owns_fd_) ::close(fd_);
    throw std::runtime_error("cannot switch " + description_ + " to key mode: " + why);
  }
}

TerminalInput::~TerminalInput() {
  if (is_terminal_) {
    restoreTerminal();
    g_restore_fd = -1;
    ::sigaction(SIGTERM, &g_old_term, nullptr);
    ::sigaction(SIGHUP, &g_old_hup, nullptr);
  }
  if (owns_fd_) ::close(fd_);
}

bool TerminalInput::readAvailable(std::string* bytes) {
  char buf[256];
  while (true) {
    struct pollfd p = {fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 0);
    if (ready < 0) return errno == EINTR;
    if (ready == 0) return true;
    if (p.revents & (POLLERR | POLLNVAL)) return false;
    const ssize_t n = ::read(fd_, buf, sizeof(buf));
    if (n > 0) {
      bytes->append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0) return errno == EINTR || errno == EAGAIN;
    // n == 0: the end of a pipe or file; a terminal that said it was readable hung up.
    return false;
  }
}

}  // namespace teleop
}  // namespace ssosil_sim
