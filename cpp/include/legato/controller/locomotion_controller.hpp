// The locomotion framework of Fig. 3 in one tick: estimators (Sec. 2.4), the walking pattern
// generator (Sec. 3: scheduler, leg state machines, foothold planner, swing trajectories, CLIK)
// and the whole-body controller (Sec. 2). Input: what a real robot measures (IMU quaternion and
// gyro, joint positions, velocities and torques); output: joint torques. Never the base position
// or linear velocity. Nothing allocates per tick after construction.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "legato/controller/clik.hpp"
#include "legato/controller/command_shaping.hpp"
#include "legato/controller/parameters.hpp"
#include "legato/controller/safety.hpp"
#include "legato/estimation/base_height.hpp"
#include "legato/estimation/base_velocity.hpp"
#include "legato/estimation/contact_force.hpp"
#include "legato/estimation/terrain_plane.hpp"
#include "legato/gait/leg_state_machine.hpp"
#include "legato/gait/scheduler.hpp"
#include "legato/gait/swing_planner.hpp"
#include "legato/model/robot_model.hpp"
#include "legato/wbc/constraints/torque_limits.hpp"
#include "legato/wbc/standard_stacks.hpp"
#include "legato/wbc/whole_body_controller.hpp"

namespace legato {

/// What the controller is doing.
enum class LocomotionMode {
  Idle = 0,     ///< zero torques (before stand-up); estimators run
  StandingUp,   ///< joint references blend from the posture at the request to the nominal one
  Standing,     ///< all feet in stance, height control (Eq. 31, 32), orientation task
  Walking,      ///< the gait scheduler triggers swings; Standing again once asked to stop
  StandingDown, ///< joint references blend to the rest posture
  Down,         ///< holding the rest posture
  Damping,      ///< safe mode: tau = -Kd dq, bounded (a fall, a fault, or damp())
  Passive,      ///< safe mode: zero torques (passive())
};
const char* to_string(LocomotionMode mode);

struct LocomotionTimings {
  double model_us = 0.0;  ///< RobotModel::update (Pinocchio), shared by the WPG and the WBC
  double wpg_us = 0.0;    ///< estimators, scheduler, planner, trajectories, CLIK, references
  double wbc_us = 0.0;    ///< the whole-body controller's tasks, QPs and torques
  double total_us = 0.0;
};

class LocomotionController : private LegTransitionHandler {
 public:
  /// Builds stack `stack` ("S1" or "S3", S1 with `s1_weights`) on `model`, with `settings` for
  /// the QPs, ground friction `friction` and the gaits `gaits` (the first is the initial one;
  /// names must be distinct). Checks every argument.
  LocomotionController(std::shared_ptr<RobotModel> model, const LocomotionParameters& params,
                       const std::vector<Gait>& gaits, const std::string& stack = "S1",
                       const HqpSettings& settings = HqpSettings(), double friction = 0.8,
                       const S1Weights& s1_weights = S1Weights());
  LocomotionController(const LocomotionController&) = delete;
  LocomotionController& operator=(const LocomotionController&) = delete;

  /// One control tick from the sensors: IMU quaternion (x, y, z, w) and gyro (base frame,
  /// rad/s), joint positions [rad], velocities [rad/s] and measured torques [N m]. Returns the
  /// torques to apply: finite, within the URDF's effort limits, whatever the values. Throws only
  /// for wrong sizes (DimensionError); a non-finite or absurd reading is replaced by the last
  /// good one (sensors_replaced()), and the supervisor sends the controller to Damping on a
  /// fall, a fault or readings bad for too long (safety_reason()).
  const Vector& update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                       const Eigen::Ref<const Eigen::Vector3d>& gyro,
                       const Eigen::Ref<const Vector>& q, const Eigen::Ref<const Vector>& dq,
                       const Eigen::Ref<const Vector>& tau_measured);
  /// The same with the IMU's accelerometer: the specific force in the base frame [m/s^2] (at
  /// rest +g along the base's up axis), used by velocity_accelerometer. A non-finite reading or
  /// one above kMaxSpecificForce is not used this tick (counted in accelerometer_rejected()).
  const Vector& update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                       const Eigen::Ref<const Eigen::Vector3d>& gyro,
                       const Eigen::Ref<const Eigen::Vector3d>& accelerometer,
                       const Eigen::Ref<const Vector>& q, const Eigen::Ref<const Vector>& dq,
                       const Eigen::Ref<const Vector>& tau_measured);
  /// [m/s^2] Readings beyond this (20 g) are taken for sensor faults.
  static constexpr double kMaxSpecificForce = 200.0;
  /// Accelerometer readings not used (non-finite or beyond kMaxSpecificForce) since construction.
  long accelerometer_rejected() const { return accel_rejected_; }

  // --- commands ---
  void set_command(const LocomotionCommand& command);  ///< checks finiteness and ranges
  const LocomotionCommand& command() const { return command_; }
  /// The twist in use: the command's, within the stride and acceleration limits.
  const Eigen::Vector3d& twist() const { return shaper_.twist(); }
  /// From Idle, Down or StandingDown; from a safe mode only upright or lying still (else
  /// StateError).
  void stand_up();
  void stand_down();  ///< from Standing (or Walking: stops walking first)
  void start_walking();  ///< from Standing (or queued while StandingUp)
  void stop_walking();   ///< swings in flight finish, then Standing
  /// Gait by name, taken at the next cycle boundary while walking; the gait already walked
  /// changes nothing (its timing is kept) and cancels a change not yet taken. Throws
  /// UnknownNameError.
  void set_gait(const std::string& name);
  /// Cycle time T [s] and duty factor of the current gait, now.
  void set_gait_timing(double cycle_time, double duty_factor);
  /// Safe modes, from any mode: Damping (tau = -Kd dq, bounded) or Passive (zero torques).
  void damp();
  void passive();
  /// Leaves a safe mode for Idle (zero torques, then stand_up()), only upright or lying still
  /// (else StateError); from another mode, StateError.
  void reset();
  /// Whether a safe mode may be left now: upright, or lying still.
  bool can_leave_safe_mode() const;
  /// New parameters, checked; those fixed at construction (dt, nominal_posture, rest_posture,
  /// torque_limits, center_footholds_on_com) must be unchanged (InvalidParameterError).
  void set_parameters(const LocomotionParameters& params);

  // --- state ---
  LocomotionMode mode() const { return mode_; }
  bool in_safe_mode() const { return mode_ == LocomotionMode::Damping || mode_ == LocomotionMode::Passive; }
  /// Why the controller entered its safe mode (None when not in one), and when [s of its time].
  SafetyReason safety_reason() const { return safety_reason_; }
  double safety_time() const { return safety_time_; }
  int sensors_replaced() const { return screen_.replaced(); }  ///< readings replaced this tick
  StackKind stack_kind() const { return stack_kind_; }
  bool walk_requested() const { return walk_requested_; }
  double time() const { return time_; }
  const Gait& gait() const { return scheduler_.gait(); }
  /// Index of the current gait in the constructor's list.
  int gait_index() const;
  const std::vector<Gait>& gaits() const { return gaits_; }
  const GaitScheduler& scheduler() const { return scheduler_; }
  const LegStateMachines& legs() const { return legs_; }
  LegPhase leg_phase(int leg) const { return legs_[leg].phase; }
  double swing_phase(int leg) const { return legs_[leg].s; }
  bool contact_detected(int leg) const { return legs_[leg].contact; }
  /// Eq. 18 force estimates in W, 3 x n_feet [N].
  const Matrix3X& estimated_forces() const { return contact_estimator_.forces(); }
  double estimated_height() const { return height_estimator_.estimate(); }  ///< Eq. 17 [m]
  double height_reference() const { return shaper_.height(); }
  /// CommandClamp bits of this tick: the command was outside the envelope and was clamped
  /// (twist scaled to the legs' reach or the gait's max_speed; height to its range).
  unsigned command_clamped() const { return shaper_.clamped(); }
  /// Desired foot positions and velocities (base-centred, world-aligned) [m], [m/s], 3 x n_feet.
  const Matrix3X& foot_reference() const { return foot_ref_; }
  const Matrix3X& foot_velocity_reference() const { return foot_vel_ref_; }
  const Vector& joint_reference() const { return clik_.q_ref(); }  ///< postural q_d [rad]
  const Vector& joint_velocity_reference() const { return clik_.dq_ref(); }
  const Eigen::Vector3d& orientation_reference_rpy() const { return rpy_ref_; }
  /// Estimated terrain roll and pitch in H [rad] (zero unless terrain_estimation).
  const Eigen::Vector2d& terrain_inclination() const { return terrain_estimator_.roll_pitch(); }
  const FootholdPlan& foothold(int leg) const { return swing_.plan_of(leg); }
  /// The base's linear velocity from leg odometry (encoders and gyro), in W [m/s]: the foothold
  /// feedback's input (estimation/base_velocity.hpp).
  const Eigen::Vector3d& estimated_velocity() const { return velocity_estimator_.velocity_world(); }
  /// The stance foot's odometry disagreed with the others' this tick (it slips, or is not down).
  bool slip_detected(int leg) const { return velocity_estimator_.slipping(leg); }
  const Vector& torques() const { return tau_; }
  int late_touchdowns() const { return legs_.late_touchdowns(); }  ///< swings ended by the timeout
  int touchdowns() const { return legs_.touchdowns(); }
  int step_reflexes() const { return swing_.reflexes(); }  ///< swings that met an obstacle (parameters.hpp)
  bool step_reflex(int leg) const { return legs_[leg].phase == LegPhase::Swing && swing_.reflex(leg); }
  int saturated_ticks() const { return saturated_; }  ///< ticks with a torque clipped
  /// Ticks on which the QP's torque limits were released after a push (torque_limits_release_error).
  int released_ticks() const { return released_ticks_; }
  /// The low-pass fraction of the ticks with an output torque at its effort limit
  /// (torque_limits_saturation_time), which torque_limits_saturation compares.
  double saturation() const { return saturation_; }
  /// The effort limits are a constraint of the QPs this tick (torque_limits, or
  /// torque_limits_speed or torque_limits_saturation reached, and not released after a push).
  bool torque_limits_engaged() const { return torque_limits_ && !released_; }
  const LocomotionTimings& timings() const { return timings_; }
  const LocomotionParameters& parameters() const { return params_; }

  WholeBodyController& wbc() { return *wbc_; }
  const WholeBodyController& wbc() const { return *wbc_; }
  RobotModel& model() { return *model_; }
  const RobotModel& model() const { return *model_; }
  StandardTasks& tasks() { return tasks_; }
  ContactSet& contacts() { return *contacts_; }

  // --- the run log's controller array (controller/run_log.cpp) ---
  /// Column names of write_log's row, in order.
  std::vector<std::string> log_fields() const;
  int log_size() const { return log_size_; }
  /// This tick's diagnostics into row (log_size() entries). Allocation-free.
  void write_log(Eigen::Ref<Vector> row) const;

 private:
  const Vector& tick(const Eigen::Ref<const Eigen::Vector4d>& quat, const Eigen::Ref<const Eigen::Vector3d>& gyro,
                     const Eigen::Ref<const Vector>& q, const Eigen::Ref<const Vector>& dq,
                     const Eigen::Ref<const Vector>& tau_measured);
  // The blocks of Fig. 3, called in this order by update().
  void read_sensors(const Eigen::Ref<const Eigen::Vector4d>& quat,
                    const Eigen::Ref<const Eigen::Vector3d>& gyro, const Eigen::Ref<const Vector>& q,
                    const Eigen::Ref<const Vector>& dq, const Eigen::Ref<const Vector>& tau_measured);
  void estimate();                // Sec. 2.4: Eq. 18 and contacts, Eq. 16-17, terrain plane
  void blend_posture();           // standing up or down
  void locomote();                // Standing and Walking: commands, gait, swings, CLIK
  void step_gait();               // Sec. 3.1: scheduler and leg state machines (Fig. 5)
  /// The terrain's roll and pitch in H: the given (terrain_rpy) plus the estimate (Sec. 4.6),
  /// for the swing frame and the friction cones' normal.
  Eigen::Vector2d terrain_roll_pitch() const {
    return params_.terrain_rpy.head<2>() + terrain_estimator_.roll_pitch();
  }
  void plan_swings();             // Sec. 3.2, 3.3: Eq. 19-29
  void set_task_references();     // Sec. 4, 5: gains, contacts and loading, orientation
  void apply_torques();           // Sec. 2: the WBC's torques, within the effort limits
  void supervise();               // safety.hpp: the checks; a trip sends the controller to Damping
  void safe_torques();            // Damping or Passive
  void enter_safe_mode(LocomotionMode mode, SafetyReason reason);
  void require_leavable(const char* what) const;
  // Fig. 5's transitions, from the leg state machines.
  void on_touchdown(int leg, bool timed_out) override;
  void on_liftoff(int leg) override;
  void enter(LocomotionMode mode);
  void apply_task_parameters();

  std::shared_ptr<RobotModel> model_;
  LocomotionParameters params_;
  std::vector<Gait> gaits_;
  int n_, nf_;
  StackKind stack_kind_;
  // Whole-body controller (Sec. 2).
  std::shared_ptr<ContactSet> contacts_;
  StandardTasks tasks_;
  std::shared_ptr<TorqueLimitsConstraint> torque_limits_;
  std::unique_ptr<WholeBodyController> wbc_;
  // Estimators (Sec. 2.4).
  ContactEstimator contact_estimator_;
  HeightEstimator height_estimator_;
  TerrainEstimator terrain_estimator_;
  BaseVelocityEstimator velocity_estimator_;
  Eigen::Vector2d velocity_error_mean_ = Eigen::Vector2d::Zero();  ///< foothold feedback's, in H
  double velocity_error_ = 0.0;   ///< |odometry - shaped twist| in H while walking [m/s]
  double release_left_ = 0.0;     ///< torque limits released for this long still [s]
  double release_error_time_ = 0.0;  ///< how long the error has been above the release's [s]
  bool released_ = false;
  bool speed_limited_ = false;    ///< torque_limits_speed reached (the limits engaged)
  bool saturation_limited_ = false;  ///< torque_limits_saturation reached (the limits engaged)
  bool margins_set_ = false;  ///< the friction margin has narrowed the cones (undone when its gain is 0)
  double saturation_ = 0.0;       ///< low-pass fraction of the ticks with the output at a limit
  double saturation_quiet_ = 0.0; ///< how long saturation_ has stayed below half the threshold [s]
  double twist_speed_ = 0.0;      ///< twist_speed() of the shaped twist, set by locomote() [m/s]
  std::vector<bool> contact_flags_;
  // Walking pattern generator (Sec. 3).
  GaitScheduler scheduler_;
  Eigen::VectorXi triggers_;
  LegStateMachines legs_;
  SwingPlanner swing_;
  Clik clik_;
  CommandShaper shaper_;
  Matrix3X foot_ref_, foot_vel_ref_;
  // Mode and commands.
  LocomotionMode mode_ = LocomotionMode::Idle;
  bool walk_requested_ = false, stand_down_requested_ = false;
  LocomotionCommand command_;
  double time_ = 0.0, mode_time_ = 0.0;
  Vector blend_from_, blend_to_, rest_;
  bool capture_start_ = true;
  double yaw_ref_ = 0.0;
  bool yaw_initialized_ = false;
  Eigen::Vector3d rpy_ref_ = Eigen::Vector3d::Zero();
  double hip_radius_ = 0.0;  ///< largest horizontal hip distance from the base [m]
  // Safety.
  SensorScreen screen_;
  Supervisor supervisor_;
  SafetyReason safety_reason_ = SafetyReason::None;
  double safety_time_ = 0.0;
  Eigen::Vector3d accel_ = Eigen::Vector3d::Zero();  ///< this tick's accelerometer [m/s^2], B
  bool accel_valid_ = false;                          ///< accel_ was read and usable this tick
  long accel_rejected_ = 0;
  // Sensors (screened) and output.
  Vector q_, dq_, tau_meas_, tau_, tau_limit_, kp_, kd_;
  int saturated_ = 0;
  int released_ticks_ = 0;
  int log_size_ = 0;
  LocomotionTimings timings_;
};

}  // namespace legato
