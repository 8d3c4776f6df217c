#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ssosil_learning {

// Which unlabelled demos a user should label next: demos that cover the embedding's variety,
// so that a few labels reach many tasks; "random" is the baseline they are measured against
// (docs/active_labels.md).
//   "clusters":  k-means of the unlabelled demos into as many clusters as demos wanted; from
//                each, the demo nearest its centre (largest cluster first);
//   "farthest":  k-center greedy: each time the demo farthest from every labelled or
//                already proposed one (without labels, the first is the demo nearest the
//                mean);
//   "random":    a seeded uniform choice, the baseline the others are measured against.
constexpr const char* PROPOSAL_STRATEGY_NAMES = "'clusters', 'farthest' or 'random'";
bool isProposalStrategy(const std::string& strategy);

struct ProposalRequest {
  std::string strategy = "clusters";
  std::size_t count = 0;  // demos to propose, >= 1
  std::uint32_t seed = 0;
};

// Rows of `embeddings` ([N x dim], row-major) to label next, best first. `row_tasks[i]` is
// row i's task when it is labelled, -1 when not; only unlabelled rows are proposed.
// Throws ConfigError for an unknown strategy, a count of 0 or more than the unlabelled rows,
// or sizes that do not match.
std::vector<std::size_t> proposeDemos(const std::vector<float>& embeddings, int dim,
                                      const std::vector<int>& row_tasks,
                                      const ProposalRequest& request);

}  // namespace ssosil_learning
