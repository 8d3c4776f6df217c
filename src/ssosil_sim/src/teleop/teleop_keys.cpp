#include "ssosil_sim/teleop_keys.h"

#include <cctype>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace ssosil_sim {
namespace teleop {
namespace {

constexpr char ESC = 0x1b;

std::optional<Key> keyFromChar(char c) {
  switch (std::tolower(static_cast<unsigned char>(c))) {
    case 'w':
      return Key::Up;
    case 's':
      return Key::Down;
    case 'a':
      return Key::Left;
    case 'd':
      return Key::Right;
    case ' ':
      return Key::Space;
    case 'r':
      return Key::Reset;
    case 'q':
      return Key::Quit;
    default:
      return std::nullopt;
  }
}

// Final byte of a cursor-key sequence.
std::optional<Key> arrowFromFinal(char c) {
  switch (c) {
    case 'A':
      return Key::Up;
    case 'B':
      return Key::Down;
    case 'C':
      return Key::Right;
    case 'D':
      return Key::Left;
    default:
      return std::nullopt;
  }
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string keyName(Key key) {
  switch (key) {
    case Key::Up:
      return "up";
    case Key::Down:
      return "down";
    case Key::Left:
      return "left";
    case Key::Right:
      return "right";
    case Key::Space:
      return "space";
    case Key::Reset:
      return "reset";
    case Key::Quit:
      return "quit";
  }
  return "?";
}

bool isMove(Key key) { return key != Key::Reset && key != Key::Quit; }

std::vector<Key> KeyDecoder::feed(const char* data, std::size_t size) {
  std::vector<Key> keys;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = data[i];
    switch (state_) {
      case State::Plain:
        if (c == ESC) {
          state_ = State::Escape;
        } else if (auto key = keyFromChar(c)) {
          keys.push_back(*key);
        }
        break;
      case State::Escape:
        if (c == '[') {
          state_ = State::Csi;
        } else if (c == 'O') {
          state_ = State::Ss3;
        } else if (c == ESC) {
          // A lone Esc press followed by another sequence.
        } else {
          // Alt+key or a lone Esc: the byte counts on its own.
          state_ = State::Plain;
          if (auto key = keyFromChar(c)) keys.push_back(*key);
        }
        break;
      case State::Csi:
        // Parameter and intermediate bytes (0x20-0x3f) until the final byte (0x40-0x7e).
        if (c >= 0x40 && c <= 0x7e) {
          state_ = State::Plain;
          if (auto key = arrowFromFinal(c)) keys.push_back(*key);
        } else if (c < 0x20 || c > 0x3f) {
          state_ = c == ESC ? State::Escape : State::Plain;  // malformed: drop it
        }
        break;
      case State::Ss3:
        state_ = State::Plain;
        if (auto key = arrowFromFinal(c)) keys.push_back(*key);
        break;
    }
  }
  return keys;
}

std::vector<Key> parseKeyText(const std::string& text) {
  static const Key ALL[] = {Key::Up,    Key::Down,  Key::Left, Key::Right,
                            Key::Space, Key::Reset, Key::Quit};
  std::vector<Key> keys;
  std::istringstream tokens(text);
  for (std::string token; tokens >> token;) {
    const std::string name = lower(token);
    bool named = false;
    for (Key k : ALL) {
      if (name == keyName(k)) {
        keys.push_back(k);
        named = true;
        break;
      }
    }
    if (named) continue;
    std::vector<Key> chars;
    for (char c : token) {
      const auto key = keyFromChar(c);
      if (!key)
        throw std::invalid_argument("unknown key '" + token +
                                    "' (names: up down left right space reset quit; "
                                    "characters: w a s d r q)");
      chars.push_back(*key);
    }
    keys.insert(keys.end(), chars.begin(), chars.end());
  }
  return keys;
}

}  // namespace teleop
}  // namespace ssosil_sim
