// The base height above the stance feet (Sec. 2.4.2, Eq. 16 and 17).
#pragma once

#include <vector>

#include "legato/model/robot_model.hpp"

namespace legato {

/// Eq. 16 and 17: the base height above the stance feet, -mean(H x_ci,z) over the feet whose
/// flag is set [m]. Returns NaN when no foot is in stance.
double estimate_base_height(const RobotModel& model, const std::vector<bool>& stance);

/// Eq. 17 each tick, and the rate-limited copy that Eq. 32's height control uses: on uneven
/// ground the mean over the stance feet jumps at every support exchange, and Eq. 31 would turn
/// each jump into a push (HyQ bounced on blocks). Rate-limited, not low-passed: a lag inside
/// Eq. 31's loop (an integrator at P = 10 1/s) made ANYmal's height oscillate.
class HeightEstimator {
 public:
  /// Keeps the last estimate when no foot is in stance.
  void update(const RobotModel& model, const std::vector<bool>& stance, double max_rate, double dt);
  double estimate() const { return estimate_; }  ///< Eq. 17 [m]
  double filtered() const { return filtered_; }  ///< rate-limited [m]
  /// The filtered value jumps to the estimate (at the end of a stand-up or stand-down).
  void sync() { filtered_ = estimate_; }

 private:
  double estimate_ = 0.0, filtered_ = 0.0;
  bool initialized_ = false;
};

}  // namespace legato
