// The run-files helpers every layer writes its files with (util/run_files.h).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {
namespace {

namespace fs = std::filesystem;

TEST(RunFiles, ShellQuoteSurvivesTheShell) {
  for (const std::string s : {"plain", "it's", "a b", "$HOME", "x\"y", ""}) {
    const auto [status, out] = runCommand("printf %s " + shellQuote(s));
    EXPECT_EQ(status, 0) << s;
    EXPECT_EQ(out, s);
  }
}

TEST(RunFiles, RunCommandReportsTheExitStatus) {
  const auto [status, out] = runCommand("echo hi; exit 3");
  EXPECT_EQ(out, "hi\n");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

TEST(RunFiles, FindScriptHonoursTheConfigAndFindsThePackagesScripts) {
  EXPECT_EQ(findScript("none", "plot_losses.py"), "");
  EXPECT_EQ(findScript("/elsewhere/plot.py", "plot_losses.py"), "/elsewhere/plot.py");
  EXPECT_EQ(findScript("", "no_such_script.py"), "");
  // Found from any working directory (the source tree's scripts/).
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const std::string found = findScript("", "plot_losses.py");
  fs::current_path(cwd);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(fs::exists(found)) << found;
  EXPECT_EQ(fs::path(found).filename(), "plot_losses.py");
}

TEST(RunFiles, UtcNowIsIso8601AndSecondsSinceCounts) {
  const std::string now = utcNow();
  ASSERT_EQ(now.size(), 20u) << now;
  EXPECT_EQ(now[4], '-');
  EXPECT_EQ(now[10], 'T');
  EXPECT_EQ(now.back(), 'Z');
  const auto t0 = std::chrono::steady_clock::now() - std::chrono::seconds(2);
  EXPECT_GE(secondsSince(t0), 2.0);
}

TEST(RunFiles, BlockWriterWritesEveryBlockInOrder) {
  const fs::path path = fs::temp_directory_path() / ("block_writer_" + std::to_string(::getpid()));
  std::string expected;
  {
    BlockWriter out(path.string());
    for (int i = 0; i < 300000; ++i) {  // ~2.5 MiB: several full blocks and a rest
      out.buffer() += "line,";
      appendInt(out.buffer(), i);
      out.buffer() += '\n';
      expected += "line," + std::to_string(i) + "\n";
      out.flushIfFull();
      EXPECT_LE(out.buffer().size(), (1u << 20) + 32u);
    }
    out.close();
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream read;
  read << in.rdbuf();
  EXPECT_EQ(read.str(), expected);
  fs::remove(path);
}

TEST(RunFiles, BlockWriterNamesTheFileItCannotWrite) {
  BlockWriter out("/nonexistent_dir/pairs.csv");
  out.buffer() = "x\n";
  try {
    out.close();
    FAIL() << "no error";
  } catch (const LearningError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/pairs.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace ssosil_learning
