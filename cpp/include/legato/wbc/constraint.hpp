// Constraints applied to every level of the stack (Eq. 4, 10, 11, 12); the paper's are in
// constraints/:
//   equality     C x = d            (lower == upper)
//   inequality   lower <= C x <= upper
//   bounds       lower <= x <= upper (one row per variable; +-inf where free)
#pragma once

#include <string>

#include "legato/model/robot_model.hpp"
#include "legato/wbc/contacts.hpp"
#include "legato/wbc/variable_layout.hpp"

namespace legato {

class Constraint {
 public:
  enum class Type { Equality, Inequality, Bounds };

  Constraint(std::string name, Type type, int rows, const VariableLayout& layout);
  virtual ~Constraint() = default;

  const std::string& name() const { return name_; }
  Type type() const { return type_; }
  int rows() const { return static_cast<int>(lower_.size()); }
  const VariableLayout& layout() const { return layout_; }

  /// Fills C, lower and upper from the model's current state. Allocates nothing.
  virtual void update(const RobotModel& model, const ContactSet& contacts) = 0;

  const Matrix& C() const { return C_; }  ///< rows x nx (empty for bounds)
  const Vector& lower() const { return lower_; }
  const Vector& upper() const { return upper_; }
  /// Largest violation at x (0 when satisfied).
  double violation(const Eigen::Ref<const Vector>& x) const;

 protected:
  Matrix C_;
  Vector lower_, upper_;

 private:
  std::string name_;
  Type type_;
  VariableLayout layout_;
};

}  // namespace legato
