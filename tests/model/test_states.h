#pragma once
// Seeded random states in a realistic walking range for model tests.
#include <random>

#include "model/types.h"

namespace fivelink::testing {

/// θ near a walking posture (stance leg up, torso up, swing leg down) with
/// ±0.6 rad spread; θ̇ uniform in ±3 rad/s.
inline model::ChainState randomChainState(std::mt19937& rng) {
  std::uniform_real_distribution<double> ang(-0.6, 0.6), rate(-3.0, 3.0);
  model::ChainState s;
  const model::Vec5 nominal(0.1, -0.1, 0.0, M_PI + 0.2, M_PI - 0.1);
  for (int i = 0; i < 5; ++i) {
    s.theta(i) = nominal(i) + ang(rng);
    s.dtheta(i) = rate(rng);
  }
  return s;
}

inline model::FloatingState randomFloatingState(std::mt19937& rng, model::Leg stance) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0), vel(-1.0, 1.0);
  const model::ChainState c = randomChainState(rng);
  model::FloatingState s;
  s.stance = stance;
  s.theta = c.theta;
  s.dtheta = c.dtheta;
  s.p_W_base = model::Vec2(pos(rng), 0.1 * pos(rng));
  s.v_W_base = model::Vec2(vel(rng), vel(rng));
  return s;
}

}  // namespace fivelink::testing
