#include "legato/wbc/tasks/linear_task.hpp"

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

LinearTask::LinearTask(const VariableLayout& layout, int rows, std::string name)
    : Task(std::move(name), rows, layout) {
  if (rows <= 0) {
    throw DimensionError("a linear task needs at least one row, got " + std::to_string(rows));
  }
}

void LinearTask::set(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b) {
  detail::check_shape(A, rows(), layout().nx(), ("A of task '" + name() + "'").c_str());
  detail::check_finite(A, ("A of task '" + name() + "'").c_str());
  detail::check_vector(b, rows(), ("b of task '" + name() + "'").c_str());
  A_ = A;
  b_ = b;
}

}  // namespace legato
