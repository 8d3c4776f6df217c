// Teleoperation keys: what a terminal sends (escape sequences of the arrow keys, WASD) and
// the text of a teleop/keys message, decoded into keys.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "ssosil_sim/teleop_keys.h"

using ssosil_sim::teleop::Key;
using ssosil_sim::teleop::KeyDecoder;
using ssosil_sim::teleop::parseKeyText;
using Keys = std::vector<Key>;

namespace {

Keys decode(const std::string& bytes) {
  KeyDecoder decoder;
  return decoder.feed(bytes);
}

}  // namespace

TEST(KeyDecoder, ArrowEscapeSequences) {
  EXPECT_EQ(decode("\x1b[A"), Keys{Key::Up});
  EXPECT_EQ(decode("\x1b[B"), Keys{Key::Down});
  EXPECT_EQ(decode("\x1b[C"), Keys{Key::Right});
  EXPECT_EQ(decode("\x1b[D"), Keys{Key::Left});
  // Repeats arrive back to back in one read.
  EXPECT_EQ(decode("\x1b[C\x1b[C\x1b[A"), (Keys{Key::Right, Key::Right, Key::Up}));
}

TEST(KeyDecoder, ApplicationModeAndModifiedArrows) {
  EXPECT_EQ(decode("\x1bOA\x1bOD"), (Keys{Key::Up, Key::Left}));
  EXPECT_EQ(decode("\x1b[1;5C"), Keys{Key::Right});  // Ctrl+Right
  EXPECT_EQ(decode("\x1b[1;2B"), Keys{Key::Down});   // Shift+Down
}

TEST(KeyDecoder, SequenceSplitAcrossReads) {
  KeyDecoder decoder;
  EXPECT_TRUE(decoder.feed("\x1b").empty());
  EXPECT_TRUE(decoder.feed("[").empty());
  EXPECT_EQ(decoder.feed("Bw"), (Keys{Key::Down, Key::Up}));
}

TEST(KeyDecoder, WasdEitherCaseSpaceResetQuit) {
  EXPECT_EQ(decode("wasd"), (Keys{Key::Up, Key::Left, Key::Down, Key::Right}));
  EXPECT_EQ(decode("WASD"), (Keys{Key::Up, Key::Left, Key::Down, Key::Right}));
  EXPECT_EQ(decode(" rRqQ"), (Keys{Key::Space, Key::Reset, Key::Reset, Key::Quit, Key::Quit}));
}

TEST(KeyDecoder, OtherKeysAndSequencesAreSkipped) {
  // F1..F4 (ESC O P..S), Home (ESC [ H), Delete (ESC [ 3 ~), Page Up (ESC [ 5 ~), letters.
  EXPECT_TRUE(decode("\x1bOP\x1bOS\x1b[H\x1b[3~\x1b[5~xyz\n\t1").empty());
  // A sequence ends at its final byte ('~'); the key after it counts.
  EXPECT_EQ(decode("\x1b[5~d"), Keys{Key::Right});
  // A lone Esc, then a plain key: the key counts.
  EXPECT_EQ(decode("\x1bw"), Keys{Key::Up});
  EXPECT_EQ(decode("\x1b\x1b[A"), Keys{Key::Up});
  // Final bytes of arrow sequences mean nothing outside one ('A' and 'D' are WASD keys).
  EXPECT_TRUE(decode("BC[O").empty());
  EXPECT_EQ(decode("AD"), (Keys{Key::Left, Key::Right}));
}

TEST(ParseKeyText, NamesAndCharacters) {
  EXPECT_EQ(parseKeyText("d d d w"), (Keys{Key::Right, Key::Right, Key::Right, Key::Up}));
  EXPECT_EQ(parseKeyText("right"), Keys{Key::Right});
  EXPECT_EQ(parseKeyText("  UP\tLeft\ndown "), (Keys{Key::Up, Key::Left, Key::Down}));
  EXPECT_EQ(parseKeyText("space reset quit"), (Keys{Key::Space, Key::Reset, Key::Quit}));
  EXPECT_EQ(parseKeyText("ddw r"), (Keys{Key::Right, Key::Right, Key::Up, Key::Reset}));
  EXPECT_TRUE(parseKeyText("").empty());
  EXPECT_TRUE(parseKeyText("   ").empty());
}

TEST(ParseKeyText, UnknownTokenIsRefusedByName) {
  try {
    parseKeyText("d jump w");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'jump'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseKeyText("dx"), std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
