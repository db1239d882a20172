// Closed-loop inverse kinematics of the legs (Sec. 3.4, Eq. 30) and the stance legs' height
// control (Eq. 31, 32), integrated into the postural task's joint references.
#pragma once

#include <Eigen/Core>

#include "legato/gait/leg_state_machine.hpp"
#include "legato/model/robot_model.hpp"

namespace legato {

/// How a swing leg's CLIK keeps its joints inside the URDF's limits (LocomotionParameters'
/// swing_joint_margin, swing_joint_braking, swing_height_weight). margin 0: clamped at the limits.
struct SwingJointRange {
  double margin = 0.0;          ///< [rad] inside each limit
  double braking = 30.0;        ///< [rad/s^2] the references' deceleration towards it
  double height_weight = 10.0;  ///< the foot's vertical velocity's weight against the horizontal
};

class Clik {
 public:
  Clik(const RobotModel& model, const Vector& initial_posture);

  const Vector& q_ref() const { return q_ref_; }    ///< joint references [rad]
  const Vector& dq_ref() const { return dq_ref_; }  ///< [rad/s]

  /// References at q, at rest.
  void hold(const Eigen::Ref<const Vector>& q);
  /// References blended from `from` to `to` at s in [0, 1], moving at ds [1/s].
  void blend(const Vector& from, const Vector& to, double s, double ds);
  /// A leg's references at its measured joints q (at lift-off and touch-down).
  void hold_leg(const RobotModel& model, int leg, const Eigen::Ref<const Vector>& q);
  /// Touch-down of `leg`: its references at the measured q, plus, when `carry_lag`, the stance
  /// legs' mean horizontal tracking error (the base's lag behind their references), clamped to
  /// max_lag [m], so that the support exchange keeps the stance reference's memory. Relative
  /// only: no base position is estimated.
  void touchdown(const RobotModel& model, int leg, const LegStateMachines& legs,
                 const Eigen::Ref<const Vector>& q, bool carry_lag, double max_lag);
  /// Eq. 30 for swing legs (foot_ref, foot_vel_ref given, base-centred W), Eq. 31 and 32 for
  /// stance legs (their feet move at minus the twist in use and against the height error
  /// height_error = h_ref - h [m]; foot_ref and foot_vel_ref are written for them), integrated
  /// over dt [s] with gain P [1/s] and kept within the URDF's joint limits; a swing leg's joints
  /// swing_range.margin [rad] inside them (when > 0), its other joints then following the foot in
  /// weighted least squares.
  void step(const RobotModel& model, const LegStateMachines& legs, const Eigen::Vector3d& twist,
            double height_error, double gain, double dt, Matrix3X& foot_ref, Matrix3X& foot_vel_ref,
            const SwingJointRange& swing_range = SwingJointRange{});
  /// The feet of the current references, base-centred W (foot_ref while blending postures).
  void feet_of_references(const RobotModel& model, Matrix3X& foot_ref);

 private:
  Vector q_ref_, dq_ref_;
  Matrix3X ref_feet_base_;
  Matrix ref_leg_jac_;
};

}  // namespace legato
