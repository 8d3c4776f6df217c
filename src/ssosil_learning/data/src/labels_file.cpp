// The labels file: LabelSet::load and LabelSet::save, and a task's id or name as written.
#include "ssosil_learning/data/labels.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "double_text.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/utf8.h"

namespace ssosil_learning {
namespace {

using detail::doubleText;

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

}  // namespace

std::optional<int> taskIdOf(const std::string& text, const std::vector<std::string>& names) {
  if (!isTaskName(text)) return std::stoi(text);
  const auto it = std::find(names.begin(), names.end(), text);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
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

}  // namespace ssosil_learning
