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
  void update(const RobotModel& model, const ContactSet& contacts) override {}
  void set_limit(double limit);  ///< [rad/s^2], > 0, all joints
  void set_limits(const Eigen::Ref<const Vector>& limits);  ///< per joint
};

}  // namespace legato
