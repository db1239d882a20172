#include "legato/estimation/terrain_plane.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "legato/estimation/filters.hpp"

namespace legato {

TerrainEstimator::TerrainEstimator(int n_feet) : last_stance_feet_(Matrix3X::Zero(3, n_feet)) {}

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
