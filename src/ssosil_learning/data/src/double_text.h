#pragma once
// doubleText, shared by labels.cpp and labels_file.cpp: a double as its shortest exact text.

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ssosil_learning {
namespace detail {

// Shortest decimal text that reads back as the same double ("0.15", not
// "0.14999999999999999").
inline std::string doubleText(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace detail
}  // namespace ssosil_learning
