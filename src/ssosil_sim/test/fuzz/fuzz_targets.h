#pragma once
// The fuzz targets of ssosil_sim (see ssosil_testing/fuzz.h).

#include <cstddef>
#include <cstdint>

namespace ssosil_sim {
namespace fuzz {

// An episode of either env driven by arbitrary ssosil_msgs/Action messages (any type,
// observation number, number of values, NaN, infinities, indices): a message the sim cannot
// read says why; a rejected action leaves the episode where it was, an applied or clamped one
// advances it by one step, and the state stays finite.
int actionMessages(const std::uint8_t* data, std::size_t size);
// Makes both envs (once; the target reuses them).
void makeEnvs();

}  // namespace fuzz
}  // namespace ssosil_sim
