// The evaluation's result files: results.md, summary.csv, trials.csv, results.json.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/eval/success_interval.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::string percent(double rate) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", 100.0 * rate);
  return buf;
}

std::string meanStdText(const MeanStd& m) {
  if (m.n == 0) return "n/a";
  return percent(m.mean) + " ± " + percent(m.std) + " %";
}

// "4/6, 95 % CI 30.0-90.3 %".
std::string pooledText(const GroupRate& g) {
  const RateInterval ci = g.interval();
  return std::to_string(g.successes) + "/" + std::to_string(g.trials) + ", 95 % CI " +
         percent(ci.low) + "-" + percent(ci.high) + " %";
}

// "87/100 (87.0 %; 78.9-92.2 %)", or "n/a" for a group that did not run.
std::string seedRateText(const GroupRate& g) {
  if (g.trials == 0) return "n/a";
  const RateInterval ci = g.interval();
  return std::to_string(g.successes) + "/" + std::to_string(g.trials) + " (" + percent(g.rate()) +
         " %; " + percent(ci.low) + "-" + percent(ci.high) + " %)";
}

std::string groupCell(const MeanStd& m, const GroupRate& pooled) {
  if (m.n == 0) return "n/a";
  return meanStdText(m) + " (" + pooledText(pooled) + ")";
}

std::string text(int v) { return std::to_string(v); }
const std::string& text(const std::string& v) { return v; }

template <class T>
std::string joined(const std::vector<T>& v, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + text(v[i]);
  return out;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

// A JSON number, or null for NaN and infinities (JSON has neither).
Json jsonNumber(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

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
      os << "\nWhere failed episodes ended (distances in m from the sim's state; nearer the "
            "distractor: nearer another object than the target):\n\n"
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

// Envs with a hold rule (pointmass, scenes): the success rate beside the rates under earlier
// rules, pooled over seeds.
std::string ruleComparisonText(const EvalReport& r) {
  if (!(r.rule.radius > 0)) return "";
  std::ostringstream os;
  os << "\nSuccess beside earlier rules (all seeds pooled; every trial runs to the step "
        "limit):\n\n| group | success ("
     << r.rule.hold_steps << " steps on the target) | ends on the target at step "
     << r.rule.max_steps << " | ever within " << r.rule.radius
     << " m | median step of success |\n|---|---|---|---|---|\n";
  for (const char* group : {"train", "held_out"}) {
    const bool held_out = std::string(group) == "held_out";
    const GroupRate g = held_out ? r.pooledHeldOut() : r.pooledTrain();
    std::vector<double> success_steps;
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

// summary.csv: per seed, then the pooled trials, mean and std; metadata on every row.
std::string formatSummaryCsv(const EvalReport& r) {
  const EvalConfig& c = r.config;
  std::ostringstream os;
  os << "row,seed,checkpoint,train_trials,train_successes,train_success,train_ci_low,"
        "train_ci_high,held_out_trials,held_out_successes,held_out_success,held_out_ci_low,"
        "held_out_ci_high,seconds,train_ends_on_target,train_ever_within,"
        "held_out_ends_on_target,held_out_ever_within,env,policy,trials_per_group,seeds,"
        "dataset,labels,dataset_fingerprint,checkpoint_fingerprint,git_commit,"
        "compute_seconds,started,max_steps,success_hold_steps,success_radius,interval\n";
  std::ostringstream m;
  m << csvField(c.env) << "," << c.policy << "," << c.trials << ","
    << csvField(joined(c.seeds, " ")) << "," << csvField(c.dataset_dir) << ","
    << csvField(c.labels_file) << "," << r.dataset_fingerprint << "," << r.checkpoint_fingerprint
    << "," << r.git_commit << "," << number(r.compute_seconds) << "," << r.started << ","
    << r.rule.max_steps << "," << r.rule.hold_steps << "," << number(r.rule.radius)
    << ",wilson 95 %";
  const std::string meta = m.str();
  // trials, successes, rate and interval of one group; empty cells for one that did not run.
  auto rate = [](const GroupRate& g) {
    if (g.trials == 0) return std::string("0,0,,,");
    const RateInterval ci = g.interval();
    return std::to_string(g.trials) + "," + std::to_string(g.successes) + "," + number(g.rate()) +
           "," + number(ci.low) + "," + number(ci.high);
  };
  auto counts = [](const GroupRate& g) {
    return std::to_string(g.ends_on_target) + "," + std::to_string(g.ever_within);
  };
  for (const auto& s : r.seeds)
    os << "seed," << s.seed << "," << csvField(s.checkpoint) << "," << rate(s.train) << ","
       << rate(s.held_out) << "," << number(s.seconds) << "," << counts(s.train) << ","
       << counts(s.held_out) << "," << meta << "\n";
  const GroupRate ptr = r.pooledTrain(), pho = r.pooledHeldOut();
  os << "pooled,,," << rate(ptr) << "," << rate(pho) << ",," << counts(ptr) << "," << counts(pho)
     << "," << meta << "\n";
  const MeanStd tr = r.train(), ho = r.heldOut();
  os << "mean,,,,," << number(tr.mean) << ",,,,," << (ho.n ? number(ho.mean) : "") << ",,,,,,,,"
     << meta << "\n";
  os << "std,,,,," << number(tr.std) << ",,,,," << (ho.n ? number(ho.std) : "") << ",,,,,,,,"
     << meta << "\n";
  return os.str();
}

// trials.csv: one row per trial.
std::string formatTrialsCsv(const EvalReport& r) {
  std::ostringstream os;
  os << "seed,group,trial,task_id,demo,reset_seed,success,steps,seconds,error,"
        "final_target_distance,final_distractor_distance,min_target_distance,success_step,"
        "demo_success_hold_steps,more_demos\n";
  for (const auto& t : r.trials)
    os << t.trial.seed << "," << t.trial.group << "," << t.trial.index << "," << t.trial.task_id
       << "," << csvField(t.trial.demo_file) << "," << t.trial.reset_seed << ","
       << (t.success ? 1 : 0) << "," << t.steps << "," << number(t.seconds) << ","
       << csvField(t.error) << "," << number(t.final_target_distance) << ","
       << number(t.final_distractor_distance) << "," << number(t.min_target_distance) << ","
       << t.success_step << "," << t.demo_success_hold_steps << ","
       << csvField(joined(t.trial.more_demo_files, ";")) << "\n";
  return os.str();
}

Json groupJson(const GroupRate& g) {
  Json j = {{"trials", g.trials},
            {"successes", g.successes},
            {"success", g.trials ? Json(g.rate()) : Json(nullptr)}};
  if (g.trials) {
    const RateInterval ci = g.interval();
    j["ci95"] = {ci.low, ci.high};
  }
  j["ends_on_target"] = g.ends_on_target;
  j["ever_within"] = g.ever_within;
  return j;
}

Json meanStdJson(const MeanStd& m, const GroupRate& pooled) {
  if (m.n == 0) return nullptr;
  return {{"mean", m.mean}, {"std", m.std}, {"seeds", m.n}, {"pooled", groupJson(pooled)}};
}

// results.json: config, rule, provenance, summary, per seed and per trial.
std::string formatResultsJson(const EvalReport& r) {
  const EvalConfig& c = r.config;
  Json j;
  j["config"] = {{"env", c.env},
                 {"videos", c.videos},
                 {"demos_per_trial", c.demos_per_trial},
                 {"policy", c.policy},
                 {"dataset", c.dataset_dir},
                 {"labels", c.labels_file},
                 {"conditioning_demos", c.demos_dir.empty() ? "labels" : c.demos_dir},
                 {"trials_per_group", c.trials},
                 {"threads", c.threads},
                 {"precision", c.precision},
                 {"episode_timeout", c.episode_timeout},
                 {"oracle", r.oracle}};
  j["success_rule"] = {{"max_steps", r.rule.max_steps},
                       {"success_hold_steps", r.rule.hold_steps},
                       {"success_radius", r.rule.radius},
                       {"trials_with_demos_of_another_rule", trialsWithOtherDemoRule(r)}};
  j["checkpoints"] = c.checkpoints;
  j["checkpoint_steps"] = r.checkpoint_step;
  j["seeds"] = c.seeds;
  j["dataset_fingerprint"] = r.dataset_fingerprint;
  j["checkpoint_dataset_fingerprint"] = r.checkpoint_fingerprint;
  j["git_commit"] = r.git_commit;
  j["started"] = r.started;
  j["compute_seconds"] = r.compute_seconds;
  j["steps"] = r.total_steps;
  j["videos"] = r.videos;
  j["summary"] = {{"interval", "wilson score, 95 %, over the pooled trials of all seeds"},
                  {"train", meanStdJson(r.train(), r.pooledTrain())},
                  {"held_out", meanStdJson(r.heldOut(), r.pooledHeldOut())}};
  j["per_seed"] = Json::array();
  for (const auto& s : r.seeds)
    j["per_seed"].push_back({{"seed", s.seed},
                             {"checkpoint", s.checkpoint},
                             {"train", groupJson(s.train)},
                             {"held_out", groupJson(s.held_out)},
                             {"seconds", s.seconds}});
  j["trials"] = Json::array();
  for (const auto& t : r.trials)
    j["trials"].push_back({{"seed", t.trial.seed},
                           {"group", t.trial.group},
                           {"trial", t.trial.index},
                           {"task_id", t.trial.task_id},
                           {"demo", t.trial.demo_file},
                           {"more_demos", t.trial.more_demo_files},
                           {"reset_seed", t.trial.reset_seed},
                           {"success", t.success},
                           {"steps", t.steps},
                           {"seconds", t.seconds},
                           {"error", t.error},
                           {"final_target_distance", jsonNumber(t.final_target_distance)},
                           {"final_distractor_distance", jsonNumber(t.final_distractor_distance)},
                           {"min_target_distance", jsonNumber(t.min_target_distance)},
                           {"success_step", t.success_step},
                           {"demo_success_hold_steps", t.demo_success_hold_steps}});
  // Invalid UTF-8 in a path or an error message is replaced, not a reason to lose the results.
  return j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace

std::string successText(const GroupRate& g) {
  if (g.trials == 0) return "n/a";
  return percent(g.rate()) + " % (" + pooledText(g) + ")";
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
     << " | " << groupCell(r.train(), r.pooledTrain()) << " | "
     << groupCell(r.heldOut(), r.pooledHeldOut()) << " | " << joined(c.seeds, ", ") << " | "
     << c.trials << " per group |\n\n";
  os << "Mean ± sample standard deviation of the seeds' rates; in brackets the trials of all "
        "seeds pooled with their 95 % interval (Wilson score; it covers the chance in which "
        "trials succeed, not how much another training seed would differ). Each trial "
        "conditions the policy on "
     << (c.demos_per_trial > 1 ? "up to " + std::to_string(c.demos_per_trial) + " demos of one task"
                               : std::string("one demo"))
     << " never used in training (labels' validation / held_out sections) and runs a fresh "
        "episode of that task.\n\n";
  os << "| seed | checkpoint | train | held-out | seconds |\n|---|---|---|---|---|\n";
  for (const auto& s : r.seeds)
    os << "| " << s.seed << " | " << (s.checkpoint.empty() ? "-" : s.checkpoint) << " | "
       << seedRateText(s.train) << " | " << seedRateText(s.held_out) << " | " << std::fixed
       << std::setprecision(1) << s.seconds << std::defaultfloat << " |\n";
  os << ruleComparisonText(r);
  os << failedEpisodesText(r);
  if (!r.videos.empty()) {
    os << "\nRollout videos (demo beside rollout):\n\n";
    for (const std::string& v : r.videos) os << "- [" << v << "](" << v << ")\n";
  }
  os << "\n- env: " << c.env << "\n- policy: " << c.policy
     << "\n- checkpoints: " << (r.checkpoint_step.empty() ? "-" : r.checkpoint_step)
     << "\n- dataset: " << c.dataset_dir << "\n- labels: " << c.labels_file
     << "\n- conditioning demos: "
     << (c.demos_dir.empty() ? "the labels' validation and held-out demos" : c.demos_dir)
     << "\n- dataset fingerprint (labels): " << r.dataset_fingerprint
     << "\n- dataset fingerprint (checkpoint): "
     << (r.checkpoint_fingerprint.empty() ? "-" : r.checkpoint_fingerprint)
     << "\n- success rule: " << ruleText(r.rule) << "\n- seeds: " << joined(c.seeds, ",")
     << "\n- trials: " << c.trials << " per seed and group\n- git commit: " << r.git_commit
     << "\n- started: " << r.started << "\n- compute time: " << std::fixed << std::setprecision(1)
     << r.compute_seconds << " s (" << std::setprecision(0) << r.total_steps << " steps)\n";
  return os.str();
}

std::vector<std::string> writeEvalReport(const EvalReport& r) {
  const EvalConfig& c = r.config;
  std::error_code ec;
  fs::create_directories(c.out_dir, ec);
  if (!fs::is_directory(c.out_dir, ec)) throw DataError("cannot create " + c.out_dir);
  const fs::path out(c.out_dir);
  std::vector<std::string> written;
  // results.json last: its presence says the evaluation is complete.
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

}  // namespace ssosil_learning
