// Contact force bounds, Eq. 11 and Sec. 4.2.
#pragma once

#include <string>

#include "legato/wbc/constraint.hpp"

namespace legato {

/// Contact force bounds (Eq. 11, Table 2): stance bounds from the ContactSet, zero in swing, and
/// the time-varying normal force limit for smooth loading and unloading (Sec. 4.2).
class ForceBoundsConstraint : public Constraint {
 public:
  explicit ForceBoundsConstraint(const RobotModel& model, std::string name = "force_bounds");
  void update(const RobotModel& model, const ContactSet& contacts) override;
};

}  // namespace legato
