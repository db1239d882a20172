// Joint acceleration bounds, Eq. 12.
#pragma once

#include <string>

#include "legato/wbc/constraint.hpp"

namespace legato {

/// Joint acceleration bounds on the actuated joints (Eq. 12), |qdd_a| <= limit.
class JointAccelerationBounds : public Constraint {
 public:
  explicit JointAccelerationBounds(const RobotModel& model, double limit = 500.0,
                                   std::string name = "joint_acceleration");
  /// With end stops on: a joint within the tolerance of its URDF position limit and not moving
  /// away from it may not accelerate into it (its bound on that side is 0). The stop holds the
  /// joint in the plant whatever the torque; a QP that does not know it spends the leg's torque
  /// on an acceleration that never happens (and on the reaction it expects on the trunk).
  void update(const RobotModel& model, const ContactSet& contacts) override;
  void set_limit(double limit);  ///< [rad/s^2], > 0, all joints
  void set_limits(const Eigen::Ref<const Vector>& limits);  ///< per joint
  /// [rad] >= 0; 0: off (Eq. 12 only).
  void set_end_stops(double tolerance);
  double end_stop_tolerance() const { return end_stop_tolerance_; }

 private:
  Vector limits_;
  double end_stop_tolerance_ = 0.0;
};

}  // namespace legato
