// Appendix A: joint impedance through inverse dynamics (Eq. A3), in one place.
#pragma once

#include <Eigen/Core>

#include "legato/model/robot_model.hpp"

namespace legato {

/// Eq. A3 on one leg: the joint accelerations qdd = M_ll^-1 tau_r that the torques tau_r [N m]
/// produce on the leg's own inertia block M_ll (its rows and columns of M at the measured state,
/// the coupling to the base and the other legs neglected, as Eq. A4 neglects the non-linear
/// terms). Used as the postural reference, the gains then read as joint stiffness and damping
/// (Sec. 4.1). A three-joint leg; allocation-free.
Eigen::Vector3d leg_impedance_acceleration(const RobotModel& model, int foot,
                                           const Eigen::Vector3d& tau_r);

}  // namespace legato
