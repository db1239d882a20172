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

 private:
  Matrix3X last_stance_feet_;  ///< base-centred W
  Eigen::Vector2d roll_pitch_ = Eigen::Vector2d::Zero();
};

}  // namespace legato
