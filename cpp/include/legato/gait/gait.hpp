// A gait as data (Sec. 3.1, Fig. 4): the timed sequence of lift-offs the scheduler plays.
#pragma once

#include <string>
#include <vector>

namespace legato {

/// Cycle time T, duty factor df = T_stance / T, and the phase of each leg's lift-off in the
/// cycle, in [0, 1), one per foot in the model's feet order. Swing time T (1 - df), swing
/// frequency 1 / (T (1 - df)).
struct Gait {
  std::string name = "trot";
  double cycle_time = 1.0;    ///< T [s], > 0
  double duty_factor = 0.55;  ///< df in (0, 1)
  std::vector<double> liftoff_phase;  ///< one per leg, in [0, 1)
  /// The fastest this gait walks [m/s], |v_xy| + |yaw rate| x hip radius (the command is scaled
  /// down to it, as to the legs' reach); 0: the reach alone limits it.
  double max_speed = 0.0;
  /// Speed-adapted timing (not in the paper, whose T and df are fixed): from fast_from_speed to
  /// fast_speed [m/s] (|v_xy| + |yaw rate| x hip radius of the twist in use) the cycle time and
  /// the duty factor go linearly from cycle_time, duty_factor to fast_cycle_time,
  /// fast_duty_factor, and stay there above. A fixed stride at a fixed cycle caps the speed
  /// (HyQ's 0.8 s trot at 0.67 m/s); short strides at a short cycle walk faster. 0: fixed timing.
  double fast_speed = 0.0;
  double fast_from_speed = 0.0;   ///< [m/s] (see fast_speed)
  double fast_cycle_time = 0.0;   ///< [s] (see fast_speed)
  double fast_duty_factor = 0.0;  ///< (see fast_speed)

  double swing_time() const { return cycle_time * (1.0 - duty_factor); }
  double stance_time() const { return cycle_time * duty_factor; }
  double swing_frequency() const { return 1.0 / swing_time(); }
  bool speed_adapted() const { return fast_speed > 0.0; }
  /// The cycle time [s] and duty factor at speed v [m/s] (the fixed ones without fast_speed).
  void timing_at(double v, double& T, double& df) const;
  /// The speed [m/s] (|v_xy| + |yaw rate| r_hip) the legs' reach lets through for a command of
  /// `limit`, within max_speed: the limit where a stance foot travels at most max_stride [m]
  /// relative to the base in one stance at the timing of that speed, else a boundary below it
  /// (bisection; v T_stance(v) need not be monotone with a speed-adapted timing). Fixed timing:
  /// min(limit, max_stride / stance_time()).
  double reach_speed(double max_stride, double limit = 1e3) const;
  /// Throws InvalidParameterError (naming the field, what is expected and what came).
  void validate(int n_legs) const;
  /// The most legs the schedule has in swing at once (trot 2, crawl 1): a leg lifts off only if
  /// the others left in stance are at least as many as the schedule keeps, so that a late
  /// touch-down, or a gait switch, never puts two legs of a crawl in the air.
  int max_concurrent_swings() const;

  /// Diagonal pairs (LF+RH, then RF+LH), feet in the order LF, RF, LH, RH.
  static Gait trot(double cycle_time = 0.9, double duty_factor = 0.55);
  /// One leg at a time, LH, LF, RH, RF (the statically stable sequence), same feet order.
  static Gait crawl(double cycle_time = 2.4, double duty_factor = 0.8);
};

/// The gaits, each validated for n_legs legs, with distinct names and at least one; throws
/// InvalidParameterError or DimensionError.
const std::vector<Gait>& validated(const std::vector<Gait>& gaits, int n_legs);

}  // namespace legato
