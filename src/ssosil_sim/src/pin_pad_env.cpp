#include "ssosil_sim/pin_pad_env.h"

#include <random>
#include <string>
#include <utility>

#include "detail/seeded_random.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

using pin_pad::COLS;
using pin_pad::IMAGE_SIZE;
using pin_pad::NUM_COLOURS;
using pin_pad::NUM_MOVES;
using pin_pad::NUM_PADS;
using pin_pad::ROWS;

namespace {

// Row/column offsets of the moves, indexed by pin_pad::Move.
constexpr int MOVE_DROW[NUM_MOVES] = {0, -1, 1, 0, 0};
constexpr int MOVE_DCOL[NUM_MOVES] = {0, 0, 0, -1, 1};

void fill(Image& image, int row, int col0, int col1, const PinPadEnv::Rgb& rgb) {
  for (int c = col0; c <= col1; ++c) {
    std::uint8_t* px = &image.rgb[3 * (row * image.width + c)];
    px[0] = rgb[0];
    px[1] = rgb[1];
    px[2] = rgb[2];
  }
}

}  // namespace

PinPadEnv::PinPadEnv(const EnvConfig& config) : max_steps_(config.pinpad_max_steps) {
  if (max_steps_ < 1) {
    throw ConfigError("pinpad_max_steps must be >= 1 (got " + std::to_string(max_steps_) + ")");
  }
  for (int p = 0; p < NUM_PADS; ++p) pad_colour_[p] = p;
  image_.width = IMAGE_SIZE;
  image_.height = IMAGE_SIZE;
  image_.rgb.assign(3 * IMAGE_SIZE * IMAGE_SIZE, 0);
}

const std::array<PinPadEnv::Rgb, NUM_COLOURS>& PinPadEnv::palette() {
  static const std::array<Rgb, NUM_COLOURS> colours = {{
      {255, 0, 0},    // red
      {0, 200, 0},    // green
      {0, 64, 255},   // blue (lifted off pure blue so it stands out from the black floor)
      {255, 255, 0},  // yellow
      {255, 0, 255},  // magenta
      {0, 255, 255}   // cyan
  }};
  return colours;
}

std::string PinPadEnv::taskName(int task_id) const {
  // taskFirstPad throws UnknownTaskError for a bad id.
  const int first = pin_pad::taskFirstPad(task_id);
  return pin_pad::padName(first) + " then " + pin_pad::padName(pin_pad::taskSecondPad(task_id));
}

void PinPadEnv::reset(int task_id, std::uint32_t seed) {
  // Validate before touching anything so a bad id leaves the episode as it was.
  const int first = pin_pad::taskFirstPad(task_id);
  const int second = pin_pad::taskSecondPad(task_id);

  // Draws use detail::uniformInt rather than std::shuffle/uniform_int_distribution, whose
  // algorithms are implementation-defined, so episodes replay across standard libraries.
  std::mt19937 rng(seed);
  // Fisher-Yates shuffle of the colours over the pads.
  for (int p = 0; p < NUM_PADS; ++p) pad_colour_[p] = p;
  for (int i = NUM_PADS - 1; i > 0; --i) {
    std::swap(pad_colour_[i], pad_colour_[detail::uniformInt(rng, i + 1)]);
  }

  // Start on a free floor cell so that every pad press is an explicit entry.
  int free_cells[ROWS * COLS];
  int num_free = 0;
  for (int r = 0; r < ROWS; ++r) {
    for (int c = 0; c < COLS; ++c) {
      if (!pin_pad::isWall(r, c) && pin_pad::padAt(r, c) < 0) free_cells[num_free++] = r * COLS + c;
    }
  }
  const int start = free_cells[detail::uniformInt(rng, num_free)];

  task_id_ = task_id;
  seed_ = seed;
  first_pad_ = first;
  second_pad_ = second;
  step_ = 0;
  row_ = start / COLS;
  col_ = start % COLS;
  pads_pressed_.clear();
  first_entered_ = -1;
  second_entered_ = -1;
  done_ = false;
  success_ = false;
  image_dirty_ = true;
}

ActionCheck PinPadEnv::step(const Action& action) {
  if (done_ || action.type != ActionType::Discrete || action.discrete < 0 ||
      action.discrete >= NUM_MOVES) {
    return ActionCheck::Rejected;
  }
  const int old_pad = pin_pad::padAt(row_, col_);
  const int new_row = row_ + MOVE_DROW[action.discrete];
  const int new_col = col_ + MOVE_DCOL[action.discrete];
  if (!pin_pad::isWall(new_row, new_col)) {
    row_ = new_row;
    col_ = new_col;
  }
  ++step_;

  const int new_pad = pin_pad::padAt(row_, col_);
  if (new_pad >= 0 && new_pad != old_pad) {
    pads_pressed_.push_back(new_pad);
    if (first_entered_ < 0) {
      first_entered_ = new_pad;
    } else if (new_pad != first_entered_) {
      second_entered_ = new_pad;
      done_ = true;
      success_ = first_entered_ == first_pad_ && second_entered_ == second_pad_;
    }
  }
  if (step_ >= max_steps_) done_ = true;
  image_dirty_ = true;
  return ActionCheck::Applied;
}

const Image& PinPadEnv::image() {
  if (image_dirty_) render();
  return image_;
}

void PinPadEnv::render() {
  const auto& colours = palette();
  for (int r = 0; r < ROWS; ++r) {
    for (int c = 0; c < COLS; ++c) {
      const int pad = pin_pad::padAt(r, c);
      const Rgb& rgb = pin_pad::isWall(r, c) ? WALL_RGB
                       : pad >= 0            ? colours[pad_colour_[pad]]
                                             : FLOOR_RGB;
      fill(image_, r, c, c, rgb);
    }
  }
  if (task_id_ >= 0) fill(image_, row_, col_, col_, AGENT_RGB);

  // Status bar: left half the first pad entered, right half the second distinct one.
  const Rgb& left = first_entered_ >= 0 ? colours[pad_colour_[first_entered_]] : FLOOR_RGB;
  const Rgb& right = second_entered_ >= 0 ? colours[pad_colour_[second_entered_]] : FLOOR_RGB;
  for (int r = ROWS; r < IMAGE_SIZE; ++r) {
    fill(image_, r, 0, IMAGE_SIZE / 2 - 1, left);
    fill(image_, r, IMAGE_SIZE / 2, IMAGE_SIZE - 1, right);
  }
  image_dirty_ = false;
}

EnvState PinPadEnv::state() const {
  EnvState s;
  s.task_id = task_id_;
  s.seed = seed_;
  s.step = step_;
  s.agent_position.x = col_;
  s.agent_position.y = row_;
  const auto& all = pin_pad::pads();
  s.object_positions.resize(NUM_PADS);
  s.object_ids.resize(NUM_PADS);
  for (int p = 0; p < NUM_PADS; ++p) {
    s.object_positions[p].x = 0.5 * (all[p].col0 + all[p].col1);
    s.object_positions[p].y = 0.5 * (all[p].row0 + all[p].row1);
    s.object_ids[p] = pad_colour_[p];
  }
  s.pads_pressed = pads_pressed_;
  s.done = done_;
  s.success = success_;
  return s;
}

}  // namespace ssosil_sim
