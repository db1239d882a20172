#include "legato/wbc/tasks/orientation_task.hpp"

#include <cmath>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/core/math.hpp"

namespace legato {

Eigen::Vector3d orientation_error_world(const Eigen::Quaterniond& actual,
                                        const Eigen::Quaterniond& desired) {
  // Footnote 8 (Yuan 1988): alpha_e = [eta_a eta_d + eps_a . eps_d,
  //                                    eta_a eps_d - eta_d eps_a - eps_a x eps_d] = q_a^-1 q_d,
  // the rotation from the measured to the desired frame, in the measured (base) frame.
  const double eta_a = actual.w(), eta_d = desired.w();
  const Eigen::Vector3d eps_a = actual.vec(), eps_d = desired.vec();
  double eta_e = eta_a * eta_d + eps_a.dot(eps_d);
  Eigen::Vector3d eps_e = eta_a * eps_d - eta_d * eps_a - eps_a.cross(eps_d);
  if (eta_e < 0.0) {  // same rotation, shortest path
    eta_e = -eta_e;
    eps_e = -eps_e;
  }
  const double s = eps_e.norm();
  Eigen::Vector3d e_base;
  if (s < 1e-12) {
    e_base = 2.0 * eps_e;  // limit of 2 acos(eta) eps / |eps| as eps -> 0
  } else {
    e_base = (2.0 * std::atan2(s, eta_e) / s) * eps_e;  // = 2 acos(eta_e) eps_e / |eps_e|
  }
  return actual.toRotationMatrix() * e_base;
}

OrientationTask::OrientationTask(const RobotModel& model, std::string name)
    : Task(std::move(name), 3, VariableLayout::of(model)) {}

void OrientationTask::set_gains(const Eigen::Vector3d& kp, const Eigen::Vector3d& kd) {
  detail::check_gain(kp, 3, "orientation Kp", true);
  detail::check_gain(kd, 3, "orientation Kd", true);
  kp_ = kp;
  kd_ = kd;
}

void OrientationTask::set_reference(const Eigen::Vector4d& q, OrientationFrame frame,
                                    const Eigen::Vector3d& omega_d,
                                    const Eigen::Vector3d& omegadot_d) {
  detail::check_finite(q, "orientation reference quaternion");
  if (!(q.norm() > 1e-6)) {
    throw InvalidParameterError("orientation reference quaternion (x, y, z, w) must be non-zero");
  }
  detail::check_finite(omega_d, "desired angular velocity");
  detail::check_finite(omegadot_d, "desired angular acceleration");
  quat_des_ = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
  frame_ = frame;
  omega_d_ = omega_d;
  omegadot_d_ = omegadot_d;
}

void OrientationTask::set_reference_rpy(double roll, double pitch, double yaw,
                                        OrientationFrame frame) {
  set_reference(quaternion_from_rpy(roll, pitch, yaw).coeffs(), frame, Eigen::Vector3d::Zero(),
                Eigen::Vector3d::Zero());
}

void OrientationTask::update(const RobotModel& model, const ContactSet&) {
  const int nv = layout().nv;
  const Eigen::Matrix3d& R = model.rotation_base_to_world();
  R_des_world_ = quat_des_.toRotationMatrix();
  if (frame_ == OrientationFrame::Horizontal) {
    R_des_world_ = model.rotation_horizontal_to_world() * R_des_world_;
  }
  const Eigen::Quaterniond q_actual(R), q_desired(R_des_world_);
  error_ = orientation_error_world(q_actual, q_desired);
  const Eigen::Vector3d omega = model.base_angular_velocity_world();
  A_.leftCols(nv) = model.base_orientation_jacobian();  // Eq. 8
  b_ = omegadot_d_ - model.base_orientation_drift() + kp_.cwiseProduct(error_) +
       kd_.cwiseProduct(omega_d_ - omega);
}

}  // namespace legato
