#include "legato/controller/command_shaping.hpp"

#include <algorithm>
#include <cmath>

#include "legato/estimation/filters.hpp"

namespace legato {

void CommandShaper::shape_twist(const Eigen::Vector3d& command, const Gait& gait, double hip_radius,
                                const LocomotionParameters& p) {
  Eigen::Vector3d target = command;
  // The legs' reach: a stance foot travels |v| T_stance relative to the base; and the gait's cap.
  const double v = twist_speed(target, hip_radius);
  const double v_max = gait.reach_speed(p.max_stride, v);
  twist_clamped_ = 0;
  if (v > v_max) {
    target *= v_max / v;
    twist_clamped_ = kTwistScaled;
  }
  // The envelope's own bounds, the direction kept.
  const double speed = target.head<2>().norm(), yaw = std::abs(target.z());
  double k = std::min(speed > p.max_command_speed ? p.max_command_speed / speed : 1.0,
                      yaw > p.max_command_yaw_rate ? p.max_command_yaw_rate / yaw : 1.0);
  if (std::isfinite(p.max_command_lateral_speed)) {
    // The ellipse (vx / max_command_speed)^2 + (vy / max_command_lateral_speed)^2 <= 1.
    const double ex = std::isfinite(p.max_command_speed) ? target.x() / p.max_command_speed : 0.0;
    const double ey = target.y() / p.max_command_lateral_speed;
    const double r = std::sqrt(ex * ex + ey * ey);
    if (r > 1.0) k = std::min(k, 1.0 / r);
  }
  if (k < 1.0) {
    target *= k;
    twist_clamped_ = kTwistScaled;
  }
  const double a_lin = p.linear_acceleration_limit * p.dt;
  const double a_yaw = p.yaw_acceleration_limit * p.dt;
  twist_.x() = rate_limit(twist_.x(), target.x(), a_lin);
  twist_.y() = rate_limit(twist_.y(), target.y(), a_lin);
  twist_.z() = rate_limit(twist_.z(), target.z(), a_yaw);
}

void CommandShaper::shape_orientation(const Eigen::Vector3d& target, const LocomotionParameters& p) {
  const double step = p.orientation_rate * p.dt;
  tilt_clamped_ = 0;
  for (int k = 0; k < 3; ++k) {
    double t = target(k);
    if (k < 2 && std::abs(t) > p.tilt_envelope) {
      t = std::copysign(p.tilt_envelope, t);
      tilt_clamped_ = kTiltClamped;
    }
    rpy_offset_(k) = rate_limit(rpy_offset_(k), t, step);
  }
}

void CommandShaper::shape_height(double target, const LocomotionParameters& p) {
  const double lo = p.min_height_fraction * p.nominal_height, hi = p.max_height_fraction * p.nominal_height;
  height_clamped_ = (target < lo || target > hi) ? static_cast<unsigned>(kHeightClamped) : 0u;
  height_ = rate_limit(height_, std::clamp(target, lo, hi), p.height_rate * p.dt);
}

}  // namespace legato
