// The walking pattern generator's pieces (Sec. 3), as small value types and pure functions so
// each can be checked against the paper's equations on its own:
//   Gait, GaitScheduler  - Sec. 3.1, Fig. 4 and 5 (a gait is a timed sequence of lift-offs),
//   plan_foothold        - Sec. 3.2, Eq. 19 to 25 (robo-centric, in the horizontal frame H),
//   swing_trajectory     - Sec. 3.3, Eq. 26 to 29 (the sine-built ellipse in the swing frame S),
//   estimate_contact_force, estimate_base_height - Sec. 2.4.2 and 2.4.3 (Eq. 16 to 18).
// Nothing here allocates after construction.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "legato/robot_model.hpp"

namespace legato {

/// A gait: cycle time T, duty factor df = T_stance / T, and the phase of each leg's lift-off in
/// the cycle, in [0, 1). Swing time T (1 - df), swing frequency 1 / (T (1 - df)) (Fig. 4).
struct Gait {
  std::string name = "trot";
  double cycle_time = 1.0;    ///< T [s], > 0
  double duty_factor = 0.55;  ///< df in (0, 1)
  std::vector<double> liftoff_phase;  ///< one per leg, in [0, 1)

  double swing_time() const { return cycle_time * (1.0 - duty_factor); }
  double stance_time() const { return cycle_time * duty_factor; }
  double swing_frequency() const { return 1.0 / swing_time(); }
  /// Throws InvalidParameterError (naming the field, what is expected and what came).
  void validate(int n_legs) const;

  /// Diagonal pairs (LF+RH, then RF+LH), legs in the order LF, RF, LH, RH.
  static Gait trot(double cycle_time = 0.9, double duty_factor = 0.55);
  /// One leg at a time, LH, LF, RH, RF (the statically stable sequence), same leg order.
  static Gait crawl(double cycle_time = 2.4, double duty_factor = 0.8);
};

/// Triggers lift-offs (Sec. 3.1): a phase clock runs at 1 / T; a leg's trigger fires when the
/// clock crosses its lift-off phase. The scheduler only says *when*; whether the leg may lift
/// off (it must be in stance and have completed its step cycle) is the leg state machine's
/// decision. A new gait is taken at the next cycle boundary, so no leg is cut short.
class GaitScheduler {
 public:
  GaitScheduler(int n_legs, const Gait& gait);

  /// Starts the clock so that legs with lift-off phase 0 fire on the next step.
  void start();
  void stop();
  bool running() const { return running_; }
  /// Advances the clock by dt [s]; triggers(i) is set to 1 for each leg whose lift-off phase was
  /// crossed, 0 otherwise.
  void step(double dt, Eigen::Ref<Eigen::VectorXi> triggers);

  /// The gait to use from the next cycle boundary on (immediately when stopped).
  void set_gait(const Gait& gait);
  /// Changes T or df of the current gait now (the clock's phase is kept).
  void set_timing(double cycle_time, double duty_factor);
  const Gait& gait() const { return gait_; }
  bool gait_change_pending() const { return pending_; }
  double phase() const { return phase_; }  ///< in [0, 1)
  int cycles() const { return cycles_; }

 private:
  int n_;
  Gait gait_, next_;
  bool pending_ = false, running_ = false;
  double phase_ = 0.0;
  int cycles_ = 0;
};

/// The foothold planner's result for one swing leg (Eq. 21 to 25), in H.
struct FootholdPlan {
  Eigen::Vector2d linear = Eigen::Vector2d::Zero();   ///< Delta L_xy0, Eq. 19
  Eigen::Vector2d angular = Eigen::Vector2d::Zero();  ///< Delta L_h0, Eq. 20
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();   ///< v_f,xy, Eq. 22
  Eigen::Vector2d delta = Eigen::Vector2d::Zero();    ///< Delta L_xy, Eq. 23
  double length = 0.0;   ///< L_s, Eq. 24 [m]
  double heading = 0.0;  ///< psi_s, Eq. 25 [rad] (0 when L_s is 0)
};

/// Eq. 19 to 25. All vectors in H [m, m/s]: commanded linear velocity (vx, vy) and yaw rate
/// [rad/s], the swing frequency [Hz], the leg's hip position, its virtual foothold x0_f and the
/// current foot position x_f (the swing's origin).
FootholdPlan plan_foothold(const Eigen::Vector2d& velocity, double yaw_rate, double swing_frequency,
                           const Eigen::Vector2d& hip, const Eigen::Vector2d& virtual_foothold,
                           const Eigen::Vector2d& foot);

/// Eq. 26 and 29 in the swing frame S, as a function of the swing phase s = f_sw t (s in [0, 1]
/// is the planned swing). Past s = 1 the reaching motion of Sec. 3.3 goes on: x holds L_s and z
/// follows the same sine below the lift-off height down to -reach_depth (reached at s = 1.5),
/// then holds. Position [m] and velocity [m/s] in S.
void swing_trajectory(double s, double step_length, double step_height, double swing_frequency,
                      double reach_depth, Eigen::Vector3d& position, Eigen::Vector3d& velocity);

/// The rotation W_R_S of Eq. 27: yaw psi_s + psi about z, then the terrain roll and pitch.
Eigen::Matrix3d swing_frame_rotation(double heading_world, double terrain_roll, double terrain_pitch);

/// Eq. 18: the contact force of one foot from the measured torques of its leg (static leg
/// equation, accelerations neglected), F = -J_c^-T (tau - h), in W [N] (the force the ground
/// applies to the robot, the controller's convention). `tau_joints` holds all n joints.
/// Uses the model's current update. A singular leg Jacobian gives a least-squares force.
Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau_joints);
/// Eq. 18 with the acceleration term (footnote 12): F = -J_c^-T (tau - h - (M qdd)_leg), with
/// qdd (nv) the accelerations that produced tau. The controller passes its own solution qdd*
/// of the tick that computed the measured torques: no differentiated encoders, no filter.
Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau_joints,
                                       const Eigen::Ref<const Vector>& qdd);

/// Eq. 16 and 17: the base height above the stance feet, -mean(H x_ci,z) over the feet whose
/// flag is set [m]. Returns NaN when no foot is in stance.
double estimate_base_height(const RobotModel& model, const std::vector<bool>& stance);

}  // namespace legato
