#include "legato/wbc/constraints/dynamics.hpp"

namespace legato {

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

}  // namespace legato
