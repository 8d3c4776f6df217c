#include "detail/scene_ik.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "detail/seeded_random.h"

namespace ssosil_sim {
namespace detail {

namespace {

constexpr int NUM_STARTS = 16;
constexpr int MAX_ITERATIONS = 200;
constexpr double TOLERANCE = 1e-4;  // m
constexpr double DAMPING = 1e-4;    // m^2: steps stay bounded near singular poses
constexpr double PI = 3.14159265358979323846;

double wrapped(double a) { return std::remainder(a, 2.0 * PI); }

}  // namespace

SiteIk::SiteIk(const mjModel* model, int site, const std::array<bool, 3>& axes)
    : model_(model), site_(site), data_(mj_makeData(model)) {
  for (int r = 0; r < 3; ++r)
    if (axes[r]) axes_.push_back(r);
  usable_ = model->nq == model->nv && data_ != nullptr;
  for (int j = 0; j < model->njnt && usable_; ++j)
    usable_ = model->jnt_type[j] == mjJNT_HINGE || model->jnt_type[j] == mjJNT_SLIDE;
  if (!usable_) return;
  jacobian_.assign(3 * model->nv, 0.0);
  wraps_.assign(model->nq, false);
  for (int j = 0; j < model->njnt; ++j)
    wraps_[model->jnt_qposadr[j]] = model->jnt_type[j] == mjJNT_HINGE && !model->jnt_limited[j];
  // Fixed starts (a constant seed): the same goal gives the same pose in every episode.
  std::mt19937 rng(0);
  for (int k = 0; k < NUM_STARTS; ++k) {
    std::vector<double> q(model->nq, 0.0);
    for (int j = 0; j < model->njnt; ++j) {
      const int a = model->jnt_qposadr[j];
      q[a] = model->jnt_limited[j]
                 ? uniform(rng, model->jnt_range[2 * j], model->jnt_range[2 * j + 1])
                 : uniform(rng, -PI, PI);
    }
    starts_.push_back(q);
  }
}

// Damped least squares from q, joints kept inside their ranges.
bool SiteIk::descend(std::vector<double>& q, const Vec3& goal) {
  const mjModel* m = model_;
  mjData* d = data_.get();
  const int nv = m->nv;
  const int k = static_cast<int>(axes_.size());
  const double g[3] = {goal.x, goal.y, goal.z};
  for (int it = 0; it < MAX_ITERATIONS; ++it) {
    std::copy(q.begin(), q.end(), d->qpos);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const mjtNum* p = d->site_xpos + 3 * site_;
    mjtNum err[3];
    double norm2 = 0.0;
    for (int i = 0; i < k; ++i) {
      err[i] = g[axes_[i]] - p[axes_[i]];
      norm2 += err[i] * err[i];
    }
    if (norm2 < TOLERANCE * TOLERANCE) return true;
    mj_jacSite(m, d, jacobian_.data(), nullptr, site_);
    mjtNum jjt[9];
    for (int r = 0; r < k; ++r)
      for (int c = 0; c < k; ++c) {
        double sum = r == c ? DAMPING : 0.0;
        for (int j = 0; j < nv; ++j)
          sum += jacobian_[axes_[r] * nv + j] * jacobian_[axes_[c] * nv + j];
        jjt[k * r + c] = sum;
      }
    mjtNum solved[3];
    mju_cholFactor(jjt, k, 0);
    mju_cholSolve(solved, jjt, err, k);
    for (int c = 0; c < nv; ++c)
      for (int r = 0; r < k; ++r) q[c] += jacobian_[axes_[r] * nv + c] * solved[r];
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_limited[j]) {
        const int a = m->jnt_qposadr[j];
        q[a] = std::clamp(q[a], m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      }
  }
  return false;
}

std::vector<double> SiteIk::difference(const std::vector<double>& pose,
                                       const std::vector<double>& q) const {
  std::vector<double> out(q.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    out[i] = wraps_[i] ? wrapped(pose[i] - q[i]) : pose[i] - q[i];
  return out;
}

bool SiteIk::solve(const std::vector<double>& q, const Vec3& goal, std::vector<double>& pose) {
  if (!usable_ || static_cast<int>(q.size()) != model_->nq) return false;
  double best = INFINITY;
  for (int k = -1; k < NUM_STARTS; ++k) {
    std::vector<double> candidate = k < 0 ? q : starts_[k];
    if (!descend(candidate, goal)) continue;
    double d2 = 0.0;
    for (double v : difference(candidate, q)) d2 += v * v;
    if (d2 < best) {
      best = d2;
      pose = candidate;
    }
  }
  return best < INFINITY;
}

}  // namespace detail
}  // namespace ssosil_sim
