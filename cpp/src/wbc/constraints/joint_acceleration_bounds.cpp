#include "legato/wbc/constraints/joint_acceleration_bounds.hpp"

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/model/robot_model.hpp"

#include <cmath>
#include <string>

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
  limits_ = limits;
  lower_.segment(6, limits.size()) = -limits;
  upper_.segment(6, limits.size()) = limits;
}

void JointAccelerationBounds::set_end_stops(double tolerance) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    throw InvalidParameterError("joint end-stop tolerance must be finite and >= 0 [rad], got " +
                                std::to_string(tolerance));
  }
  end_stop_tolerance_ = tolerance;
  set_limits(limits_);  // Eq. 12's bounds until the next update
}

void JointAccelerationBounds::update(const RobotModel& model, const ContactSet&) {
  if (end_stop_tolerance_ <= 0.0) return;
  const Vector& lo = model.joint_position_lower();
  const Vector& hi = model.joint_position_upper();
  const int n = static_cast<int>(limits_.size());
  for (int j = 0; j < n; ++j) {
    const double q = model.q()(7 + j), v = model.v()(6 + j);
    lower_(6 + j) = q <= lo(j) + end_stop_tolerance_ && v <= 0.0 ? 0.0 : -limits_(j);
    upper_(6 + j) = q >= hi(j) - end_stop_tolerance_ && v >= 0.0 ? 0.0 : limits_(j);
  }
}

}  // namespace legato
