#pragma once
// File helpers shared by the system tests (test_collect, test_eval, test_learner).
#include <cstddef>
#include <fstream>
#include <iterator>
#include <string>

namespace ssosil_test {

inline int lineCount(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The last `chars` characters of a log, for failure messages.
inline std::string tail(const std::string& path, std::size_t chars = 3000) {
  const std::string text = readFile(path);
  return text.size() > chars ? text.substr(text.size() - chars) : text;
}

}  // namespace ssosil_test
