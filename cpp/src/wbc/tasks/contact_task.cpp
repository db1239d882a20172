#include "legato/wbc/tasks/contact_task.hpp"

#include "legato/core/errors.hpp"

namespace legato {

ContactTask::ContactTask(const RobotModel& model, int foot, std::string name)
    : Task(name.empty() ? "contact_" + (foot >= 0 && foot < model.n_feet()
                                            ? model.foot_names()[foot]
                                            : std::to_string(foot))
                        : name,
           3, VariableLayout::of(model)),
      foot_(foot) {
  if (foot < 0 || foot >= model.n_feet()) {
    throw UnknownNameError("foot index must be in [0, " + std::to_string(model.n_feet()) +
                           "), got " + std::to_string(foot));
  }
}

void ContactTask::update(const RobotModel& model, const ContactSet& contacts) {
  const int nv = layout().nv;
  if (!contacts.in_stance(foot_)) {
    A_.setZero();
    b_.setZero();
    return;
  }
  A_.leftCols(nv) = model.foot_jacobian(foot_);  // Eq. 7
  b_ = -model.foot_drift(foot_);
}

}  // namespace legato
