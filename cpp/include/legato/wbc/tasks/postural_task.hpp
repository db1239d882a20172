// Postural task (Eq. 9) with per-leg gain modes (Sec. 4.1, Appendix A).
#pragma once

#include <string>
#include <vector>

#include "legato/wbc/task.hpp"

namespace legato {

/// How the postural gains of a leg are read.
enum class PosturalGainMode {
  Acceleration,  ///< Eq. 9: qdd_r = qdd_d + Kp (q_d - q) + Kd (dq_d - dq); acceleration gains
  Impedance,     ///< Eq. A3: qdd_r = qdd_d + M_ll^-1 [Kp (q_d - q) + Kd (dq_d - dq)]; Kp, Kd are
                 ///< joint stiffness and damping [N m/rad, N m s/rad] (wbc/impedance.hpp)
  Mixed,         ///< reported by gain_mode() when legs differ; not settable
};

/// qdd_a = qdd_r on the actuated joints. Per-joint gains and per-leg gain modes, settable at
/// run time (the walking pattern generator schedules stance and swing gains, Sec. 5).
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
  /// Every leg's mode (Acceleration or Impedance).
  void set_gain_mode(PosturalGainMode mode);
  /// The legs' common mode, or Mixed.
  PosturalGainMode gain_mode() const;
  /// One leg's mode (foot index, the model's feet). Joints in no leg stay in Acceleration.
  void set_leg_gain_mode(int foot, PosturalGainMode mode);
  PosturalGainMode leg_gain_mode(int foot) const;

 private:
  void check_foot(int foot) const;
  Vector kp_, kd_, q_d_, dq_d_, ddq_d_, tau_r_;
  std::vector<PosturalGainMode> leg_modes_;
};

}  // namespace legato
