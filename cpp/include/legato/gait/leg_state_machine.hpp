// The legs' state machines (Sec. 3.1, Fig. 5): stance and swing, lift-off on the scheduler's
// trigger, touch-down on a detected contact (haptic) or by a time-out.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace legato {

enum class LegPhase { Stance = 0, Swing };
const char* to_string(LegPhase phase);

/// One leg's state.
struct LegState {
  LegPhase phase = LegPhase::Stance;
  double s = 0.0;              ///< swing phase f_sw t (Sec. 3.3)
  double time_in_phase = 0.0;  ///< [s]
  bool contact = false;        ///< contact detected this tick (the estimator's)
  double contact_time = 0.0;   ///< [s] the contact has been detected without a break
  bool pending = false;        ///< a lift-off trigger waits for the leg to be ready
  double pending_time = 0.0;   ///< [s] since that trigger
  double waited = 0.0;         ///< [s] ready to lift off, held back by the support rule
  double since_touchdown = 0.0;  ///< [s], for the loading ramp (Sec. 4.2); infinite: loaded
};

/// The transition rules' parameters (LocomotionParameters holds them).
struct LegTransitionRules {
  double haptic_enable_phase = 0.5;      ///< contact detection off before this swing phase
  /// A touch-down needs the contact detected without a break for this long [s]: Eq. 18 on a
  /// fast swing leg spikes past the threshold for a tick (its accelerations are filtered
  /// differences), and a swing ended in mid-air drops the trunk onto that corner.
  double contact_confirm_time = 0.0;
  double touchdown_timeout_phase = 1.0;  ///< swing phases past s = 1 before a forced touch-down
  double min_stance_fraction = 0.5;      ///< of T_stance a leg stands before it may lift off
  int min_stance_legs = 2;               ///< a lift-off waits while fewer would stay in stance
  /// A lift-off also waits, up to this long [s], while fewer than min_stance_legs of the legs
  /// that stay have a detected contact (0: no such wait).
  double support_wait_max = 0.0;
  /// The gait's lift-off phases (one per leg), or none. With them a lift-off that would leave two
  /// legs in stance waits unless the two share a lift-off phase: the pair the gait stands on (a
  /// trot's diagonal), not two legs of a pair split by a late touch-down (two legs of one side).
  const std::vector<double>* liftoff_phase = nullptr;
  /// A trigger that finds its leg swinging (a late touch-down) is kept: the leg lifts off once it
  /// has stood min_stance_fraction of its stance after the touch-down. False: it is dropped and
  /// the leg waits for its next turn, a cycle later (its partner, down in time, lifts alone).
  bool queue_in_swing = false;
};

/// What the controller does at each transition, called in leg order as it happens.
class LegTransitionHandler {
 public:
  virtual ~LegTransitionHandler() = default;
  virtual void on_touchdown(int leg, bool timed_out) = 0;
  virtual void on_liftoff(int leg) = 0;
};

class LegStateMachines {
 public:
  explicit LegStateMachines(int n_legs);

  int size() const { return static_cast<int>(legs_.size()); }
  const LegState& operator[](int leg) const { return legs_[leg]; }
  /// This tick's detected contact; dt [s] extends an unbroken detection's contact_time.
  void set_contact(int leg, bool contact, double dt) {
    LegState& l = legs_[leg];
    l.contact_time = contact ? l.contact_time + dt : 0.0;
    l.contact = contact;
  }
  /// The phases' clocks: time in phase and since touch-down, by dt [s].
  void advance_clocks(double dt);
  /// Every leg in stance, fully loaded, no lift-off pending (standing up, down, or holding).
  void hold_stance();
  bool all_in_stance() const;
  /// Stance flags, one per leg (for the estimators).
  const std::vector<bool>& stance_flags() const { return stance_; }

  /// One walking tick (Fig. 5). Swing legs advance their phase at swing_frequency [Hz] and end
  /// on a contact detected past haptic_enable_phase (for contact_confirm_time), or at 1 + touchdown_timeout_phase
  /// (`late_touchdowns` counts those). Stance legs triggered by the scheduler become pending;
  /// pending legs that have stood for min_stance_fraction of stance_time [s] lift off together,
  /// if at least min_stance_legs stay on the ground, and (for up to support_wait_max) at least
  /// min_stance_legs of those have a detected contact. A trigger that finds its leg swinging is
  /// kept only with queue_in_swing (and queue_unready). No trigger is kept while the scheduler is
  /// stopped, nor, unless `queue_unready`, one that finds its leg not ready yet (during a new
  /// gait's first cycle: the leg takes its turn in the next cycle instead of out of order).
  /// When the pending legs cannot lift together (too few legs, or a non-pair of two, would stay),
  /// the group of them that shares a lift-off phase (each leg its own group without
  /// liftoff_phase) and can lift alone does, the longest pending first: two pending legs of
  /// different pairs (LF and LH of a trot whose pairs a late touch-down split) would otherwise
  /// wait for each other for ever while all four feet stand.
  /// `handler` hears every transition.
  void step(double dt, double swing_frequency, double stance_time,
            const Eigen::Ref<const Eigen::VectorXi>& triggers, bool scheduler_running,
            const LegTransitionRules& rules, LegTransitionHandler& handler, bool queue_unready = true);

  int touchdowns() const { return touchdowns_; }
  int late_touchdowns() const { return late_touchdowns_; }  ///< ended by the time-out

 private:
  void update_flags();
  std::vector<LegState> legs_;
  std::vector<bool> stance_;
  int touchdowns_ = 0, late_touchdowns_ = 0;
};

}  // namespace legato
