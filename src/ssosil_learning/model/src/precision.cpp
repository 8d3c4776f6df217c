#include "ssosil_learning/model/precision.h"

#include <fstream>
#include <sstream>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

bool cpuHasBf16() {
  static const bool has = [] {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("flags", 0) != 0) continue;
      std::istringstream words(line);
      std::string w;
      while (words >> w)
        if (w == "avx512_bf16" || w == "amx_bf16") return true;
      return false;
    }
    return false;
  }();
  return has;
}

Precision resolvePrecision(const std::string& name, const std::string& key, bool cpu_has_bf16) {
  if (name == "fp32") return Precision::Fp32;
  if (name == "auto") return cpu_has_bf16 ? Precision::Bf16 : Precision::Fp32;
  if (name == "bf16") {
    if (!cpu_has_bf16)
      throw ConfigError(key +
                        ": bf16 needs a CPU with avx512_bf16 or amx_bf16 (neither is among "
                        "the flags of /proc/cpuinfo here); use fp32, or auto to take bf16 "
                        "only where the CPU has it");
    return Precision::Bf16;
  }
  throw ConfigError(key + ": '" + name + "' is not fp32, bf16 or auto");
}

const char* precisionName(Precision precision) {
  return precision == Precision::Bf16 ? "bf16" : "fp32";
}

}  // namespace ssosil_learning
