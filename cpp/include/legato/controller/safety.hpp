// The controller's own supervision, as real-robot stacks do it (MIT Cheetah's safety checker,
// legged_control's and WoLF's emergency states): every tick, the sensors are screened (a
// non-finite or absurd reading is replaced by the last good one) and the state is checked; a
// fall, a fault or a QP that keeps failing sends the controller to a safe mode (damping). The
// tick never throws for a bad value and never returns a non-finite torque.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "legato/controller/parameters.hpp"
#include "legato/model/robot_model.hpp"

namespace legato {

/// Why the controller is in a safe mode.
enum class SafetyReason {
  None = 0,
  Requested,         ///< damp() or passive() was called
  Tilt,              ///< |roll| or |pitch| beyond safety_max_tilt
  HeightCollapse,    ///< the height estimate below safety_min_height_fraction of the nominal
  NoContact,         ///< no foot in contact for safety_no_contact_time while standing or walking
  JointVelocity,     ///< a joint faster than its URDF limit by safety_velocity_margin
  JointPosition,     ///< a joint beyond its URDF limits by safety_position_margin
  TorqueSaturation,  ///< a torque at its effort limit for safety_saturation_time
  QpFailure,         ///< the whole-body controller failed for safety_qp_failure_time
  SensorFault,       ///< non-finite or absurd readings for safety_sensor_fault_time
  StaleSensors,      ///< the readings unchanged, bit for bit, for safety_stale_time
};
const char* to_string(SafetyReason reason);

/// Screens the readings each tick: a non-finite or absurd value (a quaternion far from unit
/// norm, an angular velocity above the IMU's range, a joint more than a turn beyond its limits,
/// a joint speed or a torque no sensor reads) is replaced by the last good value of that
/// channel (before any good one: identity, zero, the nominal posture). Allocation-free.
class SensorScreen {
 public:
  SensorScreen(const RobotModel& model, const Vector& nominal_posture);

  void screen(const Eigen::Ref<const Eigen::Vector4d>& quat, const Eigen::Ref<const Eigen::Vector3d>& gyro,
              const Eigen::Ref<const Vector>& q, const Eigen::Ref<const Vector>& dq,
              const Eigen::Ref<const Vector>& tau, double dt);

  const Eigen::Vector4d& quat() const { return quat_; }
  const Eigen::Vector3d& gyro() const { return gyro_; }
  const Vector& q() const { return q_; }
  const Vector& dq() const { return dq_; }
  const Vector& tau() const { return tau_; }
  int replaced() const { return replaced_; }     ///< readings replaced this tick
  double fault_time() const { return fault_time_; }  ///< consecutive time with a replacement [s]
  double unchanged_time() const { return unchanged_time_; }  ///< readings bit-identical for [s]

 private:
  void take(double raw, double& last, double lo, double hi);
  Eigen::Vector4d quat_ = Eigen::Vector4d(0, 0, 0, 1);
  Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero();
  Vector q_, dq_, tau_, q_lo_, q_hi_, dq_max_, tau_max_;
  Vector previous_;  ///< the last tick's raw readings, for the stale check
  int replaced_ = 0;
  double fault_time_ = 0.0, unchanged_time_ = 0.0;
  bool have_previous_ = false;
};

/// The checks, each with its own timer, on the screened readings and the controller's state.
class Supervisor {
 public:
  explicit Supervisor(const RobotModel& model);

  /// What one tick's checks find (None: all well; always None unless `active`, though the
  /// stillness timer runs in every mode). `standing` is true while the controller
  /// stands or walks (stand-up and stand-down done), `tilt` the base's |roll|, |pitch| [rad],
  /// `height` the estimate (Eq. 17) [m], `contacts` how many feet it detects, `wbc_failed`
  /// this tick's whole-body status, `tau` the torques about to be applied.
  SafetyReason check(const RobotModel& model, const SensorScreen& sensors, const LocomotionParameters& p,
                     bool active, bool standing, double roll, double pitch, double height, int contacts,
                     bool wbc_failed, const Vector& tau);
  /// Lying still (every speed below safety_still_speed) for safety_still_time: a safe mode may
  /// be left.
  bool still() const { return still_time_ >= still_needed_; }
  void reset_timers();

 private:
  Vector saturated_time_;
  double no_contact_time_ = 0.0, height_time_ = 0.0, velocity_time_ = 0.0, position_time_ = 0.0;
  double failed_time_ = 0.0, still_time_ = 0.0, still_needed_ = 0.0;
};

}  // namespace legato
