// Acceleration-level tasks (Eq. 5, 6): each yields rows A x = b on x = [qdd (nv), F (3 n_feet)]
// and a weight matrix W, so that the cost is ||A x - b||^2_W.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "legato/contacts.hpp"
#include "legato/robot_model.hpp"

namespace legato {

/// Sizes of the decision vector x = [qdd, F].
struct VariableLayout {
  int nv = 0;       ///< generalized accelerations, 6 + n
  int n_feet = 0;   ///< point contacts, 3 force components each
  int nx() const { return nv + 3 * n_feet; }
  int force_offset(int foot) const { return nv + 3 * foot; }
  static VariableLayout of(const RobotModel& model) { return {model.nv(), model.n_feet()}; }
};

class Task {
 public:
  Task(std::string name, int rows, const VariableLayout& layout);
  virtual ~Task() = default;

  const std::string& name() const { return name_; }
  int rows() const { return static_cast<int>(b_.size()); }
  const VariableLayout& layout() const { return layout_; }

  /// Fills A and b from the model's current state. Allocates nothing.
  virtual void update(const RobotModel& model, const ContactSet& contacts) = 0;

  const Matrix& A() const { return A_; }
  const Vector& b() const { return b_; }

  /// Scalar weight w >= 0: W = w I.
  void set_weight(double w);
  /// Diagonal weight, every entry >= 0.
  void set_weight_diagonal(const Eigen::Ref<const Vector>& w);
  /// Full symmetric positive semi-definite weight matrix (rows x rows).
  void set_weight_matrix(const Eigen::Ref<const Matrix>& W);
  const Matrix& weight() const { return W_; }
  /// Square root S of the weight, W = S^T S: the solver stacks S A and S b.
  const Matrix& weight_sqrt() const { return S_; }
  bool weight_is_diagonal() const { return diagonal_; }
  const Vector& weight_sqrt_diagonal() const { return s_diag_; }

  /// Writes S A and S b into the given blocks (rows() x nx, rows()).
  void write_weighted(Eigen::Ref<Matrix> A_out, Eigen::Ref<Vector> b_out) const;
  /// ||A x - b||^2_W at the last update.
  double cost(const Eigen::Ref<const Vector>& x) const;

 protected:
  Matrix A_;
  Vector b_;

 private:
  std::string name_;
  VariableLayout layout_;
  Matrix W_, S_;
  Vector s_diag_;
  bool diagonal_ = true;
};

/// Contact task of one foot (Eq. 7): J_c,i qdd = -J̇_c,i v, position part in W, no feedback
/// term. A swing foot yields zero rows, so the QP keeps its size.
class ContactTask : public Task {
 public:
  ContactTask(const RobotModel& model, int foot, std::string name = "");
  void update(const RobotModel& model, const ContactSet& contacts) override;
  int foot() const { return foot_; }

 private:
  int foot_;
};

/// Reference frame of the base orientation reference.
enum class OrientationFrame {
  World,       ///< the reference is the base orientation in W
  Horizontal,  ///< the reference is relative to H: its yaw is added to the measured base yaw
};

/// Trunk orientation task (Eq. 8, footnote 8), rows in W:
///   J_bl qdd = omegadot_d - J̇_bl v + Kp e_o + Kd (omega_d - omega),
/// with e_o the rotation vector from the measured to the desired orientation, in W. (Eq. 8 as
/// printed, -Kp e_o with footnote 8's error, turns the base away from the reference; see
/// DESIGN.md. The sign here makes the error shrink, which a test checks.)
class OrientationTask : public Task {
 public:
  OrientationTask(const RobotModel& model, std::string name = "orientation");
  void update(const RobotModel& model, const ContactSet& contacts) override;

  void set_gains(const Eigen::Vector3d& kp, const Eigen::Vector3d& kd);  ///< [1/s^2], [1/s], > 0
  const Eigen::Vector3d& kp() const { return kp_; }
  const Eigen::Vector3d& kd() const { return kd_; }
  /// Desired orientation quaternion (x, y, z, w) in `frame`, desired angular velocity and
  /// acceleration in W [rad/s], [rad/s^2].
  void set_reference(const Eigen::Vector4d& quat_xyzw, OrientationFrame frame,
                     const Eigen::Vector3d& omega_d, const Eigen::Vector3d& omegadot_d);
  void set_reference_rpy(double roll, double pitch, double yaw, OrientationFrame frame);
  /// Orientation error e_o in W at the last update [rad].
  const Eigen::Vector3d& error() const { return error_; }
  /// The desired orientation in W used at the last update.
  const Eigen::Matrix3d& desired_rotation_world() const { return R_des_world_; }

 private:
  Eigen::Vector3d kp_ = Eigen::Vector3d::Constant(1000.0), kd_ = Eigen::Vector3d::Constant(100.0);
  Eigen::Quaterniond quat_des_ = Eigen::Quaterniond::Identity();
  OrientationFrame frame_ = OrientationFrame::Horizontal;
  Eigen::Vector3d omega_d_ = Eigen::Vector3d::Zero(), omegadot_d_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_des_world_ = Eigen::Matrix3d::Identity();
};

/// Rotation vector e_o from the measured orientation `actual` to `desired`, expressed in W:
/// footnote 8's quaternion error (Yuan 1988), rotated from the base frame to W, shortest path.
Eigen::Vector3d orientation_error_world(const Eigen::Quaterniond& actual,
                                        const Eigen::Quaterniond& desired);

/// How the postural gains are read (Sec. 4.1, Appendix A).
enum class PosturalGainMode {
  Acceleration,  ///< Eq. 9: qdd_r = qdd_d + Kp (q_d - q) + Kd (dq_d - dq), Kp, Kd acceleration gains
  Impedance,     ///< Eq. A3: qdd_r = qdd_d + (M^-1)_aa [Kp (q_d - q) + Kd (dq_d - dq)]: N m/rad, N m s/rad
};

/// Postural task (Eq. 9) on the actuated joints: qdd_a = qdd_r. Per-joint gains, settable at run
/// time (stance and swing gains are scheduled by the walking pattern generator).
/// (Eq. 9 prints -Kd (dq_d - dq): a typo for +Kd; see DESIGN.md.)
class PosturalTask : public Task {
 public:
  PosturalTask(const RobotModel& model, std::string name = "posture");
  void update(const RobotModel& model, const ContactSet& contacts) override;

  void set_gains(const Eigen::Ref<const Vector>& kp, const Eigen::Ref<const Vector>& kd);
  void set_joint_gains(int joint, double kp, double kd);
  const Vector& kp() const { return kp_; }
  const Vector& kd() const { return kd_; }
  void set_reference(const Eigen::Ref<const Vector>& q_d, const Eigen::Ref<const Vector>& dq_d);
  void set_reference(const Eigen::Ref<const Vector>& q_d, const Eigen::Ref<const Vector>& dq_d,
                     const Eigen::Ref<const Vector>& ddq_d);
  const Vector& q_reference() const { return q_d_; }
  const Vector& dq_reference() const { return dq_d_; }
  void set_gain_mode(PosturalGainMode mode) { mode_ = mode; }
  PosturalGainMode gain_mode() const { return mode_; }

 private:
  Vector kp_, kd_, q_d_, dq_d_, ddq_d_, tau_r_;
  PosturalGainMode mode_ = PosturalGainMode::Acceleration;
  Eigen::LLT<Matrix> llt_;
  Matrix minv_;
};

/// A task given directly as rows A x = b (set by the user, each tick or once). The way to add
/// any further task (a base height task, a CoM task) without writing C++.
class LinearTask : public Task {
 public:
  LinearTask(const VariableLayout& layout, int rows, std::string name = "linear");
  void update(const RobotModel& model, const ContactSet& contacts) override {}
  void set(const Eigen::Ref<const Matrix>& A, const Eigen::Ref<const Vector>& b);
};

}  // namespace legato
