#include "ssosil_sim/pin_pad_layout.h"

#include <string>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace pin_pad {

namespace {

// Ordered pairs (first, second) of distinct pads: t = first * 5 + r, where r skips `first`
// so that every ordered pair gets exactly one id in [0, 30).
constexpr int SECONDS_PER_FIRST = NUM_PADS - 1;

void checkTask(int task_id) {
  if (task_id < 0 || task_id >= NUM_TASKS) {
    throw UnknownTaskError("pinpad: unknown task id " + std::to_string(task_id) +
                           " (valid ids are 0.." + std::to_string(NUM_TASKS - 1) + ")");
  }
}

}  // namespace

const std::array<Pad, NUM_PADS>& pads() {
  // {row0, row1, col0, col1}, inclusive; index order as documented in the header.
  static const std::array<Pad, NUM_PADS> layout = {{
      {1, 3, 1, 3},     // top-left
      {1, 3, 12, 14},   // top-right
      {5, 8, 1, 3},     // middle-left
      {5, 8, 12, 14},   // middle-right
      {10, 12, 1, 3},   // bottom-left
      {10, 12, 12, 14}  // bottom-right
  }};
  return layout;
}

int padAt(int row, int col) {
  const auto& all = pads();
  for (int p = 0; p < NUM_PADS; ++p) {
    const Pad& pad = all[p];
    if (row >= pad.row0 && row <= pad.row1 && col >= pad.col0 && col <= pad.col1) return p;
  }
  return -1;
}

bool isWall(int row, int col) {
  // Anything outside the grid counts as wall, so movement code needs no bounds check.
  return row <= 0 || row >= ROWS - 1 || col <= 0 || col >= COLS - 1;
}

int taskFirstPad(int task_id) {
  checkTask(task_id);
  return task_id / SECONDS_PER_FIRST;
}

int taskSecondPad(int task_id) {
  checkTask(task_id);
  const int first = task_id / SECONDS_PER_FIRST;
  const int r = task_id % SECONDS_PER_FIRST;
  return r < first ? r : r + 1;
}

int taskId(int first_pad, int second_pad) {
  if (first_pad < 0 || first_pad >= NUM_PADS || second_pad < 0 || second_pad >= NUM_PADS ||
      first_pad == second_pad) {
    throw UnknownTaskError("pinpad: no task for pads (" + std::to_string(first_pad) + ", " +
                           std::to_string(second_pad) + "); pads are 0.." +
                           std::to_string(NUM_PADS - 1) + " and must differ");
  }
  const int r = second_pad < first_pad ? second_pad : second_pad - 1;
  return first_pad * SECONDS_PER_FIRST + r;
}

std::string padName(int pad) {
  static const char* const names[NUM_PADS] = {"top-left",     "top-right",   "middle-left",
                                              "middle-right", "bottom-left", "bottom-right"};
  if (pad < 0 || pad >= NUM_PADS) {
    throw SimError("pinpad: unknown pad index " + std::to_string(pad) + " (valid indices are 0.." +
                   std::to_string(NUM_PADS - 1) + ")");
  }
  return names[pad];
}

}  // namespace pin_pad
}  // namespace ssosil_sim
