#include "experts/point_mass_expert.h"

#include <algorithm>

#include "detail/seeded_random.h"

namespace ssosil_sim {

PointMassExpert::PointMassExpert() : PointMassExpert(Gains()) {}

PointMassExpert::PointMassExpert(const Gains& gains) : gains_(gains), rng_(0) {}

void PointMassExpert::reset(std::uint32_t seed) { rng_.seed(seed); }

Action PointMassExpert::act(const EnvState& state) {
  if (state.object_positions.empty()) return Action::makeContinuous(0.0f, 0.0f);
  const Vec2& target = state.object_positions[0];
  const Vec2& p = state.agent_position;
  const Vec2& v = state.agent_velocity;
  // Noise is drawn for both axes every call so the sequence depends only on the seed and
  // the number of calls.
  const double noise_x = gains_.noise_stddev * detail::gaussian(rng_);
  const double noise_y = gains_.noise_stddev * detail::gaussian(rng_);
  const double ux = gains_.kp * (target.x - p.x) - gains_.kd * v.x + noise_x;
  const double uy = gains_.kp * (target.y - p.y) - gains_.kd * v.y + noise_y;
  return Action::makeContinuous(static_cast<float>(std::clamp(ux, -1.0, 1.0)),
                                static_cast<float>(std::clamp(uy, -1.0, 1.0)));
}

std::unique_ptr<Expert> makePointMassExpert() { return std::make_unique<PointMassExpert>(); }

}  // namespace ssosil_sim
