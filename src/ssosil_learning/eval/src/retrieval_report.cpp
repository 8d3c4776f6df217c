#include "ssosil_learning/eval/retrieval_report.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/encoder_view.h"
#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string percent(double fraction) {
  std::ostringstream os;
  const double p = fraction * 100.0;
  if (std::fabs(p - std::round(p)) < 1e-6)
    os << static_cast<long>(std::lround(p)) << "%";
  else
    os << std::setprecision(3) << p << "%";
  return os.str();
}

// "15%" -> 15; unparsable -> -1 (sorted last).
double percentValue(const std::string& text) {
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return -1.0;
  }
}

// The experiment protocol's order (README, "Reproducing the results"); other names after.
int methodRank(const std::string& method) {
  static const std::array<const char*, 5> ORDER = {"Imitation", "+Contrastive", "+Contrastive+Aug",
                                                   "+Contrastive+Relabel",
                                                   "+Contrastive+Aug+Relabel"};
  const std::string base = method.substr(0, method.find(" x"));
  for (std::size_t i = 0; i < ORDER.size(); ++i)
    if (base == ORDER[i]) return static_cast<int>(i) * 100 + (base == method ? 0 : 1);
  return 1000;
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "encoder" : out;
}

std::vector<std::size_t> subsetEpisodes(const std::string& subset, const LabelSet& labels,
                                        const DemoDataset& dataset) {
  std::vector<std::string> files;
  if (subset == "training" || subset == "labelled")
    for (const auto& l : labels.labelled) files.push_back(l.file);
  if (subset == "training" || subset == "unlabelled")
    files.insert(files.end(), labels.unlabelled.begin(), labels.unlabelled.end());
  if (subset == "evaluation") {
    for (const auto& l : labels.validation) files.push_back(l.file);
    for (const auto& l : labels.held_out) files.push_back(l.file);
  }
  std::vector<std::size_t> out;
  for (const auto& f : files) {
    const long e = dataset.findEpisode(f);
    if (e < 0) throw DataError("report: " + f + " of the labels is not in the dataset");
    out.push_back(static_cast<std::size_t>(e));
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw DataError("report: subset '" + subset + "' has no demos");
  return out;
}

std::string scoreText(double mean, double std, std::size_t n) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << mean;
  if (n > 1) os << " ± " << std::setprecision(3) << std;
  return os.str();
}

}  // namespace

EncoderScores evaluateEncoder(const std::string& checkpoint, const DemoDataset& dataset,
                              const std::vector<int>& true_tasks, const std::vector<int>& ks,
                              const std::vector<std::size_t>& episodes, int threads) {
  const auto t0 = Clock::now();
  if (true_tasks.size() != dataset.numEpisodes())
    throw DataError("evaluateEncoder: " + std::to_string(true_tasks.size()) + " tasks for " +
                    std::to_string(dataset.numEpisodes()) + " demos");
  const Embedder embedder(checkpoint, threads);
  EncoderScores s;
  s.checkpoint_dir = embedder.checkpointDir();
  s.step = embedder.step();
  s.config = embedder.config();
  s.dim = embedder.dim();
  if (episodes.empty()) {
    for (std::size_t e = 0; e < dataset.numEpisodes(); ++e)
      if (true_tasks[e] >= 0) s.episodes.push_back(e);
  } else {
    for (std::size_t e : episodes) {
      if (e >= dataset.numEpisodes()) throw DataError("evaluateEncoder: episode out of range");
      if (true_tasks[e] >= 0) s.episodes.push_back(e);
    }
  }
  if (s.episodes.empty()) {
    s.seconds = secondsSince(t0);
    return s;
  }
  s.embeddings = detail::embedEpisodesOf(embedder, dataset, s.episodes);
  const std::size_t n = s.episodes.size();
  if (n >= 2 && !ks.empty()) {
    int k_max = 1;
    std::set<int> capped;
    for (int k : ks) {
      if (k < 1) throw ConfigError("evaluateEncoder: k must be >= 1");
      capped.insert(static_cast<int>(std::min<std::size_t>(k, n - 1)));
      k_max = std::max(k_max, static_cast<int>(std::min<std::size_t>(k, n - 1)));
    }
    KnnOptions options;
    options.k = k_max;
    options.threads = threads;
    const KnnResult knn = nearestNeighbours(s.embeddings, s.dim, options);
    std::vector<int> tasks;
    for (std::size_t e : s.episodes) tasks.push_back(true_tasks[e]);
    for (int k : capped) s.tr_scores.emplace_back(k, trScore(knn, tasks, k));
    s.by_task = retrievalByTask(knn, tasks);
  }
  s.seconds = secondsSince(t0);
  return s;
}

std::string describeMethod(const ExperimentConfig& config) {
  std::string m = config.loss.contrastive_weight > 0 ? "+Contrastive" : "Imitation";
  if (config.loss.self_supervised_weight > 0) m += "+Aug";
  if (config.phase.rfind("student_", 0) == 0) {
    m += "+Relabel";
    const std::string round = config.phase.substr(8);
    if (!round.empty() && round != "1") m += " x" + round;
  }
  return m;
}

void RetrievalReportOptions::validate() const {
  if (out_dir.empty()) throw ConfigError("report: out_dir is unset");
  if (ks.empty()) throw ConfigError("report: ks is empty");
  for (int k : ks)
    if (k < 1) throw ConfigError("report: every k must be >= 1, got " + std::to_string(k));
  if (subset != "all" && subset != "training" && subset != "labelled" && subset != "unlabelled" &&
      subset != "evaluation")
    throw ConfigError(
        "report: subset must be all, training, labelled, unlabelled or evaluation, "
        "got '" +
        subset + "'");
  if (threads <= 0) throw ConfigError("report: threads must be > 0");
  if (tsne_max_points < 10) throw ConfigError("report: tsne_max_points must be >= 10");
}

namespace {

// One encoder's row: its labels, method, scores and embeddings file (the i-th of the report).
RetrievalReportRow scoreEntry(const ReportEntry& entry, std::size_t i, const DemoDataset& dataset,
                              const std::vector<int>& true_tasks,
                              const RetrievalReportOptions& options, const fs::path& out) {
  RetrievalReportRow row;
  row.entry = entry;
  // The labels file: the report's, else the one the encoder was trained with.
  const Embedder probe(entry.checkpoint, options.threads);
  const ExperimentConfig& cfg = probe.config();
  row.labels_file = options.labels_file.empty() ? cfg.labels_file : options.labels_file;
  row.seed = cfg.seed;
  LabelSet labels;
  bool have_labels = false;
  try {
    if (!row.labels_file.empty()) {
      labels = LabelSet::load(row.labels_file);
      have_labels = true;
    }
  } catch (const DataError&) {
    if (options.subset != "all") throw;
  }
  if (row.entry.method.empty()) row.entry.method = describeMethod(cfg);
  if (row.entry.fraction.empty())
    row.entry.fraction = have_labels ? percent(labels.labelled_fraction) : "?";
  const std::vector<std::size_t> episodes = options.subset == "all"
                                                ? std::vector<std::size_t>{}
                                                : subsetEpisodes(options.subset, labels, dataset);
  row.scores =
      evaluateEncoder(entry.checkpoint, dataset, true_tasks, options.ks, episodes, options.threads);
  std::ostringstream name;
  name << std::setw(2) << std::setfill('0') << i + 1 << "_" << slug(row.entry.fraction) << "_"
       << slug(row.entry.method) << ".csv";
  row.embeddings_file = (out / "embeddings" / name.str()).string();
  writeEmbeddingsCsv(row.embeddings_file, dataset, row.scores.episodes, row.scores.embeddings,
                     row.scores.dim, have_labels ? &labels : nullptr, true_tasks);
  return row;
}

double scoreAt(const EncoderScores& s, int k) {
  for (const auto& [kk, v] : s.tr_scores)
    if (kk == k) return v;
  return std::nan("");
}

// t-SNE of every row's embeddings into <out>/tsne.png (or the reason it is not there).
void drawTsne(RetrievalReport& report, const RetrievalReportOptions& options, const fs::path& out) {
  const std::string script = findScript(options.tsne_script, "plot_tsne.py");
  if (!script.empty()) {
    const std::string png = (out / "tsne.png").string();
    std::string command = (fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3") +
                          std::string(" ") + shellQuote(script) + " --out " + shellQuote(png) +
                          " --max-points " + std::to_string(options.tsne_max_points);
    for (const auto& row : report.rows)
      command +=
          " " + shellQuote(row.embeddings_file + "=" + row.entry.fraction + " " + row.entry.method +
                           " (step " + std::to_string(row.scores.step) + ")");
    const auto [status, output] = runCommand(command + " 2>&1");
    if (status == 0 && fs::exists(png))
      report.tsne_file = png;
    else
      report.tsne_error = "t-SNE plot failed (" + script + "): " + output;
  } else if (options.tsne_script != "none") {
    report.tsne_error = "t-SNE plot skipped: scripts/plot_tsne.py not found";
  }
}

// Where retrieval fails: a row per true task, a column per encoder (the table above's #).
std::string byTaskMarkdown(const RetrievalReport& report) {
  std::map<int, std::size_t> items;  // the scored demos, the same for every encoder
  for (const auto& row : report.rows)
    for (const TaskRetrieval& t : row.scores.by_task) items[t.task] = t.items;
  if (items.empty()) return "";
  std::ostringstream md;
  md << "\n## TR@1 by true task\n\nPer encoder: the share of the task's demos whose nearest "
        "neighbour has their task, and in brackets the task that most of the others' nearest "
        "neighbours have, with how many.\n\n| Task | Demos |";
  for (std::size_t i = 0; i < report.rows.size(); ++i) md << " #" << i + 1 << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < report.rows.size(); ++i) md << "---|";
  md << "\n" << std::fixed << std::setprecision(3);
  for (const auto& [task, n] : items) {
    md << "| " << task << " | " << n << " |";
    for (const auto& row : report.rows) {
      const auto& bt = row.scores.by_task;
      const auto it = std::find_if(
          bt.begin(), bt.end(), [task = task](const TaskRetrieval& t) { return t.task == task; });
      if (it == bt.end()) {
        md << " – |";
        continue;
      }
      md << " " << it->tr1;
      if (it->confused_with >= 0) md << " (" << it->confused_with << ": " << it->confused << ")";
      md << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string reportMarkdown(const RetrievalReport& report, const std::vector<int>& ks,
                           const DemoDataset& dataset, const RetrievalReportOptions& options,
                           double seconds_so_far) {
  // Groups of (fraction, method): several seeds give mean ± std.
  std::vector<std::pair<std::string, std::string>> groups;
  for (const auto& row : report.rows) {
    const auto g = std::make_pair(row.entry.fraction, row.entry.method);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    const double fa = percentValue(a.first), fb = percentValue(b.first);
    if (fa != fb) return fa > fb;
    return methodRank(a.second) < methodRank(b.second);
  });

  std::ostringstream md;
  md << "# Trajectory retrieval (TR@k)\n\n"
     << "TR@k: for every scored demo, the share of its k nearest neighbours (L2 in the "
        "encoder's embedding, itself excluded) with its true task, averaged over the demos. "
        "k is capped at N - 1.\n\n"
     << "- dataset: `" << (dataset.dir().empty() ? "(in memory)" : dataset.dir()) << "` ("
     << dataset.env() << ", " << dataset.numEpisodes() << " demos, fingerprint "
     << dataset.fingerprint() << ")\n"
     << "- scored demos: " << options.subset << " ("
     << (report.rows.empty() ? 0 : report.rows.front().scores.episodes.size()) << ")\n"
     << "- git commit: " << options.git_commit << "\n"
     << "- created: " << utcNow() << "\n";
  md << "- compute: " << std::fixed << std::setprecision(1) << seconds_so_far << " s\n\n";
  md << "| Labelled | Method | n |";
  for (int k : ks) md << " TR@" << k << " |";
  md << "\n|---|---|---|";
  for (std::size_t i = 0; i < ks.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [fraction, method] : groups) {
    std::vector<const RetrievalReportRow*> members;
    for (const auto& row : report.rows)
      if (row.entry.fraction == fraction && row.entry.method == method) members.push_back(&row);
    md << "| " << fraction << " | " << method << " | " << members.size() << " |";
    for (int k : ks) {
      double sum = 0, sq = 0;
      std::size_t n = 0;
      for (const auto* m : members) {
        const double v = scoreAt(m->scores, k);
        if (std::isnan(v)) continue;
        sum += v;
        sq += v * v;
        ++n;
      }
      if (n == 0) {
        md << " – |";
        continue;
      }
      const double mean = sum / n;
      const double var = n > 1 ? std::max(0.0, (sq - n * mean * mean) / (n - 1)) : 0.0;
      md << " " << scoreText(mean, std::sqrt(var), n) << " |";
    }
    md << "\n";
  }
  md << "\nn: encoders (seeds) per row; mean ± sample std where n > 1.\n\n## Encoders\n\n"
     << "| # | Labelled | Method | Seed | Step | Checkpoint | Embeddings | Seconds |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < report.rows.size(); ++i) {
    const auto& row = report.rows[i];
    md << "| " << i + 1 << " | " << row.entry.fraction << " | " << row.entry.method << " | "
       << row.seed << " | " << row.scores.step << " | `" << row.scores.checkpoint_dir << "` | ["
       << fs::path(row.embeddings_file).filename().string() << "](embeddings/"
       << fs::path(row.embeddings_file).filename().string() << ") | " << std::setprecision(1)
       << row.scores.seconds << " |\n";
  }
  md << byTaskMarkdown(report);
  md << "\n## t-SNE of the embeddings, coloured by true task\n\n";
  if (!report.tsne_file.empty())
    md << "![t-SNE](tsne.png)\n\n(scripts/plot_tsne.py, at most " << options.tsne_max_points
       << " demos per encoder.)\n";
  else
    md << "Not drawn: " << (report.tsne_error.empty() ? "none asked for" : report.tsne_error)
       << "\n";

  return md.str();
}

std::string reportCsv(const RetrievalReport& report, const std::vector<int>& ks,
                      const DemoDataset& dataset, const RetrievalReportOptions& options) {
  std::ostringstream csv;
  csv << "labelled,method,seed,step,checkpoint,subset,num_demos";
  for (int k : ks) csv << ",tr_at_" << k;
  csv << ",dataset_fingerprint,labels_file,embeddings_file,git_commit,seconds\n";
  for (const auto& row : report.rows) {
    csv << csvField(row.entry.fraction) << "," << csvField(row.entry.method) << "," << row.seed
        << "," << row.scores.step << "," << csvField(row.scores.checkpoint_dir) << ","
        << options.subset << "," << row.scores.episodes.size();
    for (int k : ks) {
      const double v = scoreAt(row.scores, k);
      csv << "," << (std::isnan(v) ? std::string() : formatDouble(v));
    }
    csv << "," << dataset.fingerprint() << "," << csvField(row.labels_file) << ","
        << csvField(row.embeddings_file) << "," << options.git_commit << ","
        << formatDouble(row.scores.seconds) << "\n";
  }
  return csv.str();
}

}  // namespace

RetrievalReport writeRetrievalReport(const std::vector<ReportEntry>& entries,
                                     const DemoDataset& dataset, const std::vector<int>& true_tasks,
                                     const RetrievalReportOptions& options) {
  const auto t0 = Clock::now();
  options.validate();
  if (entries.empty()) throw ConfigError("report: no encoders to score");
  const fs::path out(options.out_dir);
  std::error_code ec;
  fs::create_directories(out / "embeddings", ec);
  if (!fs::is_directory(out / "embeddings"))
    throw LearningError("cannot create " + (out / "embeddings").string());

  RetrievalReport report;
  for (std::size_t i = 0; i < entries.size(); ++i)
    report.rows.push_back(scoreEntry(entries[i], i, dataset, true_tasks, options, out));

  // Columns: the union of the capped ks (one dataset: the same for every row).
  std::vector<int> ks;
  for (const auto& row : report.rows)
    for (const auto& [k, s] : row.scores.tr_scores)
      if (std::find(ks.begin(), ks.end(), k) == ks.end()) ks.push_back(k);
  std::sort(ks.begin(), ks.end());

  // t-SNE first, so the Markdown can say whether the picture exists.
  drawTsne(report, options, out);
  report.markdown_file = (out / "report.md").string();
  report.csv_file = (out / "report.csv").string();
  writeFileAtomically(report.markdown_file,
                      reportMarkdown(report, ks, dataset, options, secondsSince(t0)));
  writeFileAtomically(report.csv_file, reportCsv(report, ks, dataset, options));
  report.seconds = secondsSince(t0);
  return report;
}

}  // namespace ssosil_learning
