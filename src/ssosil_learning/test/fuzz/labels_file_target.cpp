#include <stdexcept>
#include <string>

#include <ssosil_testing/fuzz.h>

#include "fuzz_targets.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace fuzz {
namespace {

bool sameDemos(const std::vector<LabelledDemo>& a, const std::vector<LabelledDemo>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].file != b[i].file || a[i].task_id != b[i].task_id) return false;
  return true;
}

}  // namespace

int labelsFile(const std::uint8_t* data, std::size_t size) {
  static const std::string path = ssosil_testing::fuzzInputPath(".labels.yaml");
  static const std::string saved = ssosil_testing::fuzzInputPath(".saved.labels.yaml");
  ssosil_testing::writeFuzzInput(path, data, size);
  LabelSet labels;
  try {
    labels = LabelSet::load(path);
  } catch (const DataError&) {
    return 0;
  }
  labels.save(saved);
  const LabelSet again = LabelSet::load(saved);
  if (again.env != labels.env || again.dataset_fingerprint != labels.dataset_fingerprint ||
      again.seed != labels.seed || again.labelled_fraction != labels.labelled_fraction ||
      again.held_out_tasks != labels.held_out_tasks || again.task_names != labels.task_names ||
      !sameDemos(again.labelled, labels.labelled) || again.unlabelled != labels.unlabelled ||
      !sameDemos(again.validation, labels.validation) ||
      !sameDemos(again.held_out, labels.held_out) ||
      again.trainingDigest() != labels.trainingDigest())
    throw std::logic_error("labels file: saved and loaded again, the labels changed");
  return 0;
}

}  // namespace fuzz
}  // namespace ssosil_learning

SSOSIL_FUZZ_ENTRY(ssosil_learning::fuzz::labelsFile)
