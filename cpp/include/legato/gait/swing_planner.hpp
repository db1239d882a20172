// The swing legs' references each tick: the foothold (Eq. 19-25), re-planned from the command
// and the base yaw, and the swing trajectory towards it (Eq. 26-29), in W.
#pragma once

#include <vector>

#include "legato/gait/foothold_planner.hpp"
#include "legato/gait/leg_state_machine.hpp"
#include "legato/gait/swing_trajectory.hpp"
#include "legato/model/robot_model.hpp"

namespace legato {

class SwingPlanner {
 public:
  struct Parameters {
    double step_height = 0.1;  ///< H_s [m]
    double reach_depth = 0.1;  ///< reaching below the lift-off height [m] (Sec. 3.3)
    double heading_rate_filter_time = 0.02;  ///< low-pass of W_R_S's rate for Eq. 28 [s]
    Eigen::Vector2d terrain_roll_pitch = Eigen::Vector2d::Zero();  ///< in H [rad]
    Eigen::Vector2d foothold_feedback = Eigen::Vector2d::Zero();   ///< added to every foothold, H [m]
    /// The swing phase that ends the horizontal motion (swing_trajectory) where the terrain falls
    /// away along the step by stride_end_slope [rad] or more; 1 (Eq. 26) where it falls by less
    /// than half that (or rises), linearly in between.
    double stride_end = 1.0;
    double stride_end_slope = 0.17;
    /// The step reflex (swing_trajectory.hpp's StepReflexShape): a swing foot more than
    /// reflex_error [m] below its last reference (and half that behind it along the step) at a swing phase in [reflex_min_phase,
    /// reflex_max_phase] met an obstacle on its way up; it waits reflex_retract [m] behind where it
    /// stopped while it rises by reflex_lift [m] over reflex_rise phases, then goes on. Once per
    /// swing; reflex_lift 0: off (the paper's swing).
    double reflex_lift = 0.0;
    double reflex_error = 0.03;
    double reflex_retract = 0.02;
    double reflex_rise = 0.2;
    double reflex_min_phase = 0.05;
    double reflex_max_phase = 0.6;
  };

  /// Hips (the legs' first joints) and virtual footholds (Fig. 6) in the base frame, 3 x n_feet.
  SwingPlanner(const Matrix3X& hips, const Matrix3X& virtual_footholds);
  /// The legs' first joints in the base frame, 3 x n_feet.
  static Matrix3X hips(const RobotModel& model);
  /// Virtual footholds (Fig. 6): the feet of the nominal posture in the base frame (H when the
  /// trunk is level); with `center_on_com`, centred on that posture's centre of mass rather than
  /// on the base frame's origin (HyQ's is 3 cm ahead of it): with no CoM planning, a support
  /// polygon centred on the CoM keeps a three-legged crawl from falling towards the heavier end.
  static Matrix3X virtual_footholds(const RobotModel& model, const Vector& nominal_posture, bool center_on_com);

  /// A leg lifts off from where its foot is now (base-centred W).
  void start_swing(int leg, const Eigen::Vector3d& foot_world);
  /// Eq. 19-29 for every swing leg, writing its columns of foot_ref and foot_vel_ref
  /// (base-centred W, [m], [m/s]): commanded twist (vx, vy in H [m/s], yaw rate [rad/s]),
  /// swing frequency [Hz], the legs' phases, period dt [s].
  void plan(const RobotModel& model, const LegStateMachines& legs, const Eigen::Vector3d& twist,
            double swing_frequency, double dt, const Parameters& p, Matrix3X& foot_ref,
            Matrix3X& foot_vel_ref);

  const FootholdPlan& plan_of(int leg) const { return plans_[leg]; }
  /// The leg's swing has had a step reflex (until its next lift-off).
  bool reflex(int leg) const { return swings_[leg].reflex; }
  /// Its foot is still rising in it (the controller ignores its contacts meanwhile: it scrapes
  /// the obstacle on its way up).
  bool reflex_rising(int leg, double s) const {
    const Swing& w = swings_[leg];
    return w.reflex && s < w.shape.phase + w.shape.rise;
  }
  int reflexes() const { return reflexes_; }  ///< since construction
  const Matrix3X& hips() const { return hips_; }
  const Matrix3X& virtual_footholds() const { return virtual_footholds_; }

 private:
  struct Swing {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< lift-off point, base-centred W [m]
    double heading = 0.0;       ///< psi_s + psi of the last tick [rad] (NaN at lift-off)
    double heading_rate = 0.0;  ///< its low-passed rate [rad/s]
    Eigen::Vector3d last_ref = Eigen::Vector3d::Zero();  ///< the last tick's reference
    bool planned = false;  ///< last_ref holds this swing's reference
    bool reflex = false;
    StepReflexShape shape;
  };
  Matrix3X hips_, virtual_footholds_;
  std::vector<Swing> swings_;
  std::vector<FootholdPlan> plans_;
  int reflexes_ = 0;
};

}  // namespace legato
