// The locomotion controller's safe modes (controller/safety.hpp): the supervisor's verdict each
// tick, Damping and Passive, and the ways out of them.
#include <algorithm>
#include <string>

#include "legato/controller/locomotion_controller.hpp"
#include "legato/core/errors.hpp"
#include "legato/core/math.hpp"

namespace legato {

bool LocomotionController::can_leave_safe_mode() const {
  const Eigen::Vector2d tilt = roll_pitch(model_->rotation_base_to_world());
  return tilt.cwiseAbs().maxCoeff() < params_.safety_upright_tilt || supervisor_.still();
}

void LocomotionController::require_leavable(const char* what) const {
  if (!can_leave_safe_mode()) {
    throw StateError(std::string(what) + " leaves the safe mode only with the robot upright (|roll|, |pitch| < " +
                     std::to_string(params_.safety_upright_tilt) + " rad) or lying still; it is " +
                     to_string(mode_) + " since " + to_string(safety_reason_) + " and moving or tilted");
  }
}

void LocomotionController::damp() { enter_safe_mode(LocomotionMode::Damping, SafetyReason::Requested); }
void LocomotionController::passive() { enter_safe_mode(LocomotionMode::Passive, SafetyReason::Requested); }

void LocomotionController::reset() {
  if (!in_safe_mode()) {
    throw StateError(std::string("reset() leaves a safe mode; the controller is ") + to_string(mode_));
  }
  require_leavable("reset()");
  safety_reason_ = SafetyReason::None;
  enter(LocomotionMode::Idle);
}

void LocomotionController::enter_safe_mode(LocomotionMode mode, SafetyReason reason) {
  if (!in_safe_mode()) {  // the first reason stays; damp() after a trip only changes the mode
    safety_reason_ = reason;
    safety_time_ = time_;
  }
  enter(mode);
  walk_requested_ = false;
  stand_down_requested_ = false;
  scheduler_.stop();
  shaper_.stop();
  supervisor_.reset_timers();
}

void LocomotionController::supervise() {
  const bool active = !(mode_ == LocomotionMode::Idle || in_safe_mode());
  const bool standing = mode_ == LocomotionMode::Standing || mode_ == LocomotionMode::Walking;
  const Eigen::Vector2d tilt = roll_pitch(model_->rotation_base_to_world());
  int contacts = 0;
  for (int i = 0; i < nf_; ++i) contacts += legs_[i].contact ? 1 : 0;
  const SafetyReason reason =
      supervisor_.check(*model_, screen_, params_, active, standing, tilt.x(), tilt.y(), height_estimator_.estimate(),
                        contacts, wbc_->status() == TickStatus::Failed, tau_);
  if (reason == SafetyReason::None) return;
  enter_safe_mode(LocomotionMode::Damping, reason);
  safe_torques();  // this very tick
}

void LocomotionController::safe_torques() {
  if (mode_ == LocomotionMode::Passive) {  // (Idle with idle_damping uses Damping's torques)
    tau_.setZero();
    return;
  }
  for (int j = 0; j < n_; ++j) {
    const double bound = params_.damping_torque_fraction * tau_limit_(j);
    tau_(j) = std::clamp(-params_.damping_kd * dq_(j), -bound, bound);
  }
}

}  // namespace legato
