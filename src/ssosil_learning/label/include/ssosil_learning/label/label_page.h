#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ssosil_learning/relabel/demo_clusters.h"

namespace ssosil_learning {

class DemoDataset;

// What the labelling page shows of one demo besides its frames. Never its true task: the
// page is where a task is given.
struct LabelPageDemo {
  std::string source;        // who acted ("expert", "teleop", "rosbag record", ...), "" unknown
  int success = -1;          // as recorded: 1, 0, or -1 unknown
  std::string task;          // its task in a labels file given to the page, "" unlabelled
  std::string pseudo_task;   // a relabel round's guess for an unlabelled demo, "" none
  float confidence = -1.0f;  // of that guess, in [0, 1]
};

struct LabelPageRequest {
  std::string out_dir;
  std::vector<LabelPageDemo> demos;     // per dataset episode; empty: nothing known
  DemoClusters clusters;                // of the dataset's episodes, in their order
  std::string grouping;                 // how the clusters were made, said on the page
  std::vector<std::size_t> proposed;    // episodes to label first, best first
  std::string proposal;                 // the strategy that proposed them
  std::vector<std::string> task_names;  // offered as the user types (a labels file's names)
  std::uint32_t seed = 0;               // recorded in the saved labels file
  int thumb = 64;                       // pixels per side of a frame on the page
  int max_frames = 16;                  // frames per demo's animation (first and last kept)
};

struct LabelPageSummary {
  std::string page;  // out_dir/index.html
  std::size_t demos = 0;
  std::uint64_t frame_bytes = 0;  // of the frame strips written
};

// Writes out_dir/index.html, its script label_demos.js and frames/<episode>.jpg (one strip
// of frames per demo). The page needs no server or network: opened from disk it animates
// every demo, groups them by cluster, lists the proposed ones first, takes a task name per
// demo or per cluster and saves labels.yaml for the dataset. index.html is written last
// (through a temporary and a rename), so an interrupted run leaves no page pointing at
// missing frames. Throws DataError for a dataset without demos or an unwritable out_dir,
// ConfigError for a request that does not match the dataset.
LabelPageSummary writeLabelPage(const DemoDataset& dataset, const LabelPageRequest& request);

}  // namespace ssosil_learning
