// make_split: writes the labels file of a dataset for one labelled fraction and seed.

#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/util/errors.h"
#include "tool_cli.h"

namespace {

const char* DESCRIPTION =
    "Makes a seeded, per-task stratified, episode-level split of the demo bags in DIR and\n"
    "writes it as a labels file (YAML). Tasks: 10 for pointmass, 30 for pinpad; a scene env has\n"
    "the tasks its bags record, and the labels file names them.";

std::string percentText(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", fraction * 100.0);
  return buf;
}

// A task id, or a name of the dataset's tasks. Throws ConfigError listing the names.
int heldOutTask(const std::string& text, const ssosil_learning::DatasetTasks& tasks) {
  if (const std::optional<int> id = ssosil_learning::taskIdOf(text, tasks.names)) return *id;
  std::string names;
  for (const std::string& n : tasks.names) names += (names.empty() ? "" : ", ") + n;
  throw ssosil_learning::ConfigError(
      "--held-out: no task '" + text + "'" +
      (names.empty() ? " (this env's tasks are ids)" : " (the tasks: " + names + ")"));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(DESCRIPTION, "make_split");
  std::string dir, out;
  SplitOptions split;
  std::uint32_t seed = 0;
  bool skip_invalid = false;
  app.add_option("--dataset", dir, "directory of demo bags (*.bag)")->required();
  app.add_option("--fraction", split.labelled_fraction,
                 "labelled fraction of each training task's training demos, (0, 1]")
      ->required();
  app.add_option("--seed", seed, "split seed")->capture_default_str();
  std::vector<std::string> held_out;
  app.add_option("--held-out", held_out,
                 "tasks held out of training entirely, comma-separated ids or (a scene env's) "
                 "names (default none)")
      ->delimiter(',');
  app.add_option("--validation", split.validation_fraction,
                 "fraction of each training task's demos kept for validation, [0, 1)")
      ->capture_default_str();
  app.add_option("--out", out, "output (default DIR/labels_<100F>_seed<S>.yaml)");
  std::string robot_file;
  app.add_option("--robot", robot_file,
                 "robot file of bags recorded from a robot's topics (its camera and commands)");
  app.add_flag("--skip-invalid", skip_invalid,
               "skip broken bags (listed with why) instead of failing; a directory mixing envs "
               "or image sizes fails either way");
  return cli::runTool(app, argc, argv, [&] {
    split.seed = seed;
    if (out.empty())
      out = dir + "/labels_" + percentText(split.labelled_fraction) + "_seed" +
            std::to_string(split.seed) + ".yaml";
    split.validate();  // before the (long) load

    DatasetLoadOptions load = robotLoadOptions(robot_file);
    load.skip_invalid = skip_invalid;
    load.keep_frames = false;  // the split needs names and tasks, not pixels
    const DemoDataset dataset = DemoDataset::load(dir, load);
    for (const std::string& s : dataset.skipped()) std::cerr << "skipped " << s << "\n";
    const std::vector<EpisodeTruth> truth = readEpisodeTruth(dataset);
    const DatasetTasks env_tasks = datasetTasks(dataset, truth);
    const int num_tasks = env_tasks.num_tasks;
    for (const std::string& t : held_out) split.held_out_tasks.push_back(heldOutTask(t, env_tasks));
    std::vector<int> tasks;
    std::map<int, std::string> names;
    for (const EpisodeTruth& t : truth) {
      tasks.push_back(t.task_id);
      names.emplace(t.task_id, t.task_name);
    }
    LabelSet labels = makeSplit(dataset, tasks, num_tasks, split);
    labels.task_names = env_tasks.names;  // a scene env's tasks go by name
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
  });
}
