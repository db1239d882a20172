// The commands as the tick uses them: the twist within acceleration limits and the legs' reach,
// the orientation offsets and the height within rate limits.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "legato/controller/parameters.hpp"
#include "legato/gait/gait.hpp"

namespace legato {

/// What the shaping changed in this tick's command, as bits of CommandShaper::clamped().
enum CommandClamp : unsigned {
  kTwistScaled = 1u,    ///< the twist was scaled down: the legs' reach, the gait's max_speed, max_command_*
  kHeightClamped = 2u,  ///< the height command was outside [min, max]_height_fraction x nominal
  kTiltClamped = 4u,    ///< a roll or pitch offset beyond tilt_envelope
};

/// |v_xy| + |yaw rate| x hip_radius [m/s]: how fast the fastest hip's stance foot travels
/// relative to the base under a twist (H: vx, vy, yaw rate); the reach, the gaits' max_speed,
/// the speed-adapted timing and torque_limits_speed all measure speed so.
inline double twist_speed(const Eigen::Vector3d& twist, double hip_radius) {
  return twist.head<2>().norm() + std::abs(twist.z()) * hip_radius;
}

class CommandShaper {
 public:
  /// The twist in use follows `target` (H: vx, vy [m/s], yaw rate [rad/s]) within the
  /// acceleration limits, after scaling it down so that a stance foot travels at most
  /// max_stride during a stance of the gait's stance time at that speed (a crawl at a trot's
  /// speed otherwise overreaches and falls; Gait::reach_speed) and to the gait's max_speed;
  /// hip_radius [m] converts the yaw rate into foot travel.
  void shape_twist(const Eigen::Vector3d& target, const Gait& gait, double hip_radius,
                   const LocomotionParameters& p);
  /// Roll, pitch and yaw offsets within orientation_rate, roll and pitch clamped to +-tilt_envelope.
  void shape_orientation(const Eigen::Vector3d& target_rpy, const LocomotionParameters& p);
  /// The base height reference within height_rate, the target clamped to
  /// [min_height_fraction, max_height_fraction] x nominal_height.
  void shape_height(double target, const LocomotionParameters& p);
  /// CommandClamp bits set by this tick's shape_twist() and shape_height() (0: as commanded).
  unsigned clamped() const { return twist_clamped_ | height_clamped_ | tilt_clamped_; }
  void set_height(double height) { height_ = height; }
  /// The twist in use back to zero (after a safe mode).
  void stop() {
    twist_.setZero();
    twist_clamped_ = height_clamped_ = tilt_clamped_ = 0;
  }

  const Eigen::Vector3d& twist() const { return twist_; }
  const Eigen::Vector3d& rpy_offset() const { return rpy_offset_; }
  double height() const { return height_; }

 private:
  Eigen::Vector3d twist_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_offset_ = Eigen::Vector3d::Zero();
  double height_ = 0.0;
  unsigned twist_clamped_ = 0, height_clamped_ = 0, tilt_clamped_ = 0;
};

}  // namespace legato
