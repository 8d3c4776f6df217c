#pragma once

#include <string>

namespace ssosil_learning {

// Arithmetic of the model's convolutions and linear layers. Weights, optimizer state and
// losses stay fp32 in both: bf16 has fp32's exponent range, so no loss scaling.
enum class Precision { Fp32, Bf16 };

// Whether this CPU has bf16 dot-product instructions (avx512_bf16 or amx_bf16 among the
// flags of /proc/cpuinfo); without them oneDNN emulates bf16, slower than fp32.
bool cpuHasBf16();

// "fp32", "bf16" or "auto" (bf16 where cpuHasBf16(), else fp32). "bf16" on a CPU without
// the instructions throws ConfigError naming the flags: a run asked for bf16 does not
// silently train in fp32. `key` names the setting in the message.
Precision resolvePrecision(const std::string& name, const std::string& key = "precision",
                           bool cpu_has_bf16 = cpuHasBf16());

const char* precisionName(Precision precision);

}  // namespace ssosil_learning
