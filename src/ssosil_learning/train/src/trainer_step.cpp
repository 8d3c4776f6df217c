// One optimisation step: lr schedule, embedding, losses, backward over workers, update.
#include "trainer_impl.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "ssosil_learning/distributed/worker_group.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/hue_rotation.h"
#include "ssosil_learning/model/imitation_loss.h"
#include "ssosil_learning/model/info_nce.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int MAX_SKIPPED_IN_A_ROW = 20;

// The hue angle of each sample of `batch` [begin, end): its pair's.
void appendSampleHues(const PairBatch& batch, const std::vector<float>& pair_angles,
                      std::int64_t begin, std::int64_t end, std::vector<float>& out) {
  for (auto i = begin; i < end; ++i) out.push_back(pair_angles[batch.sample_pair[i]]);
}

}  // namespace

double Trainer::Impl::lrAt(std::int64_t s) const {
  const OptimConfig& o = cfg.optim;
  if (s < o.warmup_steps) return o.lr * static_cast<double>(s + 1) / o.warmup_steps;
  if (!o.cosine_decay) return o.lr;
  const double span = std::max<std::int64_t>(1, cfg.steps - o.warmup_steps);
  const double p = std::min(1.0, static_cast<double>(s - o.warmup_steps) / span);
  return o.lr * (o.min_lr_ratio + (1.0 - o.min_lr_ratio) * 0.5 * (1.0 + std::cos(M_PI * p)));
}

// This worker's share of the step's losses, weighted and summed (each part also recorded
// in `m`): the imitation samples [lab and pseudo] are split over the workers, each mean
// scaled by the share of samples it covers; the InfoNCE terms, cheap on the gathered z, are
// computed by every worker and scaled by 1 / workers. Summed over the workers, values and
// gradients are those of the whole batch in one process (one worker: the whole batch).
torch::Tensor Trainer::Impl::lossOf(const StepBatch& b, const torch::Tensor& z, bool pseudo,
                                    bool contrastive, bool ssl, StepMetrics& m) {
  const LossConfig& L = cfg.loss;
  const int rank = group ? group->rank() : 0, workers = group ? group->size() : 1;
  auto total = torch::zeros({}, torch::TensorOptions().device(device));
  const int64_t n_lab = static_cast<int64_t>(b.lab.sample_t.size());
  const int64_t n_pse = static_cast<int64_t>(b.pse.sample_t.size());
  const auto [a0, a1] = shardOf(n_lab, rank, workers);
  const auto [p0, p1] = shardOf(n_pse, rank, workers);
  m.losses["imitation"] = 0.0;
  if (pseudo) m.losses["pseudo_imitation"] = 0.0;
  if (a1 > a0 || p1 > p0) {  // one policy pass for labelled and pseudo samples
    std::vector<std::size_t> eps(b.lab.sample_episode.begin() + a0,
                                 b.lab.sample_episode.begin() + a1);
    std::vector<int> ts(b.lab.sample_t.begin() + a0, b.lab.sample_t.begin() + a1);
    std::vector<int64_t> z_index(b.lab.sample_pair.begin() + a0, b.lab.sample_pair.begin() + a1);
    eps.insert(eps.end(), b.pse.sample_episode.begin() + p0, b.pse.sample_episode.begin() + p1);
    ts.insert(ts.end(), b.pse.sample_t.begin() + p0, b.pse.sample_t.begin() + p1);
    for (auto i = p0; i < p1; ++i)
      z_index.push_back(b.pse_z0 + static_cast<int64_t>(b.pse.sample_pair[i]));
    auto states = builder->states(eps, ts);
    if (!b.lab_hue.empty() || !b.pse_hue.empty()) {
      std::vector<float> hues;
      if (!b.lab_hue.empty())
        appendSampleHues(b.lab, b.lab_hue, a0, a1, hues);
      else
        hues.resize(a1 - a0, 0.0f);
      if (!b.pse_hue.empty())
        appendSampleHues(b.pse, b.pse_hue, p0, p1, hues);
      else
        hues.resize(hues.size() + (p1 - p0), 0.0f);
      states = rotateHue(states, torch::tensor(hues, torch::kFloat));
    }
    states = states.to(device);
    const auto target = builder->actions(eps, ts).to(device);
    const auto zi = torch::tensor(z_index, torch::kLong).to(device);
    const auto out = model->act(states, z.index_select(0, zi));
    const int64_t n = a1 - a0;
    if (n > 0) {
      const auto l_im = imitationLoss(out.slice(0, 0, n), target.slice(0, 0, n), io.discrete) *
                        (static_cast<double>(n) / n_lab);
      total = total + l_im;
      m.losses["imitation"] = l_im.item<double>();
    }
    if (pseudo && p1 > p0) {
      const auto l_ps = imitationLoss(out.slice(0, n), target.slice(0, n), io.discrete) *
                        (static_cast<double>(p1 - p0) / n_pse);
      total = total + L.pseudo_pair_weight * l_ps;
      m.losses["pseudo_imitation"] = l_ps.item<double>();
    }
  }
  if (contrastive) {
    std::vector<int64_t> tasks;
    for (const auto& p : b.lab.pairs) tasks.push_back(p.task);
    const auto l_c = infoNce(z.slice(0, 0, static_cast<int64_t>(tasks.size())),
                             torch::tensor(tasks, torch::kLong), L.temperature) /
                     workers;
    total = total + L.contrastive_weight * l_c;
    m.losses["contrastive"] = l_c.item<double>();
  }
  if (ssl) {
    const auto p = model->project(z.slice(0, b.ssl_z0, b.ssl_z0 + 2 * b.ssl_n));
    const auto l_s = selfSupervisedInfoNce(p.slice(0, 0, b.ssl_n), p.slice(0, b.ssl_n, 2 * b.ssl_n),
                                           L.temperature) /
                     workers;
    total = total + L.self_supervised_weight * l_s;
    m.losses["self_supervised"] = l_s.item<double>();
  }
  return total;
}

Trainer::Impl::Embedding Trainer::Impl::embedStep(const StepBatch& b, bool oracle) {
  Embedding e;
  if (oracle) {
    std::vector<int64_t> tasks;
    for (const auto& p : b.lab.pairs) tasks.push_back(p.task);
    e.z = model->embedTasks(torch::tensor(tasks, torch::kLong).to(device));
    return e;
  }
  const DemoInput demos = concatDemoInputs(b.parts);
  if (!group) {
    e.z = model->embed(demoInputTo(demos, device));
    return e;
  }
  std::vector<int64_t> counts;
  for (int r = 0; r < group->size(); ++r) {
    const auto [r0, r1] = shardOf(demos.batchSize(), r, group->size());
    counts.push_back(r1 - r0);
  }
  const auto [r0, r1] = shardOf(demos.batchSize(), group->rank(), group->size());
  e.local = model->embed(demoInputTo(sliceDemoInput(demos, r0, r1), device));
  e.local_row = r0;
  e.z = group->allGatherRows(e.local, counts, "gathering z").requires_grad_(true);
  return e;
}

// Backward of this worker's share; with workers, dL/dz and then every parameter gradient
// and the loss values are summed over them, so all take the same optimizer step.
void Trainer::Impl::backward(const torch::Tensor& total, const Embedding& e, StepMetrics& m) {
  optimizer->zero_grad();
  total.backward();
  if (!group) {
    m.total_loss = total.item<double>();
    return;
  }
  if (e.local.defined()) {
    std::vector<torch::Tensor> dz = {e.z.grad().defined() ? e.z.grad() : torch::zeros_like(e.z)};
    group->allReduceSum(dz, "summing dL/dz");
    e.local.backward(dz[0].slice(0, e.local_row, e.local_row + e.local.size(0)));
  }
  // A parameter without a gradient on any worker keeps none (Adam then leaves it alone, as
  // in one process): the flags are summed with the gradients.
  std::vector<torch::Tensor> params = model->parameters(), sums;
  torch::Tensor flags = torch::zeros({static_cast<int64_t>(params.size())});
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].grad().defined()) {
      flags[static_cast<int64_t>(i)] = 1.0;
    } else {
      params[i].mutable_grad() = torch::zeros_like(params[i]);
    }
    sums.push_back(params[i].mutable_grad());
  }
  std::vector<double> values = {total.item<double>()};
  for (const auto& [name, v] : m.losses) values.push_back(v);
  torch::Tensor losses = torch::tensor(values, torch::kDouble);
  sums.push_back(flags);
  sums.push_back(losses);
  group->allReduceSum(sums, "summing gradients");
  for (std::size_t i = 0; i < params.size(); ++i)
    if (flags[static_cast<int64_t>(i)].item<double>() == 0.0)
      params[i].mutable_grad() = torch::Tensor();
  m.total_loss = losses[0].item<double>();
  int64_t k = 1;
  for (auto& [name, v] : m.losses) v = losses[k++].item<double>();
}

// Clipping and the optimizer step; a non-finite loss or gradient skips the step (too many
// in a row are an error).
void Trainer::Impl::applyGradients(std::int64_t s, StepMetrics& m) {
  const OptimConfig& O = cfg.optim;
  const double max_norm =
      O.grad_clip_norm > 0 ? O.grad_clip_norm : std::numeric_limits<double>::infinity();
  m.grad_norm = torch::nn::utils::clip_grad_norm_(model->parameters(), max_norm);
  if (std::isfinite(m.total_loss) && std::isfinite(m.grad_norm)) {
    optimizer->step();
    skipped_in_a_row = 0;
  } else {
    optimizer->zero_grad();
    m.skipped = true;
    if (++skipped_in_a_row >= MAX_SKIPPED_IN_A_ROW)
      throw LearningError(cfg.phase + ": " + std::to_string(MAX_SKIPPED_IN_A_ROW) +
                          " non-finite losses in a row at step " + std::to_string(s) +
                          " (lower optim.lr or set optim.grad_clip_norm)");
  }
}

StepMetrics Trainer::Impl::doStep() {
  const auto t0 = Clock::now();
  model->train();
  const std::int64_t s = step;
  const double lr = lrAt(s);
  for (auto& group : optimizer->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);

  const LossConfig& L = cfg.loss;
  const bool contrastive = L.contrastive_weight > 0;
  const bool ssl = L.self_supervised_weight > 0;
  const bool pseudo = pseudo_pairs && L.pseudo_pair_weight > 0;
  // The oracle: z of a labelled pair is the embedding of its task id, not of demo a.
  const bool oracle = cfg.model.conditioning == "task";

  const StepBatch b = sampleBatch(s, pseudo, ssl, oracle);
  const Embedding e = embedStep(b, oracle);
  StepMetrics m;
  backward(lossOf(b, e.z, pseudo, contrastive, ssl, m), e, m);
  applyGradients(s, m);
  ++step;

  const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
  compute_seconds += dt;
  ema_step_seconds = ema_step_seconds == 0 ? dt : 0.9 * ema_step_seconds + 0.1 * dt;
  m.step = step;
  m.total_steps = cfg.steps;
  m.phase = cfg.phase;
  m.lr = lr;
  m.step_seconds = dt;
  m.it_per_s = 1.0 / ema_step_seconds;
  m.eta_seconds = std::max<std::int64_t>(0, cfg.steps - step) * ema_step_seconds;
  m.compute_seconds = compute_seconds;
  if (group) {  // includes the last step's agreement to go on
    m.communication_seconds = group->collectiveSeconds() - collective_seconds;
    collective_seconds = group->collectiveSeconds();
  }
  return m;
}

}  // namespace ssosil_learning
