#include "experts/pin_pad_expert.h"

#include <array>
#include <cmath>

#include "detail/seeded_random.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {

using pin_pad::COLS;
using pin_pad::NUM_MOVES;
using pin_pad::NUM_TASKS;
using pin_pad::ROWS;

namespace {

constexpr int MOVE_DROW[NUM_MOVES] = {0, -1, 1, 0, 0};
constexpr int MOVE_DCOL[NUM_MOVES] = {0, 0, 0, -1, 1};
constexpr int NUM_CELLS = ROWS * COLS;

// Breadth-first distances (in steps) from the nearest goal cell over passable cells;
// -1 where unreachable. The grid is tiny (224 cells), so recomputing per act() is cheap
// and keeps the expert stateless apart from its tie-break generator.
template <typename IsGoal, typename IsPassable>
std::array<int, NUM_CELLS> distances(IsGoal is_goal, IsPassable is_passable) {
  std::array<int, NUM_CELLS> dist;
  dist.fill(-1);
  std::array<int, NUM_CELLS> queue;
  int head = 0;
  int tail = 0;
  for (int r = 0; r < ROWS; ++r) {
    for (int c = 0; c < COLS; ++c) {
      if (is_passable(r, c) && is_goal(r, c)) {
        dist[r * COLS + c] = 0;
        queue[tail++] = r * COLS + c;
      }
    }
  }
  while (head < tail) {
    const int cell = queue[head++];
    const int r = cell / COLS;
    const int c = cell % COLS;
    for (int m = 1; m < NUM_MOVES; ++m) {
      const int nr = r + MOVE_DROW[m];
      const int nc = c + MOVE_DCOL[m];
      if (nr < 0 || nr >= ROWS || nc < 0 || nc >= COLS) continue;
      const int next = nr * COLS + nc;
      if (dist[next] >= 0 || !is_passable(nr, nc)) continue;
      dist[next] = dist[cell] + 1;
      queue[tail++] = next;
    }
  }
  return dist;
}

}  // namespace

PinPadExpert::PinPadExpert() : rng_(0) {}

void PinPadExpert::reset(std::uint32_t seed) { rng_.seed(seed); }

Action PinPadExpert::act(const EnvState& state) {
  const Action noop = Action::makeDiscrete(pin_pad::NOOP);
  if (state.done || state.task_id < 0 || state.task_id >= NUM_TASKS) return noop;
  const int row = static_cast<int>(std::lround(state.agent_position.y));
  const int col = static_cast<int>(std::lround(state.agent_position.x));
  if (pin_pad::isWall(row, col)) return noop;

  const int first = pin_pad::taskFirstPad(state.task_id);
  const int second = pin_pad::taskSecondPad(state.task_id);
  // Head for the second pad once the first has been entered first; otherwise (nothing
  // pressed yet, or the episode already went wrong) keep heading for the first.
  const bool first_done = !state.pads_pressed.empty() && state.pads_pressed.front() == first;
  const int target = first_done ? second : first;
  const int current_pad = pin_pad::padAt(row, col);

  // Standing on the target without having entered it (not a start the env produces):
  // step off onto plain floor first, since only an entry counts as a press.
  const bool leave = current_pad == target;
  auto is_goal = [&](int r, int c) {
    const int pad = pin_pad::padAt(r, c);
    return leave ? pad < 0 : pad == target;
  };
  auto is_passable = [&](int r, int c) {
    if (pin_pad::isWall(r, c)) return false;
    const int pad = pin_pad::padAt(r, c);
    return pad < 0 || pad == target || pad == current_pad;
  };
  const std::array<int, NUM_CELLS> dist = distances(is_goal, is_passable);
  const int here = dist[row * COLS + col];
  if (here <= 0) return noop;  // unreachable (cannot happen on this layout) or already there

  int candidates[NUM_MOVES];
  int num_candidates = 0;
  for (int m = 1; m < NUM_MOVES; ++m) {
    const int nr = row + MOVE_DROW[m];
    const int nc = col + MOVE_DCOL[m];
    if (pin_pad::isWall(nr, nc)) continue;
    if (dist[nr * COLS + nc] == here - 1) candidates[num_candidates++] = m;
  }
  if (num_candidates == 0) return noop;
  // detail::uniformInt rather than std::uniform_int_distribution keeps demos identical
  // across standard libraries; a forced move consumes no random number.
  const int pick = num_candidates == 1 ? 0 : detail::uniformInt(rng_, num_candidates);
  return Action::makeDiscrete(candidates[pick]);
}

std::unique_ptr<Expert> makePinPadExpert() { return std::make_unique<PinPadExpert>(); }

}  // namespace ssosil_sim
