#include "ssosil_learning/data/labels.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/fnv_hash.h"
#include "ssosil_learning/util/utf8.h"

namespace ssosil_learning {
namespace {

const char* const KNOWN_KEYS[] = {"env",      "dataset_fingerprint", "seed",
                                  "tasks",    "labelled_fraction",   "held_out_tasks",
                                  "labelled", "unlabelled",          "validation",
                                  "held_out"};
const char* const TASK_SECTIONS[] = {"labelled", "validation", "held_out"};

// Text saved again as it was read: UTF-8 (yaml-cpp writes other bytes back as U+FFFD) and
// no control characters (YAML folds line breaks, so a CR in a name does not survive).
void checkText(const std::string& text, const std::string& where) {
  if (!isUtf8(text)) throw DataError(where + " is not UTF-8 text");
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw DataError(where + " holds a control character");
}

// A demo's file: a non-empty text (an empty list entry reads as null, which yaml-cpp turns
// into the name "null").
std::string fileName(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar() || node.Scalar().empty()) throw DataError(where + " must be a file name");
  checkText(node.Scalar(), where);
  return node.Scalar();
}

// An id is all digits (a sign allowed); anything else is a task's name.
bool isTaskName(const std::string& text) {
  const std::size_t digits_from = !text.empty() && text[0] == '-' ? 1 : 0;
  const bool id =
      text.size() > digits_from && std::all_of(text.begin() + digits_from, text.end(),
                                               [](char c) { return c >= '0' && c <= '9'; });
  return !text.empty() && !id;
}

// One spelling per task: case, spaces and underscores do not tell tasks apart.
std::string spellingKey(const std::string& name) {
  std::string key;
  for (const char c : name) {
    const bool gap = c == ' ' || c == '_' || c == '\t';
    if (gap) {
      if (!key.empty() && key.back() != '_') key += '_';
    } else {
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  if (!key.empty() && key.back() == '_') key.pop_back();
  return key;
}

// The file's task names: its `tasks` list, else every name its entries use, sorted. Only
// well-formed entries are looked at here; parsing the sections names the others.
std::vector<std::string> taskNamesOf(const YAML::Node& root, const std::string& path) {
  std::vector<std::string> names;
  if (const YAML::Node listed = root["tasks"]) {
    if (!listed.IsSequence()) throw DataError(path + ": tasks must be a list of task names");
    for (std::size_t i = 0; i < listed.size(); ++i) {
      const std::string where = path + ": tasks[" + std::to_string(i) + "]";
      if (!listed[i].IsScalar() || !isTaskName(listed[i].Scalar()))
        throw DataError(where + " must be a task name (not all digits)");
      checkText(listed[i].Scalar(), where);
      names.push_back(listed[i].Scalar());
    }
  } else {
    auto take = [&](const YAML::Node& task) {
      if (task && task.IsScalar() && isTaskName(task.Scalar())) names.push_back(task.Scalar());
    };
    for (const char* section : TASK_SECTIONS) {
      const YAML::Node demos = root[section];
      if (demos && demos.IsSequence())
        for (const YAML::Node& item : demos)
          if (item.IsMap()) take(item["task"]);
    }
    const YAML::Node held = root["held_out_tasks"];
    if (held && held.IsSequence())
      for (const YAML::Node& task : held) take(task);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
  }
  std::map<std::string, std::string> spelt;  // spelling key -> name
  for (const std::string& name : names) {
    const std::string key = spellingKey(name);
    if (key.empty()) throw DataError(path + ": task name '" + name + "' has no letter or digit");
    const auto ins = spelt.emplace(key, name);
    if (!ins.second)
      throw DataError(path + ": tasks '" + ins.first->second + "' and '" + name +
                      (ins.first->second == name ? "' are listed twice"
                                                 : "' differ only by case, spaces or "
                                                   "underscores: spell the task one way"));
  }
  return names;
}

// A task as written: an id, or one of `names` (its index).
int taskOf(const YAML::Node& node, const std::vector<std::string>& names,
           const std::string& where) {
  if (!node.IsScalar()) throw DataError(where + " must be a task id or name");
  const std::string& text = node.Scalar();
  if (!isTaskName(text)) return node.as<int>();
  checkText(text, where);
  if (const std::optional<int> id = taskIdOf(text, names)) return *id;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw DataError(where + ": unknown task '" + text + "' (the file's tasks: " + known + ")");
}

std::vector<LabelledDemo> parseLabelled(const YAML::Node& node,
                                        const std::vector<std::string>& names,
                                        const std::string& where) {
  std::vector<LabelledDemo> out;
  if (!node || node.IsNull()) return out;
  if (!node.IsSequence()) throw DataError(where + " must be a list of {file, task}");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node& item = node[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) throw DataError(at + " must be a map {file, task}");
    for (const auto& kv : item) {
      const std::string key = kv.first.as<std::string>();
      if (key != "file" && key != "task") throw DataError(at + ": unknown key '" + key + "'");
    }
    if (!item["file"]) throw DataError(at + ": missing 'file'");
    if (!item["task"]) throw DataError(at + ": missing 'task'");
    LabelledDemo d;
    d.file = fileName(item["file"], at + ".file");
    d.task_id = taskOf(item["task"], names, at + ".task");
    out.push_back(std::move(d));
  }
  return out;
}

// A task as saved: its name when it has one, else its id.
void emitTask(YAML::Emitter& out, int task_id, const std::vector<std::string>& names) {
  if (task_id >= 0 && task_id < static_cast<int>(names.size()))
    out << names[task_id];
  else
    out << task_id;
}

void emitLabelled(YAML::Emitter& out, const char* key, const std::vector<LabelledDemo>& demos,
                  const std::vector<std::string>& names) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const LabelledDemo& d : demos) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value << d.file << YAML::Key
        << "task" << YAML::Value;
    emitTask(out, d.task_id, names);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

// Shortest decimal text that reads back as the same double ("0.15", not
// "0.14999999999999999").
std::string doubleText(double v) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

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

std::optional<int> taskIdOf(const std::string& text, const std::vector<std::string>& names) {
  if (!isTaskName(text)) return std::stoi(text);
  const auto it = std::find(names.begin(), names.end(), text);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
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

LabelSet LabelSet::load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw DataError(path + ": cannot open labels file");
  } catch (const YAML::Exception& e) {
    throw DataError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw DataError(path + ": a labels file must be a YAML map");

  LabelSet ls;
  std::string key;
  try {
    ls.task_names = taskNamesOf(root, path);
    for (const auto& kv : root) {
      key = kv.first.as<std::string>();
      if (std::find(std::begin(KNOWN_KEYS), std::end(KNOWN_KEYS), key) == std::end(KNOWN_KEYS))
        throw DataError(path + ": unknown key '" + key + "'");
      const YAML::Node& v = kv.second;
      if (key == "env") {
        ls.env = v.as<std::string>();
      } else if (key == "dataset_fingerprint") {
        ls.dataset_fingerprint = v.IsNull() ? "" : v.as<std::string>();
      } else if (key == "seed") {
        ls.seed = v.as<std::uint32_t>();
      } else if (key == "labelled_fraction") {
        ls.labelled_fraction = v.as<double>();
      } else if (key == "held_out_tasks") {
        if (!v.IsNull() && !v.IsSequence())
          throw DataError(path + ": held_out_tasks must be a list of task ids or names");
        for (std::size_t i = 0; i < v.size(); ++i)
          ls.held_out_tasks.push_back(
              taskOf(v[i], ls.task_names, path + ": held_out_tasks[" + std::to_string(i) + "]"));
      } else if (key == "labelled") {
        ls.labelled = parseLabelled(v, ls.task_names, path + ": labelled");
      } else if (key == "validation") {
        ls.validation = parseLabelled(v, ls.task_names, path + ": validation");
      } else if (key == "held_out") {
        ls.held_out = parseLabelled(v, ls.task_names, path + ": held_out");
      } else if (key == "unlabelled") {
        if (!v.IsNull() && !v.IsSequence())
          throw DataError(path + ": unlabelled must be a list of file names");
        for (std::size_t i = 0; i < v.size(); ++i)
          ls.unlabelled.push_back(fileName(v[i], path + ": unlabelled[" + std::to_string(i) + "]"));
      }
    }
  } catch (const YAML::Exception& e) {
    throw DataError(path + ": bad value for key '" + key + "': " + e.what());
  }
  checkText(ls.env, path + ": env");
  checkText(ls.dataset_fingerprint, path + ": dataset_fingerprint");
  return ls;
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

void LabelSet::save(const std::string& path) const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "env" << YAML::Value << env;
  // Quoted: an all-digit fingerprint must read back as text.
  out << YAML::Key << "dataset_fingerprint" << YAML::Value << YAML::DoubleQuoted
      << dataset_fingerprint;
  out << YAML::Key << "seed" << YAML::Value << seed;
  if (!task_names.empty()) out << YAML::Key << "tasks" << YAML::Value << YAML::Flow << task_names;
  out << YAML::Key << "labelled_fraction" << YAML::Value << doubleText(labelled_fraction);
  out << YAML::Key << "held_out_tasks" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const int t : held_out_tasks) emitTask(out, t, task_names);
  out << YAML::EndSeq;
  emitLabelled(out, "labelled", labelled, task_names);
  out << YAML::Key << "unlabelled" << YAML::Value << YAML::BeginSeq;
  for (const std::string& f : unlabelled) out << f;
  out << YAML::EndSeq;
  emitLabelled(out, "validation", validation, task_names);
  emitLabelled(out, "held_out", held_out, task_names);
  out << YAML::EndMap;
  if (!out.good()) throw DataError(path + ": cannot emit YAML: " + out.GetLastError());

  // Written beside the target and renamed: a reader never sees half a labels file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::out | std::ios::trunc);
    f << out.c_str() << "\n";
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw DataError(tmp + ": cannot write labels file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw DataError(path + ": cannot rename " + tmp + " into place");
  }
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
