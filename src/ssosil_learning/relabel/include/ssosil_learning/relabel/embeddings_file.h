#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"

namespace ssosil_learning {

// Writes an embeddings file: row,episode,file,split,label,true_task,z_0..z_{dim-1}. `split`
// and `label` (the labelled task, -1 otherwise) come from `labels` when given ("labelled",
// "unlabelled", "validation", "held_out", "unused"); `true_task` is evaluation only, given by the
// caller (-1 when unknown or `true_tasks` is empty). scripts/plot_tsne.py reads these files. Throws
// LearningError.
void writeEmbeddingsCsv(const std::string& path, const DemoDataset& dataset,
                        const std::vector<std::size_t>& episodes, const std::vector<float>& z,
                        int dim, const LabelSet* labels, const std::vector<int>& true_tasks);

}  // namespace ssosil_learning
