// The paper's tasks and constraints for one robot, and its two stacks: S3 (Eq. 14, strict
// priorities) and S1 (Eq. 15, one weighted level). The one definition of each; the locomotion
// controller, the Python API and the examples all build their stacks here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "legato/wbc/constraints/dynamics.hpp"
#include "legato/wbc/constraints/force_bounds.hpp"
#include "legato/wbc/constraints/friction_cone.hpp"
#include "legato/wbc/constraints/joint_acceleration_bounds.hpp"
#include "legato/wbc/stack.hpp"
#include "legato/wbc/tasks/contact_task.hpp"
#include "legato/wbc/tasks/orientation_task.hpp"
#include "legato/wbc/tasks/postural_task.hpp"

namespace legato {

/// The paper's two stacks.
enum class StackKind { S1, S3 };
/// "S1" or "S3", either case; throws UnknownNameError for anything else.
StackKind parse_stack_kind(const std::string& name);
const char* to_string(StackKind kind);  ///< "S1" or "S3"

/// S1's weights (Eq. 15): ratios of 1e3 between what S3 puts on different levels (Sec. 2.3).
struct S1Weights {
  double contact = 1e6;
  double orientation = 1e3;
  double posture = 1.0;
};

struct StandardTasks {
  std::vector<std::shared_ptr<ContactTask>> contacts;   ///< Eq. 7, one per foot
  std::shared_ptr<OrientationTask> orientation;         ///< Eq. 8
  std::shared_ptr<PosturalTask> posture;                ///< Eq. 9
  std::shared_ptr<DynamicsConstraint> dynamics;         ///< Eq. 4
  std::shared_ptr<FrictionConeConstraint> friction;     ///< Eq. 10
  std::shared_ptr<JointAccelerationBounds> joint_acceleration;  ///< Eq. 12
  std::shared_ptr<ForceBoundsConstraint> force_bounds;  ///< Eq. 11

  explicit StandardTasks(const RobotModel& model);
  Level all_contacts() const;  ///< the sum of the contact tasks
  /// The four constraints of both stacks: dynamics, friction, joint accelerations, force bounds.
  std::vector<std::shared_ptr<Constraint>> constraints() const;
  /// Eq. 14: contacts / orientation / posture << C_fb << C_fc << C_qdd << C_Fc.
  Stack s3() const;
  /// Eq. 15: one level, w_c contacts + w_o orientation + w_p posture, the same constraints.
  Stack s1(const S1Weights& weights = S1Weights()) const;
  /// s1(weights) or s3().
  Stack stack(StackKind kind, const S1Weights& weights = S1Weights()) const;
};

}  // namespace legato
