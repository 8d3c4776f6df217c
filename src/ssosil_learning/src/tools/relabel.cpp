// relabel: one relabel (pseudo-pairs from a teacher's embedding) without ROS, e.g. to compare
// pair selections on one teacher before training students on them.

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "cli_args.h"
#include "ssosil_learning/demo_dataset.h"
#include "ssosil_learning/labels.h"
#include "ssosil_learning/relabeler.h"

namespace {

const char* USAGE =
    "usage: relabel --teacher DIR --dataset DIR --labels FILE --out DIR [--round R] [--k K]\n"
    "               [--selection knn|mutual|propagation|kmeans|self] [--min-confidence C]\n"
    "               [--neighbours unlabelled|training] [--index flat|ivf|hnsw] [--threads N]\n"
    "\n"
    "Embeds the training demos with the teacher's encoder and writes the pseudo-pairs of the\n"
    "unlabelled demos to OUT/relabel_round_<R>/ (embeddings.csv, pseudo_pairs.csv,\n"
    "relabel.yaml), as train.launch and the /relabel service do.\n"
    "\n"
    "  --teacher DIR          checkpoint or run directory (its latest checkpoint)\n"
    "  --dataset DIR          the demo bags the teacher was trained on\n"
    "  --labels FILE          labels file (its unlabelled demos are the queries)\n"
    "  --out DIR              pipeline directory the round is written into\n"
    "  --round R              round number of the output directory (default 1)\n"
    "  --k K                  pairs per unlabelled demo, at most (default 10)\n"
    "  --selection S          which neighbours become pairs (default knn)\n"
    "  --min-confidence C     propagation / kmeans: pseudo-task confidence cut (default 0)\n"
    "  --neighbours P         neighbour pool (default unlabelled)\n"
    "  --index I              kNN index (default flat)\n"
    "  --threads N            torch and FAISS threads (default 2)\n"
    "\n"
    "Prints the number of pairs, the unlabelled demos they cover and, from the bags' ground\n"
    "truth (evaluation only), their precision. Exit status 1 on any error.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  try {
    const cli::Args args =
        cli::parseArgs(argc, argv,
                       {"teacher", "dataset", "labels", "out", "round", "k", "selection",
                        "min-confidence", "neighbours", "index", "threads"},
                       {});
    if (args.help) {
      std::cout << USAGE;
      return 0;
    }
    if (!args.positional.empty())
      throw cli::UsageError("unexpected argument '" + args.positional[0] + "'");
    for (const char* required : {"teacher", "dataset", "labels", "out"})
      if (!args.has(required)) throw cli::UsageError(std::string("--") + required + " is required");

    RelabelRequest request;
    request.teacher_checkpoint = args.get("teacher", "");
    request.pipeline_dir = args.get("out", "");
    request.round = static_cast<int>(cli::toLong("round", args.get("round", "1")));
    request.k = static_cast<int>(cli::toLong("k", args.get("k", "10")));
    request.selection = args.get("selection", request.selection);
    request.min_confidence = cli::toDouble("min-confidence", args.get("min-confidence", "0"));
    request.neighbours = args.get("neighbours", request.neighbours);
    request.index = args.get("index", request.index);
    request.threads = static_cast<int>(cli::toLong("threads", args.get("threads", "2")));
    request.validate();  // before the (long) load

    const DemoDataset dataset = DemoDataset::load(args.get("dataset", ""));
    const LabelSet labels = LabelSet::load(args.get("labels", ""));
    RelabelHooks hooks;
    hooks.log = [](const std::string& m) { std::cerr << m << "\n"; };
    const RelabelResult r = relabel(request, dataset, labels, hooks);
    std::printf(
        "selection %s k %d min_confidence %g: %zu pairs, %zu of %zu unlabelled demos "
        "covered (%.3f)\n",
        request.selection.c_str(), r.k, request.min_confidence, r.num_pairs, r.num_covered,
        r.num_unlabelled,
        r.num_unlabelled ? static_cast<double>(r.num_covered) / r.num_unlabelled : 0.0);
    if (r.tr_score >= 0) std::printf("pair precision %.3f\n", r.tr_score);
    if (r.pseudo_task_accuracy >= 0)
      std::printf("pseudo-task accuracy of the covered demos %.3f\n", r.pseudo_task_accuracy);
    std::printf("wrote %s\n", r.dir.c_str());
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << "relabel: " << e.what() << "\n(see relabel --help)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "relabel: " << e.what() << "\n";
    return 1;
  }
}
