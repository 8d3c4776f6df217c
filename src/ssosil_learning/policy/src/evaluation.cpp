#include "ssosil_learning/policy/evaluation.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t RESET_SEED_BASE = 1000000000u;
constexpr int MAX_EVAL_SEED = 3000;  // keeps 1e9 + seed * 1e6 + ... inside uint32

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r[]\"'");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\n\r[]\"'");
  return s.substr(b, e - b + 1);
}

std::string jsonEscape(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

std::string percent(double rate) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", 100.0 * rate);
  return buf;
}

std::string meanStdText(const MeanStd& m) {
  if (m.n == 0) return "n/a";
  return percent(m.mean) + " ± " + percent(m.std) + " %";
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string joinedInts(const std::vector<int>& v, const std::string& sep) {
  std::vector<std::string> s;
  for (int x : v) s.push_back(std::to_string(x));
  return joined(s, sep);
}

// Empty for NaN (a CSV cell with no value).
std::string csvNumber(double v) { return std::isfinite(v) ? jsonNumber(v) : std::string(); }

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// results.md section: where the failed pointmass episodes of each group ended. Empty when
// no trial has positions (pinpad, or a sim without the state topic).
std::string failedEpisodesText(const EvalReport& r) {
  std::ostringstream os;
  bool any = false;
  for (const char* group : {"train", "held_out"}) {
    int failed = 0, at_distractor = 0;
    std::vector<double> final_target, closest;
    for (const TrialResult& t : r.trials) {
      if (t.trial.group != group || t.success || !std::isfinite(t.final_target_distance)) continue;
      ++failed;
      if (t.final_distractor_distance < t.final_target_distance) ++at_distractor;
      final_target.push_back(t.final_target_distance);
      closest.push_back(t.min_target_distance);
    }
    if (failed == 0) continue;
    if (!any)
      os << "\nWhere failed episodes ended (pointmass; distances in m from the sim's state):\n\n"
            "| group | failed | ended nearer the distractor | median final distance to target | "
            "median closest approach to target |\n|---|---|---|---|---|\n";
    any = true;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "| %s | %d | %d (%.1f %%) | %.3f | %.3f |\n", group, failed,
                  at_distractor, 100.0 * at_distractor / failed, median(final_target),
                  median(closest));
    os << buf;
  }
  return os.str();
}

std::string ruleText(const SuccessRule& rule) {
  std::ostringstream os;
  if (rule.hold_steps > 0)
    os << rule.hold_steps << " consecutive steps within " << rule.radius
       << " m of the target, step limit " << rule.max_steps;
  else if (rule.max_steps > 0)
    os << "the env's own, step limit " << rule.max_steps;
  else
    os << "-";
  return os.str();
}

// Pointmass: the success rate beside the rates under earlier rules, pooled over seeds.
std::string ruleComparisonText(const EvalReport& r) {
  if (!(r.rule.radius > 0)) return "";
  std::ostringstream os;
  os << "\nSuccess beside earlier rules (pointmass, all seeds pooled; every trial runs to the "
        "step limit):\n\n| group | success ("
     << r.rule.hold_steps << " steps on the target) | ends on the target at step "
     << r.rule.max_steps << " | ever within " << r.rule.radius
     << " m | median step of success |\n|---|---|---|---|---|\n";
  for (const char* group : {"train", "held_out"}) {
    GroupRate g;
    std::vector<double> success_steps;
    for (const auto& s : r.seeds) {
      const GroupRate& x = std::string(group) == "held_out" ? s.held_out : s.train;
      g.trials += x.trials;
      g.successes += x.successes;
      g.ends_on_target += x.ends_on_target;
      g.ever_within += x.ever_within;
    }
    for (const TrialResult& t : r.trials)
      if (t.trial.group == group && t.success_step > 0) success_steps.push_back(t.success_step);
    if (g.trials == 0) continue;
    auto pct = [&](int n) { return percent(static_cast<double>(n) / g.trials); };
    os << "| " << group << " | " << pct(g.successes) << " % | " << pct(g.ends_on_target) << " % | "
       << pct(g.ever_within) << " % | ";
    if (success_steps.empty())
      os << "-";
    else
      os << median(success_steps);
    os << " |\n";
  }
  const int other = trialsWithOtherDemoRule(r);
  if (other > 0)
    os << "\nWarning: " << other << " trials were conditioned on demos recorded under another "
       << "success hold than " << r.rule.hold_steps << " steps (their final frames may not show "
       << "the agent on the target).\n";
  return os.str();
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
  if (trials <= 0) throw ConfigError("eval: trials must be > 0, got " + std::to_string(trials));
  if (out_dir.empty()) throw ConfigError("eval: out is unset");
  if (threads < 0) throw ConfigError("eval: threads must be >= 0");
  if (!(episode_timeout > 0)) throw ConfigError("eval: episode_timeout must be > 0");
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
                                  const std::set<std::uint32_t>& avoid_seeds) {
  if (trials <= 0) throw ConfigError("eval: trials must be > 0");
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
      const auto& files = by_task[t.task_id];
      t.demo_file = files[std::uniform_int_distribution<std::size_t>(0, files.size() - 1)(rng)];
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

std::string formatMarkdown(const EvalReport& r) {
  const EvalConfig& c = r.config;
  std::ostringstream os;
  os << "# Closed-loop evaluation: " << c.env << ", policy " << c.policy << "\n\n";
  os << "| policy | train tasks success | held-out tasks success | seeds | trials per seed |\n";
  os << "|---|---|---|---|---|\n";
  os << "| "
     << (c.policy == "random" ? "random"
         : r.oracle           ? "oracle (true task)"
                              : "one-shot (checkpoint)")
     << " | " << meanStdText(r.train()) << " | " << meanStdText(r.heldOut()) << " | "
     << joinedInts(c.seeds, ", ") << " | " << c.trials << " per group |\n\n";
  os << "Mean ± sample standard deviation over seeds. Each trial conditions the policy on one "
        "demo never used in training (labels' validation / held_out sections) and runs a fresh "
        "episode of that demo's task.\n\n";
  os << "| seed | checkpoint | train | held-out | seconds |\n|---|---|---|---|---|\n";
  for (const auto& s : r.seeds) {
    os << "| " << s.seed << " | " << (s.checkpoint.empty() ? "-" : s.checkpoint) << " | "
       << s.train.successes << "/" << s.train.trials << " (" << percent(s.train.rate()) << " %) | ";
    if (s.held_out.trials > 0)
      os << s.held_out.successes << "/" << s.held_out.trials << " (" << percent(s.held_out.rate())
         << " %)";
    else
      os << "n/a";
    os << " | " << std::fixed << std::setprecision(1) << s.seconds << std::defaultfloat << " |\n";
  }
  os << ruleComparisonText(r);
  os << failedEpisodesText(r);
  os << "\n- env: " << c.env << "\n- policy: " << c.policy
     << "\n- checkpoints: " << (r.checkpoint_step.empty() ? "-" : r.checkpoint_step)
     << "\n- dataset: " << c.dataset_dir << "\n- labels: " << c.labels_file
     << "\n- dataset fingerprint (labels): " << r.dataset_fingerprint
     << "\n- dataset fingerprint (checkpoint): "
     << (r.checkpoint_fingerprint.empty() ? "-" : r.checkpoint_fingerprint)
     << "\n- success rule: " << ruleText(r.rule) << "\n- seeds: " << joinedInts(c.seeds, ",")
     << "\n- trials: " << c.trials << " per seed and group\n- git commit: " << r.git_commit
     << "\n- started: " << r.started << "\n- compute time: " << std::fixed << std::setprecision(1)
     << r.compute_seconds << " s (" << std::setprecision(0) << r.total_steps << " steps)\n";
  return os.str();
}

namespace {

// summary.csv: per seed, then mean and std; metadata on every row.
std::string formatSummaryCsv(const EvalReport& r) {
  const EvalConfig& c = r.config;
  std::ostringstream os;
  os << "row,seed,checkpoint,train_trials,train_successes,train_success,held_out_trials,"
        "held_out_successes,held_out_success,seconds,train_ends_on_target,train_ever_within,"
        "held_out_ends_on_target,held_out_ever_within,env,policy,trials_per_group,seeds,"
        "dataset,labels,dataset_fingerprint,checkpoint_fingerprint,git_commit,"
        "compute_seconds,started,max_steps,success_hold_steps,success_radius\n";
  auto meta = [&] {
    std::ostringstream m;
    m << csvField(c.env) << "," << c.policy << "," << c.trials << ","
      << csvField(joinedInts(c.seeds, " ")) << "," << csvField(c.dataset_dir) << ","
      << csvField(c.labels_file) << "," << r.dataset_fingerprint << "," << r.checkpoint_fingerprint
      << "," << r.git_commit << "," << jsonNumber(r.compute_seconds) << "," << r.started << ","
      << r.rule.max_steps << "," << r.rule.hold_steps << "," << jsonNumber(r.rule.radius);
    return m.str();
  };
  for (const auto& s : r.seeds) {
    os << "seed," << s.seed << "," << csvField(s.checkpoint) << "," << s.train.trials << ","
       << s.train.successes << "," << jsonNumber(s.train.rate()) << "," << s.held_out.trials << ","
       << s.held_out.successes << "," << (s.held_out.trials ? jsonNumber(s.held_out.rate()) : "")
       << "," << jsonNumber(s.seconds) << "," << s.train.ends_on_target << ","
       << s.train.ever_within << "," << s.held_out.ends_on_target << "," << s.held_out.ever_within
       << "," << meta() << "\n";
  }
  const MeanStd tr = r.train(), ho = r.heldOut();
  os << "mean,,,,," << jsonNumber(tr.mean) << ",,," << (ho.n ? jsonNumber(ho.mean) : "") << ",,,,,,"
     << meta() << "\n";
  os << "std,,,,," << jsonNumber(tr.std) << ",,," << (ho.n ? jsonNumber(ho.std) : "") << ",,,,,,"
     << meta() << "\n";
  return os.str();
}

// trials.csv: one row per trial.
std::string formatTrialsCsv(const EvalReport& r) {
  std::ostringstream os;
  os << "seed,group,trial,task_id,demo,reset_seed,success,steps,seconds,error,"
        "final_target_distance,final_distractor_distance,min_target_distance,success_step,"
        "demo_success_hold_steps\n";
  for (const auto& t : r.trials)
    os << t.trial.seed << "," << t.trial.group << "," << t.trial.index << "," << t.trial.task_id
       << "," << csvField(t.trial.demo_file) << "," << t.trial.reset_seed << ","
       << (t.success ? 1 : 0) << "," << t.steps << "," << jsonNumber(t.seconds) << ","
       << csvField(t.error) << "," << csvNumber(t.final_target_distance) << ","
       << csvNumber(t.final_distractor_distance) << "," << csvNumber(t.min_target_distance) << ","
       << t.success_step << "," << t.demo_success_hold_steps << "\n";
  return os.str();
}

// results.json: config, rule, provenance, summary, per seed and per trial.
std::string formatResultsJson(const EvalReport& r) {
  const EvalConfig& c = r.config;
  std::ostringstream os;
  const MeanStd tr = r.train(), ho = r.heldOut();
  os << "{\n  \"config\": {\"env\": " << jsonEscape(c.env)
     << ", \"policy\": " << jsonEscape(c.policy) << ", \"dataset\": " << jsonEscape(c.dataset_dir)
     << ", \"labels\": " << jsonEscape(c.labels_file) << ", \"trials_per_group\": " << c.trials
     << ", \"threads\": " << c.threads << ", \"episode_timeout\": " << jsonNumber(c.episode_timeout)
     << ", \"oracle\": " << (r.oracle ? "true" : "false") << "},\n";
  os << "  \"success_rule\": {\"max_steps\": " << r.rule.max_steps
     << ", \"success_hold_steps\": " << r.rule.hold_steps
     << ", \"success_radius\": " << jsonNumber(r.rule.radius)
     << ", \"trials_with_demos_of_another_rule\": " << trialsWithOtherDemoRule(r) << "},\n";
  os << "  \"checkpoints\": [";
  for (std::size_t i = 0; i < c.checkpoints.size(); ++i)
    os << (i ? ", " : "") << jsonEscape(c.checkpoints[i]);
  os << "],\n  \"checkpoint_steps\": " << jsonEscape(r.checkpoint_step) << ",\n";
  os << "  \"seeds\": [" << joinedInts(c.seeds, ", ") << "],\n";
  os << "  \"dataset_fingerprint\": " << jsonEscape(r.dataset_fingerprint) << ",\n";
  os << "  \"checkpoint_dataset_fingerprint\": " << jsonEscape(r.checkpoint_fingerprint) << ",\n";
  os << "  \"git_commit\": " << jsonEscape(r.git_commit) << ",\n";
  os << "  \"started\": " << jsonEscape(r.started) << ",\n";
  os << "  \"compute_seconds\": " << jsonNumber(r.compute_seconds) << ",\n";
  os << "  \"steps\": " << jsonNumber(r.total_steps) << ",\n";
  os << "  \"summary\": {\"train\": {\"mean\": " << jsonNumber(tr.mean)
     << ", \"std\": " << jsonNumber(tr.std) << ", \"seeds\": " << tr.n << "}, \"held_out\": ";
  if (ho.n)
    os << "{\"mean\": " << jsonNumber(ho.mean) << ", \"std\": " << jsonNumber(ho.std)
       << ", \"seeds\": " << ho.n << "}";
  else
    os << "null";
  os << "},\n  \"per_seed\": [\n";
  for (std::size_t i = 0; i < r.seeds.size(); ++i) {
    const auto& s = r.seeds[i];
    os << "    {\"seed\": " << s.seed << ", \"checkpoint\": " << jsonEscape(s.checkpoint)
       << ", \"train\": {\"trials\": " << s.train.trials << ", \"successes\": " << s.train.successes
       << ", \"success\": " << jsonNumber(s.train.rate())
       << ", \"ends_on_target\": " << s.train.ends_on_target
       << ", \"ever_within\": " << s.train.ever_within
       << "}, \"held_out\": {\"trials\": " << s.held_out.trials
       << ", \"successes\": " << s.held_out.successes
       << ", \"ends_on_target\": " << s.held_out.ends_on_target
       << ", \"ever_within\": " << s.held_out.ever_within
       << ", \"success\": " << (s.held_out.trials ? jsonNumber(s.held_out.rate()) : "null")
       << "}, \"seconds\": " << jsonNumber(s.seconds) << "}" << (i + 1 < r.seeds.size() ? "," : "")
       << "\n";
  }
  os << "  ],\n  \"trials\": [\n";
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const auto& t = r.trials[i];
    os << "    {\"seed\": " << t.trial.seed << ", \"group\": " << jsonEscape(t.trial.group)
       << ", \"trial\": " << t.trial.index << ", \"task_id\": " << t.trial.task_id
       << ", \"demo\": " << jsonEscape(t.trial.demo_file)
       << ", \"reset_seed\": " << t.trial.reset_seed
       << ", \"success\": " << (t.success ? "true" : "false") << ", \"steps\": " << t.steps
       << ", \"seconds\": " << jsonNumber(t.seconds) << ", \"error\": " << jsonEscape(t.error)
       << ", \"final_target_distance\": " << jsonNumber(t.final_target_distance)
       << ", \"final_distractor_distance\": " << jsonNumber(t.final_distractor_distance)
       << ", \"min_target_distance\": " << jsonNumber(t.min_target_distance)
       << ", \"success_step\": " << t.success_step
       << ", \"demo_success_hold_steps\": " << t.demo_success_hold_steps << "}"
       << (i + 1 < r.trials.size() ? "," : "") << "\n";
  }
  os << "  ]\n}\n";
  return os.str();
}

}  // namespace

std::vector<std::string> writeEvalReport(const EvalReport& r) {
  const EvalConfig& c = r.config;
  std::error_code ec;
  fs::create_directories(c.out_dir, ec);
  if (!fs::is_directory(c.out_dir, ec)) throw DataError("cannot create " + c.out_dir);
  const fs::path out(c.out_dir);
  std::vector<std::string> written;
  for (const auto& [name, text] :
       {std::pair<const char*, std::string>{"results.md", formatMarkdown(r)},
        {"summary.csv", formatSummaryCsv(r)},
        {"trials.csv", formatTrialsCsv(r)},
        {"results.json", formatResultsJson(r)}}) {
    writeFileAtomically((out / name).string(), text);
    written.push_back((out / name).string());
  }
  return written;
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

int RandomPolicy::discrete() { return std::uniform_int_distribution<int>(0, 4)(rng_); }

}  // namespace ssosil_learning
