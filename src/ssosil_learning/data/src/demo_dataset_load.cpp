// DemoDataset::load: a directory's bags indexed, read in parallel into one frame buffer, checked.
#include "ssosil_learning/data/demo_dataset.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <ssosil_demo_bag/format.h>

#include "ssosil_learning/data/bag_reader.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Bag files of `dir` (relative names, sorted). `.bag.active` files are still being written
// by the recorder and do not end in `.bag`, so they are left out here.
std::vector<std::string> listBags(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw DataError(dir + ": not a directory");
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (endsWith(name, ".bag") && it->is_regular_file(ec)) files.push_back(name);
  }
  if (ec) throw DataError(dir + ": cannot list: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

// The count checks that need only the bag index; BagReader::readEpisode repeats them on the data.
std::string countProblem(const detail::BagCounts& c, bool require_actions) {
  using namespace detail;
  if (!c.topics.recorder) {
    // Stamps, not counts, pair the frames and actions of such a bag (see BagReader).
    if (c.images == 0) return "no frames on " + c.topics.image;
    if (require_actions && c.topics.action.empty())
      return "no ssosil_msgs/Action topic (topics read: " + c.topics.text() +
             "): a bag without actions can condition a policy but is no training demo";
    if (require_actions && c.actions == 0) return "no actions on " + c.topics.action;
    return "";
  }
  if (c.images == 0) return std::string("missing topic ") + ssosil_demo_bag::IMAGE_TOPIC;
  if (c.infos == 0) return std::string("missing topic ") + ssosil_demo_bag::EPISODE_INFO_TOPIC;
  if (c.actions == 0)
    return c.images > 1 ? std::string("missing topic ") + ssosil_demo_bag::ACTION_TOPIC
                        : std::string("empty episode (0 actions)");
  if (c.images != c.actions + 1)
    return std::to_string(c.images) + " images for " + std::to_string(c.actions) +
           " actions (expected actions + 1)";
  return "";
}

// Transparent huge pages for a large buffer not yet touched. Filling gigabytes of fresh
// 4 KiB pages is dominated by page faults (one per 4 KiB; very expensive in VMs); 2 MiB
// pages cut them 512-fold. Only a hint: without THP nothing changes.
void adviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t HUGE_PAGE = std::uintptr_t(2) << 20;
  if (bytes < 8 * HUGE_PAGE) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
  const std::uintptr_t last = (begin + bytes) & ~(HUGE_PAGE - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// Gives the pages of [data, data + bytes) back to the system (the range stays mapped).
void releasePages(std::uint8_t* data, std::size_t bytes) {
  const std::uintptr_t page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + page - 1) & ~(page - 1);
  const std::uintptr_t last = (begin + bytes) & ~(page - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
}

int resolveThreads(int requested, std::size_t work) {
  int n = requested;
  if (n <= 0) n = std::min(4, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(n, work)));
}

// Runs fn(worker, i) for every i in [0, n) on `workers` threads, indices handed out in
// increasing order. fn returns false for a failed item; with stop_on_failure, items above
// the lowest failed one are not started, yet every item below it still runs, so the lowest
// failure is the same whatever the thread count.
void parallelFor(std::size_t n, int workers, bool stop_on_failure,
                 const std::function<bool(int, std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> limit{n};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int w) {
    try {
      for (std::size_t i = next++; i < limit.load(); i = next++) {
        if (fn(w, i) || !stop_on_failure) continue;
        std::size_t cur = limit.load();
        while (i < cur && !limit.compare_exchange_weak(cur, i)) {
        }
      }
    } catch (...) {  // fn reports bag problems itself; this is bad_alloc and the like
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      limit = 0;
    }
  };
  if (workers <= 1) {
    work(0);
  } else {
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(work, w);
    work(0);
    for (std::thread& t : threads) t.join();
  }
  if (error) std::rethrow_exception(error);
}

struct Candidate {
  std::string file;
  std::string path;
  std::uint64_t bytes = 0;
  detail::BagCounts counts;
  std::string problem;         // empty while the bag is valid
  bool mismatch = false;       // valid, but not like the first valid bag (DatasetMismatch)
  std::size_t slot_frame = 0;  // where its frames go in the buffer (frame index)
  detail::EpisodeContents contents;
};

// "file: problem; ..." for the bags with a problem (only the mismatched ones if asked).
std::string listProblems(const std::vector<Candidate>& cands, bool mismatched_only) {
  std::string out;
  for (const Candidate& c : cands) {
    if (c.problem.empty() || (mismatched_only && !c.mismatch)) continue;
    if (!out.empty()) out += "; ";
    out += c.file + ": " + c.problem;
  }
  return out;
}

}  // namespace

// DemoDataset::load in its passes. Pass 1 reads only the bags' indexes; pass 2 reads the
// first valid bag (it fixes env, image size and action type) and then the rest in parallel,
// each straight into its slot of one frame buffer; then the dataset is assembled in file
// order.
class DemoDataset::Loader {
 public:
  Loader(DemoDataset& ds, const std::string& dir, const DatasetLoadOptions& options)
      : ds_(ds),
        dir_(dir),
        options_(options),
        choice_{options.topics.image, options.topics.action, options.topics.command},
        stop_(!options.skip_invalid) {}

  void listBagsToRead() {
    std::vector<std::string> files;
    if (options_.only_files.empty()) {
      files = listBags(dir_);
      if (files.empty()) throw DataError(dir_ + ": no .bag files");
    } else {
      std::error_code ec;
      if (!fs::is_directory(dir_, ec)) throw DataError(dir_ + ": not a directory");
      files = options_.only_files;
      std::sort(files.begin(), files.end());
      files.erase(std::unique(files.begin(), files.end()), files.end());
    }
    cands_.resize(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
      cands_[i].file = files[i];
      cands_[i].path = (fs::path(dir_) / files[i]).string();
    }
    workers_ = resolveThreads(options_.num_threads, cands_.size());
    for (int w = 0; w < workers_; ++w) readers_.push_back(std::make_unique<detail::BagReader>());
  }

  // First problem in file order, which (see parallelFor) does not depend on thread timing.
  void throwFirstProblem() const {
    if (!stop_) return;
    for (const Candidate& c : cands_)
      if (!c.problem.empty()) throw DataError(c.path + ": " + c.problem);
  }

  // Pass 1, index only: drop what the counts already show is broken and learn how many
  // frames each bag holds, so the pixel buffer is allocated once and each bag's frames get
  // a fixed slot in it.
  void indexBags() {
    parallelFor(cands_.size(), workers_, stop_, [&](int w, std::size_t i) {
      Candidate& c = cands_[i];
      if (!endsWith(c.file, ".bag")) {
        c.problem = "not a .bag file";
        return false;
      }
      std::error_code ec;
      c.bytes = fs::file_size(c.path, ec);
      if (ec) {
        c.problem = "cannot read bag: " + ec.message();
        return false;
      }
      try {
        c.counts = readers_[w]->countMessages(c.path, choice_);
        c.problem = countProblem(c.counts, options_.require_actions);
      } catch (const DataError& e) {  // readable, but its topics are not a demo's
        c.problem = e.what();
      } catch (const std::exception& e) {
        c.problem = std::string("cannot read bag: ") + e.what();
      }
      return c.problem.empty();
    });
    throwFirstProblem();
  }

  // Pass 2a: the first valid bag fixes env, image size and action type for the rest. Its
  // frames go through a small scratch buffer, as the frame size is not known before it;
  // then the one buffer for every frame is allocated.
  void readFirstValidBag() {
    std::size_t first = 0;
    std::vector<std::uint8_t> scratch;
    for (; first < cands_.size() && !expect_.known; ++first) {
      Candidate& c = cands_[first];
      if (!c.problem.empty()) continue;
      scratch.clear();
      const detail::FrameDest to_scratch = [&](std::size_t t, std::size_t fb) -> std::uint8_t* {
        if (!options_.keep_frames) return nullptr;
        scratch.resize((t + 1) * fb);
        return scratch.data() + t * fb;
      };
      if (!readInto(*readers_[0], c, to_scratch)) {
        throwFirstProblem();
        continue;
      }
      expect_.known = true;
      expect_.env = c.contents.info.env;
      expect_.first_file = c.file;
      expect_.width = c.contents.width;
      expect_.height = c.contents.height;
      expect_.action_dim = c.contents.action_dim;
      expect_.discrete = c.contents.discrete;
    }
    if (!expect_.known)
      throw DataError(dir_ + ": no valid demo bags (" + std::to_string(cands_.size()) +
                      " skipped: " + listProblems(cands_, false) + ")");
    first_valid_ = first - 1;
    fb_ = static_cast<std::size_t>(expect_.width) * expect_.height * 3;

    // One allocation for every frame the indexes promise, never zero-filled: the readers
    // write every byte of the slots of valid bags.
    std::size_t slot_frames = 0;
    for (std::size_t i = first_valid_; i < cands_.size(); ++i) {
      if (!cands_[i].problem.empty()) continue;
      cands_[i].slot_frame = slot_frames;
      slot_frames += cands_[i].counts.images;
    }
    if (options_.keep_frames) {
      ds_.frames_capacity_ = slot_frames * fb_;
      ds_.frames_.reset(new std::uint8_t[ds_.frames_capacity_]);
      adviseHugePages(ds_.frames_.get(), ds_.frames_capacity_);
      std::memcpy(ds_.frames_.get(), scratch.data(), scratch.size());
    }
  }

  // Pass 2b: the remaining bags in parallel, each straight into its slot.
  void readOtherBags() {
    const std::size_t rest_begin = first_valid_ + 1;
    parallelFor(cands_.size() - rest_begin, workers_, stop_, [&](int w, std::size_t k) {
      Candidate& c = cands_[rest_begin + k];
      if (!c.problem.empty()) return false;
      std::uint8_t* slot = options_.keep_frames ? ds_.frames_.get() + c.slot_frame * fb_ : nullptr;
      const std::size_t slot_len = c.counts.images;
      const detail::FrameDest to_slot = [&](std::size_t t, std::size_t bytes) -> std::uint8_t* {
        if (bytes != fb_ || t >= slot_len)  // the reader checks sizes; this guards the slot
          throw DataError("image " + std::to_string(t) + " does not fit the indexed slot");
        return slot ? slot + t * fb_ : nullptr;
      };
      return readInto(*readers_[w], c, to_slot);
    });
    throwFirstProblem();
  }

  // Bags without episode info may not name their env, so the first valid bag may not fix
  // it: the first that names one does, in file order. Skipping is for broken bags; bags of
  // another env, image size or action type are a second dataset, and keeping whichever
  // comes first by name would be arbitrary.
  void refuseMixedDatasets() {
    std::string env;
    for (Candidate& c : cands_) {
      if (!c.problem.empty() || c.contents.info.env.empty()) continue;
      if (env.empty()) {
        env = c.contents.info.env;
        if (expect_.env.empty()) {
          expect_.env = env;
          expect_.first_file = c.file;
        }
      } else if (c.contents.info.env != env) {
        c.problem = "env '" + c.contents.info.env + "' differs from the dataset's '" + env + "' (" +
                    expect_.first_file + ")";
        c.mismatch = true;
      }
    }
    const std::size_t mismatched =
        std::count_if(cands_.begin(), cands_.end(), [](const Candidate& c) { return c.mismatch; });
    if (mismatched > 0)
      throw DataError(dir_ + ": mixes datasets: " + std::to_string(mismatched) + " of " +
                      std::to_string(cands_.size()) + " bags differ from " + expect_.first_file +
                      " (" + expect_.env + ", " + std::to_string(expect_.width) + "x" +
                      std::to_string(expect_.height) + "): " + listProblems(cands_, true) +
                      "; keep one dataset per directory (--skip-invalid skips broken bags only)");
  }

  // In file order; bags refused in pass 2 leave holes, closed by moving later frames down
  // (only then is anything copied).
  void assemble() {
    std::size_t num_actions = 0;
    for (std::size_t i = first_valid_; i < cands_.size(); ++i)
      if (cands_[i].problem.empty()) num_actions += cands_[i].contents.actions.size();
    ds_.actions_.reserve(num_actions);
    for (Candidate& c : cands_) {
      if (!c.problem.empty()) {
        ds_.skipped_.push_back(c.file + ": " + c.problem);
        continue;
      }
      const std::size_t n = static_cast<std::size_t>(c.contents.num_images);
      if (options_.keep_frames && c.slot_frame != ds_.total_frames_)
        std::memmove(ds_.frames_.get() + ds_.total_frames_ * fb_,
                     ds_.frames_.get() + c.slot_frame * fb_, n * fb_);
      DemoEpisode ep;
      ep.file = c.file;
      ep.seed = c.contents.info.seed;
      ep.success_hold_steps = static_cast<int>(c.contents.info.success_hold_steps);
      ep.num_frames = c.contents.num_images;
      ep.first_frame = ds_.total_frames_;
      ep.first_action = expect_.action_dim > 0 ? ds_.actions_.size() / expect_.action_dim : 0;
      ep.file_bytes = c.bytes;
      ep.verified = c.contents.verified;
      ds_.actions_.insert(ds_.actions_.end(), c.contents.actions.begin(), c.contents.actions.end());
      ds_.total_frames_ += n;
      ds_.episodes_.push_back(std::move(ep));
      c.contents = detail::EpisodeContents();
    }
    if (options_.keep_frames) {
      ds_.frames_size_ = ds_.total_frames_ * fb_;
      if (ds_.frames_size_ < ds_.frames_capacity_)
        releasePages(ds_.frames_.get() + ds_.frames_size_, ds_.frames_capacity_ - ds_.frames_size_);
    }
    ds_.env_ = expect_.env;
    ds_.width_ = expect_.width;
    ds_.height_ = expect_.height;
    ds_.action_dim_ = expect_.action_dim;
    ds_.discrete_ = expect_.discrete;
  }

 private:
  bool readInto(detail::BagReader& reader, Candidate& c, const detail::FrameDest& dest) {
    try {
      c.contents = reader.readEpisode(c.path, expect_, dest, choice_, options_.require_actions);
    } catch (const detail::DatasetMismatch& e) {
      c.problem = e.what();
      c.mismatch = true;
    } catch (const DataError& e) {
      c.problem = e.what();
    } catch (const std::exception& e) {
      c.problem = std::string("cannot read bag: ") + e.what();
    }
    return c.problem.empty();
  }

  DemoDataset& ds_;
  const std::string& dir_;
  const DatasetLoadOptions& options_;
  const detail::TopicChoice choice_;
  const bool stop_;
  std::vector<Candidate> cands_;
  int workers_ = 1;
  std::vector<std::unique_ptr<detail::BagReader>> readers_;
  detail::EpisodeExpectation expect_;
  std::size_t first_valid_ = 0;
  std::size_t fb_ = 0;  // bytes per frame
};

DemoDataset DemoDataset::load(const std::string& dir, const DatasetLoadOptions& options) {
  DemoDataset ds;
  ds.dir_ = dir;
  ds.topics_ = options.topics;
  Loader loader(ds, dir, options);
  loader.listBagsToRead();
  loader.indexBags();
  loader.readFirstValidBag();
  loader.readOtherBags();
  loader.refuseMixedDatasets();
  loader.assemble();
  ds.buildIndex();
  ds.computeFingerprint();
  return ds;
}

}  // namespace ssosil_learning
