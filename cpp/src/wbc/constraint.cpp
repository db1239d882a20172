#include "legato/wbc/constraint.hpp"

#include <cmath>
#include <limits>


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

}  // namespace legato
