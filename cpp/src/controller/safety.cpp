#include "legato/controller/safety.hpp"

#include <cmath>
#include <limits>

namespace legato {

namespace {
constexpr double kTurn = 2.0 * 3.14159265358979323846;
/// A measured torque beyond this many times the effort limit is no reading of a real sensor.
constexpr double kAbsurdTorqueFactor = 10.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

const char* to_string(SafetyReason reason) {
  switch (reason) {
    case SafetyReason::None: return "none";
    case SafetyReason::Requested: return "requested";
    case SafetyReason::Tilt: return "tilt";
    case SafetyReason::HeightCollapse: return "height_collapse";
    case SafetyReason::NoContact: return "no_contact";
    case SafetyReason::JointVelocity: return "joint_velocity";
    case SafetyReason::JointPosition: return "joint_position";
    case SafetyReason::TorqueSaturation: return "torque_saturation";
    case SafetyReason::QpFailure: return "qp_failure";
    case SafetyReason::SensorFault: return "sensor_fault";
    case SafetyReason::StaleSensors: return "stale_sensors";
  }
  return "unknown";
}

// ------------------------------------------------------------------ sensor screen

SensorScreen::SensorScreen(const RobotModel& model, const Vector& nominal)
    : q_(nominal),
      dq_(Vector::Zero(model.n_joints())),
      tau_(Vector::Zero(model.n_joints())),
      q_lo_(model.joint_position_lower().array() - kTurn),
      q_hi_(model.joint_position_upper().array() + kTurn),
      dq_max_(Vector::Constant(model.n_joints(), RobotModel::kMaxJointSpeed)),
      tau_max_(kAbsurdTorqueFactor * model.joint_torque_limit()),
      previous_(Vector::Zero(7 + 3 * model.n_joints())) {
  for (int j = 0; j < tau_max_.size(); ++j) {
    if (!(tau_max_(j) > 0.0)) tau_max_(j) = kInf;  // no effort limit in the URDF
  }
}

void SensorScreen::take(double raw, double& last, double lo, double hi) {
  if (std::isfinite(raw) && raw >= lo && raw <= hi) {
    last = raw;
  } else {
    ++replaced_;
  }
}

void SensorScreen::screen(const Eigen::Ref<const Eigen::Vector4d>& quat,
                          const Eigen::Ref<const Eigen::Vector3d>& gyro, const Eigen::Ref<const Vector>& q,
                          const Eigen::Ref<const Vector>& dq, const Eigen::Ref<const Vector>& tau, double dt) {
  replaced_ = 0;
  const double norm = quat.norm();  // NaN if any entry is
  if (norm >= 0.5 && norm <= 2.0) {
    quat_ = quat;
  } else {
    ++replaced_;
  }
  for (int k = 0; k < 3; ++k) take(gyro(k), gyro_(k), -RobotModel::kMaxAngularSpeed, RobotModel::kMaxAngularSpeed);
  const Eigen::Index n = q_.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    take(q(j), q_(j), q_lo_(j), q_hi_(j));
    take(dq(j), dq_(j), -dq_max_(j), dq_max_(j));
    take(tau(j), tau_(j), -tau_max_(j), tau_max_(j));
  }
  fault_time_ = replaced_ ? fault_time_ + dt : 0.0;
  // A driver that stopped updating repeats its last message: every reading bit-identical.
  const bool same = have_previous_ && previous_.head<4>() == quat && previous_.segment<3>(4) == gyro &&
                    previous_.segment(7, n) == q && previous_.segment(7 + n, n) == dq &&
                    previous_.tail(n) == tau;
  unchanged_time_ = same ? unchanged_time_ + dt : 0.0;
  previous_.head<4>() = quat;
  previous_.segment<3>(4) = gyro;
  previous_.segment(7, n) = q;
  previous_.segment(7 + n, n) = dq;
  previous_.tail(n) = tau;
  have_previous_ = true;
}

// ------------------------------------------------------------------ supervisor

Supervisor::Supervisor(const RobotModel& model) : saturated_time_(Vector::Zero(model.n_joints())) {}

void Supervisor::reset_timers() {
  saturated_time_.setZero();
  no_contact_time_ = height_time_ = velocity_time_ = position_time_ = failed_time_ = 0.0;
}

SafetyReason Supervisor::check(const RobotModel& model, const SensorScreen& sensors, const LocomotionParameters& p,
                               bool active, bool standing, double roll, double pitch, double height, int contacts,
                               bool wbc_failed, const Vector& tau) {
  const double dt = p.dt;
  auto timer = [dt](double& t, bool condition) {
    t = condition ? t + dt : 0.0;
    return t;
  };
  const bool moving = sensors.gyro().cwiseAbs().maxCoeff() >= p.safety_still_speed ||
                      sensors.dq().cwiseAbs().maxCoeff() >= p.safety_still_speed;
  timer(still_time_, !moving);
  still_needed_ = p.safety_still_time;
  if (!p.safety_supervisor || !active) return SafetyReason::None;

  if (sensors.fault_time() > p.safety_sensor_fault_time) return SafetyReason::SensorFault;
  if (sensors.unchanged_time() > p.safety_stale_time) return SafetyReason::StaleSensors;
  if (std::abs(roll) > p.safety_max_tilt || std::abs(pitch) > p.safety_max_tilt) return SafetyReason::Tilt;
  if (timer(height_time_, standing && height < p.safety_min_height_fraction * p.nominal_height) >
      p.safety_height_time) {
    return SafetyReason::HeightCollapse;
  }
  if (timer(no_contact_time_, standing && contacts == 0) > p.safety_no_contact_time) return SafetyReason::NoContact;

  const Vector& q = sensors.q();
  const Vector& dq = sensors.dq();
  const auto& lo = model.joint_position_lower();
  const auto& hi = model.joint_position_upper();
  const auto& v_lim = model.joint_velocity_limit();
  const auto& t_lim = model.joint_torque_limit();
  bool too_fast = false, beyond = false;
  SafetyReason saturation = SafetyReason::None;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    if (v_lim(j) > 0.0 && std::abs(dq(j)) > (1.0 + p.safety_velocity_margin) * v_lim(j)) too_fast = true;
    if (q(j) < lo(j) - p.safety_position_margin || q(j) > hi(j) + p.safety_position_margin) beyond = true;
    const bool at_limit = t_lim(j) > 0.0 && std::abs(tau(j)) >= t_lim(j) * (1.0 - 1e-9);
    if (timer(saturated_time_(j), at_limit) > p.safety_saturation_time) saturation = SafetyReason::TorqueSaturation;
  }
  if (timer(velocity_time_, too_fast) > p.safety_velocity_time) return SafetyReason::JointVelocity;
  if (timer(position_time_, beyond) > p.safety_position_time) return SafetyReason::JointPosition;
  if (saturation != SafetyReason::None) return saturation;
  if (timer(failed_time_, wbc_failed) > p.safety_qp_failure_time) return SafetyReason::QpFailure;
  return SafetyReason::None;
}

}  // namespace legato
