#pragma once
// A relabel round's files: their names and the writers relabel() calls (relabel_files.cpp).

#include <cstddef>
#include <string>
#include <vector>

#include "ssosil_learning/relabel/relabeler.h"

namespace ssosil_learning {
namespace detail {

inline constexpr const char* EMBEDDINGS_FILE = "embeddings.csv";
inline constexpr const char* PAIRS_FILE = "pseudo_pairs.csv";
inline constexpr const char* PSEUDO_LABELS_FILE = "pseudo_labels.yaml";
inline constexpr const char* SUMMARY_FILE = "relabel.yaml";

// The files of a complete round, as relabel.yaml lists them.
std::vector<std::string> roundFiles(bool pseudo_labels);

// pseudo_pairs.csv; same_task from `true_tasks` (evaluation only, empty: unknown).
void writePairs(const std::string& path, const DemoDataset& dataset, const PseudoPairs& pp,
                const std::vector<int>& true_tasks);

// relabel.yaml's text.
std::string summaryYaml(const RelabelRequest& req, const RelabelResult& r,
                        const DemoDataset& dataset, const LabelSet& labels, unsigned teacher_seed,
                        std::size_t pool_size);

}  // namespace detail
}  // namespace ssosil_learning
