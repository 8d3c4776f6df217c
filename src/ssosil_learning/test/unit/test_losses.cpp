#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "ssosil_learning/model/imitation_loss.h"
#include "ssosil_learning/model/info_nce.h"

using namespace ssosil_learning;

namespace {

// Straight from the definition, one (anchor, positive) at a time.
double referenceInfoNce(const torch::Tensor& z, const std::vector<int64_t>& labels, double tau) {
  const auto zn =
      torch::nn::functional::normalize(z, torch::nn::functional::NormalizeFuncOptions().dim(1));
  const auto s = (torch::matmul(zn, zn.t()) / tau).to(torch::kDouble);
  const auto acc = s.accessor<double, 2>();
  const int n = static_cast<int>(labels.size());
  double sum = 0.0;
  int anchors = 0;
  for (int i = 0; i < n; ++i) {
    double neg = 0.0;
    for (int j = 0; j < n; ++j)
      if (labels[j] != labels[i]) neg += std::exp(acc[i][j]);
    double per = 0.0;
    int pos = 0;
    for (int p = 0; p < n; ++p) {
      if (p == i || labels[p] != labels[i]) continue;
      per += -std::log(std::exp(acc[i][p]) / (std::exp(acc[i][p]) + neg));
      ++pos;
    }
    if (pos > 0) {
      sum += per / pos;
      ++anchors;
    }
  }
  return anchors ? sum / anchors : 0.0;
}

}  // namespace

TEST(InfoNce, MatchesHandComputedValue) {
  // z0 = (1, 0), z1 = (0.6, 0.8), z2 = (0, 1), all unit; tasks [0, 0, 1]; tau = 0.5.
  // Cosines: s01 = 0.6, s02 = 0, s12 = 0.8; divided by tau: 1.2, 0, 1.6.
  // Anchor 0: positive 1, negative 2: -log(e^1.2 / (e^1.2 + e^0)) = log(1 + e^-1.2) = 0.263282
  // Anchor 1: positive 0, negative 2: -log(e^1.2 / (e^1.2 + e^1.6)) = log(1 + e^0.4) = 0.913015
  // Anchor 2: no positive, skipped. Loss = (0.263282 + 0.913015) / 2 = 0.588149.
  const auto z = torch::tensor({1.0f, 0.0f, 0.6f, 0.8f, 0.0f, 1.0f}).view({3, 2});
  const auto labels = torch::tensor({0, 0, 1}, torch::kLong);
  EXPECT_NEAR(infoNce(z, labels, 0.5).item<double>(), 0.588149, 1e-5);
  // Same with tau = 1: (log(1 + e^-0.6) + log(1 + e^0.2)) / 2 = (0.437488 + 0.798139) / 2.
  EXPECT_NEAR(infoNce(z, labels, 1.0).item<double>(), 0.617813, 1e-5);
  // Cosine similarity: scaling an embedding changes nothing.
  EXPECT_NEAR(
      infoNce(z * torch::tensor({3.0f, 0.5f, 2.0f}).view({3, 1}), labels, 0.5).item<double>(),
      0.588149, 1e-5);
}

TEST(InfoNce, SameTaskItemsAreNeverNegatives) {
  // All one task: no negatives, so every term is -log(e^s / e^s) = 0. An unmasked InfoNCE
  // would treat the other two items as negatives and give a positive loss.
  const auto z = torch::randn({3, 4});
  EXPECT_NEAR(infoNce(z, torch::tensor({5, 5, 5}, torch::kLong), 0.1).item<double>(), 0.0, 1e-6);

  // Moving a same-task item (2) does not change anchor 0's term with positive 1.
  torch::manual_seed(0);
  auto a = torch::randn({5, 8});
  const std::vector<int64_t> lab = {0, 0, 0, 1, 2};
  const auto labels = torch::tensor(lab, torch::kLong);
  EXPECT_NEAR(infoNce(a, labels, 0.1).item<double>(), referenceInfoNce(a, lab, 0.1), 1e-4);
  const std::vector<int64_t> lab2 = {0, 1, 0, 1, 2, 2, 1};
  auto b = torch::randn({7, 8});
  EXPECT_NEAR(infoNce(b, torch::tensor(lab2, torch::kLong), 0.2).item<double>(),
              referenceInfoNce(b, lab2, 0.2), 1e-4);
}

TEST(InfoNce, GradientsStayFinite) {
  auto z = torch::randn({4, 3}, torch::requires_grad());
  const auto loss = infoNce(z, torch::tensor({0, 0, 0, 0}, torch::kLong), 0.1) +
                    infoNce(z, torch::tensor({0, 1, 2, 3}, torch::kLong), 0.1);
  loss.backward();
  EXPECT_TRUE(torch::isfinite(z.grad()).all().item<bool>());
}

TEST(InfoNce, SelfSupervisedViews) {
  // v1 = v2 = [(1,0), (0,1)], tau = 1: for every anchor the positive has s = 1 and the two
  // negatives s = 0: -log(e / (e + 2)) = log(1 + 2/e) = 0.551445.
  const auto v = torch::tensor({1.0f, 0.0f, 0.0f, 1.0f}).view({2, 2});
  EXPECT_NEAR(selfSupervisedInfoNce(v, v, 1.0).item<double>(), 0.551445, 1e-5);
}

TEST(ImitationLoss, ContinuousAndDiscrete) {
  const auto out = torch::tensor({0.5f, -0.5f, 0.0f, 1.0f}).view({2, 2});
  const auto target = torch::tensor({0.5f, 0.5f, 0.0f, 2.0f}).view({2, 2});   // 2 clips to 1
  EXPECT_NEAR(imitationLoss(out, target, false).item<double>(), 0.25, 1e-6);  // (0+1+0+0)/4

  const auto logits = torch::tensor({0.0f, 0.0f, 0.0f, 0.0f, 0.0f}).view({1, 5});
  EXPECT_NEAR(imitationLoss(logits, torch::tensor({2}, torch::kLong), true).item<double>(),
              std::log(5.0), 1e-5);
}
