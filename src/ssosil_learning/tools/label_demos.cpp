// label_demos: writes a page that shows every demo of a directory, grouped by cluster, with
// the ones worth labelling first; the user names tasks there and saves labels.yaml.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/label/demo_proposal.h"
#include "ssosil_learning/label/label_page.h"
#include "ssosil_learning/label/last_frame_embedding.h"
#include "ssosil_learning/relabel/demo_clusters.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/pair_selection.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"
#include "tool_cli.h"

namespace {

using namespace ssosil_learning;

const char* DESCRIPTION =
    "Writes a labelling page for the demo bags in DIR: open OUT/index.html in a browser (from\n"
    "disk, no server), name the task of a few demos (or of a whole cluster) and save\n"
    "labels.yaml, the labels file train.launch and the tools take. --check validates such a\n"
    "file against DIR instead.";

int check(const std::string& dir, const std::string& labels_file, DatasetLoadOptions load) {
  load.keep_frames = false;
  const DemoDataset dataset = DemoDataset::load(dir, load);
  const LabelSet labels = LabelSet::load(labels_file);
  const int num_tasks = numTasksForLabels(dataset.env(), labels);
  labels.validate(dataset, num_tasks);
  std::map<int, int> per_task;
  for (const LabelledDemo& d : labels.labelled) ++per_task[d.task_id];
  std::printf("%s: valid for %s (%zu demos): %zu labelled, %zu unlabelled\n", labels_file.c_str(),
              dir.c_str(), dataset.numEpisodes(), labels.labelled.size(), labels.unlabelled.size());
  for (const auto& [task, n] : per_task)
    std::printf("  %-32s %d labelled\n", labels.taskText(task).c_str(), n);
  const std::string unpaired = labels.unpairedText(num_tasks);
  if (!unpaired.empty())
    std::printf(
        "warning: no labelled pair for %s: those tasks are learnt from their unlabelled "
        "demos only\n",
        unpaired.c_str());
  return 0;
}

// OUT/proposed.yaml: the proposed demos' files, best first, for scripts that label them.
void writeProposals(const DemoDataset& dataset, const LabelPageRequest& page,
                    const std::string& out) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "dataset" << YAML::Value << dataset.dir();
  y << YAML::Key << "fingerprint" << YAML::Value << dataset.fingerprint();
  y << YAML::Key << "strategy" << YAML::Value << page.proposal;
  y << YAML::Key << "seed" << YAML::Value << page.seed;
  y << YAML::Key << "grouping" << YAML::Value << page.grouping;
  y << YAML::Key << "proposed" << YAML::Value << YAML::BeginSeq;
  for (const std::size_t e : page.proposed) y << dataset.episode(e).file;
  y << YAML::EndSeq << YAML::EndMap;
  writeFileAtomically(out + "/proposed.yaml", std::string(y.c_str()) + "\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(DESCRIPTION, "label_demos");
  std::string dir, out, teacher, labels_file, check_file, robot_file;
  ProposalRequest proposal;
  LabelPageRequest page;
  int clusters = 0, threads = 2;
  bool skip_invalid = false;
  app.add_option("--dataset", dir, "directory of demo bags (*.bag)")->required();
  app.add_option("--out", out, "directory of the page (default DIR/label_page)");
  app.add_option("--teacher", teacher,
                 "a trained run or checkpoint: group and propose demos by its embedding "
                 "(default: by their last frames, a rough guide)");
  app.add_option("--labels", labels_file,
                 "a labels file: its tasks fill the page, its labelled demos steer the proposal "
                 "and give each unlabelled demo a guessed task");
  app.add_option("--propose", proposal.count, "demos to propose for labelling first (0: none)")
      ->capture_default_str();
  app.add_option("--strategy", proposal.strategy,
                 std::string("how to propose: ") + PROPOSAL_STRATEGY_NAMES)
      ->capture_default_str();
  app.add_option("--clusters", clusters,
                 "clusters to group the demos in (default: sqrt(demos / 2), at most a built-in "
                 "env's task count)");
  app.add_option("--seed", proposal.seed, "seed of clustering, proposal and the labels file")
      ->capture_default_str();
  app.add_option("--thumb", page.thumb, "pixels per side of a frame on the page")
      ->capture_default_str();
  app.add_option("--frames", page.max_frames, "frames per demo's animation")->capture_default_str();
  app.add_option("--threads", threads, "torch threads of the teacher's embedding")
      ->capture_default_str();
  app.add_option("--robot", robot_file,
                 "robot file of bags recorded from a robot's topics (its camera and commands)");
  app.add_flag("--skip-invalid", skip_invalid, "skip broken bags (listed with why)");
  app.add_option("--check", check_file, "validate this labels file against DIR and exit");
  return cli::runTool(app, argc, argv, [&] {
    DatasetLoadOptions load = robotLoadOptions(robot_file);
    load.skip_invalid = skip_invalid;
    load.require_actions = false;  // a demo to look at needs only its frames
    if (!check_file.empty()) return check(dir, check_file, load);
    if (proposal.count > 0 && !isProposalStrategy(proposal.strategy))
      throw cli::UsageError(std::string("--strategy must be ") + PROPOSAL_STRATEGY_NAMES);
    if (out.empty()) out = dir + "/label_page";

    const DemoDataset dataset = DemoDataset::load(dir, load);
    for (const std::string& s : dataset.skipped()) std::cerr << "skipped " << s << "\n";
    if (dataset.numEpisodes() == 0) throw DataError(dir + ": no demos to label");
    const std::size_t n = dataset.numEpisodes();

    std::vector<float> embeddings;
    int dim = 0;
    if (!teacher.empty()) {
      const Embedder embedder(teacher, threads);
      embeddings = embedder.embed(dataset);
      dim = embedder.dim();
      page.grouping = "the embedding of " + embedder.checkpointDir();
    } else {
      const int side = 8;
      embeddings = lastFrameEmbedding(dataset, side);
      dim = side * side * 3;
      page.grouping = "their last frames (no --teacher: a rough guide)";
    }

    page.demos.resize(n);
    std::vector<int> row_tasks(n, -1);
    LabelSet labels;
    if (!labels_file.empty()) {
      labels = LabelSet::load(labels_file);
      page.task_names = labels.task_names;
      for (const auto* section : {&labels.labelled, &labels.validation})
        for (const LabelledDemo& d : *section) {
          const long e = dataset.findEpisode(d.file);
          if (e < 0) throw DataError(labels_file + ": " + d.file + " is not a demo of " + dir);
          page.demos[e].task = labels.taskName(d.task_id);
          row_tasks[e] = d.task_id;
        }
      // Each unlabelled demo's likeliest task by the labelled ones (a k-means seeded with
      // them, as relabelling's "kmeans" selection), for the user to confirm or correct.
      const long unlabelled = std::count(row_tasks.begin(), row_tasks.end(), -1);
      if (unlabelled > 0 && unlabelled < static_cast<long>(n)) {
        const PseudoTasks guess = seededKMeans(embeddings, dim, row_tasks);
        for (std::size_t e = 0; e < n; ++e)
          if (row_tasks[e] < 0) {
            page.demos[e].pseudo_task = labels.taskName(guess.task[e]);
            page.demos[e].confidence = guess.confidence[e];
          }
      }
    }
    try {
      const std::vector<EpisodeTruth> truth = readEpisodeTruth(dataset);
      for (std::size_t e = 0; e < n; ++e) {
        page.demos[e].source = truth[e].source;
        // A stock recording says nothing of success.
        if (dataset.episode(e).verified) page.demos[e].success = truth[e].success ? 1 : 0;
      }
    } catch (const DataError& e) {
      std::cerr << "label_demos: sources not shown: " << e.what() << "\n";
    }

    if (clusters <= 0) {
      // The usual rule of thumb, at most the built-in env's task count.
      clusters = std::max(2, static_cast<int>(std::lround(std::sqrt(n / 2.0))));
      try {
        clusters = std::min(clusters, numTasksForEnv(dataset.env()));
      } catch (const DataError&) {
      }
    }
    page.clusters = clusterDemos(embeddings, dim, clusters, proposal.seed);
    if (proposal.count > 0) {
      page.proposed = proposeDemos(embeddings, dim, row_tasks, proposal);
      page.proposal = proposal.strategy;
    }
    page.out_dir = out;
    page.seed = proposal.seed;
    const LabelPageSummary summary = writeLabelPage(dataset, page);
    if (!page.proposed.empty()) writeProposals(dataset, page, out);
    const std::string by = page.proposed.empty() ? "" : " by '" + proposal.strategy + "'";
    std::printf("wrote %s: %zu demos in %d clusters by %s, %zu proposed%s, %.1f MB of frames\n",
                summary.page.c_str(), summary.demos, page.clusters.count, page.grouping.c_str(),
                page.proposed.size(), by.c_str(), summary.frame_bytes / 1e6);
    return 0;
  });
}
