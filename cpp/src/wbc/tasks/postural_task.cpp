#include "legato/wbc/tasks/postural_task.hpp"

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/wbc/impedance.hpp"

namespace legato {

PosturalTask::PosturalTask(const RobotModel& model, std::string name)
    : Task(std::move(name), model.n_joints(), VariableLayout::of(model)),
      kp_(Vector::Constant(model.n_joints(), 500.0)),
      kd_(Vector::Constant(model.n_joints(), 20.0)),
      q_d_(Vector::Zero(model.n_joints())),
      dq_d_(Vector::Zero(model.n_joints())),
      ddq_d_(Vector::Zero(model.n_joints())),
      tau_r_(Vector::Zero(model.n_joints())),
      leg_modes_(model.n_feet(), PosturalGainMode::Acceleration) {
  A_.block(0, 6, model.n_joints(), model.n_joints()).setIdentity();  // Eq. 9: selects qdd_a
}

void PosturalTask::set_gains(const Eigen::Ref<const Vector>& kp, const Eigen::Ref<const Vector>& kd) {
  // Non-negative: a zero gain leaves that joint to its feed-forward acceleration.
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

void PosturalTask::check_foot(int foot) const {
  if (foot < 0 || foot >= static_cast<int>(leg_modes_.size())) {
    throw UnknownNameError("foot index must be in [0, " + std::to_string(leg_modes_.size()) +
                           "), got " + std::to_string(foot));
  }
}

void PosturalTask::set_gain_mode(PosturalGainMode mode) {
  for (int i = 0; i < static_cast<int>(leg_modes_.size()); ++i) set_leg_gain_mode(i, mode);
}

void PosturalTask::set_leg_gain_mode(int foot, PosturalGainMode mode) {
  check_foot(foot);
  if (mode == PosturalGainMode::Mixed) {
    throw InvalidParameterError("a leg's postural gain mode is Acceleration or Impedance, not Mixed");
  }
  leg_modes_[foot] = mode;
}

PosturalGainMode PosturalTask::leg_gain_mode(int foot) const {
  check_foot(foot);
  return leg_modes_[foot];
}

PosturalGainMode PosturalTask::gain_mode() const {
  for (const auto m : leg_modes_) {
    if (m != leg_modes_.front()) return PosturalGainMode::Mixed;
  }
  return leg_modes_.empty() ? PosturalGainMode::Acceleration : leg_modes_.front();
}

void PosturalTask::update(const RobotModel& model, const ContactSet&) {
  const int n = rows();
  tau_r_ = kp_.cwiseProduct(q_d_ - model.q().tail(n)) + kd_.cwiseProduct(dq_d_ - model.v().tail(n));
  b_ = ddq_d_ + tau_r_;
  for (int i = 0; i < static_cast<int>(leg_modes_.size()); ++i) {
    if (leg_modes_[i] != PosturalGainMode::Impedance) continue;
    // Eq. A3 on the leg: the gains become the leg's joint stiffness and damping.
    const auto& leg = model.leg_joints(i);
    const Eigen::Vector3d tau(tau_r_(leg[0]), tau_r_(leg[1]), tau_r_(leg[2]));
    const Eigen::Vector3d acc = leg_impedance_acceleration(model, i, tau);
    for (int k = 0; k < 3; ++k) b_(leg[k]) = ddq_d_(leg[k]) + acc(k);
  }
}

}  // namespace legato
