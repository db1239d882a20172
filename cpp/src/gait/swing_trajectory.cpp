#include "legato/gait/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "legato/core/math.hpp"

namespace legato {

void swing_trajectory(double s, double L, double H, double f, double reach_depth,
                      Eigen::Vector3d& x, Eigen::Vector3d& v, double stride_end) {
  const double w = kPi * f;  // d(pi s)/dt
  if (s <= 1.0) {
    const double a = kPi * std::max(s, 0.0);
    x << 0.5 * L * (1.0 - std::cos(a)), 0.0, H * std::sin(a);      // Eq. 26
    v << 0.5 * L * w * std::sin(a), 0.0, H * w * std::cos(a);      // Eq. 29
    if (stride_end < 1.0) {  // the horizontal half over [0, stride_end], then L_s
      const double ax = kPi * std::max(s, 0.0) / stride_end;
      x.x() = s < stride_end ? 0.5 * L * (1.0 - std::cos(ax)) : L;
      v.x() = s < stride_end ? 0.5 * L * (w / stride_end) * std::sin(ax) : 0.0;
    }
    return;
  }
  // Reaching (Sec. 3.3): the sine goes on below the lift-off height until contact.
  const double depth = std::max(reach_depth, 0.0);
  x.x() = L;
  x.y() = 0.0;
  v.setZero();
  if (H > 0.0 && depth > 0.0) {
    // z = H sin(pi s) until it reaches -depth (s = 1 + asin(depth / H) / pi when depth <= H),
    // beyond which it holds; when depth > H the sine's trough is followed by a hold at -H.
    const double z = H * std::sin(kPi * s);
    const double floor_z = -std::min(depth, H);
    if (s < 1.5 && z > floor_z) {
      x.z() = z;
      v.z() = H * w * std::cos(kPi * s);
    } else {
      x.z() = floor_z;
    }
  } else {
    x.z() = 0.0;
  }
}

void step_reflex_trajectory(double s, double L, double f, const StepReflexShape& r, Eigen::Vector3d& x,
                            Eigen::Vector3d& v) {
  if (s < r.phase) return;  // Eq. 26 up to the trigger
  const double u = std::clamp((s - r.phase) / r.rise, 0.0, 1.0);
  const bool rising = s > r.phase && s < r.phase + r.rise;
  x.z() += r.lift * 0.5 * (1.0 - std::cos(kPi * u));
  v.z() += rising ? r.lift * 0.5 * kPi * std::sin(kPi * u) * f / r.rise : 0.0;
  const double rest = 1.0 - r.phase - r.rise;  // of the swing, to move from hold to L
  if (s < r.phase + r.rise) {
    x.x() = r.hold;
    v.x() = 0.0;
  } else if (s < 1.0) {
    const double a = kPi * (s - r.phase - r.rise) / rest;
    x.x() = r.hold + 0.5 * (L - r.hold) * (1.0 - std::cos(a));
    v.x() = 0.5 * (L - r.hold) * std::sin(a) * kPi * f / rest;
  } else {
    x.x() = L;
    v.x() = 0.0;
  }
}

Eigen::Matrix3d swing_frame_rotation(double heading, double roll, double pitch) {
  return rotation_from_rpy(roll, pitch, heading);
}

}  // namespace legato
