// relabel: one relabel (pseudo-pairs from a teacher's embedding) without ROS, e.g. to compare
// pair selections on one teacher before training students on them.

#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "config_options.h"
#include "local_workers.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(
      "Embeds the training demos with the teacher's encoder and writes the pseudo-pairs of the\n"
      "unlabelled demos to OUT/relabel_round_<R>/ (embeddings.csv, pseudo_pairs.csv,\n"
      "relabel.yaml), as train.launch and the /relabel service do. Prints the number of pairs,\n"
      "the unlabelled demos they cover and, from the bags' ground truth (evaluation only),\n"
      "their precision.",
      "relabel");
  RelabelRequest request;
  std::string dataset_dir, labels_file, pipeline_dir;
  app.add_option("--teacher", request.teacher_checkpoint,
                 "checkpoint or run directory (its latest checkpoint)")
      ->required();
  app.add_option("--dataset", dataset_dir, "the demo bags the teacher was trained on")->required();
  app.add_option("--labels", labels_file, "labels file (its unlabelled demos are the queries)")
      ->required();
  app.add_option("--out", pipeline_dir, "pipeline directory the round is written into")->required();
  app.add_option("--round", request.round, "round number of the output directory")
      ->capture_default_str();
  visitRelabelSettings(request, cli::settingFlags(app));
  app.add_option("--seed", request.seed, "seed of the clusters' k-means")->capture_default_str();
  app.add_option("--threads", request.threads, "torch and FAISS threads")->capture_default_str();
  cli::DistributedCliOptions distributed(app);
  return cli::runTool(app, argc, argv, [&] {
    request.out_dir = relabelDir(pipeline_dir, request.round);
    request.validate();  // before the (long) load
    const DistributedOptions workers = distributed.get();
    const auto others =
        cli::startLocalWorkers(distributed.startsTheOthers(), argc, argv, workers.workers);
    const DemoDataset dataset = DemoDataset::load(dataset_dir);
    const LabelSet labels = LabelSet::load(labels_file);
    RelabelHooks hooks;
    hooks.log = [](const std::string& m) { std::cerr << m << "\n"; };
    hooks.true_tasks = readTrueTasks;  // the TR scores only
    if (workers.enabled())             // every worker must relabel the same thing
      hooks.group = joinWorkers(
          workers, relabelSettingsYaml(request) + "\nteacher " + request.teacher_checkpoint +
                       " round " + std::to_string(request.round) + " dataset " +
                       dataset.fingerprint() + " labels " + labels.trainingDigest());
    const RelabelResult r = relabel(request, dataset, labels, hooks);
    if (others) others->wait();
    std::printf("embedding %.3f s, kNN %.3f s%s\n", r.embed_seconds, r.knn_seconds,
                workers.enabled() ? " (this worker)" : "");
    if (workers.rank != 0) return 0;
    std::printf(
        "selection %s k %d min_confidence %g: %zu pairs, %zu of %zu unlabelled demos "
        "covered (%.3f)\n",
        request.selection.c_str(), r.k, request.min_confidence, r.num_pairs, r.num_covered,
        r.num_unlabelled,
        r.num_unlabelled ? static_cast<double>(r.num_covered) / r.num_unlabelled : 0.0);
    if (r.tr_score >= 0) std::printf("pair precision %.3f\n", r.tr_score);
    if (request.label_clusters > 0)
      std::printf("%zu unlabelled demos pseudo-labelled (%s)%s\n", r.num_pseudo_labelled,
                  r.labels_file.c_str(),
                  r.pseudo_label_accuracy >= 0
                      ? (", accuracy " + std::to_string(r.pseudo_label_accuracy)).c_str()
                      : "");
    if (r.pseudo_task_accuracy >= 0)
      std::printf("pseudo-task accuracy of the covered demos %.3f\n", r.pseudo_task_accuracy);
    std::printf("wrote %s\n", r.dir.c_str());
    return 0;
  });
}
