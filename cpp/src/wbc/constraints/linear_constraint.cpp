#include "legato/wbc/constraints/linear_constraint.hpp"

#include <cmath>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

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
