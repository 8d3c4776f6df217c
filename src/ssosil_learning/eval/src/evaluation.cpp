#include "ssosil_learning/eval/evaluation.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

constexpr std::uint32_t RESET_SEED_BASE = 1000000000u;
constexpr int MAX_EVAL_SEED = 3000;  // keeps 1e9 + seed * 1e6 + ... inside uint32
constexpr int MAX_DEMOS_PER_TRIAL = 50;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r[]\"'");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\n\r[]\"'");
  return s.substr(b, e - b + 1);
}

}  // namespace

void EvalConfig::validate() const {
  if (env.empty()) throw ConfigError("eval: env is unset");
  if (policy != "checkpoint" && policy != "random")
    throw ConfigError("eval: policy must be 'checkpoint' or 'random', got '" + policy + "'");
  if (seeds.empty()) throw ConfigError("eval: seeds is empty");
  for (int s : seeds)
    if (s < 0 || s > MAX_EVAL_SEED)
      throw ConfigError("eval: seeds must be in [0, " + std::to_string(MAX_EVAL_SEED) + "], got " +
                        std::to_string(s));
  if (policy == "checkpoint") {
    if (checkpoints.empty()) throw ConfigError("eval: checkpoint is unset (or use policy random)");
    if (checkpoints.size() != 1 && checkpoints.size() != seeds.size())
      throw ConfigError("eval: " + std::to_string(checkpoints.size()) + " checkpoints for " +
                        std::to_string(seeds.size()) + " seeds: give one, or one per seed");
  }
  if (dataset_dir.empty()) throw ConfigError("eval: dataset is unset");
  if (labels_file.empty()) throw ConfigError("eval: labels is unset");
  if (!demos_dir.empty() && policy != "checkpoint")
    throw ConfigError("eval: demos is for the one-shot policy (policy checkpoint), not random");
  if (trials <= 0) throw ConfigError("eval: trials must be > 0, got " + std::to_string(trials));
  if (out_dir.empty()) throw ConfigError("eval: out is unset");
  if (threads < 0) throw ConfigError("eval: threads must be >= 0");
  if (videos < 0)
    throw ConfigError("eval: videos must be >= 0 (trials per group and outcome), got " +
                      std::to_string(videos));
  if (videos > trials)
    throw ConfigError("eval: videos " + std::to_string(videos) +
                      " is more than the trials per group (" + std::to_string(trials) + ")");
  if (!(episode_timeout > 0)) throw ConfigError("eval: episode_timeout must be > 0");
  if (demos_per_trial < 1 || demos_per_trial > MAX_DEMOS_PER_TRIAL)
    throw ConfigError("eval: demos_per_trial must be in 1.." + std::to_string(MAX_DEMOS_PER_TRIAL) +
                      ", got " + std::to_string(demos_per_trial));
  if (demos_per_trial > 1 && policy != "checkpoint")
    throw ConfigError("eval: demos_per_trial is for the one-shot policy (policy checkpoint)");
}

std::string EvalConfig::checkpointFor(std::size_t seed_index) const {
  if (policy != "checkpoint" || checkpoints.empty()) return "";
  return checkpoints.size() == 1 ? checkpoints[0] : checkpoints.at(seed_index);
}

std::vector<int> parseIntList(const std::string& key, const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : parseStringList(text)) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || errno != 0)
      throw ConfigError(key + ": '" + item + "' is not an integer (expected e.g. \"0,1,2\")");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

std::vector<std::string> parseStringList(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

LabelSet conditioningFrom(const LabelSet& labels, const std::vector<std::string>& files,
                          const std::vector<EpisodeTruth>& truth,
                          std::vector<std::string>* left_out) {
  if (files.size() != truth.size())
    throw DataError("conditioningFrom: " + std::to_string(truth.size()) + " episode infos for " +
                    std::to_string(files.size()) + " demos");
  LabelSet out = labels;
  out.validation.clear();
  out.held_out.clear();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const EpisodeTruth& t = truth[i];
    int task = t.task_id;
    std::string why;
    if (!labels.task_names.empty()) {
      const std::optional<int> id =
          t.task_name.empty() ? std::nullopt : taskIdOf(t.task_name, labels.task_names);
      task = id ? *id : -1;
      if (!id) why = "task '" + t.task_name + "' is not one of the labels file's";
    } else if (task < 0) {
      why = "its task is unknown (no episode info)";
    }
    if (why.empty() && !t.success) why = "it failed (it does not show its task)";
    if (!why.empty()) {
      if (left_out) left_out->push_back(files[i] + ": " + why);
      continue;
    }
    const bool held = std::find(labels.held_out_tasks.begin(), labels.held_out_tasks.end(), task) !=
                      labels.held_out_tasks.end();
    (held ? out.held_out : out.validation).push_back(LabelledDemo{files[i], task});
  }
  if (out.validation.empty() && out.held_out.empty())
    throw DataError("none of the " + std::to_string(files.size()) +
                    " demos can condition a trial (each failed or has no known task)");
  return out;
}

std::set<std::uint32_t> demoSeedsOfLabels(const LabelSet& labels) {
  std::set<std::uint32_t> seeds;
  auto add = [&](const std::string& file) {
    const auto pos = file.rfind("_seed");
    if (pos == std::string::npos) return;
    const std::string digits = file.substr(pos + 5, file.find('.', pos) - pos - 5);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return;
    seeds.insert(static_cast<std::uint32_t>(std::stoul(digits)));
  };
  for (const auto& l : labels.labelled) add(l.file);
  for (const auto& f : labels.unlabelled) add(f);
  for (const auto& l : labels.validation) add(l.file);
  for (const auto& l : labels.held_out) add(l.file);
  return seeds;
}

std::vector<EvalTrial> planTrials(const LabelSet& labels, int trials, int seed,
                                  const std::set<std::uint32_t>& avoid_seeds, int demos_per_trial) {
  if (trials <= 0) throw ConfigError("eval: trials must be > 0");
  if (demos_per_trial < 1 || demos_per_trial > MAX_DEMOS_PER_TRIAL)
    throw ConfigError("eval: demos_per_trial must be in 1.." + std::to_string(MAX_DEMOS_PER_TRIAL) +
                      ", got " + std::to_string(demos_per_trial));
  if (seed < 0 || seed > MAX_EVAL_SEED)
    throw ConfigError("eval: seed " + std::to_string(seed) + " out of [0, 3000]");
  if (labels.validation.empty() && labels.held_out.empty())
    throw DataError(
        "labels file has no validation and no held-out demos: nothing was kept out "
        "of training to condition the policy on (make the split with --validation > 0)");
  const std::vector<std::pair<std::string, const std::vector<LabelledDemo>*>> groups = {
      {"train", &labels.validation}, {"held_out", &labels.held_out}};
  std::vector<EvalTrial> out;
  std::set<std::uint32_t> used;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::map<int, std::vector<std::string>> by_task;
    for (const auto& d : *groups[g].second) by_task[d.task_id].push_back(d.file);
    if (by_task.empty()) continue;
    std::vector<int> tasks;
    for (auto& [task, files] : by_task) {
      std::sort(files.begin(), files.end());
      tasks.push_back(task);
    }
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(g), 0x5eedu};
    std::mt19937 rng(seq);
    std::seed_seq more_seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(g),
                           0xde305u};
    std::mt19937 more_rng(more_seq);
    std::vector<int> cycle;
    for (int i = 0; i < trials; ++i) {
      const std::size_t pos = static_cast<std::size_t>(i) % tasks.size();
      if (pos == 0) {
        cycle = tasks;
        std::shuffle(cycle.begin(), cycle.end(), rng);
      }
      EvalTrial t;
      t.seed = seed;
      t.index = i;
      t.group = groups[g].first;
      t.task_id = cycle[pos];
      if (!labels.task_names.empty()) t.task_name = labels.taskName(t.task_id);
      const auto& files = by_task[t.task_id];
      t.demo_file = files[std::uniform_int_distribution<std::size_t>(0, files.size() - 1)(rng)];
      if (demos_per_trial > 1) {
        std::vector<std::string> others;
        for (const auto& f : files)
          if (f != t.demo_file) others.push_back(f);
        std::shuffle(others.begin(), others.end(), more_rng);
        others.resize(std::min<std::size_t>(others.size(), demos_per_trial - 1));
        t.more_demo_files = std::move(others);
      }
      std::uint32_t rs = RESET_SEED_BASE + static_cast<std::uint32_t>(seed) * 1000000u +
                         static_cast<std::uint32_t>(g) * 100000u + static_cast<std::uint32_t>(i);
      while (avoid_seeds.count(rs) || used.count(rs)) rs += 1000003u;
      used.insert(rs);
      t.reset_seed = rs;
      out.push_back(std::move(t));
    }
  }
  return out;
}

MeanStd meanStd(const std::vector<double>& values) {
  MeanStd m;
  m.n = static_cast<int>(values.size());
  if (values.empty()) return m;
  double sum = 0;
  for (double v : values) sum += v;
  m.mean = sum / values.size();
  if (values.size() > 1) {
    double ss = 0;
    for (double v : values) ss += (v - m.mean) * (v - m.mean);
    m.std = std::sqrt(ss / (values.size() - 1));
  }
  return m;
}

MeanStd EvalReport::train() const {
  std::vector<double> v;
  for (const auto& s : seeds)
    if (s.train.trials > 0) v.push_back(s.train.rate());
  return meanStd(v);
}

MeanStd EvalReport::heldOut() const {
  std::vector<double> v;
  for (const auto& s : seeds)
    if (s.held_out.trials > 0) v.push_back(s.held_out.rate());
  return meanStd(v);
}

GroupRate& GroupRate::operator+=(const GroupRate& o) {
  trials += o.trials;
  successes += o.successes;
  ends_on_target += o.ends_on_target;
  ever_within += o.ever_within;
  return *this;
}

GroupRate EvalReport::pooledTrain() const {
  GroupRate g;
  for (const auto& s : seeds) g += s.train;
  return g;
}

GroupRate EvalReport::pooledHeldOut() const {
  GroupRate g;
  for (const auto& s : seeds) g += s.held_out;
  return g;
}

std::vector<SeedResult> aggregate(const EvalConfig& config, const std::vector<TrialResult>& trials,
                                  const SuccessRule& rule) {
  std::vector<SeedResult> out;
  for (std::size_t i = 0; i < config.seeds.size(); ++i) {
    SeedResult s;
    s.seed = config.seeds[i];
    s.checkpoint = config.checkpointFor(i);
    for (const auto& r : trials) {
      if (r.trial.seed != s.seed) continue;
      GroupRate& g = r.trial.group == "held_out" ? s.held_out : s.train;
      ++g.trials;
      g.successes += r.success ? 1 : 0;
      if (rule.radius > 0) {
        g.ends_on_target += r.final_target_distance <= rule.radius ? 1 : 0;
        g.ever_within += r.min_target_distance <= rule.radius ? 1 : 0;
      }
      s.seconds += r.seconds;
    }
    out.push_back(s);
  }
  return out;
}

int trialsWithOtherDemoRule(const EvalReport& r) {
  int n = 0;
  for (const TrialResult& t : r.trials)
    n += t.demo_success_hold_steps != 0 && r.rule.hold_steps > 0 &&
                 t.demo_success_hold_steps != r.rule.hold_steps
             ? 1
             : 0;
  return n;
}

void notePositions(TrialResult& r, const PointmassPositions& p) {
  r.final_target_distance = std::hypot(p.agent_x - p.target_x, p.agent_y - p.target_y);
  r.final_distractor_distance = std::hypot(p.agent_x - p.distractor_x, p.agent_y - p.distractor_y);
  if (!(r.min_target_distance <= r.final_target_distance))  // also when still NaN
    r.min_target_distance = r.final_target_distance;
}

RandomPolicy::RandomPolicy(bool discrete, int action_dim, std::uint32_t seed)
    : discrete_(discrete), action_dim_(action_dim), rng_(seed) {}

std::vector<float> RandomPolicy::continuous() {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> a(action_dim_);
  for (float& v : a) v = u(rng_);
  return a;
}

int RandomPolicy::discrete() {
  return std::uniform_int_distribution<int>(0, action_dim_ - 1)(rng_);
}

}  // namespace ssosil_learning
