// Trunk orientation task (Eq. 8, footnote 8).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "legato/wbc/task.hpp"

namespace legato {

/// Reference frame of the base orientation reference.
enum class OrientationFrame {
  World,       ///< the reference is the base orientation in W
  Horizontal,  ///< the reference is relative to H: its yaw is added to the measured base yaw
};

/// Rows in W:  J_bl qdd = omegadot_d - J̇_bl v + Kp e_o + Kd (omega_d - omega),
/// with e_o the rotation vector from the measured to the desired orientation, in W. (Eq. 8 as
/// printed, -Kp e_o with footnote 8's error, turns the base away from the reference; see
/// DESIGN.md. The sign here makes the error shrink, which a test checks.)
class OrientationTask : public Task {
 public:
  OrientationTask(const RobotModel& model, std::string name = "orientation");
  void update(const RobotModel& model, const ContactSet& contacts) override;

  void set_gains(const Eigen::Vector3d& kp, const Eigen::Vector3d& kd);  ///< [1/s^2], [1/s], > 0
  const Eigen::Vector3d& kp() const { return kp_; }
  const Eigen::Vector3d& kd() const { return kd_; }
  /// Desired orientation quaternion (x, y, z, w) in `frame`, desired angular velocity and
  /// acceleration in W [rad/s], [rad/s^2].
  void set_reference(const Eigen::Vector4d& quat_xyzw, OrientationFrame frame,
                     const Eigen::Vector3d& omega_d, const Eigen::Vector3d& omegadot_d);
  void set_reference_rpy(double roll, double pitch, double yaw, OrientationFrame frame);
  /// Orientation error e_o in W at the last update [rad].
  const Eigen::Vector3d& error() const { return error_; }
  /// The desired orientation in W used at the last update.
  const Eigen::Matrix3d& desired_rotation_world() const { return R_des_world_; }

 private:
  Eigen::Vector3d kp_ = Eigen::Vector3d::Constant(1000.0), kd_ = Eigen::Vector3d::Constant(100.0);
  Eigen::Quaterniond quat_des_ = Eigen::Quaterniond::Identity();
  OrientationFrame frame_ = OrientationFrame::Horizontal;
  Eigen::Vector3d omega_d_ = Eigen::Vector3d::Zero(), omegadot_d_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_des_world_ = Eigen::Matrix3d::Identity();
};

/// Rotation vector e_o from the measured orientation `actual` to `desired`, expressed in W:
/// footnote 8's quaternion error (Yuan 1988), rotated from the base frame to W, shortest path.
Eigen::Vector3d orientation_error_world(const Eigen::Quaterniond& actual,
                                        const Eigen::Quaterniond& desired);

}  // namespace legato
