// A constraint given directly as rows, set by the user.
#pragma once

#include <string>

#include "legato/wbc/constraint.hpp"

namespace legato {

/// A constraint given directly (equality or inequality rows), set by the user.
class LinearConstraint : public Constraint {
 public:
  LinearConstraint(const VariableLayout& layout, Type type, int rows, std::string name = "linear");
  void update(const RobotModel& model, const ContactSet& contacts) override {}
  void set(const Eigen::Ref<const Matrix>& C, const Eigen::Ref<const Vector>& lower,
           const Eigen::Ref<const Vector>& upper);
};

}  // namespace legato
