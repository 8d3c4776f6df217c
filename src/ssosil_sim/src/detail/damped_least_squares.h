#pragma once
// Damped least squares through an effector's translational Jacobian: shared by the scene
// environment (velocity-controlled effectors) and the generic expert (torques). Private:
// includes mujoco.h.

#include <mujoco/mujoco.h>

#include <vector>

namespace ssosil_sim {
namespace detail {

// J_r^T (J_r J_r^T + damping I)^-1 rhs, solved by Cholesky: `jacobian` is mj_jacSite's 3 x nv
// translational Jacobian, `rows` the (at most 3) axes of it used, `rhs` one value per row.
// Returns one value per degree of freedom.
inline std::vector<double> dampedLeastSquares(const std::vector<mjtNum>& jacobian, int nv,
                                              const std::vector<int>& rows, double damping,
                                              const mjtNum* rhs) {
  const int k = static_cast<int>(rows.size());
  mjtNum jjt[9];
  for (int r = 0; r < k; ++r)
    for (int c = 0; c < k; ++c) {
      double sum = r == c ? damping : 0.0;
      for (int j = 0; j < nv; ++j) sum += jacobian[rows[r] * nv + j] * jacobian[rows[c] * nv + j];
      jjt[k * r + c] = sum;
    }
  mjtNum solved[3];
  mju_cholFactor(jjt, k, 0);
  mju_cholSolve(solved, jjt, rhs, k);
  std::vector<double> out(nv, 0.0);
  for (int c = 0; c < nv; ++c)
    for (int r = 0; r < k; ++r) out[c] += jacobian[rows[r] * nv + c] * solved[r];
  return out;
}

}  // namespace detail
}  // namespace ssosil_sim
