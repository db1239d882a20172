#include "legato/controller/locomotion_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/core/math.hpp"
#include "legato/core/timing.hpp"
#include "legato/estimation/filters.hpp"

namespace legato {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<RobotModel> require_model(std::shared_ptr<RobotModel> model) {
  if (!model) throw ModelError("LocomotionController needs a robot model, got none");
  for (int i = 0; i < model->n_feet(); ++i) {
    if (model->leg_joints(i).size() != 3) {
      throw ModelError("the walking pattern generator needs legs of three joints; foot '" +
                       model->foot_names()[i] + "' is moved by " +
                       std::to_string(model->leg_joints(i).size()));
    }
  }
  return model;
}

}  // namespace

const char* to_string(LocomotionMode mode) {
  switch (mode) {
    case LocomotionMode::Idle: return "idle";
    case LocomotionMode::StandingUp: return "standing_up";
    case LocomotionMode::Standing: return "standing";
    case LocomotionMode::Walking: return "walking";
    case LocomotionMode::StandingDown: return "standing_down";
    case LocomotionMode::Down: return "down";
    case LocomotionMode::Damping: return "damping";
    case LocomotionMode::Passive: return "passive";
  }
  return "unknown";
}

LocomotionController::LocomotionController(std::shared_ptr<RobotModel> model,
                                           const LocomotionParameters& params,
                                           const std::vector<Gait>& gaits, const std::string& stack,
                                           const HqpSettings& settings, double friction,
                                           const S1Weights& s1_weights)
    : model_(require_model(std::move(model))),
      params_(params.prepared(model_->n_joints(), model_->n_feet())),
      gaits_(validated(gaits, model_->n_feet())),
      n_(model_->n_joints()),
      nf_(model_->n_feet()),
      stack_kind_(parse_stack_kind(stack)),
      contacts_(std::make_shared<ContactSet>(nf_)),
      tasks_(*model_),
      contact_estimator_(*model_),
      terrain_estimator_(nf_),
      velocity_estimator_(nf_),
      contact_flags_(nf_, false),
      scheduler_(nf_, gaits_.front()),
      triggers_(Eigen::VectorXi::Zero(nf_)),
      legs_(nf_),
      swing_(SwingPlanner::hips(*model_), SwingPlanner::virtual_footholds(*model_, params_.nominal_posture,
                                                                              params_.center_footholds_on_com)),
      clik_(*model_, params_.nominal_posture),
      foot_ref_(Matrix3X::Zero(3, nf_)),
      foot_vel_ref_(Matrix3X::Zero(3, nf_)),
      blend_from_(params_.nominal_posture),
      blend_to_(params_.nominal_posture),
      rest_(params_.rest_posture.size() ? params_.rest_posture : params_.nominal_posture),
      screen_(*model_, params_.nominal_posture),
      supervisor_(*model_),
      q_(Vector::Zero(n_)),
      dq_(Vector::Zero(n_)),
      tau_meas_(Vector::Zero(n_)),
      tau_(Vector::Zero(n_)),
      tau_limit_(model_->joint_torque_limit()),
      kp_(Vector::Constant(n_, params_.stance_kp)),
      kd_(Vector::Constant(n_, params_.stance_kd)) {
  params_.validate_for_weight(model_->total_mass() * model_->gravity(), nf_);
  const double fmax = params_.max_normal_force;
  for (int i = 0; i < nf_; ++i) {
    contacts_->set_friction(i, friction);
    contacts_->set_force_bounds(i, Eigen::Vector3d(-fmax, -fmax, params_.min_normal_force),
                                Eigen::Vector3d::Constant(fmax));
  }
  apply_task_parameters();
  Stack s = tasks_.stack(stack_kind_, s1_weights);
  if (params_.torque_limits || std::isfinite(params_.torque_limits_speed) || params_.torque_limits_saturation > 0.0) {
    torque_limits_ = std::make_shared<TorqueLimitsConstraint>(*model_);
    if (!params_.torque_limits) torque_limits_->set_enabled(false);  // engaged by speed or saturation only
    released_ = !params_.torque_limits;
    s = s << torque_limits_;
  }
  wbc_ = std::make_unique<WholeBodyController>(model_, contacts_, s, settings);
  for (int j = 0; j < n_; ++j) {
    if (!(tau_limit_(j) > 0.0) || !std::isfinite(tau_limit_(j))) tau_limit_(j) = kInf;  // no limit
  }
  for (int i = 0; i < nf_; ++i) hip_radius_ = std::max(hip_radius_, swing_.hips().col(i).head<2>().norm());
  shaper_.set_height(params_.nominal_height);
  log_size_ = static_cast<int>(log_fields().size());
}

void LocomotionController::apply_task_parameters() { configure_tasks(tasks_, params_); }

void LocomotionController::set_parameters(const LocomotionParameters& params) {
  const LocomotionParameters p = params.prepared(n_, nf_);
  auto fixed = [&](bool same, const char* name) {
    if (!same) {
      throw InvalidParameterError(std::string("LocomotionParameters.") + name +
                                  " is fixed when the controller is built; make a new controller to change it");
    }
  };
  fixed(p.dt == params_.dt, "dt");
  fixed(p.nominal_posture == params_.nominal_posture, "nominal_posture");
  fixed(p.rest_posture.size() == params_.rest_posture.size() &&
            (p.rest_posture.size() == 0 || p.rest_posture == params_.rest_posture),
        "rest_posture");
  fixed(p.torque_limits == params_.torque_limits, "torque_limits");
  fixed(std::isfinite(p.torque_limits_speed) == std::isfinite(params_.torque_limits_speed),
        "torque_limits_speed (finite or infinite)");
  fixed((p.torque_limits_saturation > 0.0) == (params_.torque_limits_saturation > 0.0),
        "torque_limits_saturation (zero or not)");
  fixed(p.center_footholds_on_com == params_.center_footholds_on_com, "center_footholds_on_com");
  params_ = p;
  apply_task_parameters();
}

// ------------------------------------------------------------------ commands

void LocomotionController::set_command(const LocomotionCommand& c) {
  c.validate(params_);
  command_ = c;
}

void LocomotionController::enter(LocomotionMode mode) {
  mode_ = mode;
  mode_time_ = 0.0;
  if (mode == LocomotionMode::StandingUp || mode == LocomotionMode::StandingDown) capture_start_ = true;
  if (mode == LocomotionMode::StandingUp) {
    velocity_estimator_.reset();
    terrain_estimator_.forget_footholds();
  }
  if (mode == LocomotionMode::Walking) velocity_error_mean_.setZero();
  // A stand-up (and, with torque_limits_walk_start, a walk start) starts with the saturation's
  // limits engaged, until the output has been quiet for torque_limits_saturation_hold: a load
  // unknown to the controller saturates the stand-up from its first ticks, and engaging the
  // limits halfway up fell (ANYmal C, +75 %); with actuation delay the first clipped strides
  // grow a roll oscillation before the saturation filter has risen.
  const bool engage = mode == LocomotionMode::StandingUp ||
                      (mode == LocomotionMode::Walking && params_.torque_limits_walk_start);
  if (engage && params_.torque_limits_saturation > 0.0) {
    saturation_limited_ = true;
    saturation_quiet_ = 0.0;
  }
}

void LocomotionController::stand_up() {
  if (in_safe_mode()) {
    require_leavable("stand_up()");
    safety_reason_ = SafetyReason::None;
  } else if (!(mode_ == LocomotionMode::Idle || mode_ == LocomotionMode::Down ||
               mode_ == LocomotionMode::StandingDown)) {
    return;
  }
  stand_down_requested_ = false;
  enter(LocomotionMode::StandingUp);
}

void LocomotionController::stand_down() {
  walk_requested_ = false;
  if (mode_ == LocomotionMode::Standing || mode_ == LocomotionMode::StandingUp) {
    enter(LocomotionMode::StandingDown);
  } else if (mode_ == LocomotionMode::Walking) {
    stand_down_requested_ = true;  // swings finish, Standing, then down
  }
}

void LocomotionController::start_walking() { walk_requested_ = true; }
void LocomotionController::stop_walking() { walk_requested_ = false; }

void LocomotionController::set_gait(const std::string& name) {
  for (const auto& g : gaits_) {
    if (g.name == name) {
      if (scheduler_.running() && name == scheduler_.gait().name) {
        // The gait it runs: nothing changes, and a change to another one still pending is
        // cancelled. Set again as a change, the same gait reset the scheduler's first-cycle rule,
        // under which a leg not ready for its trigger skips it: a command stream that names the
        // gait with every twist stopped HyQ's trot with all four feet down for half a cycle.
        scheduler_.cancel_gait_change();
        return;
      }
      scheduler_.set_gait(g);
      return;
    }
  }
  throw UnknownNameError("unknown gait '" + name + "'; gaits are: " +
                         detail::join_names(gaits_, [](const Gait& g) { return g.name; }));
}

int LocomotionController::gait_index() const {
  const std::string& name = scheduler_.gait().name;
  for (size_t i = 0; i < gaits_.size(); ++i) {
    if (gaits_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void LocomotionController::set_gait_timing(double cycle_time, double duty_factor) {
  scheduler_.set_timing(cycle_time, duty_factor);
}

// ------------------------------------------------------------------ the tick (Fig. 3)

const Vector& LocomotionController::update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                           const Eigen::Ref<const Eigen::Vector3d>& gyro,
                                           const Eigen::Ref<const Eigen::Vector3d>& accelerometer,
                                           const Eigen::Ref<const Vector>& q,
                                           const Eigen::Ref<const Vector>& dq,
                                           const Eigen::Ref<const Vector>& tau_measured) {
  accel_valid_ = accelerometer.allFinite() && accelerometer.norm() <= kMaxSpecificForce;
  if (accel_valid_) {
    accel_ = accelerometer;
  } else {
    ++accel_rejected_;
  }
  return tick(quat, gyro, q, dq, tau_measured);
}

const Vector& LocomotionController::update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                           const Eigen::Ref<const Eigen::Vector3d>& gyro,
                                           const Eigen::Ref<const Vector>& q,
                                           const Eigen::Ref<const Vector>& dq,
                                           const Eigen::Ref<const Vector>& tau_measured) {
  accel_valid_ = false;
  return tick(quat, gyro, q, dq, tau_measured);
}

const Vector& LocomotionController::tick(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                         const Eigen::Ref<const Eigen::Vector3d>& gyro,
                                         const Eigen::Ref<const Vector>& q,
                                         const Eigen::Ref<const Vector>& dq,
                                         const Eigen::Ref<const Vector>& tau_measured) {
  const auto t0 = Clock::now();
  read_sensors(quat, gyro, q, dq, tau_measured);  // and the model update (Pinocchio)
  const auto t_model = Clock::now();
  timings_.model_us = us_between(t0, t_model);
  estimate();
  switch (mode_) {
    case LocomotionMode::Idle:
    case LocomotionMode::Damping:
    case LocomotionMode::Passive:
      clik_.hold(q_);
      yaw_initialized_ = false;
      if (mode_ == LocomotionMode::Idle && !params_.idle_damping) {
        tau_.setZero();
      } else {
        safe_torques();
      }
      supervise();  // the timers only: nothing trips outside the active modes
      timings_.wpg_us = us_since(t_model);
      timings_.wbc_us = 0.0;
      timings_.total_us = us_since(t0);
      return tau_;
    case LocomotionMode::StandingUp:
    case LocomotionMode::StandingDown: blend_posture(); break;
    case LocomotionMode::Standing:
    case LocomotionMode::Walking: locomote(); break;
    case LocomotionMode::Down: clik_.hold(blend_to_); break;
  }
  set_task_references();
  const auto t1 = Clock::now();
  timings_.wpg_us = us_between(t_model, t1);
  apply_torques();
  supervise();
  timings_.wbc_us = us_since(t1);
  timings_.total_us = us_since(t0);
  return tau_;
}

void LocomotionController::read_sensors(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                        const Eigen::Ref<const Eigen::Vector3d>& gyro,
                                        const Eigen::Ref<const Vector>& q,
                                        const Eigen::Ref<const Vector>& dq,
                                        const Eigen::Ref<const Vector>& tau_measured) {
  // Sizes are the caller's error; values never are: the screen replaces a bad one.
  detail::check_size(q, n_, "q");
  detail::check_size(dq, n_, "dq");
  detail::check_size(tau_measured, n_, "tau_measured");
  screen_.screen(quat, gyro, q, dq, tau_measured, params_.dt);
  model_->update_unchecked(screen_.quat(), screen_.gyro(), screen_.q(), screen_.dq());
  q_ = screen_.q();
  dq_ = screen_.dq();
  tau_meas_ = screen_.tau();
  time_ += params_.dt;
  mode_time_ += params_.dt;
  legs_.advance_clocks(params_.dt);
}

void LocomotionController::estimate() {
  const ContactEstimator::Parameters cp{params_.contact_threshold,
                                        params_.contact_estimator_acceleration,
                                        params_.acceleration_filter_time};
  contact_estimator_.update(*model_, *contacts_, tau_meas_, params_.dt, cp);  // Eq. 18
  for (int i = 0; i < nf_; ++i) {
    // A swing foot rising in a step reflex scrapes the obstacle: not a touch-down.
    const bool rising = legs_[i].phase == LegPhase::Swing && swing_.reflex_rising(i, legs_[i].s);
    legs_.set_contact(i, contact_estimator_.contact(i) && !rising, params_.dt);
  }
  height_estimator_.update(*model_, legs_.stance_flags(), params_.height_estimate_rate, params_.dt);
  for (int i = 0; i < nf_; ++i) contact_flags_[i] = legs_[i].contact;
  if (params_.velocity_accelerometer && accel_valid_) {
    velocity_estimator_.update_fused(*model_, legs_.stance_flags(), contact_flags_, accel_,
                                     Eigen::Vector3d(0.0, 0.0, -model_->gravity()), params_.dt,
                                     params_.velocity_fusion_time, params_.velocity_consensus_gate);
  } else {
    velocity_estimator_.update(*model_, legs_.stance_flags(), contact_flags_, params_.dt,
                               params_.velocity_filter_time, params_.velocity_consensus_gate);
  }
  if (mode_ == LocomotionMode::Standing || mode_ == LocomotionMode::Walking) {
    terrain_estimator_.update(*model_, legs_.stance_flags(), params_.terrain_estimation, params_.dt,
                              params_.terrain_filter_time, params_.terrain_max_inclination);
    if (params_.friction_margin_gain > 0.0) {
      terrain_estimator_.update_surprise(*model_, legs_.stance_flags(), velocity_estimator_.raw_world(),
                                         terrain_roll_pitch(), params_.friction_margin_distance, params_.dt);
    } else {
      terrain_estimator_.forget_footholds();  // no stale positions when the margin is turned on again
    }
  }
}

void LocomotionController::blend_posture() {
  const bool up = mode_ == LocomotionMode::StandingUp;
  if (capture_start_) {
    blend_from_ = q_;
    // Down to the profile's rest posture, or to the posture the robot stood up from.
    if (up && params_.rest_posture.size() == 0) rest_ = q_;
    blend_to_ = up ? params_.nominal_posture : rest_;
    capture_start_ = false;
    mode_time_ = 0.0;
  }
  const double T = up ? params_.stand_up_time : params_.stand_down_time;
  const double tt = std::clamp(mode_time_ / T, 0.0, 1.0);
  const double ds = (mode_time_ < T) ? 6.0 * tt * (1.0 - tt) / T : 0.0;  // d smoothstep / dt
  clik_.blend(blend_from_, blend_to_, smoothstep(mode_time_ / T), ds);
  legs_.hold_stance();
  clik_.feet_of_references(*model_, foot_ref_);  // for logs and plots
  foot_vel_ref_.setZero();
  if (mode_time_ >= T) {
    enter(up ? LocomotionMode::Standing : LocomotionMode::Down);
    shaper_.set_height(height_estimator_.estimate());
    height_estimator_.sync();
  }
}

void LocomotionController::locomote() {
  const double target_h = command_.height > 0.0 ? command_.height : params_.nominal_height;
  shaper_.shape_height(target_h, params_);
  if (mode_ == LocomotionMode::Standing && walk_requested_) enter(LocomotionMode::Walking);
  // The twist follows the command within acceleration limits (a step command from standstill
  // otherwise asks the first stride for the full speed) and the legs' reach.
  const bool walking = mode_ == LocomotionMode::Walking;
  shaper_.shape_twist(walking && walk_requested_ ? command_.twist : Eigen::Vector3d::Zero(),
                      scheduler_.nominal_gait(), hip_radius_, params_);
  twist_speed_ = twist_speed(shaper_.twist(), hip_radius_);
  scheduler_.set_speed(twist_speed_);
  if (walking) {
    step_gait();
    plan_swings();
    if (!scheduler_.running() && legs_.all_in_stance()) enter(LocomotionMode::Standing);
  }
  if (mode_ == LocomotionMode::Standing && stand_down_requested_) {
    stand_down_requested_ = false;
    enter(LocomotionMode::StandingDown);
  }
  const double dh = std::clamp(shaper_.height() - height_estimator_.filtered(),
                               -params_.max_height_correction, params_.max_height_correction);
  const Eigen::Vector3d twist = mode_ == LocomotionMode::Walking ? shaper_.twist() : Eigen::Vector3d::Zero();
  clik_.step(*model_, legs_, twist, dh, params_.clik_gain, params_.dt, foot_ref_, foot_vel_ref_,
             SwingJointRange{params_.swing_joint_margin, params_.swing_joint_braking, params_.swing_height_weight});
}

void LocomotionController::step_gait() {
  const double f_sw = scheduler_.gait().swing_frequency();  // of the gait before this step
  if (walk_requested_ && !scheduler_.running()) scheduler_.start();
  if (!walk_requested_ && scheduler_.running()) scheduler_.stop();
  scheduler_.step(params_.dt, triggers_);
  // A lift-off leaves at least the support the gait's schedule keeps (a crawl: three legs), and
  // never fewer than min_stance_legs.
  const int support = std::max(params_.min_stance_legs, nf_ - scheduler_.gait().max_concurrent_swings());
  const LegTransitionRules rules{params_.haptic_enable_phase, params_.contact_confirm_time,
                                 params_.touchdown_timeout_phase,
                                 params_.liftoff_min_stance_fraction, support,
                                 params_.liftoff_support_wait,
                                 params_.liftoff_keep_pairs ? &scheduler_.gait().liftoff_phase : nullptr,
                                 params_.liftoff_queue_in_swing};
  // In a new gait's first cycle, a leg not ready for its trigger waits for its next turn: queued,
  // it would lift out of the new gait's order (after a trot, a crawl's two left legs in a row).
  const bool queue = scheduler_.cycles_since_change() > 0;
  legs_.step(params_.dt, f_sw, scheduler_.gait().stance_time(), triggers_, scheduler_.running(), rules, *this,
             queue);
}

void LocomotionController::on_touchdown(int leg, bool) {
  clik_.touchdown(*model_, leg, legs_, q_, params_.carry_stance_lag, params_.max_stance_lag);
}

void LocomotionController::on_liftoff(int leg) {
  swing_.start_swing(leg, model_->foot_position_world(leg));
  clik_.hold_leg(*model_, leg, q_);
}

void LocomotionController::plan_swings() {
  SwingPlanner::Parameters sp;
  sp.step_height = command_.step_height >= 0.0 ? command_.step_height : params_.step_height;
  sp.reach_depth = params_.reach_depth;
  sp.heading_rate_filter_time = params_.heading_rate_filter_time;
  sp.terrain_roll_pitch = terrain_roll_pitch();
  sp.stride_end = params_.swing_stride_end;
  sp.stride_end_slope = params_.swing_stride_end_slope;
  sp.reflex_lift = params_.step_reflex_height;
  sp.reflex_error = params_.step_reflex_error;
  sp.reflex_retract = params_.step_reflex_retract;
  sp.reflex_rise = params_.step_reflex_rise;
  sp.reflex_max_phase = params_.step_reflex_max_phase;
  // Raibert's heuristic on the odometry: step ahead of the base by how much faster it moves
  // than commanded, so that a push is caught by the next footholds. Only the error's change is
  // fed back (minus its mean over foothold_feedback_time): a lasting lag (uphill, a slow trot)
  // would otherwise pull every foothold back, and the trot fell on 15-degree slopes.
  const Eigen::Vector3d v_h = model_->rotation_horizontal_to_world().transpose() * velocity_estimator_.velocity_world();
  const Eigen::Vector2d error = v_h.head<2>() - shaper_.twist().head<2>();
  velocity_error_ = error.norm();
  low_pass(velocity_error_mean_, error, params_.dt, params_.foothold_feedback_time);
  if (params_.foothold_feedback_gain > 0.0) {
    Eigen::Vector2d fb = params_.foothold_feedback_gain * (error - velocity_error_mean_);
    clamp_norm(fb, params_.foothold_feedback_max);
    sp.foothold_feedback = fb;
  }
  swing_.plan(*model_, legs_, shaper_.twist(), scheduler_.gait().swing_frequency(), params_.dt, sp,
              foot_ref_, foot_vel_ref_);
}

void LocomotionController::set_task_references() {
  // The friction cones (Eq. 10) about the terrain's normal: the estimated (or given) roll and
  // pitch of the terrain, in H. On a slope a cone about the vertical lets the feet slip uphill.
  const Eigen::Vector2d terrain_rp = terrain_roll_pitch();
  const Eigen::Vector3d normal =
      model_->rotation_horizontal_to_world() * rotation_from_rpy(terrain_rp.x(), terrain_rp.y(), 0.0).col(2);
  // Phase-scheduled postural gains (Sec. 5); swing legs as joint impedances (Appendix A).
  for (int i = 0; i < nf_; ++i) {
    contacts_->set_normal(i, normal);
    // The friction margin: a cone narrowed by the foot's surprise (the normal is known less well).
    if (params_.friction_margin_gain > 0.0) {
      const double cone = contacts_->parameters(i).cone_half_angle;
      const double margin = std::min(params_.friction_margin_gain * terrain_estimator_.surprise(i),
                                     std::min(params_.friction_margin_max, 0.9 * cone));
      contacts_->set_friction_margin(i, margin);
    } else if (margins_set_) {
      contacts_->set_friction_margin(i, 0.0);  // turned off: the paper's cones
    }
    const LegState& l = legs_[i];
    const bool swing = l.phase == LegPhase::Swing;
    const auto& leg = model_->leg_joints(i);
    for (int k = 0; k < 3; ++k) {
      kp_(leg[k]) = swing ? params_.swing_kp : params_.stance_kp;
      kd_(leg[k]) = swing ? params_.swing_kd(k) : params_.stance_kd;
    }
    tasks_.posture->set_leg_gain_mode(i, swing && params_.swing_impedance ? PosturalGainMode::Impedance
                                                                          : PosturalGainMode::Acceleration);
    contacts_->set_stance(i, !swing);
    // Smooth loading after touch-down (Sec. 4.2): the normal force limit ramps up from the
    // contact threshold to the stance bound.
    if (!swing && params_.load_time > 0.0 && l.since_touchdown < params_.load_time) {
      const double f0 = params_.contact_threshold, f1 = contacts_->parameters(i).force_max.z();
      contacts_->set_normal_force_limit(i, f0 + (f1 - f0) * (l.since_touchdown / params_.load_time));
    } else {
      contacts_->set_normal_force_limit(i, kInf);
    }
  }
  margins_set_ = params_.friction_margin_gain > 0.0;
  tasks_.posture->set_gains(kp_, kd_);
  tasks_.posture->set_reference(clik_.q_ref(), clik_.dq_ref());

  // Trunk orientation: commanded roll and pitch, the yaw integrated from the yaw-rate command
  // and kept within a window of the measured yaw (no wind-up when the robot cannot follow).
  const double yaw = model_->base_yaw();
  const double yaw_rate = mode_ == LocomotionMode::Walking ? shaper_.twist().z() : 0.0;
  if (!yaw_initialized_) {
    yaw_ref_ = yaw;
    yaw_initialized_ = true;
  }
  yaw_ref_ = wrap_angle(yaw_ref_ + yaw_rate * params_.dt);
  const double e = wrap_angle(yaw_ref_ - yaw);
  const double w = params_.yaw_tracking_window;
  if (e > w) yaw_ref_ = wrap_angle(yaw + w);
  if (e < -w) yaw_ref_ = wrap_angle(yaw - w);
  shaper_.shape_orientation(command_.rpy, params_);
  const Eigen::Vector3d& offset = shaper_.rpy_offset();
  const Eigen::Vector2d& terrain = terrain_estimator_.roll_pitch();
  const double k_terrain = params_.terrain_orientation_fraction;
  rpy_ref_ << offset.x() + k_terrain * terrain.x(), offset.y() + k_terrain * terrain.y(), wrap_angle(yaw_ref_ + offset.z());
  tasks_.orientation->set_reference(quaternion_from_rpy(rpy_ref_.x(), rpy_ref_.y(), rpy_ref_.z()).coeffs(),
                                    OrientationFrame::World, Eigen::Vector3d(0.0, 0.0, yaw_rate),
                                    Eigen::Vector3d::Zero());
}

void LocomotionController::apply_torques() {
  if (torque_limits_) {
    const bool walking = mode_ == LocomotionMode::Walking;
    if (params_.torque_limits_release_error > 0.0) {
      const bool large = walking && velocity_error_ > params_.torque_limits_release_error;
      release_error_time_ = large ? release_error_time_ + params_.dt : 0.0;
      if (large && release_error_time_ >= params_.torque_limits_release_confirm_time - 1e-9) {
        release_left_ = params_.torque_limits_release_time;
      } else {
        release_left_ = std::max(0.0, release_left_ - params_.dt);
      }
    }
    if (walking && twist_speed_ >= params_.torque_limits_speed) {
      speed_limited_ = true;
    } else if (!walking || twist_speed_ < 0.9 * params_.torque_limits_speed) {
      speed_limited_ = false;
    }
    const double s_on = params_.torque_limits_saturation;
    if (s_on > 0.0) {  // in every mode with a QP (a load saturates a stand-up too)
      saturation_quiet_ = saturation_ >= 0.5 * s_on ? 0.0 : saturation_quiet_ + params_.dt;
      if (saturation_ >= s_on) {
        saturation_limited_ = true;
      } else if (saturation_quiet_ >= params_.torque_limits_saturation_hold) {
        saturation_limited_ = false;
      }
    }
    const bool pushed = walking && release_left_ > 0.0;
    const bool release = !(params_.torque_limits || speed_limited_ || saturation_limited_) || pushed;
    if (release != released_) {
      torque_limits_->set_enabled(!release);
      released_ = release;
    }
    if (pushed) ++released_ticks_;
  }
  wbc_->compute();  // its torques are within the effort limits; a failed tick repeats the last good
  const Vector& tau = wbc_->torques();
  if (tau.allFinite()) tau_ = tau;  // (always, by construction; the guard costs nothing)
  if (wbc_->clip_excess() > 0.0) ++saturated_;
  // At a limit: clipped (limits released) or held there by the QP (engaged) alike.
  const bool at_limit = (tau_.array().abs() >= 0.99 * tau_limit_.array()).any();
  saturation_ += params_.dt / params_.torque_limits_saturation_time * ((at_limit ? 1.0 : 0.0) - saturation_);
}

}  // namespace legato
