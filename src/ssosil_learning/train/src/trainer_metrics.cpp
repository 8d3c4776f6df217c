// StepMetrics, the progress line and its throttle, metrics.csv and the loss-curve plot.
#include "ssosil_learning/train/trainer.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ssosil_learning/util/run_files.h"
#include "trainer_impl.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

const std::array<const char*, 4> LOSS_NAMES = {"imitation", "contrastive", "self_supervised",
                                               "pseudo_imitation"};

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  std::ostringstream os;
  if (s >= 3600)
    os << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << "m";
  else if (s >= 60)
    os << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  else
    os << s << "s";
  return os.str();
}

}  // namespace

double StepMetrics::loss(const std::string& name) const {
  const auto it = losses.find(name);
  return it == losses.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

bool ProgressThrottle::due(const StepMetrics& m) {
  const auto now = std::chrono::steady_clock::now();
  const bool due = m.step == 1 || m.step == m.total_steps || !m.checkpoint.empty() || m.skipped ||
                   std::chrono::duration<double>(now - last_).count() >= period_s_;
  if (due) last_ = now;
  return due;
}

std::string formatMetrics(const StepMetrics& m) {
  std::ostringstream os;
  os << m.phase << " step " << m.step << "/" << m.total_steps << " | total " << std::setprecision(4)
     << m.total_loss;
  for (const char* name : LOSS_NAMES) {
    const auto it = m.losses.find(name);
    if (it != m.losses.end()) os << " " << name << " " << it->second;
  }
  os << " | lr " << std::setprecision(3) << m.lr << " | " << std::fixed << std::setprecision(1)
     << m.it_per_s << " it/s | ETA " << formatDuration(m.eta_seconds);
  if (m.skipped) os << " | SKIPPED (non-finite loss)";
  if (!m.checkpoint.empty()) os << " | saved " << m.checkpoint;
  return os.str();
}

// metrics.csv: a header, then one row every metrics_every steps. After a resume, rows
// past the resumed step (written by the killed run) are dropped so the curve is clean.
std::ofstream Trainer::Impl::openCsv() const {
  const fs::path path = fs::path(cfg.run_dir) / "metrics.csv";
  std::string header = "step,phase,compute_seconds,lr,total_loss";
  for (const char* name : LOSS_NAMES) header += std::string(",") + name;
  header += ",grad_norm,it_per_s,skipped";
  std::vector<std::string> kept;
  if (fs::exists(path)) {
    std::ifstream in(path);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
      if (first) {
        first = false;
        continue;
      }
      if (line.empty()) continue;
      const long row_step = std::atol(line.substr(0, line.find(',')).c_str());
      if (row_step <= step) kept.push_back(line);
    }
  }
  std::ofstream out(path, std::ios::trunc);
  out << header << "\n";
  for (const auto& line : kept) out << line << "\n";
  return out;
}

void Trainer::Impl::writeCsvRow(std::ofstream& out, const StepMetrics& m) const {
  out << m.step << "," << m.phase << "," << m.compute_seconds << "," << m.lr << "," << m.total_loss;
  for (const char* name : LOSS_NAMES) {
    out << ",";
    const auto it = m.losses.find(name);
    if (it != m.losses.end()) out << it->second;
  }
  out << "," << m.grad_norm << "," << m.it_per_s << "," << (m.skipped ? 1 : 0) << "\n";
  out.flush();
}

void Trainer::Impl::plot() const {
  if (cfg.run_dir.empty()) return;
  const std::string script = findScript(cfg.plot_script, "plot_losses.py");
  if (script.empty()) {
    if (cfg.plot_script != "none") log("loss plot skipped: scripts/plot_losses.py not found");
    return;
  }
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const fs::path run(cfg.run_dir);
  const auto [status, output] = runCommand(
      python + " " + shellQuote(script) + " " + shellQuote((run / "metrics.csv").string()) + " " +
      shellQuote((run / "loss_curves.png").string()) + " 2>&1");
  if (status != 0) {
    log("loss plot failed (" + script + "): " + output);
  } else {
    log("loss curves: " + (run / "loss_curves.png").string());
  }
}

}  // namespace ssosil_learning
