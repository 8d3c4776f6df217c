#pragma once

#include <array>
#include <string>

namespace ssosil_sim {
namespace pin_pad {

// Grid world: 14 rows x 16 columns with a wall border; the image is 16x16 with one pixel
// per cell, rows 14-15 being a status bar of the pads pressed so far.
constexpr int ROWS = 14;
constexpr int COLS = 16;
constexpr int IMAGE_SIZE = 16;
constexpr int NUM_PADS = 6;
constexpr int NUM_COLOURS = 6;
constexpr int NUM_TASKS = NUM_PADS * (NUM_PADS - 1);  // ordered pairs of distinct pads

enum Move { NOOP = 0, UP = 1, DOWN = 2, LEFT = 3, RIGHT = 4, NUM_MOVES = 5 };

// A pad is a rectangle of cells [row0, row1] x [col0, col1] (inclusive).
struct Pad {
  int row0, row1, col0, col1;
};

// Six-pad layout: four corners (3x3) and the middles of the left and right walls (3 wide,
// 4 tall). Pad index order: 0 top-left, 1 top-right, 2 middle-left, 3 middle-right,
// 4 bottom-left, 5 bottom-right.
const std::array<Pad, NUM_PADS>& pads();

// Index of the pad covering (row, col), or -1.
int padAt(int row, int col);
bool isWall(int row, int col);

// Task id t in [0, 30) <-> ordered pair (first, second) of distinct pads.
int taskFirstPad(int task_id);
int taskSecondPad(int task_id);
int taskId(int first_pad, int second_pad);
std::string padName(int pad);  // "top-left", ...

}  // namespace pin_pad
}  // namespace ssosil_sim
