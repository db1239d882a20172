#include "legato/tasks.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "legato/checks.hpp"
#include "legato/errors.hpp"

namespace legato {

// ---------------------------------------------------------------- Task

Task::Task(std::string name, int rows, const VariableLayout& layout)
    : A_(Matrix::Zero(rows, layout.nx())),
      b_(Vector::Zero(rows)),
      name_(std::move(name)),
      layout_(layout),
      W_(Matrix::Identity(rows, rows)),
      S_(Matrix::Identity(rows, rows)),
      s_diag_(Vector::Ones(rows)) {}

void Task::set_weight(double w) {
  if (!(w >= 0.0) || !std::isfinite(w)) {
    throw InvalidParameterError("weight of task '" + name_ + "' must be finite and >= 0, got " +
                                std::to_string(w));
  }
  set_weight_diagonal(Vector::Constant(rows(), w));
}

void Task::set_weight_diagonal(const Eigen::Ref<const Vector>& w) {
  detail::check_gain(w, rows(), ("weight of task '" + name_ + "'").c_str(), false);
  W_ = w.asDiagonal();
  s_diag_ = w.cwiseSqrt();
  S_ = s_diag_.asDiagonal();
  diagonal_ = true;
}

void Task::set_weight_matrix(const Eigen::Ref<const Matrix>& W) {
  const std::string what = "weight matrix of task '" + name_ + "'";
  detail::check_shape(W, rows(), rows(), what.c_str());
  detail::check_finite(W, what.c_str());
  if (!W.isApprox(W.transpose(), 1e-12)) {
    throw InvalidParameterError(what + " must be symmetric");
  }
  Eigen::SelfAdjointEigenSolver<Matrix> eig(W);
  const double min_eig = eig.eigenvalues().minCoeff();
  if (min_eig < -1e-12 * std::max(1.0, eig.eigenvalues().maxCoeff())) {
    throw InvalidParameterError(what + " must be positive semi-definite, got eigenvalue " +
                                std::to_string(min_eig));
  }
  W_ = W;
  // S = diag(sqrt(lambda)) V^T, so S^T S = V diag(lambda) V^T = W.
  S_ = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  diagonal_ = W.isDiagonal(0.0);
  s_diag_ = W.diagonal().cwiseMax(0.0).cwiseSqrt();
}

void Task::write_weighted(Eigen::Ref<Matrix> A_out, Eigen::Ref<Vector> b_out) const {
  if (diagonal_) {
    A_out = s_diag_.asDiagonal() * A_;
    b_out = s_diag_.cwiseProduct(b_);
  } else {
    A_out.noalias() = S_ * A_;
    b_out.noalias() = S_ * b_;
  }
}

double Task::cost(const Eigen::Ref<const Vector>& x) const {
  const Vector r = A_ * x - b_;
  return r.dot(W_ * r);
}

// ---------------------------------------------------------------- ContactTask

ContactTask::ContactTask(const RobotModel& model, int foot, std::string name)
    : Task(name.empty() ? "contact_" + (foot >= 0 && foot < model.n_feet()
                                            ? model.foot_names()[foot]
                                            : std::to_string(foot))
                        : name,
           3, VariableLayout::of(model)),
      foot_(foot) {
  if (foot < 0 || foot >= model.n_feet()) {
    throw UnknownNameError("foot index must be in [0, " + std::to_string(model.n_feet()) +
                           "), got " + std::to_string(foot));
  }
}

void ContactTask::update(const RobotModel& model, const ContactSet& contacts) {
  const int nv = layout().nv;
  if (!contacts.in_stance(foot_)) {
    A_.setZero();
    b_.setZero();
    return;
  }
  A_.leftCols(nv) = model.foot_jacobian(foot_);  // Eq. 7
  b_ = -model.foot_drift(foot_);
}

// ---------------------------------------------------------------- OrientationTask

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
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  set_reference(q.coeffs(), frame, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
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

// ---------------------------------------------------------------- PosturalTask

PosturalTask::PosturalTask(const RobotModel& model, std::string name)
    : Task(std::move(name), model.n_joints(), VariableLayout::of(model)),
      kp_(Vector::Constant(model.n_joints(), 500.0)),
      kd_(Vector::Constant(model.n_joints(), 20.0)),
      q_d_(Vector::Zero(model.n_joints())),
      dq_d_(Vector::Zero(model.n_joints())),
      ddq_d_(Vector::Zero(model.n_joints())),
      tau_r_(Vector::Zero(model.n_joints())),
      llt_(model.nv()),
      minv_(Matrix::Zero(model.nv(), model.nv())) {
  A_.block(0, 6, model.n_joints(), model.n_joints()).setIdentity();  // Eq. 9: selects qdd_a
}

void PosturalTask::set_gains(const Eigen::Ref<const Vector>& kp, const Eigen::Ref<const Vector>& kd) {
  // Non-negative: a zero gain leaves that joint to its feed-forward acceleration (the walking
  // pattern generator gives swing legs their impedance that way).
  detail::check_gain(kp, rows(), "postural Kp", false);
  detail::check_gain(kd, rows(), "postural Kd", false);
  kp_ = kp;
  kd_ = kd;
}

void PosturalTask::set_joint_gains(int joint, double kp, double kd) {
  if (joint < 0 || joint >= rows()) {
    throw UnknownNameError("joint index must be in [0, " + std::to_string(rows()) + "), got " +
                           std::to_string(joint));
  }
  detail::check_positive(kp, "postural Kp");
  detail::check_positive(kd, "postural Kd");
  kp_[joint] = kp;
  kd_[joint] = kd;
}

void PosturalTask::set_reference(const Eigen::Ref<const Vector>& q_d,
                                 const Eigen::Ref<const Vector>& dq_d) {
  detail::check_vector(q_d, rows(), "postural q_d");
  detail::check_vector(dq_d, rows(), "postural dq_d");
  q_d_ = q_d;
  dq_d_ = dq_d;
  ddq_d_.setZero();
}

void PosturalTask::set_reference(const Eigen::Ref<const Vector>& q_d,
                                 const Eigen::Ref<const Vector>& dq_d,
                                 const Eigen::Ref<const Vector>& ddq_d) {
  detail::check_vector(ddq_d, rows(), "postural ddq_d");
  set_reference(q_d, dq_d);
  ddq_d_ = ddq_d;
}

void PosturalTask::update(const RobotModel& model, const ContactSet&) {
  const int n = rows();
  tau_r_ = kp_.cwiseProduct(q_d_ - model.q().tail(n)) + kd_.cwiseProduct(dq_d_ - model.v().tail(n));
  if (mode_ == PosturalGainMode::Impedance) {
    // Eq. A3 on a floating base: the joint accelerations that torques tau_r would produce with
    // the base free, (M^-1)_aa tau_r; the gains then read as joint stiffness and damping.
    llt_.compute(model.mass_matrix());
    minv_.setIdentity();
    llt_.solveInPlace(minv_);
    b_.noalias() = minv_.bottomRightCorner(n, n) * tau_r_;
    b_ += ddq_d_;
  } else {
    b_ = ddq_d_ + tau_r_;
  }
}

// ---------------------------------------------------------------- LinearTask

LinearTask::LinearTask(const VariableLayout& layout, int rows, std::string name)
    : Task(std::move(name), rows, layout) {
  if (rows <= 0) {
    throw DimensionError("a linear task needs at least one row, got " + std::to_string(rows));
  }
}

void LinearTask::set(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b) {
  detail::check_shape(A, rows(), layout().nx(), ("A of task '" + name() + "'").c_str());
  detail::check_finite(A, ("A of task '" + name() + "'").c_str());
  detail::check_vector(b, rows(), ("b of task '" + name() + "'").c_str());
  A_ = A;
  b_ = b;
}

}  // namespace legato
