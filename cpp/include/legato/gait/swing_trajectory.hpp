// Swing trajectories (Sec. 3.3, Eq. 26 to 29): the sine-built ellipse in the swing frame S.
#pragma once

#include <Eigen/Core>

namespace legato {

/// Eq. 26 and 29 in the swing frame S, as a function of the swing phase s = f_sw t (s in [0, 1]
/// is the planned swing). Past s = 1 the reaching motion of Sec. 3.3 goes on: x holds L_s and z
/// follows the same sine below the lift-off height down to -reach_depth (reached at s = 1.5),
/// then holds. Position [m] and velocity [m/s] in S.
///
/// `stride_end` in (0, 1] (not in the paper, which has 1): the horizontal half of Eq. 26 runs
/// over s in [0, stride_end], x = L/2 (1 - cos(pi s / stride_end)), and holds L_s after it; z is
/// Eq. 26's. The swing then ends descending only: a foot that meets the ground before s = 1
/// (on a downhill, the ground is nearer than planned) lands without moving along it.
void swing_trajectory(double s, double step_length, double step_height, double swing_frequency,
                      double reach_depth, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
                      double stride_end = 1.0);

/// The rotation W_R_S of Eq. 27: yaw psi_s + psi about z, then the terrain roll and pitch.
Eigen::Matrix3d swing_frame_rotation(double heading_world, double terrain_roll, double terrain_pitch);

}  // namespace legato
