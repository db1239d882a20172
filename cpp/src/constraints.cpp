#include "legato/constraints.hpp"

#include <cmath>
#include <limits>

#include "legato/checks.hpp"
#include "legato/errors.hpp"

namespace legato {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Constraint::Constraint(std::string name, Type type, int rows, const VariableLayout& layout)
    : C_(type == Type::Bounds ? Matrix() : Matrix::Zero(rows, layout.nx())),
      lower_(Vector::Constant(rows, -kInf)),
      upper_(Vector::Constant(rows, kInf)),
      name_(std::move(name)),
      type_(type),
      layout_(layout) {}

double Constraint::violation(const Eigen::Ref<const Vector>& x) const {
  const Vector y = type_ == Type::Bounds ? Vector(x) : Vector(C_ * x);
  return std::max(0.0, std::max((lower_ - y).maxCoeff(), (y - upper_).maxCoeff()));
}

// ---------------------------------------------------------------- dynamics, Eq. 4

DynamicsConstraint::DynamicsConstraint(const RobotModel& model, std::string name)
    : Constraint(std::move(name), Type::Equality, 6, VariableLayout::of(model)) {}

void DynamicsConstraint::update(const RobotModel& model, const ContactSet&) {
  const int nv = layout().nv;
  const int nf = layout().n_feet;
  C_.leftCols(nv) = model.mass_matrix().topRows<6>();
  C_.rightCols(3 * nf) = -model.feet_jacobian().leftCols<6>().transpose();
  lower_ = -model.nonlinear_effects().head<6>();
  upper_ = lower_;
}

// ---------------------------------------------------------------- friction cone, Eq. 10

void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  if (std::abs(n.dot(axis)) > 0.9) axis = Eigen::Vector3d::UnitY();
  t1 = (axis - axis.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

FrictionConeConstraint::FrictionConeConstraint(const RobotModel& model, std::string name)
    : Constraint(std::move(name), Type::Inequality, 5 * model.n_feet(), VariableLayout::of(model)) {
  upper_.setZero();  // every row reads  row . F <= 0
}

void FrictionConeConstraint::update(const RobotModel&, const ContactSet& contacts) {
  const double half_sqrt2 = std::sqrt(0.5);
  Eigen::Vector3d t1, t2;
  for (int i = 0; i < layout().n_feet; ++i) {
    const auto& p = contacts.parameters(i);
    const Eigen::Vector3d& n = p.normal;
    tangent_basis(n, t1, t2);
    const double k = half_sqrt2 * p.friction;
    const int r = 5 * i, c = layout().force_offset(i);
    C_.block<1, 3>(r + 0, c) = (t1 - k * n).transpose();
    C_.block<1, 3>(r + 1, c) = (-t1 - k * n).transpose();
    C_.block<1, 3>(r + 2, c) = (t2 - k * n).transpose();
    C_.block<1, 3>(r + 3, c) = (-t2 - k * n).transpose();
    C_.block<1, 3>(r + 4, c) = -n.transpose();
  }
}

// ---------------------------------------------------------------- force bounds, Eq. 11

ForceBoundsConstraint::ForceBoundsConstraint(const RobotModel& model, std::string name)
    : Constraint(std::move(name), Type::Bounds, VariableLayout::of(model).nx(),
                 VariableLayout::of(model)) {}

void ForceBoundsConstraint::update(const RobotModel&, const ContactSet& contacts) {
  Eigen::Vector3d lo, hi;
  for (int i = 0; i < layout().n_feet; ++i) {
    contacts.effective_bounds(i, lo, hi);
    lower_.segment<3>(layout().force_offset(i)) = lo;
    upper_.segment<3>(layout().force_offset(i)) = hi;
  }
}

// ---------------------------------------------------------------- joint accelerations, Eq. 12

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

// ---------------------------------------------------------------- torque limits

TorqueLimitsConstraint::TorqueLimitsConstraint(const RobotModel& model, std::string name)
    : Constraint(std::move(name), Type::Inequality, model.n_joints(), VariableLayout::of(model)) {
  set_limits(model.joint_torque_limit());
}

void TorqueLimitsConstraint::set_limits(const Eigen::Ref<const Vector>& limits) {
  detail::check_gain(limits, layout().nv - 6, "joint torque limits", true);
  limits_ = limits;
}

void TorqueLimitsConstraint::update(const RobotModel& model, const ContactSet&) {
  const int nv = layout().nv, n = nv - 6, nf = layout().n_feet;
  C_.leftCols(nv) = model.mass_matrix().bottomRows(n);
  C_.rightCols(3 * nf) = -model.feet_jacobian().rightCols(n).transpose();
  lower_ = -limits_ - model.nonlinear_effects().tail(n);
  upper_ = limits_ - model.nonlinear_effects().tail(n);
}

// ---------------------------------------------------------------- user constraint

LinearConstraint::LinearConstraint(const VariableLayout& layout, Type type, int rows,
                                   std::string name)
    : Constraint(std::move(name), type, rows, layout) {
  if (type == Type::Bounds) {
    throw InvalidParameterError("a LinearConstraint is an equality or an inequality, not bounds");
  }
  if (rows <= 0) {
    throw DimensionError("a linear constraint needs at least one row, got " + std::to_string(rows));
  }
}

void LinearConstraint::set(const Eigen::Ref<const Matrix>& C, const Eigen::Ref<const Vector>& lower,
                           const Eigen::Ref<const Vector>& upper) {
  const std::string what = "C of constraint '" + name() + "'";
  detail::check_shape(C, rows(), layout().nx(), what.c_str());
  detail::check_finite(C, what.c_str());
  detail::check_size(lower, rows(), "lower");
  detail::check_size(upper, rows(), "upper");
  for (int i = 0; i < rows(); ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || lower[i] > upper[i]) {
      throw InvalidParameterError("constraint '" + name() + "' needs lower <= upper, got " +
                                  std::to_string(lower[i]) + " and " + std::to_string(upper[i]) +
                                  " on row " + std::to_string(i));
    }
    if (type() == Type::Equality && lower[i] != upper[i]) {
      throw InvalidParameterError("equality constraint '" + name() + "' needs lower == upper");
    }
  }
  C_ = C;
  lower_ = lower;
  upper_ = upper;
}

}  // namespace legato
