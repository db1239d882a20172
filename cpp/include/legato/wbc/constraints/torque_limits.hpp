// Actuator torque limits through Eq. 3 (not in the paper's stacks).
#pragma once

#include <string>

#include "legato/wbc/constraint.hpp"

namespace legato {

/// Actuator torque limits through Eq. 3: -tau_max <= M_a qdd + h_a - J_c,a^T F <= tau_max.
/// Not in the paper's stacks; useful on a real robot.
class TorqueLimitsConstraint : public Constraint {
 public:
  /// @param limits [N m] per actuated joint, > 0 (the URDF's effort limits by default)
  explicit TorqueLimitsConstraint(const RobotModel& model, std::string name = "torque_limits");
  void update(const RobotModel& model, const ContactSet& contacts) override;
  void set_limits(const Eigen::Ref<const Vector>& limits);
  const Vector& limits() const { return limits_; }
  /// The bounds used are scale x limits (> 0; 1 by default): a per-tick change that allocates
  /// nothing and checks nothing beyond its sign.
  void set_scale(double scale);
  double scale() const { return scale_; }
  /// Disabled, the rows carry no bounds (every QP back-end skips such rows) and update() computes
  /// nothing: released limits cost the solve nothing. A per-tick switch that allocates nothing.
  void set_enabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }

 private:
  Vector limits_;
  double scale_ = 1.0;
  bool enabled_ = true;
};

}  // namespace legato
