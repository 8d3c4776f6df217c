#pragma once

#include <string>

namespace ssosil_learning {

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points beyond
// U+10FFFF). YAML files are UTF-8, and yaml-cpp reads other bytes as they are but writes them
// back as U+FFFD, so text read from a file this project writes again is checked first.
bool isUtf8(const std::string& text);

}  // namespace ssosil_learning
