// make_split: writes the labels file of a dataset for one labelled fraction and seed.

#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cli_args.h"
#include "ssosil_learning/demo_dataset.h"
#include "ssosil_learning/ground_truth.h"
#include "ssosil_learning/labels.h"

namespace {

const char* USAGE =
    "usage: make_split --dataset DIR --fraction F [--seed S] [--held-out T[,T...]]\n"
    "                  [--validation V] [--out FILE] [--skip-invalid]\n"
    "\n"
    "Makes a seeded, per-task stratified, episode-level split of the demo bags in DIR and\n"
    "writes it as a labels file (YAML).\n"
    "\n"
    "  --dataset DIR      directory of demo bags (*.bag)\n"
    "  --fraction F       labelled fraction of each training task's training demos, (0, 1]\n"
    "  --seed S           split seed (default 0)\n"
    "  --held-out T,...   task ids held out of training entirely (default none)\n"
    "  --validation V     fraction of each training task's demos kept for validation,\n"
    "                     [0, 1) (default 0.1)\n"
    "  --out FILE         output (default DIR/labels_<100F>_seed<S>.yaml)\n"
    "  --skip-invalid     skip broken bags (listed with why) instead of failing; a\n"
    "                     directory mixing envs or image sizes fails either way\n"
    "\n"
    "Tasks: 10 for pointmass, 30 for pinpad. Exit status 1 on any error.\n";

std::string percentText(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", fraction * 100.0);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  try {
    const cli::Args args =
        cli::parseArgs(argc, argv, {"dataset", "fraction", "seed", "held-out", "validation", "out"},
                       {"skip-invalid"});
    if (args.help) {
      std::cout << USAGE;
      return 0;
    }
    if (!args.positional.empty())
      throw cli::UsageError("unexpected argument '" + args.positional[0] + "'");
    if (!args.has("dataset")) throw cli::UsageError("--dataset is required");
    if (!args.has("fraction")) throw cli::UsageError("--fraction is required");

    const std::string dir = args.get("dataset", "");
    SplitOptions split;
    split.labelled_fraction = cli::toDouble("fraction", args.get("fraction", ""));
    const long seed = cli::toLong("seed", args.get("seed", "0"));
    if (seed < 0 || seed > 0xffffffffL) throw cli::UsageError("--seed must be in 0..2^32-1");
    split.seed = static_cast<std::uint32_t>(seed);
    split.validation_fraction = cli::toDouble("validation", args.get("validation", "0.1"));
    if (args.has("held-out"))
      split.held_out_tasks = cli::toIntList("held-out", args.get("held-out", ""));
    const std::string out =
        args.get("out", dir + "/labels_" + percentText(split.labelled_fraction) + "_seed" +
                            std::to_string(split.seed) + ".yaml");

    split.validate();  // before the (long) load

    DatasetLoadOptions load;
    load.skip_invalid = args.flag("skip-invalid");
    load.keep_frames = false;  // the split needs names and tasks, not pixels
    const DemoDataset dataset = DemoDataset::load(dir, load);
    for (const std::string& s : dataset.skipped()) std::cerr << "skipped " << s << "\n";
    const int num_tasks = numTasksForEnv(dataset.env());

    const std::vector<EpisodeTruth> truth = readEpisodeTruth(dataset);
    std::vector<int> tasks;
    std::map<int, std::string> names;
    for (const EpisodeTruth& t : truth) {
      tasks.push_back(t.task_id);
      names.emplace(t.task_id, t.task_name);
    }
    const LabelSet labels = makeSplit(dataset, tasks, num_tasks, split);
    labels.validate(dataset, num_tasks);
    labels.save(out);

    std::map<int, int> lab, unl, val, held;
    for (const LabelledDemo& d : labels.labelled) ++lab[d.task_id];
    for (const LabelledDemo& d : labels.validation) ++val[d.task_id];
    for (const LabelledDemo& d : labels.held_out) ++held[d.task_id];
    for (const std::string& f : labels.unlabelled)
      ++unl[tasks[static_cast<std::size_t>(dataset.findEpisode(f))]];

    std::printf("dataset %s: env %s, %zu episodes, fingerprint %s\n", dir.c_str(),
                dataset.env().c_str(), dataset.numEpisodes(), dataset.fingerprint().c_str());
    std::printf("%4s  %-28s %9s %11s %11s %9s\n", "task", "name", "labelled", "unlabelled",
                "validation", "held_out");
    for (int t = 0; t < num_tasks; ++t) {
      const auto nm = names.find(t);
      std::printf("%4d  %-28s %9d %11d %11d %9d\n", t, nm == names.end() ? "-" : nm->second.c_str(),
                  lab[t], unl[t], val[t], held[t]);
    }
    std::printf("total %-28s %9zu %11zu %11zu %9zu\n", "", labels.labelled.size(),
                labels.unlabelled.size(), labels.validation.size(), labels.held_out.size());
    std::printf("wrote %s\n", out.c_str());
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << "make_split: " << e.what() << "\n(see make_split --help)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "make_split: " << e.what() << "\n";
    return 1;
  }
}
