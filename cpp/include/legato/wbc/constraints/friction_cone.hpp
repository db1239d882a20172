// Linearized friction cones, Eq. 10.
#pragma once

#include <string>

#include "legato/wbc/constraint.hpp"

namespace legato {

/// Linearized friction cone per contact (Eq. 10), about the contact's terrain normal n:
///   n.F >= 0,  |t_k.F| <= sqrt(2)/2 mu n.F  for the two tangents t_1, t_2.
/// Five rows per foot, always present (a swing foot's force is zero by its bounds).
class FrictionConeConstraint : public Constraint {
 public:
  explicit FrictionConeConstraint(const RobotModel& model, std::string name = "friction_cone");
  void update(const RobotModel& model, const ContactSet& contacts) override;
};


/// Tangent basis (t1, t2) of a unit normal n, with t1 as close to W's x axis as possible.
void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

}  // namespace legato
