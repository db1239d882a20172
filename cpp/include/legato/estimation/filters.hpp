// The signal filters of the estimators and the command shaping: one definition each.
#pragma once

#include <algorithm>

namespace legato {

/// One step of a first-order low-pass filter of time constant tau [s] at period dt [s]
/// (backward Euler): x += dt / (dt + tau) (raw - x). Scalars or Eigen vectors and blocks.
template <typename X, typename Raw>
inline void low_pass(X&& x, const Raw& raw, double dt, double tau) {
  x += (dt / (dt + tau)) * (raw - x);
}

/// current moved towards target by at most max_step.
inline double rate_limit(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace legato
