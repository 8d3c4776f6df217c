#include <gtest/gtest.h>

#include <cmath>

#include "ssosil_learning/model/hue_rotation.h"
#include "ssosil_learning/util/errors.h"

using namespace ssosil_learning;

namespace {

// [rows, 3 * k, 2, 2] frames: pixel 0 red, 1 grey, 2 white, 3 a muddy yellow.
torch::Tensor testFrames(int rows, int k) {
  const float px[4][3] = {
      {0.9f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, {1.f, 1.f, 1.f}, {0.7f, 0.6f, 0.2f}};
  auto f = torch::zeros({rows, 3 * k, 2, 2});
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < k; ++j)
      for (int p = 0; p < 4; ++p)
        for (int c = 0; c < 3; ++c) f[r][3 * j + c][p / 2][p % 2] = px[p][c];
  return f;
}

}  // namespace

TEST(HueRotation, ZeroLeavesFramesAndGreysStay) {
  const auto f = testFrames(2, 2);
  EXPECT_TRUE(torch::allclose(rotateHue(f, torch::zeros({2})), f, 0, 1e-6));
  const auto r = rotateHue(f, torch::tensor({1.0f, 4.0f}));
  // Grey and white pixels do not move whatever the angle.
  EXPECT_TRUE(torch::allclose(r.select(3, 1).select(2, 0), f.select(3, 1).select(2, 0), 0, 1e-5));
  EXPECT_TRUE(torch::allclose(r.select(3, 0).select(2, 1), f.select(3, 0).select(2, 1), 0, 1e-5));
  // Colours do.
  EXPECT_GT((r - f).abs().max().item<float>(), 0.1f);
}

TEST(HueRotation, AThirdTurnSendsRedToGreenInEveryStackedFrame) {
  const auto f = testFrames(1, 2);
  const auto r = rotateHue(f, torch::tensor({static_cast<float>(2 * M_PI / 3)}));
  for (int j = 0; j < 2; ++j) {  // both frames of the stack alike
    EXPECT_NEAR(r[0][3 * j + 0][0][0].item<float>(), 0.1f, 1e-5);
    EXPECT_NEAR(r[0][3 * j + 1][0][0].item<float>(), 0.9f, 1e-5);
    EXPECT_NEAR(r[0][3 * j + 2][0][0].item<float>(), 0.1f, 1e-5);
  }
  // Three third turns are the identity; every value stays in [0, 1].
  auto back = f;
  for (int i = 0; i < 3; ++i)
    back = rotateHue(back, torch::tensor({static_cast<float>(2 * M_PI / 3)}));
  EXPECT_TRUE(torch::allclose(back, f, 0, 1e-5));
  const auto any = rotateHue(f, torch::tensor({0.7f}));
  EXPECT_GE(any.min().item<float>(), 0.0f);
  EXPECT_LE(any.max().item<float>(), 1.0f);
}

TEST(HueRotation, RowsTurnByTheirOwnAngles) {
  const auto f = testFrames(3, 1);
  const auto angles = torch::tensor({0.0f, 2.0f, 0.0f});
  const auto r = rotateHue(f, angles);
  EXPECT_TRUE(torch::allclose(r[0], f[0], 0, 1e-6));
  EXPECT_TRUE(torch::allclose(r[2], f[2], 0, 1e-6));
  EXPECT_TRUE(
      torch::allclose(r[1], rotateHue(f.slice(0, 1, 2), torch::tensor({2.0f}))[0], 0, 1e-6));
  EXPECT_FALSE(torch::allclose(r[1], f[1], 0, 1e-3));
}

TEST(HueRotation, BadShapesAreRefused) {
  EXPECT_THROW(rotateHue(torch::zeros({2, 4, 2, 2}), torch::zeros({2})), LearningError);
  EXPECT_THROW(rotateHue(torch::zeros({2, 3, 2, 2}), torch::zeros({3})), LearningError);
  EXPECT_THROW(rotateHue(torch::zeros({3, 2, 2}), torch::zeros({3})), LearningError);
}

TEST(HueRotation, AnglesAreSeededAndTheShareHolds) {
  std::mt19937 a(7), b(7);
  EXPECT_EQ(drawHueAngles(50, 0.5, a), drawHueAngles(50, 0.5, b));
  std::mt19937 rng(1);
  for (float x : drawHueAngles(20, 0.0, rng)) EXPECT_EQ(x, 0.0f);
  int turned = 0;
  for (float x : drawHueAngles(2000, 0.5, rng)) {
    EXPECT_GE(x, 0.0f);
    EXPECT_LT(x, static_cast<float>(2 * M_PI) + 1e-6f);
    turned += x != 0.0f;
  }
  EXPECT_NEAR(turned, 1000, 120);  // about half of them
  for (float x : drawHueAngles(20, 1.0, rng)) EXPECT_NE(x, 0.0f);
}
