// The gait scheduler (Sec. 3.1): when each leg should lift off.
#pragma once

#include <Eigen/Core>

#include "legato/gait/gait.hpp"

namespace legato {

/// A phase clock runs at 1 / T; a leg's trigger fires when the clock crosses its lift-off phase.
/// The scheduler only says *when*; whether the leg may lift off (it must be in stance and have
/// completed its step cycle) is the leg state machine's decision. A new gait is taken at the
/// next cycle boundary, so no leg is cut short.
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
  /// Changes T or df of the current gait now (the clock's phase is kept); a speed-adapted gait
  /// adapts from these.
  void set_timing(double cycle_time, double duty_factor);
  /// The speed [m/s] (|v_xy| + |yaw rate| r_hip) of the twist in use: a speed-adapted gait's
  /// cycle time and duty factor follow it (Gait::timing_at) from now on. Allocation-free.
  void set_speed(double speed);
  /// The gait in use, at the timing of the speed last set.
  const Gait& gait() const { return gait_; }
  /// The gait in use at its own timing (the profile's, or set_timing()'s).
  const Gait& nominal_gait() const { return nominal_; }
  bool gait_change_pending() const { return pending_; }
  /// Forgets a gait set while running that has not started yet (the current gait goes on).
  void cancel_gait_change() { pending_ = false; }
  double phase() const { return phase_; }  ///< in [0, 1)
  int cycles() const { return cycles_; }
  /// Cycle boundaries crossed since the gait last changed while running (0 during the new gait's
  /// first cycle; large when it never changed).
  int cycles_since_change() const { return since_change_; }

 private:
  int n_;
  void apply_speed();
  Gait gait_, nominal_, next_;
  double speed_ = 0.0;
  bool pending_ = false, running_ = false;
  double phase_ = 0.0;
  int cycles_ = 0;
  int since_change_ = 1 << 20;
};

}  // namespace legato
