#pragma once
// What the fuzz targets of every ssosil package share. A target is a plain function
// `int target(const std::uint8_t* data, std::size_t size)` that returns 0 for every input it
// handles as it should (refused with the documented error, or accepted and consistent) and
// throws or aborts otherwise. It is compiled twice: by scripts/fuzz.sh into a libFuzzer
// binary (clang, SSOSIL_LIBFUZZER defined: SSOSIL_FUZZ_ENTRY names the function), and into
// the package's unit tests, which replay the seed corpus and every input the fuzzer found
// (test/fuzz/inputs/<target>/) through the same function.

#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssosil_testing {

using FuzzTarget = int (*)(const std::uint8_t* data, std::size_t size);

// A file of this process for inputs that the code under test reads by path (bags, YAML
// files): in /dev/shm where it exists, so that millions of runs do not touch the disk.
inline std::string fuzzInputPath(const std::string& suffix) {
  const std::filesystem::path shm("/dev/shm");
  const std::filesystem::path dir =
      std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
  return (dir / ("ssosil_fuzz_" + std::to_string(::getpid()) + suffix)).string();
}

inline void writeFuzzInput(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error("cannot write fuzz input " + path);
}

// The files of `dir` (not recursive), sorted; none when it does not exist.
inline std::vector<std::string> fuzzInputs(const std::string& dir) {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::vector<std::uint8_t> readFuzzInput(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// Runs `target` on every file (the unit tests' replay): "file: what it broke" for each input
// that threw, none when all passed.
inline std::vector<std::string> replayFuzzInputs(const std::vector<std::string>& files,
                                                 FuzzTarget target) {
  std::vector<std::string> failures;
  for (const std::string& file : files) {
    const std::vector<std::uint8_t> bytes = readFuzzInput(file);
    try {
      target(bytes.data(), bytes.size());
    } catch (const std::exception& e) {
      failures.push_back(file + ": " + e.what());
    }
  }
  return failures;
}

}  // namespace ssosil_testing

// In the one file that defines a target's function: the libFuzzer entry point calls it.
#ifdef SSOSIL_LIBFUZZER
#define SSOSIL_FUZZ_ENTRY(target)                                                     \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    return target(data, size);                                                        \
  }
// Work done once before the first input (libFuzzer's LLVMFuzzerInitialize): what it keeps
// for good (an env and its GL context) is then not taken for a leak of the first input.
#define SSOSIL_FUZZ_INIT(init)                                   \
  extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) { \
    (void)argc;                                                  \
    (void)argv;                                                  \
    init();                                                      \
    return 0;                                                    \
  }
#else
#define SSOSIL_FUZZ_ENTRY(target)
#define SSOSIL_FUZZ_INIT(init)
#endif
