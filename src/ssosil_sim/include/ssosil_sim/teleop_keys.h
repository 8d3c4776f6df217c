#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ssosil_sim {
namespace teleop {

// A key of the teleoperation keyboard: arrows or WASD move, space is the no-op (pinpad) or
// lets go of every key (pointmass), r starts a new episode, q quits.
enum class Key { Up, Down, Left, Right, Space, Reset, Quit };

// "up", "down", "left", "right", "space", "reset", "quit": the names parseKeyText accepts.
std::string keyName(Key key);
bool isMove(Key key);  // arrows, WASD and space

// Decodes the bytes a terminal sends in non-canonical mode: w a s d, space, r, q (either
// case) and the arrow keys' escape sequences, ESC [ A..D (also with parameters, as
// modifiers send them: ESC [ 1 ; 5 A) and ESC O A..D (application cursor mode). Other bytes
// and sequences are skipped. A sequence split across reads is completed by the next feed().
class KeyDecoder {
 public:
  std::vector<Key> feed(const char* data, std::size_t size);
  std::vector<Key> feed(const std::string& bytes) { return feed(bytes.data(), bytes.size()); }

 private:
  enum class State { Plain, Escape, Csi, Ss3 };
  State state_ = State::Plain;
};

// The keys of a text message, e.g. "d d d w", "right", "ddw": whitespace-separated tokens,
// each a key name (as keyName gives it, any case) or a run of key characters (w a s d r q).
// Throws std::invalid_argument naming the first token that is neither.
std::vector<Key> parseKeyText(const std::string& text);

}  // namespace teleop
}  // namespace ssosil_sim
