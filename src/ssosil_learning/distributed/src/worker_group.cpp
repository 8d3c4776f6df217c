#include "ssosil_learning/distributed/worker_group.h"

#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

bool parseHostPort(const std::string& store, std::string& host, int& port) {
  const auto colon = store.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == store.size()) return false;
  host = store.substr(0, colon);
  const std::string digits = store.substr(colon + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 5)
    return false;
  port = std::stoi(digits);
  return port >= 1 && port <= 65535;
}

bool isFileStore(const std::string& store) { return store.rfind("file:", 0) == 0; }

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }
std::string stringOf(const std::vector<std::uint8_t>& b) { return {b.begin(), b.end()}; }

// "section.key: value" for every line (top-level keys ending in ':' open a section).
std::vector<std::string> keyedLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const bool indented = line[0] == ' ';
    const std::string trimmed = line.substr(line.find_first_not_of(' '));
    if (!indented && trimmed.back() == ':') {
      section = trimmed.substr(0, trimmed.size() - 1);
      continue;
    }
    out.push_back(indented && !section.empty() ? section + "." + trimmed : trimmed);
    if (!indented) section.clear();
  }
  return out;
}

// "" when equal, else the first line that differs, worker 0's and the other's.
std::string firstDifference(const std::string& ours, const std::string& theirs, int rank) {
  const std::vector<std::string> a = keyedLines(ours), b = keyedLines(theirs);
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string x = i < a.size() ? a[i] : "(nothing)";
    const std::string y = i < b.size() ? b[i] : "(nothing)";
    if (x != y)
      return "worker " + std::to_string(rank) + " trains something else than worker 0: '" + y +
             "' (worker " + std::to_string(rank) + ") vs '" + x + "' (worker 0)";
  }
  return "";
}

}  // namespace

void DistributedOptions::validate() const {
  if (workers < 1)
    throw ConfigError("distributed: workers must be >= 1, got " + std::to_string(workers));
  if (rank < 0 || rank >= workers)
    throw ConfigError("distributed: rank must be in [0, " + std::to_string(workers - 1) + "] for " +
                      std::to_string(workers) + " workers, got " + std::to_string(rank));
  std::string host;
  int port = 0;
  if (isFileStore(store) ? store.size() <= 5 : !parseHostPort(store, host, port))
    throw ConfigError("distributed: store must be HOST:PORT or file:PATH, got '" + store + "'");
  if (!(timeout_s > 0)) throw ConfigError("distributed: timeout must be > 0 s");
}

std::pair<std::int64_t, std::int64_t> shardOf(std::int64_t rows, int rank, int workers) {
  const std::int64_t base = rows / workers, extra = rows % workers;
  const std::int64_t begin = rank * base + std::min<std::int64_t>(rank, extra);
  return {begin, begin + base + (rank < extra ? 1 : 0)};
}

struct WorkerGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

WorkerGroup::WorkerGroup(const DistributedOptions& options, const std::string& identity)
    : options_(options), impl_(std::make_unique<Impl>()) {
  options_.validate();
  const auto timeout = std::chrono::milliseconds(static_cast<long>(options_.timeout_s * 1000));
  const std::string me =
      "worker " + std::to_string(options_.rank) + " of " + std::to_string(options_.workers);
  try {
    if (isFileStore(options_.store)) {
      impl_->store =
          c10::make_intrusive<c10d::FileStore>(options_.store.substr(5), options_.workers);
    } else {
      std::string host;
      int port = 0;
      parseHostPort(options_.store, host, port);
      c10d::TCPStoreOptions o;
      o.port = static_cast<std::uint16_t>(port);
      o.isServer = options_.rank == 0;
      o.numWorkers = options_.workers;
      o.waitWorkers = true;
      o.timeout = timeout;
      impl_->store = c10::make_intrusive<c10d::TCPStore>(host, o);
    }
    impl_->store->setTimeout(timeout);
  } catch (const std::exception& e) {
    throw LearningError("data-parallel workers: " + me + ": no rendezvous at store " +
                        options_.store + " within " + std::to_string(options_.timeout_s) +
                        " s (is worker 0 running there, and all workers started?): " + e.what());
  }

  // Every worker's identity against worker 0's, decided by worker 0 for all.
  std::string verdict;
  try {
    impl_->store->set("identity/" + std::to_string(options_.rank), bytesOf(identity));
    if (options_.rank == 0) {
      for (int r = 1; r < options_.workers && verdict.empty(); ++r)
        verdict = firstDifference(identity,
                                  stringOf(impl_->store->get("identity/" + std::to_string(r))), r);
      impl_->store->set("verdict", bytesOf(verdict.empty() ? "ok" : verdict));
      // Worker 0 serves the TCP store: it stays until every worker has read the verdict.
      std::vector<std::string> seen;
      for (int r = 1; r < options_.workers; ++r) seen.push_back("seen/" + std::to_string(r));
      impl_->store->wait(seen);
    } else {
      verdict = stringOf(impl_->store->get("verdict"));
      impl_->store->set("seen/" + std::to_string(options_.rank), bytesOf("1"));
      if (verdict == "ok") verdict.clear();
    }
  } catch (const std::exception& e) {
    throw LearningError("data-parallel workers: " + me + ": the workers did not all check in at " +
                        options_.store + " within " + std::to_string(options_.timeout_s) +
                        " s: " + e.what());
  }
  if (!verdict.empty()) throw ConfigError("data-parallel run refused: " + verdict);

  try {
    auto opts = c10d::ProcessGroupGloo::Options::create();
    opts->timeout = timeout;
    // As in PyTorch: GLOO_SOCKET_IFNAME picks the network interface, else the address the
    // host name resolves to.
    const char* ifname = std::getenv("GLOO_SOCKET_IFNAME");
    opts->devices.push_back(ifname && *ifname
                                ? c10d::ProcessGroupGloo::createDeviceForInterface(ifname)
                                : c10d::ProcessGroupGloo::createDefaultDevice());
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, options_.rank,
                                                               options_.workers, opts);
  } catch (const std::exception& e) {
    lost("connecting the workers", e);
  }
}

WorkerGroup::~WorkerGroup() = default;

void WorkerGroup::lost(const std::string& what, const std::exception& e) const {
  throw LearningError("data-parallel workers: " + what + " failed on worker " +
                      std::to_string(options_.rank) + " of " + std::to_string(options_.workers) +
                      " (another worker stopped or the network failed; the last checkpoint is "
                      "intact, relaunch all workers to resume): " +
                      e.what());
}

void WorkerGroup::allReduceSum(std::vector<torch::Tensor>& tensors, const std::string& what) {
  std::vector<torch::Tensor> flat;
  for (const auto& t : tensors) flat.push_back(t.detach().reshape({-1}).to(torch::kFloat));
  std::vector<torch::Tensor> buffer = {torch::cat(flat)};
  const auto t0 = std::chrono::steady_clock::now();
  try {
    impl_->group->allreduce(buffer)->wait();
  } catch (const std::exception& e) {
    lost(what, e);
  }
  collective_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::int64_t offset = 0;
  for (auto& t : tensors) {
    const std::int64_t n = t.numel();
    t.copy_(buffer[0].slice(0, offset, offset + n).view(t.sizes()));
    offset += n;
  }
}

torch::Tensor WorkerGroup::allGatherRows(const torch::Tensor& local,
                                         const std::vector<std::int64_t>& counts,
                                         const std::string& what) {
  const std::int64_t most = *std::max_element(counts.begin(), counts.end());
  std::vector<std::int64_t> shape = local.sizes().vec();
  shape[0] = most;
  // Gloo gathers equal shapes: pad each worker's rows to the largest share.
  torch::Tensor padded = torch::zeros(shape, local.options());
  padded.slice(0, 0, local.size(0)).copy_(local.detach());
  std::vector<std::vector<torch::Tensor>> out(1);
  for (int r = 0; r < options_.workers; ++r) out[0].push_back(torch::empty_like(padded));
  std::vector<torch::Tensor> in = {padded};
  const auto t0 = std::chrono::steady_clock::now();
  try {
    impl_->group->allgather(out, in)->wait();
  } catch (const std::exception& e) {
    lost(what, e);
  }
  collective_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<torch::Tensor> rows;
  for (int r = 0; r < options_.workers; ++r) rows.push_back(out[0][r].slice(0, 0, counts[r]));
  return torch::cat(rows, 0);
}

std::string WorkerGroup::broadcastBytes(const std::string& bytes, const std::string& what) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    std::vector<torch::Tensor> size = {
        torch::full({1}, static_cast<std::int64_t>(bytes.size()), torch::kLong)};
    impl_->group->broadcast(size)->wait();
    const std::int64_t n = size[0].item<std::int64_t>();
    std::vector<torch::Tensor> data = {torch::empty({n}, torch::kUInt8)};
    if (options_.rank == 0) std::memcpy(data[0].data_ptr(), bytes.data(), bytes.size());
    impl_->group->broadcast(data)->wait();
    collective_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::string(static_cast<const char*>(data[0].data_ptr()), static_cast<std::size_t>(n));
  } catch (const std::exception& e) {
    lost(what, e);
  }
}

std::string WorkerGroup::agree(const std::string& key, const std::string& value, bool patient,
                               bool last) {
  const std::string k = "agree/" + std::to_string(agreements_++) + "/" + key;
  try {
    if (options_.rank == 0) {
      impl_->store->set(k, bytesOf(value));
      if (last) {  // worker 0 serves the store: it stays until every worker has read this
        std::vector<std::string> seen;
        for (int r = 1; r < options_.workers; ++r) seen.push_back(k + "/seen/" + std::to_string(r));
        impl_->store->wait(seen);
      }
      return value;
    }
    // check() does not wait: it fails only when the store is gone.
    while (patient && !impl_->store->check({k}))
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const std::string got = stringOf(impl_->store->get(k));
    if (last) impl_->store->set(k + "/seen/" + std::to_string(options_.rank), bytesOf("1"));
    return got;
  } catch (const std::exception& e) {
    lost("waiting for worker 0 (" + key + ")", e);
  }
}

std::shared_ptr<WorkerGroup> joinWorkers(const DistributedOptions& options,
                                         const std::string& identity) {
  return std::make_shared<WorkerGroup>(options, identity);
}

int workerRank(const WorkerGroup& group) { return group.rank(); }

std::string followWorker0(WorkerGroup& group, const std::string& key, const std::string& value,
                          bool last) {
  return group.agree(key, value, true, last);
}

}  // namespace ssosil_learning
