// Everything of Legato's C++ core, by room (README, "Architecture"):
//   core/        types, errors, checks, timing, small geometry
//   model/       the floating-base model from the URDF (Pinocchio)
//   wbc/         tasks (Eq. 6-9), constraints (Eq. 4, 10-12), stacks S1 / S3 (Eq. 14, 15), the
//                QP cascade (Eq. 13) and the whole-body controller (Sec. 2)
//   qp/          the QP problem and the back-ends
//   gait/        gaits, scheduler, leg state machines, foothold planner, swing trajectories (Sec. 3)
//   estimation/  contact forces and height (Eq. 16-18), terrain plane, filters (Sec. 2.4, 4.6)
//   controller/  parameters, command shaping, CLIK, the locomotion controller (Fig. 3), run log
#pragma once

#include "legato/controller/clik.hpp"
#include "legato/controller/command_shaping.hpp"
#include "legato/controller/locomotion_controller.hpp"
#include "legato/controller/parameters.hpp"
#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/core/math.hpp"
#include "legato/core/timing.hpp"
#include "legato/core/types.hpp"
#include "legato/core/version.hpp"
#include "legato/estimation/base_height.hpp"
#include "legato/estimation/contact_force.hpp"
#include "legato/estimation/filters.hpp"
#include "legato/estimation/terrain_plane.hpp"
#include "legato/gait/foothold_planner.hpp"
#include "legato/gait/gait.hpp"
#include "legato/gait/leg_state_machine.hpp"
#include "legato/gait/scheduler.hpp"
#include "legato/gait/swing_planner.hpp"
#include "legato/gait/swing_trajectory.hpp"
#include "legato/model/robot_model.hpp"
#include "legato/qp/backend.hpp"
#include "legato/qp/problem.hpp"
#include "legato/wbc/constraint.hpp"
#include "legato/wbc/constraints/dynamics.hpp"
#include "legato/wbc/constraints/force_bounds.hpp"
#include "legato/wbc/constraints/friction_cone.hpp"
#include "legato/wbc/constraints/joint_acceleration_bounds.hpp"
#include "legato/wbc/constraints/linear_constraint.hpp"
#include "legato/wbc/constraints/torque_limits.hpp"
#include "legato/wbc/contacts.hpp"
#include "legato/wbc/hierarchical_qp.hpp"
#include "legato/wbc/impedance.hpp"
#include "legato/wbc/stack.hpp"
#include "legato/wbc/standard_stacks.hpp"
#include "legato/wbc/task.hpp"
#include "legato/wbc/tasks/contact_task.hpp"
#include "legato/wbc/tasks/linear_task.hpp"
#include "legato/wbc/tasks/orientation_task.hpp"
#include "legato/wbc/tasks/postural_task.hpp"
#include "legato/wbc/variable_layout.hpp"
#include "legato/wbc/whole_body_controller.hpp"
