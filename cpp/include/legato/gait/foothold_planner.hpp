// The robo-centric foothold planner (Sec. 3.2, Eq. 19 to 25), in the horizontal frame H.
#pragma once

#include <Eigen/Core>

namespace legato {

/// The plan of one swing leg (Eq. 21 to 25), in H.
struct FootholdPlan {
  Eigen::Vector2d linear = Eigen::Vector2d::Zero();   ///< Delta L_xy0, Eq. 19
  Eigen::Vector2d angular = Eigen::Vector2d::Zero();  ///< Delta L_h0, Eq. 20
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();   ///< v_f,xy, Eq. 22
  Eigen::Vector2d feedback = Eigen::Vector2d::Zero(); ///< the velocity feedback (not in the paper)
  Eigen::Vector2d delta = Eigen::Vector2d::Zero();    ///< Delta L_xy, Eq. 23
  double length = 0.0;   ///< L_s, Eq. 24 [m]
  double heading = 0.0;  ///< psi_s, Eq. 25 [rad] (0 when L_s is 0)
};

/// Eq. 19 to 25. All vectors in H [m, m/s]: commanded linear velocity (vx, vy) and yaw rate
/// [rad/s], the swing frequency [Hz], the leg's hip position, its virtual foothold x0_f and the
/// current foot position x_f (the swing's origin); `feedback` [m] is added to Eq. 23's Delta L_xy
/// (zero in the paper).
FootholdPlan plan_foothold(const Eigen::Vector2d& velocity, double yaw_rate, double swing_frequency,
                           const Eigen::Vector2d& hip, const Eigen::Vector2d& virtual_foothold,
                           const Eigen::Vector2d& foot,
                           const Eigen::Vector2d& feedback = Eigen::Vector2d::Zero());

}  // namespace legato
