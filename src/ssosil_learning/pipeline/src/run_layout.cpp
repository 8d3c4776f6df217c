#include "ssosil_learning/pipeline/run_layout.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

constexpr const char* STUDENT_PREFIX = "student_";
constexpr const char* RELABEL_PREFIX = "relabel_round_";

// n of "<prefix><n>" (n >= 1, digits only), else -1.
int numberAfter(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return -1;
  const std::string digits = name.substr(prefix.size());
  if (digits.empty() || digits.size() > 6 ||
      !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
    return -1;
  const int n = std::stoi(digits);
  return n >= 1 ? n : -1;
}

}  // namespace

std::string studentPhase(int round) { return STUDENT_PREFIX + std::to_string(round); }
std::string relabelPhase(int round) { return RELABEL_PREFIX + std::to_string(round); }

int trainerRound(const std::string& phase) {
  return phase == TEACHER_PHASE ? 0 : numberAfter(phase, STUDENT_PREFIX);
}
int relabelRound(const std::string& phase) { return numberAfter(phase, RELABEL_PREFIX); }

std::string phaseDir(const std::string& pipeline_dir, const std::string& phase) {
  return (fs::path(pipeline_dir) / phase).string();
}
std::string relabelDir(const std::string& pipeline_dir, int round) {
  return phaseDir(pipeline_dir, relabelPhase(round));
}
std::string relabellingRunDir(const std::string& pipeline_dir, int round) {
  return phaseDir(pipeline_dir, round <= 1 ? std::string(TEACHER_PHASE) : studentPhase(round - 1));
}
std::string reportDir(const std::string& pipeline_dir) {
  return phaseDir(pipeline_dir, PIPELINE_REPORT_DIR);
}

std::vector<std::string> trainedRunDirs(const std::string& pipeline_dir) {
  std::vector<std::string> out;
  if (!hasCheckpoint(phaseDir(pipeline_dir, TEACHER_PHASE))) return out;
  out.push_back(phaseDir(pipeline_dir, TEACHER_PHASE));
  for (int r = 1; hasCheckpoint(phaseDir(pipeline_dir, studentPhase(r))); ++r)
    out.push_back(phaseDir(pipeline_dir, studentPhase(r)));
  return out;
}

std::vector<ReportEntry> pipelineReportEntries(const std::string& pipeline_dir) {
  std::vector<ReportEntry> out;
  for (const std::string& dir : trainedRunDirs(pipeline_dir)) out.push_back({dir, "", ""});
  if (out.empty()) throw ConfigError("report: no trained phase in pipeline dir " + pipeline_dir);
  return out;
}

}  // namespace ssosil_learning
