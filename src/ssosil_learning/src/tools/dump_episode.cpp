// dump_episode: writes the frames of one demo bag as a PNG strip.

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli_args.h"
#include "ssosil_learning/demo_dataset.h"
#include "ssosil_learning/episode_strip.h"

namespace {

const char* USAGE =
    "usage: dump_episode BAG OUT.png [--scale 4] [--every N]\n"
    "\n"
    "Reads one demo bag (validated like a dataset bag) and writes its frames side by side\n"
    "as one image.\n"
    "\n"
    "  --scale S   enlarge each pixel to SxS (default 4)\n"
    "  --every N   keep every N-th frame (default 1); the final frame is always kept\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  try {
    const cli::Args args = cli::parseArgs(argc, argv, {"scale", "every"}, {});
    if (args.help) {
      std::cout << USAGE;
      return 0;
    }
    if (args.positional.size() != 2) throw cli::UsageError("expected BAG and OUT.png");
    const std::filesystem::path bag = args.positional[0];
    const std::string out = args.positional[1];
    EpisodeStripOptions strip;
    strip.scale = static_cast<int>(cli::toLong("scale", args.get("scale", "4")));
    strip.every = static_cast<int>(cli::toLong("every", args.get("every", "1")));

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
  } catch (const cli::UsageError& e) {
    std::cerr << "dump_episode: " << e.what() << "\n(see dump_episode --help)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dump_episode: " << e.what() << "\n";
    return 1;
  }
}
