#include "legato/locomotion.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "legato/checks.hpp"
#include "legato/errors.hpp"

namespace legato {

namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

double rate_limit(double current, double target, double max_step) {
  return current + clamp(target - current, -max_step, max_step);
}

double us_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

/// Joint velocities of a 3-joint leg for a foot velocity: damped least squares, well defined at
/// the straight-knee singularity.
Eigen::Vector3d damped_leg_solve(const Eigen::Matrix3d& J, const Eigen::Vector3d& foot_velocity) {
  const Eigen::Matrix3d A = J * J.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
  return J.transpose() * A.llt().solve(foot_velocity);
}

Eigen::Vector4d rpy_to_quat_xyzw(double roll, double pitch, double yaw) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
}
}  // namespace

const char* to_string(LegPhase phase) { return phase == LegPhase::Stance ? "stance" : "swing"; }

const char* to_string(LocomotionMode mode) {
  switch (mode) {
    case LocomotionMode::Idle: return "idle";
    case LocomotionMode::StandingUp: return "standing_up";
    case LocomotionMode::Standing: return "standing";
    case LocomotionMode::Walking: return "walking";
    case LocomotionMode::StandingDown: return "standing_down";
    case LocomotionMode::Down: return "down";
  }
  return "unknown";
}

static void check_parameters(const LocomotionParameters& p, int n) {
  detail::check_positive(p.dt, "LocomotionParameters.dt");
  detail::check_positive(p.contact_threshold, "LocomotionParameters.contact_threshold");
  detail::check_positive(p.clik_gain, "LocomotionParameters.clik_gain");
  detail::check_positive(p.stand_up_time, "LocomotionParameters.stand_up_time");
  detail::check_positive(p.stand_down_time, "LocomotionParameters.stand_down_time");
  detail::check_positive(p.nominal_height, "LocomotionParameters.nominal_height");
  detail::check_positive(p.height_rate, "LocomotionParameters.height_rate");
  detail::check_positive(p.height_estimate_rate, "LocomotionParameters.height_estimate_rate");
  detail::check_positive(p.max_stride, "LocomotionParameters.max_stride");
  detail::check_positive(p.max_height_correction, "LocomotionParameters.max_height_correction");
  detail::check_positive(p.linear_acceleration_limit, "LocomotionParameters.linear_acceleration_limit");
  detail::check_positive(p.yaw_acceleration_limit, "LocomotionParameters.yaw_acceleration_limit");
  detail::check_positive(p.orientation_rate, "LocomotionParameters.orientation_rate");
  detail::check_positive(p.stance_kp, "LocomotionParameters.stance_kp");
  detail::check_positive(p.stance_kd, "LocomotionParameters.stance_kd");
  detail::check_positive(p.swing_kp, "LocomotionParameters.swing_kp");
  detail::check_positive(p.orientation_kp, "LocomotionParameters.orientation_kp");
  detail::check_positive(p.orientation_kd, "LocomotionParameters.orientation_kd");
  detail::check_positive(p.joint_acceleration_limit, "LocomotionParameters.joint_acceleration_limit");
  for (int k = 0; k < 3; ++k) detail::check_positive(p.swing_kd(k), "LocomotionParameters.swing_kd");
  if (!(p.step_height >= 0.0)) {
    throw InvalidParameterError("LocomotionParameters.step_height must be >= 0 m, got " +
                                std::to_string(p.step_height));
  }
  if (!(p.reach_depth >= 0.0)) {
    throw InvalidParameterError("LocomotionParameters.reach_depth must be >= 0 m, got " +
                                std::to_string(p.reach_depth));
  }
  if (!(p.touchdown_timeout_phase >= 0.0)) {
    throw InvalidParameterError("LocomotionParameters.touchdown_timeout_phase must be >= 0, got " +
                                std::to_string(p.touchdown_timeout_phase));
  }
  if (!(p.haptic_enable_phase >= 0.0 && p.haptic_enable_phase <= 1.0)) {
    throw InvalidParameterError("LocomotionParameters.haptic_enable_phase must be in [0, 1], got " +
                                std::to_string(p.haptic_enable_phase));
  }
  if (!(p.load_time >= 0.0)) {
    throw InvalidParameterError("LocomotionParameters.load_time must be >= 0 s, got " +
                                std::to_string(p.load_time));
  }
  if (p.nominal_posture.size() != 0) detail::check_vector(p.nominal_posture, n, "LocomotionParameters.nominal_posture");
  if (p.rest_posture.size() != 0) detail::check_vector(p.rest_posture, n, "LocomotionParameters.rest_posture");
  detail::check_finite(p.terrain_rpy, "LocomotionParameters.terrain_rpy");
}

static Stack make_stack(const StandardTasks& tasks, const std::string& stack, double wc, double wo,
                        const std::shared_ptr<TorqueLimitsConstraint>& torque_limits) {
  Stack s;
  if (stack == "S1" || stack == "s1") {
    s = tasks.s1(wc, wo, 1.0);
  } else if (stack == "S3" || stack == "s3") {
    s = tasks.s3();
  } else {
    throw UnknownNameError("stack must be 'S1' or 'S3', got '" + stack + "'");
  }
  if (torque_limits) s = s << torque_limits;
  return s;
}

LocomotionController::LocomotionController(std::shared_ptr<RobotModel> model,
                                           const LocomotionParameters& params,
                                           const std::vector<Gait>& gaits, const std::string& stack,
                                           const HqpSettings& settings, double friction, double wc,
                                           double wo)
    : model_(std::move(model)),
      params_(params),
      gaits_(gaits),
      scheduler_(model_ ? model_->n_feet() : 0, gaits.empty() ? Gait::trot() : gaits.front()),
      contacts_(std::make_shared<ContactSet>(model_->n_feet())),
      tasks_(*model_),
      n_(model_->n_joints()),
      nf_(model_->n_feet()) {
  if (!model_) throw ModelError("LocomotionController needs a robot model, got none");
  if (gaits_.empty()) throw InvalidParameterError("LocomotionController needs at least one gait, got none");
  for (size_t i = 0; i < gaits_.size(); ++i) {
    gaits_[i].validate(nf_);
    for (size_t j = 0; j < i; ++j) {
      if (gaits_[i].name == gaits_[j].name) {
        throw InvalidParameterError("gait names must be distinct; '" + gaits_[i].name + "' appears twice");
      }
    }
  }
  for (int i = 0; i < nf_; ++i) {
    if (model_->leg_joints(i).size() != 3) {
      throw ModelError("the walking pattern generator needs legs of three joints; foot '" +
                       model_->foot_names()[i] + "' is moved by " +
                       std::to_string(model_->leg_joints(i).size()));
    }
  }
  if (params_.nominal_posture.size() == 0) params_.nominal_posture = Vector::Zero(n_);
  check_parameters(params_, n_);
  for (int i = 0; i < nf_; ++i) contacts_->set_friction(i, friction);
  tasks_.orientation->set_gains(Eigen::Vector3d::Constant(params_.orientation_kp),
                                Eigen::Vector3d::Constant(params_.orientation_kd));
  tasks_.joint_acceleration = std::make_shared<JointAccelerationBounds>(*model_, params_.joint_acceleration_limit);
  if (params_.torque_limits) torque_limits_ = std::make_shared<TorqueLimitsConstraint>(*model_);
  wbc_ = std::make_unique<WholeBodyController>(model_, contacts_,
                                               make_stack(tasks_, stack, wc, wo, torque_limits_), settings);

  legs_.resize(nf_);
  plans_.resize(nf_);
  stance_flags_.assign(nf_, true);
  triggers_ = Eigen::VectorXi::Zero(nf_);
  forces_est_ = Matrix3X::Zero(3, nf_);
  foot_ref_ = Matrix3X::Zero(3, nf_);
  foot_vel_ref_ = Matrix3X::Zero(3, nf_);
  ref_feet_base_ = Matrix3X::Zero(3, nf_);
  last_stance_feet_ = Matrix3X::Zero(3, nf_);
  ref_leg_jac_ = Matrix::Zero(3 * nf_, 3);
  q_ = dq_ = tau_meas_ = Vector::Zero(n_);
  q_ref_ = params_.nominal_posture;
  dq_ref_ = Vector::Zero(n_);
  ddq_ref_ = Vector::Zero(n_);
  dq_prev_ = Vector::Zero(n_);
  acc_filtered_ = Vector::Zero(model_->nv());
  q_blend_from_ = q_blend_to_ = params_.nominal_posture;
  rest_ = params_.rest_posture.size() ? params_.rest_posture : params_.nominal_posture;
  tau_ = Vector::Zero(n_);
  tau_limit_ = model_->joint_torque_limit();
  for (int j = 0; j < n_; ++j) {
    if (!(tau_limit_(j) > 0.0) || !std::isfinite(tau_limit_(j))) tau_limit_(j) = 1e9;
  }
  kp_ = Vector::Constant(n_, params_.stance_kp);
  kd_ = Vector::Constant(n_, params_.stance_kd);

  // Virtual footholds (Fig. 6): the feet of the nominal posture in the base frame, which is H
  // when the trunk is level. Hips: the legs' first joints.
  model_->reference_kinematics(params_.nominal_posture, ref_feet_base_, ref_leg_jac_);
  virtual_footholds_ = ref_feet_base_;
  // Centred on the centre of mass of the nominal posture, not on the base frame's origin (HyQ's
  // is 3 cm ahead of it): with no CoM planning, a support polygon centred on the CoM is what
  // keeps a three-legged crawl from falling towards the heavier end. A constant of the model.
  const Eigen::Vector3d com = model_->com_base(params_.nominal_posture);
  if (params_.center_footholds_on_com) {
    for (int i = 0; i < nf_; ++i) virtual_footholds_.col(i).head<2>() += com.head<2>();
  }
  hips_ = Matrix3X::Zero(3, nf_);
  for (int i = 0; i < nf_; ++i) {
    hips_.col(i) = model_->hip_position_base(i);
    hip_radius_ = std::max(hip_radius_, hips_.col(i).head<2>().norm());
  }
  height_ref_ = params_.nominal_height;
}

double LocomotionController::blend(double t, double duration) const {
  const double s = clamp(t / duration, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);  // smoothstep: zero velocity at both ends
}

void LocomotionController::set_command(const LocomotionCommand& c) {
  detail::check_finite(c.twist, "LocomotionCommand.twist");
  detail::check_finite(c.rpy, "LocomotionCommand.rpy");
  if (!std::isfinite(c.height)) throw NonFiniteError("LocomotionCommand.height must be finite, got " + std::to_string(c.height));
  if (!std::isfinite(c.step_height)) {
    throw NonFiniteError("LocomotionCommand.step_height must be finite, got " + std::to_string(c.step_height));
  }
  if (std::abs(c.rpy.x()) > 0.6 || std::abs(c.rpy.y()) > 0.6) {
    throw InvalidParameterError("LocomotionCommand.rpy roll and pitch must be within +-0.6 rad, got (" +
                                std::to_string(c.rpy.x()) + ", " + std::to_string(c.rpy.y()) + ")");
  }
  if (c.step_height > 0.5) {
    throw InvalidParameterError("LocomotionCommand.step_height must be <= 0.5 m, got " + std::to_string(c.step_height));
  }
  command_ = c;
}

void LocomotionController::stand_up() {
  if (mode_ == LocomotionMode::Idle || mode_ == LocomotionMode::Down ||
      mode_ == LocomotionMode::StandingDown) {
    mode_ = LocomotionMode::StandingUp;
    stand_down_requested_ = false;
    mode_time_ = 0.0;
    capture_start_ = true;
  }
}

void LocomotionController::stand_down() {
  walk_requested_ = false;
  if (mode_ == LocomotionMode::Standing || mode_ == LocomotionMode::StandingUp) {
    mode_ = LocomotionMode::StandingDown;
    mode_time_ = 0.0;
    capture_start_ = true;
  } else if (mode_ == LocomotionMode::Walking) {
    stand_down_requested_ = true;  // swings finish, Standing, then down
  }
}

void LocomotionController::start_walking() { walk_requested_ = true; }
void LocomotionController::stop_walking() { walk_requested_ = false; }

void LocomotionController::set_gait(const std::string& name) {
  for (const auto& g : gaits_) {
    if (g.name == name) {
      scheduler_.set_gait(g);
      return;
    }
  }
  std::string known;
  for (const auto& g : gaits_) known += (known.empty() ? "" : ", ") + g.name;
  throw UnknownNameError("unknown gait '" + name + "'; gaits are: " + known);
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

void LocomotionController::copy_leg_measured(int leg) {
  for (int j : model_->leg_joints(leg)) {
    q_ref_(j) = q_(j);
    dq_ref_(j) = 0.0;
  }
}

void LocomotionController::liftoff(int leg) {
  Leg& l = legs_[leg];
  l.phase = LegPhase::Swing;
  l.s = 0.0;
  l.time_in_phase = 0.0;
  l.pending = false;
  l.origin = model_->foot_position_world(leg);
  l.heading = std::numeric_limits<double>::quiet_NaN();
  l.heading_rate = 0.0;
  copy_leg_measured(leg);
}

void LocomotionController::touchdown(int leg, bool timed_out) {
  Leg& l = legs_[leg];
  // The base's horizontal lag behind the stance legs' references (their mean foot reference
  // error), carried over to the landing leg: the support exchange keeps the stance reference's
  // memory instead of resetting it, so the mean speed follows the command. Relative only: no
  // base position is estimated.
  Eigen::Vector3d lag = Eigen::Vector3d::Zero();
  int n_stance = 0;
  if (params_.carry_stance_lag) {
    model_->reference_kinematics(q_ref_, ref_feet_base_, ref_leg_jac_);
    const Eigen::Matrix3d& R = model_->rotation_base_to_world();
    for (int i = 0; i < nf_; ++i) {
      if (i == leg || legs_[i].phase != LegPhase::Stance) continue;
      lag += R * ref_feet_base_.col(i) - model_->foot_position_world(i);
      ++n_stance;
    }
  }
  l.phase = LegPhase::Stance;
  l.time_in_phase = 0.0;
  l.since_touchdown = 0.0;
  ++touchdowns_;
  if (timed_out) ++late_touchdowns_;
  copy_leg_measured(leg);
  if (n_stance > 0) {
    lag /= n_stance;
    lag.z() = 0.0;
    const double norm = lag.norm();
    if (norm > 0.1) lag *= 0.1 / norm;
    const auto& joints = model_->leg_joints(leg);
    const auto J = model_->foot_jacobian(leg);
    Eigen::Matrix3d Jl;
    for (int k = 0; k < 3; ++k) Jl.col(k) = J.col(6 + joints[k]);
    const Eigen::Vector3d dq = damped_leg_solve(Jl, lag);
    for (int k = 0; k < 3; ++k) q_ref_(joints[k]) += dq(k);
  }
}

void LocomotionController::estimate() {
  // Measured accelerations for Eq. 18: first-order low-pass of the velocity differences.
  if (have_previous_) {
    const double a = params_.dt / (params_.dt + params_.acceleration_filter_time);
    const Eigen::Vector3d gyro = model_->v().segment<3>(3);
    acc_filtered_.segment<3>(3) += a * ((gyro - gyro_prev_) / params_.dt - acc_filtered_.segment<3>(3));
    acc_filtered_.tail(n_) += a * ((dq_ - dq_prev_) / params_.dt - acc_filtered_.tail(n_));
  }
  gyro_prev_ = model_->v().segment<3>(3);
  dq_prev_ = dq_;
  have_previous_ = true;

  const Eigen::Vector3d normal = contacts_->parameters(0).normal;
  for (int i = 0; i < nf_; ++i) {
    // Eq. 18, with the acceleration term of footnote 12 (filtered encoder and gyro
    // differences; the base's linear acceleration, unknown, is taken as zero): the light, fast
    // swing legs of a trot otherwise read tens of newtons of inertia as contact.
    forces_est_.col(i) = params_.contact_estimator_acceleration
                             ? estimate_contact_force(*model_, i, tau_meas_, acc_filtered_)
                             : estimate_contact_force(*model_, i, tau_meas_);
    legs_[i].contact = forces_est_.col(i).dot(normal) > params_.contact_threshold;
    stance_flags_[i] = legs_[i].phase == LegPhase::Stance;
  }
  const double h = estimate_base_height(*model_, stance_flags_);  // Eq. 16, 17
  if (std::isfinite(h)) {
    height_est_ = h;
    // The control uses it rate-limited: on uneven ground the mean over the stance feet jumps at
    // every support exchange, and Eq. 31 would turn each jump into a push (HyQ bounced on blocks).
    if (!height_filter_init_) {
      height_filtered_ = h;
      height_filter_init_ = true;
    }
    // Rate-limited, not low-passed: a lag inside Eq. 31's loop (an integrator at P = 10 1/s)
    // made ANYmal's height oscillate; a rate limit spreads the jumps and leaves slow changes alone.
    height_filtered_ = rate_limit(height_filtered_, h, params_.height_estimate_rate * params_.dt);
  }
  if (mode_ == LocomotionMode::Standing || mode_ == LocomotionMode::Walking) estimate_terrain();
}

void LocomotionController::estimate_terrain() {
  int n_stance = 0;
  for (int i = 0; i < nf_; ++i) {
    if (legs_[i].phase == LegPhase::Stance) {
      last_stance_feet_.col(i) = model_->foot_position_world(i);
      ++n_stance;
    }
  }
  if (!params_.terrain_estimation || n_stance < 3) return;
  // Least-squares plane z = a x + b y + c through the feet, in H.
  const Eigen::Matrix3d& R_wh = model_->rotation_horizontal_to_world();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int i = 0; i < nf_; ++i) {
    const Eigen::Vector3d p = R_wh.transpose() * last_stance_feet_.col(i);
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    rhs += row * p.z();
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::Vector3d abc = ldlt.solve(rhs);
  if (!abc.allFinite()) return;
  // Rising ahead (a > 0) is nose up, a negative pitch; rising to the left (b > 0) a positive roll.
  const double lim = params_.terrain_max_inclination;
  const Eigen::Vector2d raw(clamp(std::atan(abc.y()), -lim, lim), clamp(-std::atan(abc.x()), -lim, lim));
  terrain_rp_ += (params_.dt / (params_.dt + params_.terrain_filter_time)) * (raw - terrain_rp_);
}

void LocomotionController::advance_legs() {
  const Gait& g = scheduler_.gait();
  const double f_sw = g.swing_frequency();
  if (walk_requested_ && !scheduler_.running()) scheduler_.start();
  if (!walk_requested_ && scheduler_.running()) scheduler_.stop();
  scheduler_.step(params_.dt, triggers_);
  for (int i = 0; i < nf_; ++i) {
    Leg& l = legs_[i];
    if (l.phase == LegPhase::Swing) {
      l.s += params_.dt * f_sw;
      // Fig. 5: Swing -> Stance on a detected contact, once the swing is past its first half.
      if (l.s >= params_.haptic_enable_phase && l.contact) {
        touchdown(i, false);
      } else if (l.s >= 1.0 + params_.touchdown_timeout_phase) {
        touchdown(i, true);
      }
    } else {
      if (triggers_(i)) l.pending = true;
    }
  }
  // Fig. 5: Stance -> Swing on the scheduler's trigger, once the leg has stood for (at least
  // half of) its stance time: a late touch-down delays the lift-off instead of skipping it. Legs
  // triggered together lift together, and only if enough legs stay on the ground.
  int stance = 0, ready = 0;
  for (int i = 0; i < nf_; ++i) {
    const Leg& l = legs_[i];
    if (l.phase != LegPhase::Stance) continue;
    ++stance;
    if (l.pending && scheduler_.running() && l.time_in_phase >= 0.5 * g.stance_time()) ++ready;
  }
  if (ready > 0 && stance - ready >= params_.min_stance_legs) {
    for (int i = 0; i < nf_; ++i) {
      const Leg& l = legs_[i];
      if (l.phase == LegPhase::Stance && l.pending && l.time_in_phase >= 0.5 * g.stance_time()) liftoff(i);
    }
  }
  if (!scheduler_.running()) {
    for (auto& l : legs_) l.pending = false;
  }
}

void LocomotionController::plan_swings() {
  const Gait& g = scheduler_.gait();
  const double f_sw = g.swing_frequency();
  const double hs = command_.step_height >= 0.0 ? command_.step_height : params_.step_height;
  const Eigen::Matrix3d& R_wh = model_->rotation_horizontal_to_world();
  const double yaw = model_->base_yaw();
  const Eigen::Vector2d v(twist_.x(), twist_.y());
  for (int i = 0; i < nf_; ++i) {
    Leg& l = legs_[i];
    if (l.phase != LegPhase::Swing) continue;
    const Eigen::Vector3d origin_h = R_wh.transpose() * l.origin;
    // Eq. 19 to 25, re-planned every tick from the current command and base yaw.
    FootholdPlan& p = plans_[i];
    p = plan_foothold(v, twist_.z(), f_sw, hips_.col(i).head<2>(),
                      virtual_footholds_.col(i).head<2>(), origin_h.head<2>());
    if (p.length < 1e-6 && std::isfinite(l.heading)) p.heading = wrap_angle(l.heading - yaw);
    const double heading_w = wrap_angle(p.heading + yaw);
    if (std::isfinite(l.heading)) {
      // W_R_S's rate for Eq. 28, low-passed (20 ms): the heading is re-planned every tick.
      const double raw = wrap_angle(heading_w - l.heading) / params_.dt;
      l.heading_rate += (params_.dt / (params_.dt + 0.02)) * (raw - l.heading_rate);
    }
    l.heading = heading_w;
    const double t_roll = params_.terrain_rpy.x() + terrain_rp_.x();
    const double t_pitch = params_.terrain_rpy.y() + terrain_rp_.y();
    // The terrain's roll and pitch are in H; S also carries the step heading: rotate them.
    const double c = std::cos(p.heading), sn = std::sin(p.heading);
    const Eigen::Matrix3d R_ws = swing_frame_rotation(heading_w, c * t_roll + sn * t_pitch, -sn * t_roll + c * t_pitch);
    Eigen::Vector3d xs, vs;
    swing_trajectory(l.s, p.length, hs, f_sw, params_.reach_depth, xs, vs);  // Eq. 26, 29
    const Eigen::Vector3d rxs = R_ws * xs;
    foot_ref_.col(i) = l.origin + rxs;                                                  // Eq. 27
    foot_vel_ref_.col(i) = Eigen::Vector3d(0.0, 0.0, l.heading_rate).cross(rxs) + R_ws * vs;  // Eq. 28
  }
}

void LocomotionController::clik() {
  const Eigen::Matrix3d& R_wb = model_->rotation_base_to_world();
  const Eigen::Matrix3d& R_wh = model_->rotation_horizontal_to_world();
  const double P = params_.clik_gain;
  const bool walking = mode_ == LocomotionMode::Walking;
  const Eigen::Vector3d twist = walking ? twist_ : Eigen::Vector3d::Zero();
  // Desired base angular velocity in the base frame (the references' rotation).
  const Eigen::Vector3d omega_b = R_wb.transpose() * Eigen::Vector3d(0.0, 0.0, twist.z());
  // Eq. 31, 32: the stance feet move against the desired height change.
  const double dh = clamp(height_ref_ - height_filtered_, -params_.max_height_correction, params_.max_height_correction);
  const Eigen::Vector3d stance_vel =
      -(R_wh * Eigen::Vector3d(twist.x(), twist.y(), 0.0)) + Eigen::Vector3d(0.0, 0.0, -P * dh);
  model_->reference_kinematics(q_ref_, ref_feet_base_, ref_leg_jac_);
  const auto& lo = model_->joint_position_lower();
  const auto& hi = model_->joint_position_upper();
  for (int i = 0; i < nf_; ++i) {
    const Eigen::Vector3d p_b = ref_feet_base_.col(i);
    const Eigen::Vector3d p_w = R_wb * p_b;
    Eigen::Vector3d xdot_w;
    if (legs_[i].phase == LegPhase::Swing) {
      // Eq. 30 with the integrated references' kinematics (standard CLIK).
      xdot_w = foot_vel_ref_.col(i) + P * (foot_ref_.col(i) - p_w);
    } else {
      // Stance (Eq. 31): the foot stays on the ground while the base moves as commanded, so
      // relative to the base it moves at minus the commanded velocity, plus the height change.
      xdot_w = stance_vel;
      foot_ref_.col(i) = p_w;
      foot_vel_ref_.col(i) = stance_vel;
    }
    // Base-frame foot velocity J qdot = R^T xdot_w - omega x p (the base's own rotation).
    const Eigen::Vector3d rhs = R_wb.transpose() * xdot_w - omega_b.cross(p_b);
    const Eigen::Matrix3d J = ref_leg_jac_.middleRows<3>(3 * i);
    const Eigen::Vector3d qdot = damped_leg_solve(J, rhs);
    const auto& leg = model_->leg_joints(i);
    for (int k = 0; k < 3; ++k) {
      const int j = leg[k];
      double qd = q_ref_(j) + qdot(k) * params_.dt;
      double dqd = qdot(k);
      if (qd < lo(j) || qd > hi(j)) {
        qd = clamp(qd, lo(j), hi(j));
        dqd = 0.0;
      }
      q_ref_(j) = qd;
      dq_ref_(j) = dqd;
    }
  }
}

void LocomotionController::set_references() {
  // Phase-scheduled postural gains (Sec. 5).
  for (int i = 0; i < nf_; ++i) {
    const bool swing = legs_[i].phase == LegPhase::Swing;
    const auto& leg = model_->leg_joints(i);
    for (int k = 0; k < 3; ++k) {
      kp_(leg[k]) = swing ? params_.swing_kp : params_.stance_kp;
      kd_(leg[k]) = swing ? params_.swing_kd(k) : params_.stance_kd;
    }
    contacts_->set_stance(i, !swing);
    // Smooth loading after touch-down (Sec. 4.2): the normal force limit ramps up.
    const Leg& l = legs_[i];
    if (!swing && params_.load_time > 0.0 && l.since_touchdown < params_.load_time) {
      const double f0 = params_.contact_threshold;
      contacts_->set_normal_force_limit(i, f0 + (1000.0 - f0) * (l.since_touchdown / params_.load_time));
    } else {
      contacts_->set_normal_force_limit(i, std::numeric_limits<double>::infinity());
    }
  }
  ddq_ref_.setZero();
  if (params_.swing_impedance) {
    // Appendix A with the leg's inertia block: qdd_r = M_ll^-1 (Kp e + Kd de) for swing legs,
    // given to the postural task as its feed-forward acceleration with zero gains.
    const Matrix& M = model_->mass_matrix();
    for (int i = 0; i < nf_; ++i) {
      if (legs_[i].phase != LegPhase::Swing) continue;
      const auto& leg = model_->leg_joints(i);
      Eigen::Matrix3d Ml;
      Eigen::Vector3d w;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) Ml(a, b) = M(6 + leg[a], 6 + leg[b]);
        const int j = leg[a];
        w(a) = kp_(j) * (q_ref_(j) - q_(j)) + kd_(j) * (dq_ref_(j) - dq_(j));
      }
      const Eigen::Vector3d acc = Ml.llt().solve(w);
      for (int a = 0; a < 3; ++a) {
        ddq_ref_(leg[a]) = acc(a);
        kp_(leg[a]) = 0.0;
        kd_(leg[a]) = 0.0;
      }
    }
  }
  tasks_.posture->set_gains(kp_, kd_);
  tasks_.posture->set_reference(q_ref_, dq_ref_, ddq_ref_);

  // Trunk orientation: commanded roll and pitch, the yaw integrated from the yaw-rate command
  // and kept within a window of the measured yaw (no wind-up when the robot cannot follow).
  const double yaw = model_->base_yaw();
  const double yaw_rate = mode_ == LocomotionMode::Walking ? twist_.z() : 0.0;
  if (!yaw_initialized_) {
    yaw_ref_ = yaw;
    yaw_initialized_ = true;
  }
  yaw_ref_ = wrap_angle(yaw_ref_ + yaw_rate * params_.dt);
  const double e = wrap_angle(yaw_ref_ - yaw);
  const double w = params_.yaw_tracking_window;
  if (e > w) yaw_ref_ = wrap_angle(yaw + w);
  if (e < -w) yaw_ref_ = wrap_angle(yaw - w);
  const double step = params_.orientation_rate * params_.dt;
  for (int k = 0; k < 3; ++k) rpy_offset_(k) = rate_limit(rpy_offset_(k), command_.rpy(k), step);
  rpy_ref_ << rpy_offset_.x() + terrain_rp_.x(), rpy_offset_.y() + terrain_rp_.y(),
      wrap_angle(yaw_ref_ + rpy_offset_.z());
  tasks_.orientation->set_reference(rpy_to_quat_xyzw(rpy_ref_.x(), rpy_ref_.y(), rpy_ref_.z()),
                                    OrientationFrame::World, Eigen::Vector3d(0.0, 0.0, yaw_rate),
                                    Eigen::Vector3d::Zero());
}

const Vector& LocomotionController::update(const Eigen::Ref<const Eigen::Vector4d>& quat,
                                           const Eigen::Ref<const Eigen::Vector3d>& gyro,
                                           const Eigen::Ref<const Vector>& q,
                                           const Eigen::Ref<const Vector>& dq,
                                           const Eigen::Ref<const Vector>& tau_measured) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::check_vector(tau_measured, n_, "tau_measured");
  model_->update(quat, gyro, q, dq);  // checks the other inputs
  const auto t_model = std::chrono::steady_clock::now();
  timings_.model_us = std::chrono::duration<double, std::micro>(t_model - t0).count();
  q_ = q;
  dq_ = dq;
  tau_meas_ = tau_measured;
  time_ += params_.dt;
  mode_time_ += params_.dt;
  for (auto& l : legs_) {
    l.time_in_phase += params_.dt;
    l.since_touchdown += params_.dt;
  }
  estimate();

  const double target_h = command_.height > 0.0 ? command_.height : params_.nominal_height;
  switch (mode_) {
    case LocomotionMode::Idle:
      q_ref_ = q_;
      dq_ref_.setZero();
      tau_.setZero();
      yaw_initialized_ = false;
      timings_.wpg_us = us_since(t_model);
      timings_.wbc_us = 0.0;
      timings_.total_us = us_since(t0);
      return tau_;
    case LocomotionMode::StandingUp:
    case LocomotionMode::StandingDown: {
      const bool up = mode_ == LocomotionMode::StandingUp;
      if (capture_start_) {
        q_blend_from_ = q_;
        // Down to the profile's rest posture, or to the posture the robot stood up from.
        if (up && params_.rest_posture.size() == 0) rest_ = q_;
        q_blend_to_ = up ? params_.nominal_posture : rest_;
        capture_start_ = false;
        mode_time_ = 0.0;
      }
      const double T = up ? params_.stand_up_time : params_.stand_down_time;
      const double s = blend(mode_time_, T);
      const double tt = clamp(mode_time_ / T, 0.0, 1.0);
      const double ds = (mode_time_ < T) ? 6.0 * tt * (1.0 - tt) / T : 0.0;
      q_ref_ = q_blend_from_ + s * (q_blend_to_ - q_blend_from_);
      dq_ref_ = ds * (q_blend_to_ - q_blend_from_);
      for (auto& l : legs_) {
        l.phase = LegPhase::Stance;
        l.pending = false;
        l.since_touchdown = 1e9;
      }
      // The feet's references follow the blended posture (for logs and plots).
      model_->reference_kinematics(q_ref_, ref_feet_base_, ref_leg_jac_);
      foot_ref_.noalias() = model_->rotation_base_to_world() * ref_feet_base_;
      foot_vel_ref_.setZero();
      if (mode_time_ >= T) {
        mode_ = up ? LocomotionMode::Standing : LocomotionMode::Down;
        mode_time_ = 0.0;
        height_ref_ = height_est_;
        height_filtered_ = height_est_;
      }
      break;
    }
    case LocomotionMode::Standing:
    case LocomotionMode::Walking: {
      height_ref_ = rate_limit(height_ref_, target_h, params_.height_rate * params_.dt);
      if (mode_ == LocomotionMode::Standing && walk_requested_) {
        mode_ = LocomotionMode::Walking;
        mode_time_ = 0.0;
      }
      // The twist in use follows the command within acceleration limits (a step command from
      // standstill otherwise asks the first stride for the full speed).
      {
        Eigen::Vector3d target = mode_ == LocomotionMode::Walking && walk_requested_
                                     ? command_.twist : Eigen::Vector3d::Zero();
        // The legs' reach: a stance foot travels |v| T_stance relative to the base; the command
        // is scaled down so that this stays within max_stride (a crawl at a trot's speed
        // otherwise overreaches and falls).
        const double t_st = scheduler_.gait().stance_time();
        const double v = target.head<2>().norm() + std::abs(target.z()) * hip_radius_;
        const double v_max = params_.max_stride / t_st;
        if (v > v_max) target *= v_max / v;
        const double a_lin = params_.linear_acceleration_limit * params_.dt;
        const double a_yaw = params_.yaw_acceleration_limit * params_.dt;
        twist_.x() = rate_limit(twist_.x(), target.x(), a_lin);
        twist_.y() = rate_limit(twist_.y(), target.y(), a_lin);
        twist_.z() = rate_limit(twist_.z(), target.z(), a_yaw);
      }
      if (mode_ == LocomotionMode::Walking) {
        advance_legs();
        plan_swings();
        bool all_stance = true;
        for (const auto& l : legs_) all_stance = all_stance && l.phase == LegPhase::Stance;
        if (!scheduler_.running() && all_stance) {
          mode_ = LocomotionMode::Standing;
          mode_time_ = 0.0;
        }
      }
      if (mode_ == LocomotionMode::Standing && stand_down_requested_) {
        stand_down_requested_ = false;
        mode_ = LocomotionMode::StandingDown;
        mode_time_ = 0.0;
        capture_start_ = true;
      }
      clik();
      break;
    }
    case LocomotionMode::Down:
      q_ref_ = q_blend_to_;
      dq_ref_.setZero();
      break;
  }
  set_references();
  const auto t1 = std::chrono::steady_clock::now();
  timings_.wpg_us = std::chrono::duration<double, std::micro>(t1 - t_model).count();

  wbc_->compute();
  const Vector& tau = wbc_->torques();
  bool clipped = false;
  if (tau.allFinite()) {
    for (int j = 0; j < n_; ++j) {
      const double t = clamp(tau(j), -tau_limit_(j), tau_limit_(j));
      clipped = clipped || t != tau(j);
      tau_(j) = t;
    }
  }  // else: keep the last torques (the WBC already returns its last good output on failure)
  if (clipped) ++saturated_;
  timings_.wbc_us = us_since(t1);
  timings_.total_us = us_since(t0);
  return tau_;
}

}  // namespace legato
