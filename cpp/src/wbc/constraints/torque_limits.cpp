#include "legato/wbc/constraints/torque_limits.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

TorqueLimitsConstraint::TorqueLimitsConstraint(const RobotModel& model, std::string name)
    : Constraint(std::move(name), Type::Inequality, model.n_joints(), VariableLayout::of(model)) {
  set_limits(model.joint_torque_limit());
}

void TorqueLimitsConstraint::set_limits(const Eigen::Ref<const Vector>& limits) {
  detail::check_gain(limits, layout().nv - 6, "joint torque limits", true);
  limits_ = limits;
}

void TorqueLimitsConstraint::set_scale(double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InvalidParameterError("TorqueLimitsConstraint scale must be finite and > 0, got " + std::to_string(scale));
  }
  scale_ = scale;
}

void TorqueLimitsConstraint::update(const RobotModel& model, const ContactSet&) {
  if (!enabled_) {
    lower_.setConstant(-std::numeric_limits<double>::infinity());
    upper_.setConstant(std::numeric_limits<double>::infinity());
    return;
  }
  const int nv = layout().nv, n = nv - 6, nf = layout().n_feet;
  C_.leftCols(nv) = model.mass_matrix().bottomRows(n);
  C_.rightCols(3 * nf) = -model.feet_jacobian().rightCols(n).transpose();
  lower_ = -scale_ * limits_ - model.nonlinear_effects().tail(n);
  upper_ = scale_ * limits_ - model.nonlinear_effects().tail(n);
}

}  // namespace legato
