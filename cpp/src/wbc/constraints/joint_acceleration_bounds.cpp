#include "legato/wbc/constraints/joint_acceleration_bounds.hpp"

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

JointAccelerationBounds::JointAccelerationBounds(const RobotModel& model, double limit,
                                                 std::string name)
    : Constraint(std::move(name), Type::Bounds, VariableLayout::of(model).nx(),
                 VariableLayout::of(model)) {
  set_limit(limit);
}

void JointAccelerationBounds::set_limit(double limit) {
  detail::check_positive(limit, "joint acceleration limit");
  set_limits(Vector::Constant(layout().nv - 6, limit));
}

void JointAccelerationBounds::set_limits(const Eigen::Ref<const Vector>& limits) {
  detail::check_gain(limits, layout().nv - 6, "joint acceleration limits", true);
  lower_.segment(6, limits.size()) = -limits;
  upper_.segment(6, limits.size()) = limits;
}

}  // namespace legato
