// The whole-body controller of Sec. 2: model update, tasks and constraints, the QP cascade,
// and the torques of Eq. 3. One call per control tick; nothing allocates after construction
// (with the default back-end, Legato's own active-set solver; qpOASES allocates).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "legato/core/errors.hpp"
#include "legato/model/robot_model.hpp"
#include "legato/wbc/contacts.hpp"
#include "legato/wbc/hierarchical_qp.hpp"
#include "legato/wbc/stack.hpp"

namespace legato {

/// Outcome of one tick.
enum class TickStatus {
  Ok = 0,    ///< every level solved
  Degraded,  ///< a lower level failed: the output is the deepest solved level's solution, which
             ///< still meets every constraint and every higher-priority task
  Failed,    ///< level 0 failed or the result was not finite: the output is the last good one
             ///< (torques, accelerations and forces of the last Ok or Degraded tick; zero torques
             ///< before the first)
  Clipped,   ///< every level solved, but torques beyond the URDF's effort limits were clipped by
             ///< more than clip_tolerance(): the applied torques do not realize x*
};
const char* to_string(TickStatus status);

struct TickTimings {
  double model_update_us = 0.0;  ///< Pinocchio (RobotModel::update)
  double tasks_us = 0.0;         ///< tasks' and constraints' rows
  double qp_build_us = 0.0;      ///< Hessians, gradients, stacked constraints of every level
  double qp_solve_us = 0.0;      ///< back-end time, all levels
  double total_us = 0.0;
};

class WholeBodyController {
 public:
  WholeBodyController(std::shared_ptr<RobotModel> model, std::shared_ptr<ContactSet> contacts,
                      Stack stack, const HqpSettings& settings = HqpSettings());
  WholeBodyController(const WholeBodyController&) = delete;
  WholeBodyController& operator=(const WholeBodyController&) = delete;

  /// One tick from the sensors: IMU quaternion (x, y, z, w), gyro [rad/s], joint positions
  /// [rad] and velocities [rad/s]. Checks its inputs (typed errors).
  TickStatus update(const Eigen::Ref<const Eigen::Vector4d>& quat_base_to_world,
                    const Eigen::Ref<const Eigen::Vector3d>& omega_base_local,
                    const Eigen::Ref<const Vector>& q_joints,
                    const Eigen::Ref<const Vector>& v_joints);
  /// One tick on the model's current state (RobotModel::update already called).
  TickStatus compute();

  TickStatus status() const { return status_; }
  const Vector& solution() const { return x_; }           ///< x* = [qdd*, F*]
  Eigen::Ref<const Vector> joint_accelerations() const {  ///< qdd* (nv)
    return x_.head(layout_.nv);
  }
  Eigen::Ref<const Vector> contact_forces() const {  ///< F* in W, 3 per foot [N]
    return x_.tail(3 * layout_.n_feet);
  }
  /// tau* (n) [N m], Eq. 3, within the URDF's effort limits (clipped; see clip_excess()).
  const Vector& torques() const { return tau_; }
  /// The largest change the clipping made to a torque this tick [N m] (0: none).
  double clip_excess() const { return clip_excess_; }
  int clipped_ticks() const { return clipped_ticks_; }  ///< ticks with a torque clipped
  /// A clip larger than this [N m] makes the tick's status Clipped (default 0.01 N m).
  void set_clip_tolerance(double tolerance);
  double clip_tolerance() const { return clip_tolerance_; }
  /// Generalized forces M qdd* + h - Jc^T F*, all nv rows (the first six ~0 by Eq. 4), before
  /// the clipping of the torques.
  const Vector& generalized_forces() const { return tau_full_; }
  const TickTimings& timings() const { return timings_; }
  int ticks() const { return ticks_; }

  RobotModel& model() { return *model_; }
  const std::shared_ptr<RobotModel>& model_ptr() const { return model_; }
  ContactSet& contacts() { return *contacts_; }
  const std::shared_ptr<ContactSet>& contacts_ptr() const { return contacts_; }
  const HierarchicalQp& hqp() const { return hqp_; }
  HierarchicalQp& hqp() { return hqp_; }
  const Stack& stack() const { return hqp_.stack(); }
  const VariableLayout& layout() const { return layout_; }
  /// A task of the stack by name; throws UnknownNameError.
  std::shared_ptr<Task> task(const std::string& name) const;

 private:
  std::shared_ptr<RobotModel> model_;
  std::shared_ptr<ContactSet> contacts_;
  VariableLayout layout_;
  HierarchicalQp hqp_;
  std::vector<Task*> tasks_;
  std::vector<Constraint*> constraints_;
  Vector x_, x_candidate_, tau_, tau_full_, tau_limit_;
  double clip_excess_ = 0.0, clip_tolerance_ = 0.01;
  int clipped_ticks_ = 0;
  Vector x_good_, tau_good_, tau_full_good_;
  TickStatus status_ = TickStatus::Failed;
  TickTimings timings_;
  int ticks_ = 0;
};

}  // namespace legato
