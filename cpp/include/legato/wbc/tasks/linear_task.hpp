// A task given directly as rows (the way to add any further task without writing C++).
#pragma once

#include <string>

#include "legato/wbc/task.hpp"

namespace legato {

/// Rows A x = b set by the user, each tick or once (a base height task, a CoM task...).
class LinearTask : public Task {
 public:
  LinearTask(const VariableLayout& layout, int rows, std::string name = "linear");
  void update(const RobotModel& model, const ContactSet& contacts) override {}
  void set(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b);
};

}  // namespace legato
