// The base's linear velocity from leg odometry: joint encoders and the gyro (no position, no
// external sensing), optionally fused with the IMU's accelerometer. Not in the paper, which has
// no velocity estimate; the foothold feedback (LocomotionParameters.foothold_feedback_gain) and
// the push release of the torque limits are its users.
#pragma once

#include <vector>

#include "legato/model/robot_model.hpp"

namespace legato {

/// A foot that stands still on the ground moves, seen from the base, at minus the base's
/// velocity: v_i = -(omega x r_f + R J_q dq) (RobotModel::foot_velocity_world, computed with a
/// zero base linear velocity). Each tick, over the stance feet with a detected contact (the
/// stance feet, when none has one):
/// - three or more: the component-wise median, which ignores one foot that slips or has not
///   really touched down;
/// - two that disagree by more than `gate`: the one closer to the last estimate;
/// then low-passed. A foot whose v_i is more than `gate` from the consensus is flagged as
/// slipping. The estimate holds while no foot is in stance.
///
/// With the accelerometer (update_fused): a complementary filter. The estimate is predicted by
/// integrating the base's acceleration, R a + g (a the specific force the IMU measures, in B),
/// and corrected toward the odometry's consensus with time constant `fusion_time`: the
/// accelerometer carries what changes faster than that (a push, a drop, feet that all slip),
/// the odometry what is slower (the accelerometer's bias). With no foot in stance it integrates
/// alone. Two disagreeing feet are then told apart by the prediction.
class BaseVelocityEstimator {
 public:
  explicit BaseVelocityEstimator(int n_feet = 4);
  /// stance and contact: one flag per foot; filter_time [s] the low-pass time constant; gate
  /// [m/s] the disagreement beyond which a foot is an outlier.
  void update(const RobotModel& model, const std::vector<bool>& stance, const std::vector<bool>& contact,
              double dt, double filter_time, double gate);
  /// The same fused with the accelerometer: specific force [m/s^2] in B (at rest: +g up),
  /// gravity_world [m/s^2] in W (0, 0, -g), fusion_time [s] the odometry's correction time.
  void update_fused(const RobotModel& model, const std::vector<bool>& stance, const std::vector<bool>& contact,
                    const Eigen::Vector3d& specific_force, const Eigen::Vector3d& gravity_world, double dt,
                    double fusion_time, double gate);
  /// Forgets the estimate (zero, as at rest): a stand-up.
  void reset();
  const Eigen::Vector3d& velocity_world() const { return filtered_; }  ///< [m/s], in W
  const Eigen::Vector3d& raw_world() const { return raw_; }            ///< this tick's consensus [m/s]
  int feet_used() const { return feet_used_; }  ///< feet the last consensus was taken over
  /// The foot's odometry disagreed with the consensus by more than the gate this tick.
  bool slipping(int foot) const { return slipping_[foot] != 0; }

 private:
  /// The consensus of the stance feet into raw_ (relative to `reference` for the tie-break and
  /// the slip flags); the feet it was taken over, 0 if none.
  int consensus(const RobotModel& model, const std::vector<bool>& stance, const std::vector<bool>& contact,
                const Eigen::Vector3d& reference, double gate);
  std::vector<Eigen::Vector3d> foot_v_;
  std::vector<int> used_;
  std::vector<double> scratch_;
  std::vector<char> slipping_;
  Eigen::Vector3d raw_ = Eigen::Vector3d::Zero(), filtered_ = Eigen::Vector3d::Zero();
  int feet_used_ = 0;
};

}  // namespace legato
