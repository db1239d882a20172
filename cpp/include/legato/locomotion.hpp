// The locomotion framework of Fig. 3 in one tick: estimators (Sec. 2.4), the walking pattern
// generator (Sec. 3: scheduler, leg state machines, foothold planner, swing trajectories, CLIK)
// and the whole-body controller (Sec. 2). Input: what a real robot measures (IMU quaternion and
// gyro, joint positions, velocities and torques); output: joint torques. Never the base position
// or linear velocity. Nothing allocates per tick after construction.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "legato/contacts.hpp"
#include "legato/robot_model.hpp"
#include "legato/tasks.hpp"
#include "legato/whole_body_controller.hpp"
#include "legato/wpg.hpp"

namespace legato {

enum class LegPhase { Stance = 0, Swing };
const char* to_string(LegPhase phase);

/// What the controller is doing.
enum class LocomotionMode {
  Idle = 0,     ///< zero torques (before stand-up); estimators run
  StandingUp,   ///< joint references blend from the posture at the request to the nominal one
  Standing,     ///< all feet in stance, height control (Eq. 31, 32), orientation task
  Walking,      ///< the gait scheduler triggers swings; Standing again once asked to stop
  StandingDown, ///< joint references blend to the rest posture
  Down,         ///< holding the rest posture
};
const char* to_string(LocomotionMode mode);

/// Parameters (Table 2, Sec. 4 and 5; robot profiles override them).
struct LocomotionParameters {
  double dt = 0.001;                 ///< control period [s] (1 kHz, Sec. 4.4)
  double contact_threshold = 50.0;   ///< haptic touch-down, normal force [N] (Sec. 4.3)
  double haptic_enable_phase = 0.5;  ///< contact detection off before this swing phase (Sec. 4.3)
  double step_height = 0.1;          ///< H_s [m] (Table 2)
  double clik_gain = 10.0;           ///< P [1/s] (Table 2)
  double reach_depth = 0.1;          ///< reaching below the lift-off height [m] (Sec. 3.3)
  /// Swing phases past the planned swing (s = 1) after which a swing with no detected contact
  /// is ended anyway: the leg goes to stance and `late_touchdowns` counts it. So a missed
  /// touch-down delays the gait by at most this much of a swing, never forever.
  double touchdown_timeout_phase = 1.0;
  double load_time = 0.03;           ///< normal force limit ramp after touch-down [s] (Sec. 4.2)
  double stand_up_time = 2.0;        ///< [s]
  double stand_down_time = 2.0;      ///< [s]
  double nominal_height = 0.55;      ///< default base height command [m]
  double yaw_tracking_window = 0.3;  ///< the yaw reference stays this close to the measured [rad]
  double orientation_kp = 1000.0, orientation_kd = 100.0;  ///< trunk task gains (Sec. 5)
  double joint_acceleration_limit = 500.0;  ///< q̈ bound [rad/s^2] (Table 2)
  double height_rate = 0.1;          ///< height command rate limit [m/s]
  /// Rate limit of the height estimate used by Eq. 32 [m/s]: the mean over the stance feet
  /// jumps at each support exchange on uneven ground.
  double height_estimate_rate = 0.2;
  double max_height_correction = 0.1;  ///< |Eq. 32's error| is clamped to this [m]
  double linear_acceleration_limit = 0.5;  ///< on the commanded vx, vy [m/s^2]
  /// Longest travel of a stance foot relative to the base [m]: the commanded twist is scaled
  /// down to (|v| + |yaw rate| r_hip) T_stance <= max_stride.
  double max_stride = 0.35;
  double yaw_acceleration_limit = 1.0;     ///< on the commanded yaw rate [rad/s^2]
  double orientation_rate = 0.5;     ///< roll, pitch, yaw offset command rate limit [rad/s]
  /// Swing gains as joint impedances [N m/rad, N m s/rad]: pre-multiplied by the inverse of the
  /// leg's inertia block (Sec. 4.1, 5, Appendix A). False: acceleration gains as in Eq. 9.
  bool swing_impedance = true;
  /// A lift-off waits while it would leave fewer legs than this in stance (a late touch-down
  /// then delays the next swings instead of dropping the robot).
  int min_stance_legs = 2;
  /// Eq. 18 with the inertial term (footnote 12), from filtered encoder and gyro differences.
  bool contact_estimator_acceleration = true;
  double acceleration_filter_time = 0.01;  ///< its low-pass time constant [s]
  /// The URDF's effort limits as a hard constraint of every level. Off by default: with the
  /// dynamics, friction and force bounds also hard, the QP becomes infeasible at some support
  /// exchanges (measured: HyQ's trot then falls); the output is clipped to the limits instead,
  /// and `saturated_ticks` counts it.
  bool torque_limits = false;
  /// At touch-down, the landing leg's reference inherits the stance legs' mean horizontal
  /// tracking error (the base's lag), so a support exchange does not reset it.
  bool carry_stance_lag = true;
  /// Virtual footholds (Fig. 6) centred on the nominal posture's centre of mass.
  bool center_footholds_on_com = true;
  double stance_kp = 500.0, stance_kd = 20.0;       ///< postural gains in stance (Sec. 5)
  double swing_kp = 300.0;                          ///< postural Kp in swing
  Eigen::Vector3d swing_kd = Eigen::Vector3d(8.0, 12.0, 5.0);  ///< per leg joint (HAA, HFE, KFE)
  Vector nominal_posture;            ///< [rad], n; empty: the model's zero posture
  Vector rest_posture;               ///< stand-down target [rad], n; empty: the start posture
  Eigen::Vector3d terrain_rpy = Eigen::Vector3d::Zero();  ///< roll, pitch (of S); yaw unused
  /// Terrain inclination estimate (Sec. 4.6): a plane through the feet's last stance positions,
  /// fitted whenever three or more feet are in stance, low-passed; it feeds the orientation
  /// reference (base parallel to the ground) and the swing frame's roll and pitch. Blind: feet only.
  bool terrain_estimation = false;
  double terrain_filter_time = 0.3;       ///< [s]
  double terrain_max_inclination = 0.35;  ///< [rad], the estimate is clamped to this
};

/// Commands, changeable at any tick.
struct LocomotionCommand {
  Eigen::Vector3d twist = Eigen::Vector3d::Zero();  ///< forward, lateral [m/s], yaw rate [rad/s], in H
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();    ///< base roll, pitch, yaw offsets [rad]
  double height = -1.0;      ///< base height [m]; <= 0: the nominal height
  double step_height = -1.0; ///< [m]; < 0: the parameter's
};

struct LocomotionTimings {
  double model_us = 0.0;  ///< RobotModel::update (Pinocchio), shared by the WPG and the WBC
  double wpg_us = 0.0;    ///< estimators, scheduler, planner, trajectories, CLIK, references
  double wbc_us = 0.0;    ///< the whole-body controller's tasks, QPs and torques
  double total_us = 0.0;
};

class LocomotionController {
 public:
  /// Builds the paper's stacks on `model`: "S1" (default) or "S3", with `settings` for the QPs,
  /// and the gaits `gaits` (the first is the initial one; names must be distinct).
  LocomotionController(std::shared_ptr<RobotModel> model, const LocomotionParameters& params,
                       const std::vector<Gait>& gaits, const std::string& stack = "S1",
                       const HqpSettings& settings = HqpSettings(), double friction = 0.8,
                       double s1_contact_weight = 1e6, double s1_orientation_weight = 1e3);
  LocomotionController(const LocomotionController&) = delete;
  LocomotionController& operator=(const LocomotionController&) = delete;

  /// One control tick from the sensors: IMU quaternion (x, y, z, w) and gyro (base frame,
  /// rad/s), joint positions [rad], velocities [rad/s] and measured torques [N m]. Returns the
  /// torques to apply (finite, within the URDF's effort limits). Checks its inputs.
  const Vector& update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                       const Eigen::Ref<const Eigen::Vector3d>& gyro,
                       const Eigen::Ref<const Vector>& q, const Eigen::Ref<const Vector>& dq,
                       const Eigen::Ref<const Vector>& tau_measured);

  // --- commands ---
  void set_command(const LocomotionCommand& command);  ///< checks finiteness and ranges
  const LocomotionCommand& command() const { return command_; }
  /// The twist in use: the command's, within the stride and acceleration limits.
  const Eigen::Vector3d& twist() const { return twist_; }
  void stand_up();    ///< from Idle, Down or StandingDown
  void stand_down();  ///< from Standing (or Walking: stops walking first)
  void start_walking();  ///< from Standing (or queued while StandingUp)
  void stop_walking();   ///< swings in flight finish, then Standing
  /// Gait by name, taken at the next cycle boundary while walking. Throws UnknownNameError.
  void set_gait(const std::string& name);
  /// Cycle time T [s] and duty factor of the current gait, now.
  void set_gait_timing(double cycle_time, double duty_factor);

  // --- state ---
  LocomotionMode mode() const { return mode_; }
  bool walk_requested() const { return walk_requested_; }
  double time() const { return time_; }
  const Gait& gait() const { return scheduler_.gait(); }
  /// Index of the current gait in the constructor's list.
  int gait_index() const;
  const std::vector<Gait>& gaits() const { return gaits_; }
  const GaitScheduler& scheduler() const { return scheduler_; }
  LegPhase leg_phase(int leg) const { return legs_[leg].phase; }
  double swing_phase(int leg) const { return legs_[leg].s; }
  bool contact_detected(int leg) const { return legs_[leg].contact; }
  /// Eq. 18 force estimates in W, 3 x n_feet [N].
  const Matrix3X& estimated_forces() const { return forces_est_; }
  double estimated_height() const { return height_est_; }  ///< Eq. 17 [m]
  double height_reference() const { return height_ref_; }
  /// Desired foot positions and velocities (base-centred, world-aligned) [m], [m/s], 3 x n_feet.
  const Matrix3X& foot_reference() const { return foot_ref_; }
  const Matrix3X& foot_velocity_reference() const { return foot_vel_ref_; }
  const Vector& joint_reference() const { return q_ref_; }       ///< postural q_d [rad]
  const Vector& joint_velocity_reference() const { return dq_ref_; }
  const Eigen::Vector3d& orientation_reference_rpy() const { return rpy_ref_; }
  /// Estimated terrain roll and pitch in H [rad] (zero unless terrain_estimation).
  const Eigen::Vector2d& terrain_inclination() const { return terrain_rp_; }
  const FootholdPlan& foothold(int leg) const { return plans_[leg]; }
  const Vector& torques() const { return tau_; }
  int late_touchdowns() const { return late_touchdowns_; }  ///< swings ended by the timeout
  int touchdowns() const { return touchdowns_; }
  int saturated_ticks() const { return saturated_; }  ///< ticks with a torque clipped
  const LocomotionTimings& timings() const { return timings_; }
  const LocomotionParameters& parameters() const { return params_; }
  LocomotionParameters& parameters() { return params_; }

  WholeBodyController& wbc() { return *wbc_; }
  const WholeBodyController& wbc() const { return *wbc_; }
  RobotModel& model() { return *model_; }
  StandardTasks& tasks() { return tasks_; }
  ContactSet& contacts() { return *contacts_; }

 private:
  struct Leg {
    LegPhase phase = LegPhase::Stance;
    double s = 0.0;                ///< swing phase f_sw t
    double time_in_phase = 0.0;    ///< [s]
    bool contact = false;
    bool pending = false;          ///< a trigger waits for the leg to be ready
    double since_touchdown = 1e9;  ///< [s], for the loading ramp
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< swing origin, base-centred W [m]
    double heading = 0.0;          ///< psi_s + psi of the last tick [rad]
    double heading_rate = 0.0;     ///< its low-passed rate [rad/s]
  };

  void estimate();
  void estimate_terrain();
  void advance_legs();
  void plan_swings();
  void clik();
  void set_references();
  void liftoff(int leg);
  void touchdown(int leg, bool timed_out);
  void copy_leg_measured(int leg);
  double blend(double t, double duration) const;

  std::shared_ptr<RobotModel> model_;
  LocomotionParameters params_;
  std::vector<Gait> gaits_;
  GaitScheduler scheduler_;
  std::shared_ptr<ContactSet> contacts_;
  StandardTasks tasks_;
  std::shared_ptr<TorqueLimitsConstraint> torque_limits_;
  std::unique_ptr<WholeBodyController> wbc_;
  int n_, nf_;

  LocomotionMode mode_ = LocomotionMode::Idle;
  bool walk_requested_ = false, stand_down_requested_ = false;
  LocomotionCommand command_;
  double time_ = 0.0, mode_time_ = 0.0;
  std::vector<Leg> legs_;
  std::vector<FootholdPlan> plans_;
  std::vector<bool> stance_flags_;
  Eigen::VectorXi triggers_;
  Matrix3X forces_est_, foot_ref_, foot_vel_ref_, virtual_footholds_, hips_, ref_feet_base_;
  Matrix ref_leg_jac_;
  Vector q_, dq_, tau_meas_, q_ref_, dq_ref_, ddq_ref_, q_blend_from_, q_blend_to_, tau_, tau_limit_, kp_, kd_;
  Eigen::Vector3d rpy_ref_ = Eigen::Vector3d::Zero(), rpy_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d twist_ = Eigen::Vector3d::Zero();  ///< rate-limited command twist
  Eigen::Vector2d terrain_rp_ = Eigen::Vector2d::Zero();
  Matrix3X last_stance_feet_;  ///< base-centred W, the feet's last positions in stance
  Vector dq_prev_, acc_filtered_, rest_;
  bool have_previous_ = false;
  bool capture_start_ = true;
  double yaw_ref_ = 0.0, height_est_ = 0.0, height_ref_ = 0.0, height_filtered_ = 0.0;
  bool height_filter_init_ = false;
  double hip_radius_ = 0.0;  ///< largest horizontal hip distance from the base [m]
  bool yaw_initialized_ = false;
  int late_touchdowns_ = 0, touchdowns_ = 0, saturated_ = 0;
  LocomotionTimings timings_;
};

}  // namespace legato
