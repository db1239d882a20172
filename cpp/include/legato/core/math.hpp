// Small geometric helpers shared by the core: one definition each.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace legato {

constexpr double kPi = 3.14159265358979323846;

/// The angle a [rad] wrapped to (-pi, pi].
inline double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// Smoothstep 3 s^2 - 2 s^3 of s clamped to [0, 1]: zero slope at both ends.
inline double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

/// v scaled down, direction kept, to a norm of at most max_norm (>= 0).
template <typename V>
inline void clamp_norm(V& v, double max_norm) {
  const double norm = v.norm();
  if (norm > max_norm) v *= max_norm / norm;
}

/// The rotation of ZYX angles [rad], R = Rz(yaw) Ry(pitch) Rx(roll): the URDF's and the paper's
/// convention (Sec. 2.4.1). The composition is written once for each representation the core
/// uses, the matrix (the swing frame, Eq. 27) and the quaternion (the orientation task's
/// reference); a test checks that they are the same rotation. (Deriving one from the other moves
/// results by 1e-16, which is enough to change which of two marginal runs falls; measured.)
inline Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  const double cz = std::cos(yaw), sz = std::sin(yaw);
  const double cy = std::cos(pitch), sy = std::sin(pitch);
  const double cx = std::cos(roll), sx = std::sin(roll);
  Eigen::Matrix3d Rz, Ry, Rx;
  Rz << cz, -sz, 0, sz, cz, 0, 0, 0, 1;
  Ry << cy, 0, sy, 0, 1, 0, -sy, 0, cy;
  Rx << 1, 0, 0, 0, cx, -sx, 0, sx, cx;
  return Rz * Ry * Rx;
}
/// Roll and pitch [rad] of a rotation R = Rz Ry Rx (the ZYX angles' first two).
inline Eigen::Vector2d roll_pitch(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0))};
}
inline Eigen::Quaterniond quaternion_from_rpy(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

}  // namespace legato
