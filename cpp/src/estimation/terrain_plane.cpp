#include "legato/estimation/terrain_plane.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "legato/estimation/filters.hpp"

namespace legato {

TerrainEstimator::TerrainEstimator(int n_feet)
    : last_stance_feet_(Matrix3X::Zero(3, n_feet)),
      previous_(Matrix3X::Zero(3, n_feet)),
      current_(Matrix3X::Zero(3, n_feet)),
      has_previous_(n_feet, 0),
      has_current_(n_feet, 0),
      was_stance_(n_feet, 0),
      surprise_(n_feet, 0.0) {}

void TerrainEstimator::forget_footholds() {
  odometry_.setZero();
  std::fill(has_previous_.begin(), has_previous_.end(), 0);
  std::fill(has_current_.begin(), has_current_.end(), 0);
  std::fill(was_stance_.begin(), was_stance_.end(), 0);
  std::fill(surprise_.begin(), surprise_.end(), 0.0);
}

void TerrainEstimator::update_surprise(const RobotModel& model, const std::vector<bool>& stance,
                                       const Eigen::Vector3d& base_velocity, const Eigen::Vector2d& plane_rp,
                                       double min_distance, double dt) {
  odometry_ += base_velocity * dt;
  const Eigen::Matrix3d& R_wh = model.rotation_horizontal_to_world();
  // The plane's slopes in H: rising ahead is a negative pitch, rising to the left a positive roll.
  const double a = -std::tan(plane_rp.y()), b = std::tan(plane_rp.x());
  for (int i = 0; i < static_cast<int>(surprise_.size()); ++i) {
    surprise_[i] = 0.0;
    if (!stance[i]) {
      was_stance_[i] = 0;
      continue;
    }
    if (!was_stance_[i] && has_current_[i]) {  // a new stance: the last one's position is the previous
      previous_.col(i) = current_.col(i);
      has_previous_[i] = 1;
    }
    was_stance_[i] = 1;
    current_.col(i) = model.foot_position_world(i) + odometry_;
    has_current_[i] = 1;
    if (!has_previous_[i]) continue;
    const Eigen::Vector3d d = R_wh.transpose() * (current_.col(i) - previous_.col(i));
    const double residual = std::abs(d.z() - (a * d.x() + b * d.y()));
    surprise_[i] = std::atan(residual / std::max(std::hypot(d.x(), d.y()), min_distance));
  }
}

void TerrainEstimator::update(const RobotModel& model, const std::vector<bool>& stance, bool fit,
                              double dt, double filter_time, double lim) {
  const int nf = model.n_feet();
  int n_stance = 0;
  for (int i = 0; i < nf; ++i) {
    if (stance[i]) {
      last_stance_feet_.col(i) = model.foot_position_world(i);
      ++n_stance;
    }
  }
  if (!fit || n_stance < 3) return;
  // Least-squares plane z = a x + b y + c through the feet, in H.
  const Eigen::Matrix3d& R_wh = model.rotation_horizontal_to_world();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int i = 0; i < nf; ++i) {
    const Eigen::Vector3d p = R_wh.transpose() * last_stance_feet_.col(i);
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    rhs += row * p.z();
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::Vector3d abc = ldlt.solve(rhs);
  if (!abc.allFinite()) return;
  // Rising ahead (a > 0) is nose up, a negative pitch; rising to the left (b > 0) a positive roll.
  const Eigen::Vector2d raw(std::clamp(std::atan(abc.y()), -lim, lim),
                            std::clamp(-std::atan(abc.x()), -lim, lim));
  low_pass(roll_pitch_, raw, dt, filter_time);
}

}  // namespace legato
