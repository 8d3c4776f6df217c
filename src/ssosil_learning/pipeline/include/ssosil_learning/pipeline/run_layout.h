#pragma once

#include <string>
#include <vector>

namespace ssosil_learning {

struct ReportEntry;  // eval/retrieval_report.h

// A pipeline directory, the one place that names its files and folders:
//   <dir>/pipeline.yaml           the summary (pipeline.h)
//   <dir>/teacher/                phase "teacher": a trainer run dir, <phase>/phase.yaml once done
//   <dir>/relabel_round_<r>/      round r's pseudo-pairs (relabeler.h)
//   <dir>/student_<r>/            phase "student_<r>"
//   <dir>/report/                 the retrieval report of every trained phase
constexpr const char* PIPELINE_SUMMARY_FILE = "pipeline.yaml";
constexpr const char* PHASE_FILE = "phase.yaml";
constexpr const char* PIPELINE_REPORT_DIR = "report";
constexpr const char* TEACHER_PHASE = "teacher";

std::string studentPhase(int round);  // "student_<r>"
std::string relabelPhase(int round);  // "relabel_round_<r>"
// r of "student_<r>", 0 for "teacher", -1 for any other name.
int trainerRound(const std::string& phase);
// r of "relabel_round_<r>", -1 for any other name.
int relabelRound(const std::string& phase);

std::string phaseDir(const std::string& pipeline_dir, const std::string& phase);
std::string relabelDir(const std::string& pipeline_dir, int round);
// The run whose encoder relabels round r: the teacher for round 1, student r-1 after.
std::string relabellingRunDir(const std::string& pipeline_dir, int round);
std::string reportDir(const std::string& pipeline_dir);
// The teacher and the students 1, 2, ... in order, as far as each has a checkpoint.
std::vector<std::string> trainedRunDirs(const std::string& pipeline_dir);
// The same as rows of a retrieval report; throws ConfigError when none is trained.
std::vector<ReportEntry> pipelineReportEntries(const std::string& pipeline_dir);

}  // namespace ssosil_learning
