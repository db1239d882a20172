// Wall-clock timing of the tick's parts (steady clock, microseconds).
#pragma once

#include <chrono>

namespace legato {

using Clock = std::chrono::steady_clock;

/// Microseconds from t0 to t1.
inline double us_between(Clock::time_point t0, Clock::time_point t1) {
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}
/// Microseconds since t0.
inline double us_since(Clock::time_point t0) { return us_between(t0, Clock::now()); }

}  // namespace legato
