#include "legato/wbc/constraints/friction_cone.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace legato {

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
    const double k = half_sqrt2 * p.effective_friction;
    const int r = 5 * i, c = layout().force_offset(i);
    C_.block<1, 3>(r + 0, c) = (t1 - k * n).transpose();
    C_.block<1, 3>(r + 1, c) = (-t1 - k * n).transpose();
    C_.block<1, 3>(r + 2, c) = (t2 - k * n).transpose();
    C_.block<1, 3>(r + 3, c) = (-t2 - k * n).transpose();
    C_.block<1, 3>(r + 4, c) = -n.transpose();
  }
}

}  // namespace legato
