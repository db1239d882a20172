// Floating-base dynamics, Eq. 4.
#pragma once

#include <string>

#include "legato/wbc/constraint.hpp"

namespace legato {

/// Floating-base dynamics (Eq. 4): M_fb qdd + h_fb = J_c,fb^T F, the first six rows of Eq. 3.
class DynamicsConstraint : public Constraint {
 public:
  explicit DynamicsConstraint(const RobotModel& model, std::string name = "dynamics");
  void update(const RobotModel& model, const ContactSet& contacts) override;
};

}  // namespace legato
