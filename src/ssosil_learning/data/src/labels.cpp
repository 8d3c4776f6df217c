#include "ssosil_learning/data/labels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>

#include "double_text.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/fnv_hash.h"

namespace ssosil_learning {
namespace {

using detail::doubleText;

// Uniform in [0, n) from mt19937 by rejection: std::uniform_int_distribution and
// std::shuffle differ between standard libraries, these do not, so a split made on one
// machine is remade on any other.
std::uint32_t uniformBelow(std::mt19937& rng, std::uint32_t n) {
  const std::uint32_t limit = static_cast<std::uint32_t>((0x100000000ULL / n) * n - 1);
  std::uint32_t x;
  do {
    x = static_cast<std::uint32_t>(rng());
  } while (x > limit);
  return x % n;
}

template <typename T>
void shuffleSeeded(std::vector<T>& v, std::mt19937& rng) {
  for (std::size_t i = v.size(); i > 1; --i)
    std::swap(v[i - 1], v[uniformBelow(rng, static_cast<std::uint32_t>(i))]);
}

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

int builtInNumTasks(const std::string& env) {
  if (env == "pointmass") return 10;
  if (env == "pinpad") return 30;
  return 0;
}

int numTasksForEnv(const std::string& env) {
  if (const int n = builtInNumTasks(env)) return n;
  throw DataError("unknown env '" + env + "' (expected pointmass or pinpad)");
}

int numTasksForLabels(const std::string& env, const LabelSet& labels) {
  // Named tasks are the file's own (a user's demos, even of a built-in env, labelled on the
  // labelling page); ids are the env's.
  const int known = builtInNumTasks(env);
  if (labels.task_names.empty() && known > 0) return known;
  int num_tasks = static_cast<int>(labels.task_names.size());
  for (const auto& l : labels.labelled) num_tasks = std::max(num_tasks, l.task_id + 1);
  return num_tasks;
}

std::string LabelSet::trainingDigest() const {
  detail::Fnv1a64 h;
  h.addString("ssosil_labels_v1");
  for (const auto& l : labelled) {
    h.addString(l.file);
    h.addValue(static_cast<std::int32_t>(l.task_id));
  }
  h.addString("unlabelled");
  for (const auto& f : unlabelled) h.addString(f);
  return h.hex();
}

std::string LabelSet::taskName(int task_id) const {
  return task_id >= 0 && task_id < static_cast<int>(task_names.size()) ? task_names[task_id]
                                                                       : std::to_string(task_id);
}

std::string LabelSet::taskText(int task_id) const {
  std::string text = "task " + std::to_string(task_id);
  if (task_id >= 0 && task_id < static_cast<int>(task_names.size()))
    text += " (" + task_names[task_id] + ")";
  return text;
}

void LabelSet::validate(const DemoDataset& dataset, int num_tasks) const {
  if (num_tasks <= 0) throw DataError("labels: num_tasks must be positive");
  if (static_cast<int>(task_names.size()) > num_tasks)
    throw DataError("labels: " + std::to_string(task_names.size()) + " task names for an env of " +
                    std::to_string(num_tasks) + " tasks");
  if (!env.empty() && env != dataset.env())
    throw DataError("labels: env '" + env + "' does not match the dataset's '" + dataset.env() +
                    "'");
  for (int t : held_out_tasks)
    if (t < 0 || t >= num_tasks)
      throw DataError("labels: held-out task " + std::to_string(t) + " outside [0, " +
                      std::to_string(num_tasks) + ")");

  std::map<std::string, std::string> section_of;  // file -> the section naming it
  auto claim = [&](const std::string& file, const std::string& section) {
    if (dataset.findEpisode(file) < 0)
      throw DataError(file + ": listed in '" + section + "' but not in the dataset " +
                      dataset.dir());
    const auto ins = section_of.emplace(file, section);
    if (!ins.second) {
      if (ins.first->second == section)
        throw DataError(file + ": listed twice in '" + section + "'");
      throw DataError(file + ": listed in both '" + ins.first->second + "' and '" + section + "'");
    }
  };
  auto checkTask = [&](const LabelledDemo& d, const std::string& section) {
    if (d.task_id < 0 || d.task_id >= num_tasks)
      throw DataError(d.file + ": task " + std::to_string(d.task_id) + " in '" + section +
                      "' outside [0, " + std::to_string(num_tasks) + ")");
    const bool held = contains(held_out_tasks, d.task_id);
    if (section == "held_out" && !held)
      throw DataError(d.file + ": in 'held_out' with " + taskText(d.task_id) +
                      ", which is not a held-out task");
    if (section != "held_out" && held)
      throw DataError(d.file + ": in '" + section + "' with held-out " + taskText(d.task_id));
  };

  for (const LabelledDemo& d : labelled) {
    claim(d.file, "labelled");
    checkTask(d, "labelled");
  }
  for (const std::string& f : unlabelled) claim(f, "unlabelled");
  for (const LabelledDemo& d : validation) {
    claim(d.file, "validation");
    checkTask(d, "validation");
  }
  for (const LabelledDemo& d : held_out) {
    claim(d.file, "held_out");
    checkTask(d, "held_out");
  }
  // A file that holds every task out (for evaluation only) has no training task to pair.
  std::size_t training = 0;
  for (int t = 0; t < num_tasks; ++t) training += !contains(held_out_tasks, t);
  if (training > 0 && unpairedTasks(num_tasks).size() == training)
    throw DataError(
        "labels: no training task has 2 labelled demos, so there is no labelled "
        "pair to train on (" +
        unpairedText(num_tasks) + "; label a second demo of a task)");
}

std::vector<int> LabelSet::unpairedTasks(int num_tasks) const {
  std::vector<int> per_task(std::max(num_tasks, 0), 0);
  for (const LabelledDemo& d : labelled)
    if (d.task_id >= 0 && d.task_id < num_tasks) ++per_task[d.task_id];
  std::vector<int> out;
  for (int t = 0; t < num_tasks; ++t)
    if (!contains(held_out_tasks, t) && per_task[t] < 2) out.push_back(t);
  return out;
}

std::string LabelSet::unpairedText(int num_tasks) const {
  std::map<int, int> per_task;
  for (const LabelledDemo& d : labelled) ++per_task[d.task_id];
  std::string text;
  for (int t : unpairedTasks(num_tasks))
    text += (text.empty() ? "" : ", ") + taskText(t) + " (" + std::to_string(per_task[t]) +
            " labelled)";
  return text;
}

void SplitOptions::validate() const {
  if (!(labelled_fraction > 0.0 && labelled_fraction <= 1.0))
    throw ConfigError("labelled_fraction " + doubleText(labelled_fraction) + " outside (0, 1]");
  if (!(validation_fraction >= 0.0 && validation_fraction < 1.0))
    throw ConfigError("validation_fraction " + doubleText(validation_fraction) + " outside [0, 1)");
}

LabelSet makeSplit(const DemoDataset& dataset, const std::vector<int>& true_tasks, int num_tasks,
                   const SplitOptions& options) {
  options.validate();
  if (num_tasks <= 0) throw ConfigError("num_tasks must be positive");
  for (int t : options.held_out_tasks)
    if (t < 0 || t >= num_tasks)
      throw ConfigError("held_out_tasks: task " + std::to_string(t) + " outside [0, " +
                        std::to_string(num_tasks) + ")");
  if (true_tasks.size() != dataset.numEpisodes())
    throw DataError("makeSplit: " + std::to_string(true_tasks.size()) + " tasks for " +
                    std::to_string(dataset.numEpisodes()) + " episodes");

  std::vector<std::vector<std::size_t>> by_task(num_tasks);
  std::vector<std::size_t> task_unknown;  // bags without episode info or status
  for (std::size_t i = 0; i < true_tasks.size(); ++i) {
    const int t = true_tasks[i];
    if (t == -1) {
      task_unknown.push_back(i);
      continue;
    }
    if (t < 0 || t >= num_tasks)
      throw DataError(dataset.episode(i).file + ": task " + std::to_string(t) + " outside [0, " +
                      std::to_string(num_tasks) + ")");
    by_task[t].push_back(i);
  }

  LabelSet ls;
  ls.env = dataset.env();
  ls.dataset_fingerprint = dataset.fingerprint();
  ls.seed = options.seed;
  ls.labelled_fraction = options.labelled_fraction;
  ls.held_out_tasks = options.held_out_tasks;
  std::sort(ls.held_out_tasks.begin(), ls.held_out_tasks.end());
  ls.held_out_tasks.erase(std::unique(ls.held_out_tasks.begin(), ls.held_out_tasks.end()),
                          ls.held_out_tasks.end());

  for (int t = 0; t < num_tasks; ++t) {
    std::vector<std::size_t>& demos = by_task[t];
    auto labelled = [&](std::size_t i) { return LabelledDemo{dataset.episode(i).file, t}; };
    if (contains(ls.held_out_tasks, t)) {
      for (std::size_t i : demos) ls.held_out.push_back(labelled(i));
      continue;
    }
    const long n = static_cast<long>(demos.size());
    if (n < 2)
      throw DataError("makeSplit: training task " + std::to_string(t) + " has " +
                      std::to_string(n) +
                      " demo(s), needs at least 2 (hold it out or record more)");
    std::seed_seq seq{options.seed, static_cast<std::uint32_t>(t)};
    std::mt19937 rng(seq);
    shuffleSeeded(demos, rng);

    long n_val = std::lround(options.validation_fraction * n);
    if (options.validation_fraction > 0.0 && n >= 3) n_val = std::max(n_val, 1L);
    n_val = std::min(n_val, n - 2);  // keep a labelled pair
    const long rest = n - n_val;
    const long n_lab = std::min(rest, std::max(2L, std::lround(options.labelled_fraction * rest)));
    for (long k = 0; k < n; ++k) {
      const std::size_t i = demos[k];
      if (k < n_val)
        ls.validation.push_back(labelled(i));
      else if (k < n_val + n_lab)
        ls.labelled.push_back(labelled(i));
      else
        ls.unlabelled.push_back(dataset.episode(i).file);
    }
  }

  // A demo of unknown task cannot be labelled or held out: it is unlabelled training data.
  for (std::size_t i : task_unknown) ls.unlabelled.push_back(dataset.episode(i).file);

  auto byFile = [](const LabelledDemo& a, const LabelledDemo& b) { return a.file < b.file; };
  std::sort(ls.labelled.begin(), ls.labelled.end(), byFile);
  std::sort(ls.validation.begin(), ls.validation.end(), byFile);
  std::sort(ls.held_out.begin(), ls.held_out.end(), byFile);
  std::sort(ls.unlabelled.begin(), ls.unlabelled.end());
  return ls;
}

}  // namespace ssosil_learning
