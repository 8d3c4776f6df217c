#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/pin_pad_layout.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

// Sequential goal navigation on a 14x16 grid with six coloured pads (see pin_pad_layout.h).
// The task is an ordered pair of pads (first, second) by position; pad colours and the
// agent's start are drawn per episode from reset()'s seed. The episode ends as soon as two
// distinct pads have been entered (success iff they were first, then second) or after
// pinpad_max_steps steps. Before the first reset() there is no episode: done() is true
// and step() rejects every action.
class PinPadEnv : public Env {
 public:
  using Rgb = std::array<std::uint8_t, 3>;

  // Throws ConfigError if config.pinpad_max_steps < 1.
  explicit PinPadEnv(const EnvConfig& config);

  std::string name() const override { return "pinpad"; }
  int numTasks() const override { return pin_pad::NUM_TASKS; }
  std::string taskName(int task_id) const override;  // "top-left then bottom-right"
  ActionType actionType() const override { return ActionType::Discrete; }
  int actionDim() const override { return pin_pad::NUM_MOVES; }
  int maxSteps() const override { return max_steps_; }
  int imageWidth() const override { return pin_pad::IMAGE_SIZE; }
  int imageHeight() const override { return pin_pad::IMAGE_SIZE; }

  void reset(int task_id, std::uint32_t seed) override;
  ActionCheck step(const Action& action) override;
  const Image& image() override;
  EnvState state() const override;

  // Colour index -> RGB of the six pad colours (red, green, blue, yellow, magenta, cyan).
  static const std::array<Rgb, pin_pad::NUM_COLOURS>& palette();
  static constexpr Rgb FLOOR_RGB = {0, 0, 0};
  static constexpr Rgb WALL_RGB = {128, 128, 128};
  static constexpr Rgb AGENT_RGB = {255, 255, 255};

 private:
  void render();

  int max_steps_;

  // Episode.
  int task_id_ = -1;
  std::uint32_t seed_ = 0;
  int first_pad_ = -1;
  int second_pad_ = -1;
  int step_ = 0;
  int row_ = 0;
  int col_ = 0;
  std::array<int, pin_pad::NUM_PADS> pad_colour_{};  // colour index of each pad
  std::vector<int> pads_pressed_;                    // every entry, in order
  int first_entered_ = -1;                           // first pad entered
  int second_entered_ = -1;                          // next pad entered that differs from it
  bool done_ = true;
  bool success_ = false;

  // The image is rendered lazily, once per step at most.
  Image image_;
  bool image_dirty_ = true;
};

}  // namespace ssosil_sim
