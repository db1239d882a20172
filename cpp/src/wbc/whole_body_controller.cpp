#include "legato/wbc/whole_body_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/core/timing.hpp"

namespace legato {

const char* to_string(TickStatus status) {
  switch (status) {
    case TickStatus::Ok: return "ok";
    case TickStatus::Degraded: return "degraded";
    case TickStatus::Failed: return "failed";
    case TickStatus::Clipped: return "clipped";
  }
  return "unknown";
}

WholeBodyController::WholeBodyController(std::shared_ptr<RobotModel> model,
                                         std::shared_ptr<ContactSet> contacts, Stack stack,
                                         const HqpSettings& settings)
    : model_(std::move(model)),
      contacts_(std::move(contacts)),
      layout_(model_ ? VariableLayout::of(*model_) : VariableLayout{}),
      hqp_((model_ && contacts_ && contacts_->size() == model_->n_feet())
               ? layout_
               : throw StackError("the controller needs a model and a contact set with one entry per foot"),
           std::move(stack), settings) {
  for (const auto& level : hqp_.stack().levels) {
    for (const auto& term : level.terms) tasks_.push_back(term.task.get());
  }
  for (const auto& c : hqp_.stack().constraints) constraints_.push_back(c.get());
  const int nx = layout_.nx(), n = model_->n_joints();
  x_ = Vector::Zero(nx);
  x_candidate_ = Vector::Zero(nx);
  x_good_ = Vector::Zero(nx);
  tau_ = Vector::Zero(n);
  tau_good_ = Vector::Zero(n);
  tau_full_ = Vector::Zero(layout_.nv);
  tau_full_good_ = Vector::Zero(layout_.nv);
  tau_limit_ = model_->joint_torque_limit();
  for (int j = 0; j < n; ++j) {
    if (!(tau_limit_(j) > 0.0)) tau_limit_(j) = std::numeric_limits<double>::infinity();  // none
  }
}

void WholeBodyController::set_clip_tolerance(double tolerance) {
  detail::check_non_negative(tolerance, "clip tolerance", "N m");
  clip_tolerance_ = tolerance;
}

std::shared_ptr<Task> WholeBodyController::task(const std::string& name) const {
  for (const auto& level : hqp_.stack().levels) {
    for (const auto& term : level.terms) {
      if (term.task->name() == name) return term.task;
    }
  }
  throw UnknownNameError("no task '" + name + "' in the stack; tasks are: " +
                         detail::join_names(tasks_, [](const Task* t) { return t->name(); }));
}

TickStatus WholeBodyController::update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                       const Eigen::Ref<const Eigen::Vector3d>& omega,
                                       const Eigen::Ref<const Vector>& q_joints,
                                       const Eigen::Ref<const Vector>& v_joints) {
  const auto t0 = Clock::now();
  model_->update(quat, omega, q_joints, v_joints);
  const double model_us = us_since(t0);
  const TickStatus s = compute();
  timings_.model_update_us = model_us;
  timings_.total_us += model_us;
  return s;
}

TickStatus WholeBodyController::compute() {
  if (!model_->updated()) {
    throw Error("RobotModel::update must run before the first WholeBodyController::compute");
  }
  const auto t0 = Clock::now();
  for (Task* t : tasks_) t->update(*model_, *contacts_);
  for (Constraint* c : constraints_) c->update(*model_, *contacts_);
  timings_.tasks_us = us_since(t0);
  timings_.model_update_us = 0.0;

  const int solved = hqp_.solve(x_candidate_);
  timings_.qp_build_us = hqp_.build_time_us();
  timings_.qp_solve_us = hqp_.solve_time_us();

  bool ok = solved > 0;
  if (ok) {
    model_->inverse_dynamics(x_candidate_.head(layout_.nv), x_candidate_.tail(3 * layout_.n_feet),
                             tau_full_);
    ok = tau_full_.allFinite();
  }
  if (ok) {
    x_ = x_candidate_;
    // Actuated rows of Eq. 3, within the effort limits.
    clip_excess_ = 0.0;
    for (int j = 0; j < model_->n_joints(); ++j) {
      const double raw = tau_full_(6 + j);
      tau_(j) = std::clamp(raw, -tau_limit_(j), tau_limit_(j));
      clip_excess_ = std::max(clip_excess_, std::abs(raw - tau_(j)));
    }
    if (clip_excess_ > 0.0) ++clipped_ticks_;
    x_good_ = x_;
    tau_good_ = tau_;
    tau_full_good_ = tau_full_;
    status_ = solved < hqp_.n_levels()          ? TickStatus::Degraded
              : clip_excess_ > clip_tolerance_ ? TickStatus::Clipped
                                               : TickStatus::Ok;
  } else {
    x_ = x_good_;
    tau_ = tau_good_;
    clip_excess_ = 0.0;
    tau_full_ = tau_full_good_;
    status_ = TickStatus::Failed;
  }
  ++ticks_;
  timings_.total_us = us_since(t0);
  return status_;
}

}  // namespace legato
