// Constraints applied to every level of the stack (Eq. 4, 10, 11, 12):
//   equality     C x = d            (lower == upper)
//   inequality   lower <= C x <= upper
//   bounds       lower <= x <= upper (one row per variable; +-inf where free)
#pragma once

#include <Eigen/Core>
#include <string>

#include "legato/contacts.hpp"
#include "legato/robot_model.hpp"
#include "legato/tasks.hpp"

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

/// Floating-base dynamics (Eq. 4): M_fb qdd + h_fb = J_c,fb^T F, the first six rows of Eq. 3.
class DynamicsConstraint : public Constraint {
 public:
  explicit DynamicsConstraint(const RobotModel& model, std::string name = "dynamics");
  void update(const RobotModel& model, const ContactSet& contacts) override;
};

/// Linearized friction cone per contact (Eq. 10), about the contact's terrain normal n:
///   n.F >= 0,  |t_k.F| <= sqrt(2)/2 mu n.F  for the two tangents t_1, t_2.
/// Five rows per foot, always present (a swing foot's force is zero by its bounds).
class FrictionConeConstraint : public Constraint {
 public:
  explicit FrictionConeConstraint(const RobotModel& model, std::string name = "friction_cone");
  void update(const RobotModel& model, const ContactSet& contacts) override;
};

/// Contact force bounds (Eq. 11, Table 2): stance bounds from the ContactSet, zero in swing, and
/// the time-varying normal force limit for smooth loading and unloading (Sec. 4.2).
class ForceBoundsConstraint : public Constraint {
 public:
  explicit ForceBoundsConstraint(const RobotModel& model, std::string name = "force_bounds");
  void update(const RobotModel& model, const ContactSet& contacts) override;
};

/// Joint acceleration bounds on the actuated joints (Eq. 12), |qdd_a| <= limit.
class JointAccelerationBounds : public Constraint {
 public:
  explicit JointAccelerationBounds(const RobotModel& model, double limit = 500.0,
                                   std::string name = "joint_acceleration");
  void update(const RobotModel& model, const ContactSet& contacts) override {}
  void set_limit(double limit);  ///< [rad/s^2], > 0, all joints
  void set_limits(const Eigen::Ref<const Vector>& limits);  ///< per joint
};

/// Actuator torque limits through Eq. 3: -tau_max <= M_a qdd + h_a - J_c,a^T F <= tau_max.
/// Not in the paper's stacks; useful on a real robot.
class TorqueLimitsConstraint : public Constraint {
 public:
  /// @param limits [N m] per actuated joint, > 0 (the URDF's effort limits by default)
  explicit TorqueLimitsConstraint(const RobotModel& model, std::string name = "torque_limits");
  void update(const RobotModel& model, const ContactSet& contacts) override;
  void set_limits(const Eigen::Ref<const Vector>& limits);
  const Vector& limits() const { return limits_; }

 private:
  Vector limits_;
};

/// A constraint given directly (equality or inequality rows), set by the user.
class LinearConstraint : public Constraint {
 public:
  LinearConstraint(const VariableLayout& layout, Type type, int rows, std::string name = "linear");
  void update(const RobotModel& model, const ContactSet& contacts) override {}
  void set(const Eigen::Ref<const Matrix>& C, const Eigen::Ref<const Vector>& lower,
           const Eigen::Ref<const Vector>& upper);
};

/// Tangent basis (t1, t2) of a unit normal n, with t1 as close to W's x axis as possible.
void tangent_basis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

}  // namespace legato
