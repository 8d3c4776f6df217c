#pragma once

#include <functional>
#include <string>

#include "ssosil_learning/data/labels.h"

namespace ssosil_learning {

class DemoDataset;

// The labels file of a learner run (train.launch): the one the user named, else
// <run_dir>/labels.yaml, made by worker 0 from `split` (the act of labelling: the split reads
// the bags' true tasks; a scene env's tasks are named as its bags name them) unless a
// resumed run made it before. The other workers of a data-parallel run wait up to
// `timeout_s` for worker 0's file.
struct RunLabels {
  std::string given;
  std::string run_dir;
  SplitOptions split;
  int rank = 0;
  double timeout_s = 60.0;
};
constexpr const char* RUN_LABELS_FILE = "labels.yaml";

// The path to train on. `stopped()` ends a wait early; `log` gets the split's summary.
// Throws ConfigError when worker 0's file does not come, DataError when the split fails.
std::string runLabelsFile(const RunLabels& r, const DemoDataset& dataset,
                          const std::function<bool()>& stopped,
                          const std::function<void(const std::string&)>& log);

}  // namespace ssosil_learning
