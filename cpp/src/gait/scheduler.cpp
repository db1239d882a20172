#include "legato/gait/scheduler.hpp"

#include <cmath>

namespace legato {

GaitScheduler::GaitScheduler(int n_legs, const Gait& gait) : n_(n_legs), gait_(gait), nominal_(gait), next_(gait) {
  gait.validate(n_legs);
}

void GaitScheduler::apply_speed() {
  nominal_.timing_at(speed_, gait_.cycle_time, gait_.duty_factor);
}

void GaitScheduler::set_speed(double speed) {
  speed_ = speed;
  if (nominal_.speed_adapted()) apply_speed();
}

void GaitScheduler::start() {
  if (running_) return;
  running_ = true;
  if (pending_) {
    gait_ = next_;
    nominal_ = next_;
    pending_ = false;
    apply_speed();
  }
  // Just below 1: the first step wraps the clock, firing the legs whose phase is 0.
  phase_ = std::nextafter(1.0, 0.0);
  cycles_ = -1;
}

void GaitScheduler::stop() { running_ = false; }

void GaitScheduler::set_gait(const Gait& gait) {
  gait.validate(n_);
  if (running_) {
    next_ = gait;
    pending_ = true;
  } else {
    gait_ = gait;
    nominal_ = gait;
    pending_ = false;
    apply_speed();
  }
}

void GaitScheduler::set_timing(double cycle_time, double duty_factor) {
  Gait g = nominal_;  // (max_speed and the fast timing stay the gait's)
  g.cycle_time = cycle_time;
  g.duty_factor = duty_factor;
  g.validate(n_);
  nominal_.cycle_time = cycle_time;
  nominal_.duty_factor = duty_factor;
  apply_speed();
  if (pending_) {
    next_.cycle_time = cycle_time;
    next_.duty_factor = duty_factor;
  }
}

void GaitScheduler::step(double dt, Eigen::Ref<Eigen::VectorXi> triggers) {
  triggers.setZero();
  if (!running_) return;
  const double p0 = phase_;
  double p1 = p0 + dt / gait_.cycle_time;
  if (p1 >= 1.0) {
    // Cycle boundary: a pending gait starts here; its legs with phase in [0, p1 - 1] fire.
    p1 -= 1.0;
    ++cycles_;
    if (since_change_ < (1 << 20)) ++since_change_;
    for (int i = 0; i < n_; ++i) {
      const double p = gait_.liftoff_phase[i];
      if (p > p0) triggers(i) = 1;
    }
    if (pending_) {
      gait_ = next_;  // (the vectors' sizes are equal: no allocation)
      nominal_ = next_;
      pending_ = false;
      since_change_ = 0;
      apply_speed();
    }
    for (int i = 0; i < n_; ++i) {
      if (gait_.liftoff_phase[i] <= p1) triggers(i) = 1;
    }
  } else {
    for (int i = 0; i < n_; ++i) {
      const double p = gait_.liftoff_phase[i];
      if (p > p0 && p <= p1) triggers(i) = 1;
    }
  }
  phase_ = p1;
}

}  // namespace legato
