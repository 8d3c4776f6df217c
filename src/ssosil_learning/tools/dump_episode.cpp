// dump_episode: writes the frames of one demo bag as a PNG strip.

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/episode_strip.h"
#include "tool_cli.h"

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(
      "Reads one demo bag (validated like a dataset bag) and writes its frames side by side "
      "as one image.",
      "dump_episode");
  std::string bag_path, out;
  EpisodeStripOptions strip;
  app.add_option("BAG", bag_path, "the demo bag")->required();
  app.add_option("OUT", out, "the PNG to write")->required();
  app.add_option("--scale", strip.scale, "enlarge each pixel to SxS")->capture_default_str();
  app.add_option("--every", strip.every, "keep every N-th frame; the final frame is always kept")
      ->capture_default_str();
  return cli::runTool(app, argc, argv, [&] {
    const std::filesystem::path bag = bag_path;
    if (!std::filesystem::is_regular_file(bag))
      throw cli::UsageError(bag.string() + ": no such file");
    DatasetLoadOptions load;
    load.only_files = {bag.filename().string()};
    const std::string dir = bag.has_parent_path() ? bag.parent_path().string() : ".";
    const DemoDataset ds = DemoDataset::load(dir, load);
    writeEpisodeStrip(ds, 0, out, strip);
    std::cout << "wrote " << out << " (" << ds.episode(0).num_frames << " frames of "
              << ds.imageWidth() << "x" << ds.imageHeight() << ", env " << ds.env() << ")\n";
    return 0;
  });
}
