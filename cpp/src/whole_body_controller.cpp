#include "legato/whole_body_controller.hpp"

#include <chrono>

#include "legato/errors.hpp"

namespace legato {

namespace {
using Clock = std::chrono::steady_clock;
double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}
}  // namespace

const char* to_string(TickStatus status) {
  switch (status) {
    case TickStatus::Ok: return "ok";
    case TickStatus::Degraded: return "degraded";
    case TickStatus::Failed: return "failed";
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
}

std::shared_ptr<Task> WholeBodyController::task(const std::string& name) const {
  std::string known;
  for (const auto& level : hqp_.stack().levels) {
    for (const auto& term : level.terms) {
      if (term.task->name() == name) return term.task;
      known += (known.empty() ? "" : ", ") + term.task->name();
    }
  }
  throw UnknownNameError("no task '" + name + "' in the stack; tasks are: " + known);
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
    tau_ = tau_full_.tail(model_->n_joints());  // actuated rows of Eq. 3
    x_good_ = x_;
    tau_good_ = tau_;
    tau_full_good_ = tau_full_;
    status_ = solved == hqp_.n_levels() ? TickStatus::Ok : TickStatus::Degraded;
  } else {
    x_ = x_good_;
    tau_ = tau_good_;
    tau_full_ = tau_full_good_;
    status_ = TickStatus::Failed;
  }
  ++ticks_;
  timings_.total_us = us_since(t0);
  return status_;
}

// ---------------------------------------------------------------- StandardTasks

StandardTasks::StandardTasks(const RobotModel& model)
    : orientation(std::make_shared<OrientationTask>(model)),
      posture(std::make_shared<PosturalTask>(model)),
      dynamics(std::make_shared<DynamicsConstraint>(model)),
      friction(std::make_shared<FrictionConeConstraint>(model)),
      joint_acceleration(std::make_shared<JointAccelerationBounds>(model)),
      force_bounds(std::make_shared<ForceBoundsConstraint>(model)) {
  for (int i = 0; i < model.n_feet(); ++i) contacts.push_back(std::make_shared<ContactTask>(model, i));
}

Level StandardTasks::all_contacts() const {
  Level level;
  for (const auto& c : contacts) level = sum(level, Level(c));
  return level;
}

Stack StandardTasks::s3() const {
  return all_contacts() / orientation / posture << dynamics << friction << joint_acceleration
                                                << force_bounds;
}

Stack StandardTasks::s1(double wc, double wo, double wp) const {
  return (wc * all_contacts() + wo * orientation + wp * posture)
         << dynamics << friction << joint_acceleration << force_bounds;
}

}  // namespace legato
