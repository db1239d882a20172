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

/// A step reflex's swing (not in the paper; after HyQ's step reflex, Focchi et al. 2013): the
/// swing foot met an obstacle on its way up (a riser, a block's side) at swing phase `phase`.
/// From there the foot waits at `hold` [m] along the step (S's x, a little behind where it was
/// stopped) while `lift` [m] is added to its height over `rise` swing phases (a half cosine),
/// then moves on to L_s, a half cosine over the rest of the swing, and lands `lift` higher
/// than Eq. 26 would (reaching goes on below that, as after Eq. 26).
struct StepReflexShape {
  double phase = 0.0;  ///< s at the trigger
  double hold = 0.0;   ///< [m] along the step, the foot's x while it rises
  double lift = 0.0;   ///< [m] added to z
  double rise = 0.2;   ///< swing phases over which the lift ramps in (phase + rise < 1)
};

/// Reshapes an Eq. 26 swing (position and velocity from swing_trajectory at the same s, with
/// stride_end 1 and a reach_depth `lift` deeper) after a step reflex, in place.
void step_reflex_trajectory(double s, double step_length, double swing_frequency, const StepReflexShape& reflex,
                            Eigen::Vector3d& position, Eigen::Vector3d& velocity);

/// The rotation W_R_S of Eq. 27: yaw psi_s + psi about z, then the terrain roll and pitch.
Eigen::Matrix3d swing_frame_rotation(double heading_world, double terrain_roll, double terrain_pitch);

}  // namespace legato
