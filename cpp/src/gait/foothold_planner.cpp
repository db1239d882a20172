#include "legato/gait/foothold_planner.hpp"

#include <cmath>

namespace legato {

FootholdPlan plan_foothold(const Eigen::Vector2d& velocity, double yaw_rate, double swing_frequency,
                           const Eigen::Vector2d& hip, const Eigen::Vector2d& virtual_foothold,
                           const Eigen::Vector2d& foot, const Eigen::Vector2d& feedback) {
  FootholdPlan p;
  const double t = 1.0 / swing_frequency;
  p.linear = velocity * t;                                   // Eq. 19
  p.angular = Eigen::Vector2d(-hip.y(), hip.x()) * (yaw_rate * t);  // Eq. 20: (0,0,psi_dot) x x_hip
  p.offset = virtual_foothold - foot;                        // Eq. 22
  p.feedback = feedback;
  p.delta = p.linear + p.angular + p.offset + feedback;      // Eq. 21, 23 (+ the feedback)
  p.length = p.delta.norm();                                 // Eq. 24
  p.heading = p.length > 0.0 ? std::atan2(p.delta.y(), p.delta.x()) : 0.0;  // Eq. 25
  return p;
}

}  // namespace legato
