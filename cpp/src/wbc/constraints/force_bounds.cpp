#include "legato/wbc/constraints/force_bounds.hpp"

namespace legato {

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

}  // namespace legato
