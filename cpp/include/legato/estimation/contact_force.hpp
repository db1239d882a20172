// Contact force estimation and haptic contact detection (Sec. 2.4.3, Eq. 18, footnote 12).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "legato/model/robot_model.hpp"
#include "legato/wbc/contacts.hpp"

namespace legato {

/// Eq. 18: the contact force of one foot from the measured torques of its leg (static leg
/// equation, accelerations neglected), F = -J_c^-T (tau - h), in W [N] (the force the ground
/// applies to the robot, the controller's convention). `tau_joints` holds all n joints.
/// Uses the model's current update. A singular leg Jacobian gives a least-squares force.
Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau_joints);
/// Eq. 18 with the acceleration term (footnote 12): F = -J_c^-T (tau - h - (M qdd)_leg), with
/// qdd (nv) the generalized accelerations; the contact estimator passes filtered differences of
/// the encoders' velocities and the gyro (ContactEstimator).
Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau_joints,
                                       const Eigen::Ref<const Vector>& qdd);

/// Eq. 18 on every foot each tick, and the haptic contact flags: a contact is a normal force
/// (along each contact's terrain normal) above a threshold.
class ContactEstimator {
 public:
  struct Parameters {
    double threshold = 50.0;         ///< [N]
    bool use_acceleration = true;    ///< footnote 12's inertial term
    double acceleration_filter_time = 0.01;  ///< [s]
  };

  explicit ContactEstimator(const RobotModel& model);
  /// One tick at the model's current update: accelerations from filtered differences of the
  /// gyro and the joint velocities (the base's linear acceleration, unknown, taken as zero),
  /// then each foot's force and contact flag.
  void update(const RobotModel& model, const ContactSet& contacts,
              const Eigen::Ref<const Vector>& tau_measured, double dt, const Parameters& p);
  const Matrix3X& forces() const { return forces_; }  ///< 3 x n_feet, W [N]
  bool contact(int foot) const { return contact_[foot] != 0; }
  /// The filtered generalized accelerations used by footnote 12's term (nv).
  const Vector& accelerations() const { return acc_filtered_; }

 private:
  Matrix3X forces_;
  std::vector<char> contact_;
  Vector dq_prev_, acc_filtered_;
  Eigen::Vector3d gyro_prev_ = Eigen::Vector3d::Zero();
  bool have_previous_ = false;
};

}  // namespace legato
