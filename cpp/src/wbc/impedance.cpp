#include "legato/wbc/impedance.hpp"

#include <Eigen/Cholesky>

namespace legato {

Eigen::Vector3d leg_impedance_acceleration(const RobotModel& model, int foot,
                                           const Eigen::Vector3d& tau_r) {
  return model.leg_mass_matrix(foot).llt().solve(tau_r);  // Eq. A3: qdd = M_ll^-1 tau_r
}

}  // namespace legato
