// A relabel round's files: pseudo_pairs.csv and relabel.yaml written, a complete round read back.
#include "relabel_files.h"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/relabel/relabel_settings.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace detail {

// The files of a complete round, as relabel.yaml lists them.
std::vector<std::string> roundFiles(bool pseudo_labels) {
  std::vector<std::string> files = {EMBEDDINGS_FILE, PAIRS_FILE, SUMMARY_FILE};
  if (pseudo_labels) files.push_back(PSEUDO_LABELS_FILE);
  return files;
}

void writePairs(const std::string& path, const DemoDataset& dataset, const PseudoPairs& pp,
                const std::vector<int>& true_tasks) {
  // k * N lines (1.6 M for 8000 demos at k = 200); file names quoted once per episode.
  std::vector<std::string> names(dataset.numEpisodes());
  for (std::size_t e = 0; e < names.size(); ++e) names[e] = csvField(dataset.episode(e).file);
  const auto name = [&](std::size_t e) -> const std::string& { return names[e]; };
  BlockWriter out(path);
  std::string& buf = out.buffer();
  buf = "query_file,neighbour_file,query_episode,neighbour_episode,rank,distance,same_task\n";
  for (std::size_t i = 0; i < pp.pairs.size(); ++i) {
    const auto [a, b] = pp.pairs[i];
    buf += name(a);
    buf += ',';
    buf += name(b);
    buf += ',';
    appendInt(buf, static_cast<long long>(a));
    buf += ',';
    appendInt(buf, static_cast<long long>(b));
    buf += ',';
    appendInt(buf, pp.ranks[i]);
    buf += ',';
    appendFloat(buf, pp.distances[i]);
    buf += ',';
    if (!true_tasks.empty() && true_tasks[a] >= 0 && true_tasks[b] >= 0)
      buf += true_tasks[a] == true_tasks[b] ? '1' : '0';
    buf += '\n';
    out.flushIfFull();
  }
  out.close();
}

std::string summaryYaml(const RelabelRequest& req, const RelabelResult& r,
                        const DemoDataset& dataset, const LabelSet& labels, unsigned teacher_seed,
                        std::size_t pool_size) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "round" << YAML::Value << r.round;
  y << YAML::Key << "k" << YAML::Value << r.k;
  y << YAML::Key << "request" << YAML::Value << YAML::BeginMap;
  emitRelabelSettings(y, req);
  if (req.label_clusters > 0) y << YAML::Key << "seed" << YAML::Value << req.seed;
  y << YAML::Key << "threads" << YAML::Value << req.threads;
  y << YAML::Key << "report_ks" << YAML::Value << YAML::Flow << req.report_ks;
  y << YAML::EndMap;
  y << YAML::Key << "teacher_checkpoint" << YAML::Value << r.teacher_checkpoint;
  y << YAML::Key << "teacher_step" << YAML::Value << r.teacher_step;
  y << YAML::Key << "seed" << YAML::Value << teacher_seed;
  y << YAML::Key << "dataset_dir" << YAML::Value << absolutePath(dataset.dir());
  y << YAML::Key << "dataset_fingerprint" << YAML::Value << r.dataset_fingerprint;
  y << YAML::Key << "labels_fingerprint" << YAML::Value << labels.dataset_fingerprint;
  y << YAML::Key << "labelled_fraction" << YAML::Value << formatDouble(labels.labelled_fraction);
  y << YAML::Key << "num_demos" << YAML::Value << r.num_demos;
  y << YAML::Key << "num_labelled" << YAML::Value << r.num_labelled;
  y << YAML::Key << "num_unlabelled" << YAML::Value << r.num_unlabelled;
  y << YAML::Key << "pool_size" << YAML::Value << pool_size;
  y << YAML::Key << "num_pairs" << YAML::Value << r.num_pairs;
  y << YAML::Key << "num_covered" << YAML::Value << r.num_covered;
  if (req.label_clusters > 0) {
    y << YAML::Key << "num_pseudo_labelled" << YAML::Value << r.num_pseudo_labelled;
    y << YAML::Key << "pseudo_labels" << YAML::Value << PSEUDO_LABELS_FILE;
    // Evaluation only, like tr_score.
    y << YAML::Key << "pseudo_label_accuracy" << YAML::Value
      << formatDouble(r.pseudo_label_accuracy);
  }
  // Evaluation only: share of same-task pairs (-1: no ground truth) and TR@k of the queries.
  y << YAML::Key << "tr_score" << YAML::Value << formatDouble(r.tr_score);
  y << YAML::Key << "pseudo_task_accuracy" << YAML::Value << formatDouble(r.pseudo_task_accuracy);
  y << YAML::Key << "tr_scores" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, s] : r.tr_scores) y << YAML::Key << k << YAML::Value << formatDouble(s);
  y << YAML::EndMap;
  y << YAML::Key << "embed_seconds" << YAML::Value << formatDouble(r.embed_seconds);
  y << YAML::Key << "knn_seconds" << YAML::Value << formatDouble(r.knn_seconds);
  y << YAML::Key << "seconds" << YAML::Value << formatDouble(r.seconds);
  y << YAML::Key << "git_commit" << YAML::Value << r.git_commit;
  y << YAML::Key << "created" << YAML::Value << utcNow();
  y << YAML::Key << "files" << YAML::Value << YAML::Flow << roundFiles(req.label_clusters > 0);
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace detail

namespace {

// The round's files (relabel_files.h).
using detail::PAIRS_FILE;
using detail::roundFiles;
using detail::SUMMARY_FILE;

}  // namespace

bool relabelComplete(const std::string& dir) {
  recoverDir(dir);
  std::error_code ec;
  for (const std::string& f : roundFiles(false))
    if (!fs::is_regular_file(fs::path(dir) / f, ec)) return false;
  return true;
}

RelabelResult loadRelabelResult(const std::string& dir, const DemoDataset& dataset) {
  if (!relabelComplete(dir)) throw DataError("relabel result " + dir + " is missing or incomplete");
  RelabelResult r;
  r.dir = absolutePath(dir);
  const std::string summary = (fs::path(dir) / SUMMARY_FILE).string();
  try {
    const YAML::Node n = YAML::LoadFile(summary);
    r.round = n["round"].as<int>();
    r.k = n["k"].as<int>();
    r.teacher_checkpoint = n["teacher_checkpoint"].as<std::string>("");
    r.teacher_step = n["teacher_step"].as<std::int64_t>(0);
    r.dataset_fingerprint = n["dataset_fingerprint"].as<std::string>("");
    r.num_demos = n["num_demos"].as<std::size_t>(0);
    r.num_labelled = n["num_labelled"].as<std::size_t>(0);
    r.num_unlabelled = n["num_unlabelled"].as<std::size_t>(0);
    r.num_pairs = n["num_pairs"].as<std::size_t>(0);
    r.num_covered = n["num_covered"].as<std::size_t>(r.num_unlabelled);  // knn: every query
    r.tr_score = n["tr_score"].as<double>(-1.0);
    r.pseudo_task_accuracy = n["pseudo_task_accuracy"].as<double>(-1.0);
    r.num_pseudo_labelled = n["num_pseudo_labelled"].as<std::size_t>(0);
    r.pseudo_label_accuracy = n["pseudo_label_accuracy"].as<double>(-1.0);
    if (n["pseudo_labels"])
      r.labels_file = (fs::path(r.dir) / n["pseudo_labels"].as<std::string>()).string();
    if (const YAML::Node scores = n["tr_scores"])
      for (const auto& kv : scores)
        r.tr_scores.emplace_back(kv.first.as<int>(), kv.second.as<double>());
    r.embed_seconds = n["embed_seconds"].as<double>(0.0);
    r.knn_seconds = n["knn_seconds"].as<double>(0.0);
    r.seconds = n["seconds"].as<double>(0.0);
    r.git_commit = n["git_commit"].as<std::string>("unknown");
  } catch (const YAML::Exception& e) {
    throw DataError("relabel summary " + summary + ": " + e.what());
  }
  if (!r.dataset_fingerprint.empty() && r.dataset_fingerprint != dataset.fingerprint())
    throw DataError("relabel result " + dir + " was made on dataset " + r.dataset_fingerprint +
                    ", this one is " + dataset.fingerprint());

  // Pairs by file name: only the two file columns are read (same_task is evaluation only).
  const std::string pairs_path = (fs::path(dir) / PAIRS_FILE).string();
  std::ifstream in(pairs_path);
  std::string line;
  std::getline(in, line);
  const auto header = parseCsvLine(line);
  if (header.size() < 2 || header[0] != "query_file" || header[1] != "neighbour_file")
    throw DataError(pairs_path + ": not a pseudo-pair file (header '" + line + "')");
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto fields = parseCsvLine(line);
    if (fields.size() < 2)
      throw DataError(pairs_path + ":" + std::to_string(line_no) + ": too few fields");
    const long a = dataset.findEpisode(fields[0]);
    const long b = dataset.findEpisode(fields[1]);
    if (a < 0 || b < 0)
      throw DataError(pairs_path + ":" + std::to_string(line_no) + ": " +
                      (a < 0 ? fields[0] : fields[1]) + " is not in the dataset");
    r.pairs.emplace_back(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
  }
  if (r.pairs.size() != r.num_pairs)
    throw DataError(pairs_path + ": " + std::to_string(r.pairs.size()) + " pairs, " + summary +
                    " says " + std::to_string(r.num_pairs));
  for (const std::string& f : roundFiles(false)) r.files.push_back((fs::path(r.dir) / f).string());
  r.pairs_file = (fs::path(r.dir) / PAIRS_FILE).string();
  if (!r.labels_file.empty()) {
    if (!fs::is_regular_file(r.labels_file))
      throw DataError("relabel result " + dir + ": " + summary + " names " + r.labels_file +
                      ", which is missing");
    r.files.push_back(r.labels_file);
  }
  return r;
}

}  // namespace ssosil_learning
