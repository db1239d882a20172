// Contact task of one foot (Eq. 7).
#pragma once

#include <string>

#include "legato/wbc/task.hpp"

namespace legato {

/// J_c,i qdd = -J̇_c,i v, position part in W, no feedback term. A swing foot yields zero rows,
/// so the QP keeps its size.
class ContactTask : public Task {
 public:
  ContactTask(const RobotModel& model, int foot, std::string name = "");
  void update(const RobotModel& model, const ContactSet& contacts) override;
  int foot() const { return foot_; }

 private:
  int foot_;
};

}  // namespace legato
