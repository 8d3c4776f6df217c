#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ssosil_learning {

class DemoDataset;

struct LabelledDemo {
  std::string file;
  int task_id = -1;
};

// The labels file (YAML) of a dataset: which demos are labelled and with which task, which
// are unlabelled, and the validation and held-out demos kept for evaluation.
//
//   env: pointmass
//   dataset_fingerprint: ...
//   seed: 0
//   labelled_fraction: 0.15
//   held_out_tasks: [9]
//   labelled:   [{file: a.bag, task: 3}, ...]   # training, labelled
//   unlabelled: [b.bag, ...]                    # training, no task
//   validation: [{file: c.bag, task: 3}, ...]   # held-in tasks, never trained on
//   held_out:   [{file: d.bag, task: 9}, ...]   # held-out tasks, never trained on
//
// Tasks may be named instead (`task: reach_red`, `held_out_tasks: [reach_blue]`): with a
// `tasks: [reach_blue, reach_red]` list task i is its i-th name and any other name is
// refused; without one the names, sorted, are the tasks. A name is any text with a
// character other than a digit (all digits is an id). Two names that differ only by case,
// spaces or underscores ("Red cube", "red_cube") are refused as one task spelt two ways.
struct LabelSet {
  std::string env;
  std::string dataset_fingerprint;
  std::uint32_t seed = 0;
  double labelled_fraction = 1.0;
  std::vector<int> held_out_tasks;
  std::vector<std::string> task_names;  // task i's name; empty: tasks are ids only
  std::vector<LabelledDemo> labelled;
  std::vector<std::string> unlabelled;
  std::vector<LabelledDemo> validation;
  std::vector<LabelledDemo> held_out;

  // Throws DataError naming the file and problem (an unknown key is named too).
  static LabelSet load(const std::string& path);
  // Hash of the labels as training sees them (labelled files and tasks, unlabelled files).
  std::string trainingDigest() const;
  // Atomic write (`path`.tmp, then rename); tasks by name when task_names is set. Throws
  // DataError.
  void save(const std::string& path) const;
  // Its name, or its id as text when it has none ("3").
  std::string taskName(int task_id) const;
  // "task 3", or "task 3 (reach_red)" when it has a name: for messages.
  std::string taskText(int task_id) const;
  // Every named file exists in the dataset and is named once, in one section; tasks in
  // [0, num_tasks); env matches the dataset's when set; labelled and validation demos have
  // no held-out task and held_out demos only held-out ones; at least one training (not
  // held-out) task has two labelled demos, so a labelled pair exists. A training task with
  // fewer (unpairedTasks) is allowed: a few labels chosen without knowing the tasks miss
  // some; such a task trains no labelled pair, its demos are learnt as unlabelled ones
  // (relabelling pairs them). Demos of the dataset that the file does not name are allowed
  // (they are simply not used). The fingerprint is not compared: the caller decides whether
  // a changed dataset is an error. Throws DataError naming the file or task.
  void validate(const DemoDataset& dataset, int num_tasks) const;
  // The training tasks with fewer than two labelled demos (no labelled pair), in id order.
  std::vector<int> unpairedTasks(int num_tasks) const;
  // "task 3 (1 labelled), task 7 (0 labelled)": unpairedTasks for a warning; empty if none.
  std::string unpairedText(int num_tasks) const;
};

// Number of tasks of an environment: 10 for "pointmass", 30 for "pinpad". Throws DataError
// for any other env.
int numTasksForEnv(const std::string& env);
// The same, 0 for any other env (a scene file's, a test's).
int builtInNumTasks(const std::string& env);

// A task as written: all digits (a sign allowed) is its id, anything else one of `names`
// (its index); nothing for a name not in `names`.
std::optional<int> taskIdOf(const std::string& text, const std::vector<std::string>& names);

// The tasks a labels file trains: with task names, the names (the file's own tasks, whatever
// the env); else numTasksForEnv for pointmass and pinpad, and for any other env (the
// synthetic datasets of the tests) one more than the largest labelled task id.
int numTasksForLabels(const std::string& env, const LabelSet& labels);

struct SplitOptions {
  std::uint32_t seed = 0;
  double labelled_fraction = 1.0;    // of each training task's training demos, in (0, 1]
  double validation_fraction = 0.1;  // of each training task's demos, in [0, 1)
  std::vector<int> held_out_tasks;   // excluded from training entirely

  // Fractions in range; throws ConfigError naming the field. (Held-out task ids are
  // checked by makeSplit, which knows the number of tasks.)
  void validate() const;
};

// Makes a seeded, per-task stratified, episode-level split. `true_tasks[i]` is the task of
// dataset episode i (read through the evaluation-only ground truth: making labels is the
// act of labelling). Deterministic per seed.
//
// Held-out tasks: every demo goes to held_out. Every other task with n demos, shuffled
// (std::mt19937 seeded with (seed, task), so one task's split does not depend on the
// others'): v = round(validation_fraction * n), raised to 1 when the fraction is positive
// and n >= 3, and capped so that 2 demos remain; those go to validation. Of the r = n - v
// left, max(2, round(labelled_fraction * r)) (at most r) are labelled, the rest
// unlabelled. Demos of unknown task (task -1: a bag without episode info or status) are
// unlabelled. Sections are sorted by file name. Throws ConfigError for fractions out of
// range or a held-out task outside [0, num_tasks), DataError when true_tasks does not match
// the dataset or a training task has fewer than 2 demos.
LabelSet makeSplit(const DemoDataset& dataset, const std::vector<int>& true_tasks, int num_tasks,
                   const SplitOptions& options);

}  // namespace ssosil_learning
