#include "legato/controller/clik.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "legato/core/math.hpp"

namespace legato {

namespace {
/// Damping of the legs' least-squares solves [m^2]: keeps the straight-knee singularity well posed.
constexpr double kLegDamping = 1e-6;

/// Joint velocities of a 3-joint leg for a foot velocity: damped least squares.
Eigen::Vector3d damped_leg_solve(const Eigen::Matrix3d& J, const Eigen::Vector3d& foot_velocity) {
  const Eigen::Matrix3d A = J * J.transpose() + kLegDamping * Eigen::Matrix3d::Identity();
  return J.transpose() * A.llt().solve(foot_velocity);
}

/// A swing leg's joint velocities that keep its references o.margin inside [lo, hi]: a joint
/// whose reference would approach its inner bound faster than a stop at o.braking [rad/s^2]
/// allows is given that rate (one beyond the bound returns at gain P), and the leg's other
/// joints solve for what is left of the foot's velocity (damped least squares on their columns,
/// the base z row weighted o.height_weight: the foot keeps its height and gives up progress),
/// repeated while a newly free solution passes another bound.
void range_aware_solve(const Eigen::Matrix3d& J, const Eigen::Vector3d& rhs, const std::vector<int>& leg,
                       const Vector& q_ref, const Vector& lo, const Vector& hi, const SwingJointRange& o,
                       double P, double dt, Eigen::Vector3d& qdot) {
  Eigen::Vector3d held = Eigen::Vector3d::Zero();
  bool is_held[3] = {false, false, false};
  for (int pass = 0; pass < 3; ++pass) {
    bool changed = false;
    for (int k = 0; k < 3; ++k) {
      if (is_held[k]) continue;
      const int j = leg[k];
      const double m = std::min(o.margin, 0.25 * (hi(j) - lo(j)));
      const double a = lo(j) + m, b = hi(j) - m;
      // The fastest outward (slowest inward) rate allowed: to the bound this tick, or, beyond
      // it, back at gain P.
      const double min_rate = q_ref(j) >= a ? -std::min(std::sqrt(2.0 * o.braking * (q_ref(j) - a)), (q_ref(j) - a) / dt)
                                            : P * (a - q_ref(j));
      const double max_rate = q_ref(j) <= b ? std::min(std::sqrt(2.0 * o.braking * (b - q_ref(j))), (b - q_ref(j)) / dt)
                                            : P * (b - q_ref(j));
      if (qdot(k) < min_rate) {
        held(k) = min_rate;
      } else if (qdot(k) > max_rate) {
        held(k) = max_rate;
      } else {
        continue;
      }
      is_held[k] = changed = true;
    }
    if (!changed) return;
    Eigen::Matrix3d Jf = J;
    for (int k = 0; k < 3; ++k) {
      if (is_held[k]) Jf.col(k).setZero();
    }
    const Eigen::Vector3d W(1.0, 1.0, o.height_weight);
    qdot = damped_leg_solve(W.asDiagonal() * Jf, W.asDiagonal() * (rhs - J * held));
    for (int k = 0; k < 3; ++k) {
      if (is_held[k]) qdot(k) = held(k);
    }
  }
}
}  // namespace

Clik::Clik(const RobotModel& model, const Vector& initial)
    : q_ref_(initial),
      dq_ref_(Vector::Zero(model.n_joints())),
      ref_feet_base_(Matrix3X::Zero(3, model.n_feet())),
      ref_leg_jac_(Matrix::Zero(3 * model.n_feet(), 3)) {}

void Clik::hold(const Eigen::Ref<const Vector>& q) {
  q_ref_ = q;
  dq_ref_.setZero();
}

void Clik::blend(const Vector& from, const Vector& to, double s, double ds) {
  q_ref_ = from + s * (to - from);
  dq_ref_ = ds * (to - from);
}

void Clik::hold_leg(const RobotModel& model, int leg, const Eigen::Ref<const Vector>& q) {
  for (int j : model.leg_joints(leg)) {
    q_ref_(j) = q(j);
    dq_ref_(j) = 0.0;
  }
}

void Clik::touchdown(const RobotModel& model, int leg, const LegStateMachines& legs,
                     const Eigen::Ref<const Vector>& q, bool carry_lag, double max_lag) {
  // The stance feet's references lag their feet by a planar rigid motion (the base lags the
  // commanded twist, turning included): fit it, a translation and a small yaw, to the stance
  // feet's errors (least squares) and give the landing foot the same motion, so that the
  // references stay one rigid pattern. A translation alone (the mean error) carries a turn's
  // rotation error into the landing leg as a sideways lag, and ANYmal's turning trot fell.
  Eigen::Vector2d mean_p = Eigen::Vector2d::Zero(), mean_e = Eigen::Vector2d::Zero();
  int n_stance = 0;
  const Eigen::Matrix3d& R = model.rotation_base_to_world();
  if (carry_lag) {
    model.reference_kinematics(q_ref_, ref_feet_base_, ref_leg_jac_);
    for (int i = 0; i < legs.size(); ++i) {
      if (i == leg || legs[i].phase != LegPhase::Stance) continue;
      mean_p += model.foot_position_world(i).head<2>();
      mean_e += (R * ref_feet_base_.col(i) - model.foot_position_world(i)).head<2>();
      ++n_stance;
    }
  }
  hold_leg(model, leg, q);
  if (n_stance == 0) return;
  mean_p /= n_stance;
  mean_e /= n_stance;
  double cross = 0.0, spread = 0.0;
  for (int i = 0; i < legs.size(); ++i) {
    if (i == leg || legs[i].phase != LegPhase::Stance) continue;
    const Eigen::Vector2d d = model.foot_position_world(i).head<2>() - mean_p;
    const Eigen::Vector2d e = (R * ref_feet_base_.col(i) - model.foot_position_world(i)).head<2>() - mean_e;
    cross += d.x() * e.y() - d.y() * e.x();
    spread += d.squaredNorm();
  }
  const double yaw_lag = n_stance >= 2 && spread > 1e-6 ? cross / spread : 0.0;
  const Eigen::Vector2d r = model.foot_position_world(leg).head<2>() - mean_p;
  Eigen::Vector3d lag(mean_e.x() - yaw_lag * r.y(), mean_e.y() + yaw_lag * r.x(), 0.0);
  clamp_norm(lag, max_lag);
  const Eigen::Vector3d dq = damped_leg_solve(model.leg_jacobian(leg), lag);
  const auto& joints = model.leg_joints(leg);
  for (int k = 0; k < 3; ++k) q_ref_(joints[k]) += dq(k);
}

void Clik::step(const RobotModel& model, const LegStateMachines& legs, const Eigen::Vector3d& twist,
                double height_error, double P, double dt, Matrix3X& foot_ref, Matrix3X& foot_vel_ref,
                const SwingJointRange& swing_range) {
  const Eigen::Matrix3d& R_wb = model.rotation_base_to_world();
  const Eigen::Matrix3d& R_wh = model.rotation_horizontal_to_world();
  // Desired base angular velocity in the base frame (the references' rotation).
  const Eigen::Vector3d omega_b = R_wb.transpose() * Eigen::Vector3d(0.0, 0.0, twist.z());
  // Eq. 31, 32: the stance feet move against the desired height change.
  const Eigen::Vector3d stance_vel =
      -(R_wh * Eigen::Vector3d(twist.x(), twist.y(), 0.0)) + Eigen::Vector3d(0.0, 0.0, -P * height_error);
  model.reference_kinematics(q_ref_, ref_feet_base_, ref_leg_jac_);
  const auto& lo = model.joint_position_lower();
  const auto& hi = model.joint_position_upper();
  for (int i = 0; i < legs.size(); ++i) {
    const Eigen::Vector3d p_b = ref_feet_base_.col(i);
    const Eigen::Vector3d p_w = R_wb * p_b;
    Eigen::Vector3d xdot_w;
    if (legs[i].phase == LegPhase::Swing) {
      // Eq. 30 with the integrated references' kinematics (standard CLIK).
      xdot_w = foot_vel_ref.col(i) + P * (foot_ref.col(i) - p_w);
    } else {
      // Stance (Eq. 31): the foot stays on the ground while the base moves as commanded, so
      // relative to the base it moves at minus the commanded velocity, plus the height change.
      xdot_w = stance_vel;
      foot_ref.col(i) = p_w;
      foot_vel_ref.col(i) = stance_vel;
    }
    // Base-frame foot velocity J qdot = R^T xdot_w - omega x p (the base's own rotation).
    const Eigen::Vector3d rhs = R_wb.transpose() * xdot_w - omega_b.cross(p_b);
    const Eigen::Matrix3d J = ref_leg_jac_.middleRows<3>(3 * i);
    Eigen::Vector3d qdot = damped_leg_solve(J, rhs);
    const auto& leg = model.leg_joints(i);
    if (swing_range.margin > 0.0 && legs[i].phase == LegPhase::Swing) {
      range_aware_solve(J, rhs, leg, q_ref_, lo, hi, swing_range, P, dt, qdot);
    }
    for (int k = 0; k < 3; ++k) {
      const int j = leg[k];
      double qd = q_ref_(j) + qdot(k) * dt;
      double dqd = qdot(k);
      if (qd < lo(j) || qd > hi(j)) {
        qd = std::clamp(qd, lo(j), hi(j));
        dqd = 0.0;
      }
      q_ref_(j) = qd;
      dq_ref_(j) = dqd;
    }
  }
}

void Clik::feet_of_references(const RobotModel& model, Matrix3X& foot_ref) {
  model.reference_kinematics(q_ref_, ref_feet_base_, ref_leg_jac_);
  foot_ref.noalias() = model.rotation_base_to_world() * ref_feet_base_;
}

}  // namespace legato
