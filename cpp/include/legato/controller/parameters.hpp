// The locomotion controller's parameters (Table 2, Sec. 4 and 5; robot profiles override them)
// and its commands. Every number the tick uses is here, with its unit and its reason.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "legato/core/types.hpp"

namespace legato {

struct StandardTasks;

struct LocomotionParameters {
  double dt = 0.001;                 ///< control period [s] (1 kHz, Sec. 4.4)
  double contact_threshold = 50.0;   ///< haptic touch-down, normal force [N] (Sec. 4.3)
  double haptic_enable_phase = 0.5;  ///< contact detection off before this swing phase (Sec. 4.3)
  /// A touch-down needs the contact detected for this long without a break [s] (not in the
  /// paper): on a fast swing, Eq. 18 spikes past the threshold for single ticks.
  double contact_confirm_time = 0.003;
  double step_height = 0.1;          ///< H_s [m] (Table 2)
  double clik_gain = 10.0;           ///< P [1/s] (Table 2)
  double reach_depth = 0.1;          ///< reaching below the lift-off height [m] (Sec. 3.3)
  /// [rad] Swing legs' CLIK (Eq. 30) keeps each joint's reference this far inside the URDF's
  /// limits (not in the paper): a joint's reference slows down towards it at swing_joint_braking
  /// [rad/s^2] (beyond it, it returns at clik_gain) and the leg's other joints follow the foot's
  /// velocity in least squares, its vertical component weighted swing_height_weight, so the foot
  /// keeps its height and gives up forward progress where the path leaves the reachable set,
  /// instead of the joint resting on its end stop. HyQ's fast trot swings its hind HFEs onto
  /// their limits on 13-35 % of the ticks; with 0.05 on 0-0.8 % (README, "The end stops").
  /// Held abruptly (no braking), the swing's torque spike read as a touch-down at mid-swing.
  /// 0: references clamped at the limits only (the paper).
  double swing_joint_margin = 0.0;
  double swing_joint_braking = 30.0;  ///< [rad/s^2] (see swing_joint_margin)
  double swing_height_weight = 10.0;  ///< (see swing_joint_margin), >= 1
  /// Swing phases past the planned swing (s = 1) after which a swing with no detected contact
  /// is ended anyway: the leg goes to stance and `late_touchdowns` counts it. So a missed
  /// touch-down delays the gait by at most this much of a swing, never forever.
  double touchdown_timeout_phase = 1.0;
  double load_time = 0.03;           ///< normal force limit ramp after touch-down [s] (Sec. 4.2)
  /// Normal force bounds of a stance foot [N] (Eq. 10's f_min, f_max). min x feet must stay
  /// below the weight: a 2.5 kg robot cannot press four feet with 20 N each (a generated profile
  /// sets them as fractions of the weight: 0.04 and 2).
  double min_normal_force = 20.0;
  double max_normal_force = 1000.0;  ///< [N], and the tangential bounds' magnitude
  double stand_up_time = 2.0;        ///< [s]
  double stand_down_time = 2.0;      ///< [s]
  double nominal_height = 0.55;      ///< default base height command [m]
  double yaw_tracking_window = 0.3;  ///< the yaw reference stays this close to the measured [rad]
  double orientation_kp = 1000.0, orientation_kd = 100.0;  ///< trunk task gains (Sec. 5)
  double joint_acceleration_limit = 500.0;  ///< q̈ bound [rad/s^2] (Table 2)
  /// [rad] End stops in Eq. 12 (not in the paper): a joint within this of its URDF limit and not
  /// moving away may not accelerate into it (wbc/constraints/joint_acceleration_bounds.hpp).
  /// The QP otherwise counts on an acceleration, and its reaction on the trunk, that the stop
  /// prevents: a HyQ leg that lifted off from its HFE stop was pushed into it at +120 N m while
  /// its swing reference went forward. 0: off.
  double end_stop_tolerance = 0.0;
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
  /// Commanded roll and pitch offsets are refused beyond this [rad]: the trunk task's
  /// linearization and the legs' reach were measured up to 0.15 rad (README envelope).
  double max_command_tilt = 0.6;
  /// Roll and pitch offsets beyond this [rad] (and below max_command_tilt) are clamped to it and
  /// flagged in command_clamped: at 0.15 rad both robots trot and stand (2026-12-14), at 0.25 a
  /// pitched ANYmal trot fell.
  double tilt_envelope = 0.15;
  /// The twist's envelope beyond the legs' reach (max_stride): |(vx, vy)| <= max_command_speed
  /// [m/s] and |yaw rate| <= max_command_yaw_rate [rad/s], scaled down together and flagged in
  /// command_clamped. Infinity: the reach only.
  double max_command_speed = std::numeric_limits<double>::infinity();
  double max_command_yaw_rate = std::numeric_limits<double>::infinity();  ///< (see max_command_speed)
  /// [m/s] With it, (vx / max_command_speed)^2 + (vy / max_command_lateral_speed)^2 <= 1 too (the
  /// twist scaled down, its direction kept): a fast trot forward is not a fast trot sideways or
  /// diagonally. Infinity: the circle |(vx, vy)| <= max_command_speed only.
  double max_command_lateral_speed = std::numeric_limits<double>::infinity();
  double max_step_height = 0.5;      ///< commanded step heights are refused beyond this [m]
  /// Height commands are clamped to [min, max] x nominal_height (the run log's command_clamped
  /// says when): the legs' reach above, the trunk's clearance and the knees' torque below.
  double min_height_fraction = 0.75;
  double max_height_fraction = 1.08;  ///< (see min_height_fraction)
  /// Swing gains as joint impedances [N m/rad, N m s/rad]: pre-multiplied by the inverse of the
  /// leg's inertia block (Sec. 4.1, 5, Appendix A). False: acceleration gains as in Eq. 9.
  bool swing_impedance = true;
  /// A lift-off waits while it would leave fewer legs than this in stance (a late touch-down
  /// then delays the next swings instead of dropping the robot).
  int min_stance_legs = 2;
  /// A triggered leg lifts off once it has stood this fraction of its stance time (Fig. 5's
  /// "step cycle completed", loosened so that a late touch-down delays the next swing by at most
  /// half a stance).
  double liftoff_min_stance_fraction = 0.5;
  /// A lift-off waits, up to this long [s], until the legs that stay (min_stance_legs, or the
  /// gait's support) have detected contacts: a leg that touched down by the time-out or bounced
  /// off its touch-down holds no weight yet. 0: lift-offs follow the schedule only (as in the
  /// paper; HyQ's profile, whose long random-command run fell three times as often with the wait).
  double liftoff_support_wait = 0.1;
  /// A lift-off that would leave two legs in stance waits unless they are a pair of the gait (legs
  /// of one lift-off phase: a trot's diagonal). A late touch-down that delays one leg of a pair
  /// otherwise lets its partner lift alone, and the next lift-offs leave two legs of one side
  /// (README, Robustness, "The long run"). False: the count of legs only.
  bool liftoff_keep_pairs = true;
  /// A lift-off trigger that finds its leg still swinging (a late touch-down) is kept: the leg
  /// lifts off once it has stood liftoff_min_stance_fraction of its stance, with its pair. False:
  /// the trigger is dropped, the leg's partner lifts alone and the leg a cycle later (the pairs
  /// split; README, Robustness, "The long run").
  bool liftoff_queue_in_swing = true;
  /// Eq. 18 with the inertial term (footnote 12), from filtered encoder and gyro differences.
  bool contact_estimator_acceleration = true;
  double acceleration_filter_time = 0.01;  ///< its low-pass time constant [s]
  /// The URDF's effort limits as a hard constraint of every level. Off by default: with the
  /// dynamics, friction and force bounds also hard, the QP becomes infeasible at some support
  /// exchanges (measured: HyQ's trot then falls); the output is clipped to the limits instead,
  /// and `saturated_ticks` counts it.
  bool torque_limits = false;
  /// [m/s] With torque_limits: while the base's horizontal velocity (leg odometry) differs from
  /// the shaped command by more than this (a push), the QP's limits are released (their rows
  /// left out of the QP: the output is clipped, as without torque_limits) for torque_limits_release_time.
  /// Clipping keeps more of a push's recovery, the limits keep a trot with actuation delay
  /// (README, Robustness). 0: never released.
  double torque_limits_release_error = 0.0;
  double torque_limits_release_time = 1.0;  ///< [s] how long a release lasts after the last large error
  /// [s] The error must stay above torque_limits_release_error this long before a release: the
  /// odometry's error at a support exchange is brief, a push's lasts. HyQ with +75 % payload
  /// (trot 0.3 m/s, realistic noise): a touch-down put a 35 ms, 1.7 m/s spike into the odometry,
  /// the release clipped the loaded trot and its height collapsed (5 of 80 runs fell; 0 of 80
  /// with 0.05 s, kicks unchanged). 0: released on the first tick.
  double torque_limits_release_confirm_time = 0.05;
  /// [m/s] Without torque_limits: the effort limits become a constraint of every level while the
  /// twist in use is this fast (|v_xy| + |yaw rate| r_hip; off again below 0.9 of it), clipped
  /// below. A fast trot clipped at the limits falls (HyQ at 1.0 m/s: 28 of 36 settings fell; with
  /// the limits in the QP 5 of 36; README, Robustness); at low speed clipping keeps
  /// more of a push's recovery. Infinity: never. Fixed finite or not when the controller is built.
  double torque_limits_speed = std::numeric_limits<double>::infinity();
  /// (0..1) Without torque_limits: the effort limits also become a constraint of every level
  /// (standing up, standing or walking) while the output has been at a limit on more than this fraction of the
  /// ticks (a low-pass filter of time constant torque_limits_saturation_time); off again once it
  /// has stayed below half of it for torque_limits_saturation_hold. Steady saturation (an unknown
  /// load, actuation delay, a speed the clipped trot cannot hold) is where clipping falls; a push
  /// saturates only briefly, and its first steps stay clipped. 0: never.
  double torque_limits_saturation = 0.0;
  double torque_limits_saturation_time = 1.0;  ///< [s] the saturation filter's time constant
  /// [s] How long the saturation must stay below half of torque_limits_saturation before the
  /// limits are released (a loaded robot saturates little while standing, at once when it walks).
  double torque_limits_saturation_hold = 2.0;
  /// With torque_limits_saturation: a walk start engages the limits, as a stand-up does (released
  /// after torque_limits_saturation_hold below half the threshold). With actuation delay the
  /// first clipped strides grow a roll oscillation before the filter rises: ANYmal C with 3 ms,
  /// 13 of 168 walk starts fell clipped, 0 engaged. An engaged trot meets its limits often enough
  /// to stay engaged (0.3-0.5 m/s), which costs kicks and slippery floors, so it is off by default
  /// (README, Robustness, "The walk start").
  bool torque_limits_walk_start = false;
  /// At touch-down, the landing leg's reference inherits the stance legs' horizontal tracking
  /// error (the base's lag, a planar rigid motion fitted to the stance feet), so a support
  /// exchange does not reset it.
  bool carry_stance_lag = true;
  /// The carried lag is clamped to this length [m]. 0.1 m let a turning trot build up a lag that
  /// threw it over (3 of 32 random commands fell); 0.04 m keeps the speed within 2 % (HyQ) and
  /// 13 % (ANYmal) at 0.5 m/s, and none of 96 fell.
  double max_stance_lag = 0.04;
  /// Virtual footholds (Fig. 6) centred on the nominal posture's centre of mass.
  bool center_footholds_on_com = true;
  /// Low-pass time constant of the swing frame's heading rate (Eq. 28) [s]: the heading is
  /// re-planned every tick and its raw difference is noisy.
  double heading_rate_filter_time = 0.02;
  /// Foothold feedback (not in the paper, which plans footholds from the command only): each
  /// swing's foothold moves by gain x (v - v_cmd) [s x m/s], v the base velocity from leg
  /// odometry (estimation/base_velocity.hpp) in H, at most foothold_feedback_max [m] from the
  /// commanded one; re-planned every tick, so a pushed robot steps where it is going. 0: the paper.
  double foothold_feedback_gain = 0.05;
  double foothold_feedback_max = 0.15;  ///< [m], the feedback's largest foothold offset
  /// The feedback acts on the velocity error minus its low-passed mean, of this time constant [s].
  double foothold_feedback_time = 1.0;
  /// (0..1] Downhill, the swing phase by which the foot's horizontal motion (Eq. 26's x) is
  /// complete; the rest of the swing only descends (gait/swing_trajectory.hpp; not in the paper,
  /// which has 1). In full where the terrain estimate falls away along the step by
  /// swing_stride_end_slope [rad] or more, not at all where it falls by less than half that
  /// (level ground and its estimate's noise: Eq. 26 exactly) or rises, linearly in between.
  /// With Eq. 26 a foot that met the ground early, still moving forward, skidded: down a 20 deg
  /// ramp ANYmal C's landing front feet slid 7 cm (up to 15) and 13 of 24 runs fell, 3 with 0.85
  /// (44 and 5 of 84 on seeds not tuned on; README, "The stride's end"). On every swing it cost
  /// ANYmal's clipped walk start with 3 ms of delay (3 -> 10 of 48 runs fell), hence downhill only.
  double swing_stride_end = 0.85;
  double swing_stride_end_slope = 0.17;  ///< [rad]
  /// [m] The step reflex (not in the paper; after HyQ's, Focchi et al. 2013): a swing foot held
  /// more than step_reflex_error [m] below its reference, and half that behind it along
  /// the step, on its way up (swing phase 0.05 to step_reflex_max_phase) met an obstacle, a riser or a block's side, that a blind foothold put
  /// in its path. It waits step_reflex_retract [m] behind where it stopped while it rises this
  /// much more over step_reflex_rise swing phases, then goes on to its foothold and lands that
  /// much higher (reaching below as usual); its contacts are ignored while it rises (it scrapes
  /// the obstacle). Once per swing. 0: off, the paper's swing.
  double step_reflex_height = 0.0;
  double step_reflex_error = 0.03;    ///< [m]
  double step_reflex_retract = 0.02;  ///< [m]
  double step_reflex_rise = 0.2;      ///< (0..1) swing phases
  double step_reflex_max_phase = 0.6;  ///< [0..1), with step_reflex_rise below 1
  double velocity_filter_time = 0.02;  ///< the odometry's low-pass time constant [s]
  /// The base velocity estimate fuses the IMU's accelerometer (the update() that takes it) with
  /// the odometry, a complementary filter of time constant velocity_fusion_time [s] in place of
  /// the odometry's low-pass (estimation/base_velocity.hpp). Ticks without an accelerometer
  /// reading (the update() without it, or a bad value) use the odometry alone.
  bool velocity_accelerometer = false;
  double velocity_fusion_time = 0.1;  ///< [s] the fused estimate's correction toward the odometry
  /// Feet whose odometry disagrees by more than this [m/s] are outliers (slipping, or not
  /// really down): the odometry takes the consensus (estimation/base_velocity.hpp).
  double velocity_consensus_gate = 0.3;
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
  /// The fraction of the estimated inclination the trunk's orientation reference follows (the
  /// swing frame and the friction cones take all of it). 1: parallel to the ground (Sec. 4.6).
  double terrain_orientation_fraction = 1.0;
  /// The friction margin (not in the paper): each stance foot's cone half-angle narrowed by
  /// friction_margin_gain x its surprise (estimation/terrain_plane.hpp: how far its ground
  /// departs from the terrain plane since its last stance, as an angle). Where the ground is
  /// not where the plane says (a ramp's toe, a block's edge), the cone's normal is not the
  /// ground's either (README, "Robustness": blind blocks 15 -> 3 of 240 runs fell). 0: off.
  double friction_margin_gain = 2.0;
  /// [rad] the largest margin (and never more than 0.9 atan(mu)).
  double friction_margin_max = 0.3;
  /// [m] the smallest horizontal run between two stances the surprise's height is divided by
  /// (a foot that stepped in place).
  double friction_margin_distance = 0.1;

  // --- The supervisor (controller/safety.hpp). A check that trips sends the controller to
  // Damping. The thresholds leave headroom over what 38 normal runs reached (README, "Safety").
  bool safety_supervisor = true;            ///< false: no checks (readings are still screened)
  double safety_max_tilt = 1.0;             ///< |roll| or |pitch| [rad] (normal runs: 0.22)
  double safety_min_height_fraction = 0.5;  ///< of nominal_height, standing (normal: 0.81)
  double safety_height_time = 0.02;         ///< ... for this long [s]
  double safety_no_contact_time = 0.25;     ///< no foot detected, standing [s] (normal: 0.016)
  /// Trip above (1 + margin) x the URDF's velocity limit (normal runs: 2.3 x in spikes; with
  /// 1.0 and 50 ms, a push that ANYmal recovers from tripped it).
  double safety_velocity_margin = 2.0;
  double safety_velocity_time = 0.1;        ///< ... for this long [s]
  double safety_position_margin = 0.3;      ///< trip beyond the URDF's limits by this [rad] (normal: 0.11)
  double safety_position_time = 0.05;       ///< ... for this long [s]
  double safety_saturation_time = 0.5;      ///< a torque at its effort limit this long [s] (normal: 0.2)
  double safety_qp_failure_time = 0.05;     ///< consecutive FAILED ticks [s]
  double safety_sensor_fault_time = 0.02;   ///< readings replaced (non-finite, absurd) this long [s]
  double safety_stale_time = 0.1;           ///< readings unchanged bit for bit this long [s]
  double damping_kd = 5.0;                  ///< Damping's joint damping [N m s/rad]: tau = -Kd dq
  /// Idle (before stand_up()) applies Damping's torques instead of none, as motor drivers
  /// that hold a lying robot: a light robot's legs otherwise splay flat under its weight before
  /// it is stood up (Solo-12). Off: the paper's robots start unpowered.
  bool idle_damping = false;
  double damping_torque_fraction = 0.3;     ///< Damping's torques within this fraction of the limits
  /// A safe mode is left (reset(), stand_up()) only upright (|roll|, |pitch| below this [rad]) ...
  double safety_upright_tilt = 0.5;
  double safety_still_speed = 0.5;  ///< ... or lying still: every joint and the gyro below [rad/s]
  double safety_still_time = 0.5;   ///< ... for this long [s]

  /// Throws InvalidParameterError naming the field, its domain and the value, for a model of
  /// n joints and n_feet feet.
  void validate(int n_joints, int n_feet) const;
  /// Throws InvalidParameterError where the forces cannot work on a robot of this weight [N]:
  /// the contact threshold, and min_normal_force x n_feet, must be below it.
  void validate_for_weight(double weight, int n_feet) const;
  /// A checked copy with the defaults filled in (an empty nominal posture: the zero posture).
  LocomotionParameters prepared(int n_joints, int n_feet) const;
};

/// The standard tasks' gains and references from the parameters: stance postural gains and the
/// nominal posture, the trunk's orientation gains, the joint acceleration bound (Table 2,
/// Sec. 5). What a whole-body controller without the walking pattern generator uses.
void configure_tasks(StandardTasks& tasks, const LocomotionParameters& p);

/// Commands, changeable at any tick.
struct LocomotionCommand {
  Eigen::Vector3d twist = Eigen::Vector3d::Zero();  ///< forward, lateral [m/s], yaw rate [rad/s], in H
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();    ///< base roll, pitch, yaw offsets [rad]
  double height = -1.0;      ///< base height [m]; <= 0: the nominal height
  double step_height = -1.0; ///< [m]; < 0: the parameter's

  /// Throws NonFiniteError or InvalidParameterError against the parameters' limits.
  void validate(const LocomotionParameters& p) const;
};

}  // namespace legato
