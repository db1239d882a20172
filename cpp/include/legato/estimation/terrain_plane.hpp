// Blind terrain inclination (Sec. 4.6): a plane through the feet's last stance positions.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "legato/model/robot_model.hpp"

namespace legato {

class TerrainEstimator {
 public:
  explicit TerrainEstimator(int n_feet);
  /// Records the stance feet's positions; when `fit` and three or more feet stand, fits
  /// z = a x + b y + c through the feet's last stance positions in H and low-passes its roll
  /// and pitch (time constant filter_time [s], each clamped to +-max_inclination [rad]).
  void update(const RobotModel& model, const std::vector<bool>& stance, bool fit, double dt,
              double filter_time, double max_inclination);
  /// Roll and pitch of the terrain in H [rad].
  const Eigen::Vector2d& roll_pitch() const { return roll_pitch_; }

  /// Each stance foot's surprise: how far its ground departs from the plane between its last
  /// stance and this one (not in the paper): where the foot last stood (its last stance tick)
  /// against where it stands now (sliding or not). The two positions are carried in a frame
  /// that moves with the leg odometry's displacement (the integral of `base_velocity` [m/s, W];
  /// over one step, no position estimate is needed); the angle is
  /// atan(|dz - dz_plane| / max(d, min_distance)), with d the horizontal distance between them
  /// and dz_plane the rise that the plane `plane_roll_pitch` (in H) predicts over it. A foot
  /// that stepped from the floor onto a ramp the plane does not show yet, or onto a block, has a
  /// large one; on flat ground and on a slope the plane has caught up with, it is near zero.
  /// Zero before a foot's second stance, and for feet in swing.
  void update_surprise(const RobotModel& model, const std::vector<bool>& stance, const Eigen::Vector3d& base_velocity,
                       const Eigen::Vector2d& plane_roll_pitch, double min_distance, double dt);
  double surprise(int foot) const { return surprise_[foot]; }  ///< [rad]
  /// Forgets the stance positions (a stand-up).
  void forget_footholds();

 private:
  Matrix3X last_stance_feet_;  ///< base-centred W
  Eigen::Vector2d roll_pitch_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d odometry_ = Eigen::Vector3d::Zero();  ///< the base's displacement [m], W
  /// Each foot's last and current stance positions, odometry frame (W).
  Matrix3X previous_, current_;
  std::vector<char> has_previous_, has_current_, was_stance_;
  std::vector<double> surprise_;
};

}  // namespace legato
