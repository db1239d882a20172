#include "legato/estimation/base_height.hpp"

#include <cmath>
#include <limits>

#include "legato/estimation/filters.hpp"

namespace legato {

double estimate_base_height(const RobotModel& model, const std::vector<bool>& stance) {
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < model.n_feet(); ++i) {
    if (!stance[i]) continue;
    // Eq. 16: H x_c = H_R_B B x_c; its z equals the world-aligned z (H differs by a yaw only).
    sum += model.foot_position_world(i).z();
    ++n;
  }
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  return -sum / n;  // Eq. 17
}

void HeightEstimator::update(const RobotModel& model, const std::vector<bool>& stance,
                             double max_rate, double dt) {
  const double h = estimate_base_height(model, stance);  // Eq. 16, 17
  if (!std::isfinite(h)) return;
  estimate_ = h;
  if (!initialized_) {
    filtered_ = h;
    initialized_ = true;
  }
  filtered_ = rate_limit(filtered_, h, max_rate * dt);
}

}  // namespace legato
