#include "legato/gait/leg_state_machine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "legato/core/errors.hpp"

namespace legato {

namespace {
constexpr double kLoaded = std::numeric_limits<double>::infinity();  // touched down long ago
}  // namespace

const char* to_string(LegPhase phase) { return phase == LegPhase::Stance ? "stance" : "swing"; }

namespace {
int checked_leg_count(int n_legs) {
  if (n_legs < 1 || n_legs > 32) {  // step() keeps sets of legs as 32-bit masks
    throw InvalidParameterError("LegStateMachines: the number of legs must be in [1, 32], got " +
                                std::to_string(n_legs));
  }
  return n_legs;
}
}  // namespace

LegStateMachines::LegStateMachines(int n_legs) : legs_(checked_leg_count(n_legs)), stance_(n_legs, true) {
  for (auto& l : legs_) l.since_touchdown = kLoaded;
}

void LegStateMachines::advance_clocks(double dt) {
  for (auto& l : legs_) {
    l.time_in_phase += dt;
    l.since_touchdown += dt;
  }
}

void LegStateMachines::hold_stance() {
  for (auto& l : legs_) {
    l.phase = LegPhase::Stance;
    l.pending = false;
    l.waited = 0.0;
    l.since_touchdown = kLoaded;
  }
  update_flags();
}

bool LegStateMachines::all_in_stance() const {
  for (const auto& l : legs_) {
    if (l.phase != LegPhase::Stance) return false;
  }
  return true;
}

void LegStateMachines::update_flags() {
  for (int i = 0; i < size(); ++i) stance_[i] = legs_[i].phase == LegPhase::Stance;
}

void LegStateMachines::step(double dt, double swing_frequency, double stance_time,
                            const Eigen::Ref<const Eigen::VectorXi>& triggers,
                            bool scheduler_running, const LegTransitionRules& rules,
                            LegTransitionHandler& handler, bool queue_unready) {
  const int n = size();
  const double min_stance = rules.min_stance_fraction * stance_time;
  for (int i = 0; i < n; ++i) {
    LegState& l = legs_[i];
    if (l.phase == LegPhase::Swing) {
      l.s += dt * swing_frequency;
      // Fig. 5: Swing -> Stance on a detected contact, once the swing is past its first half;
      // past the planned swing, by the time-out (a missed touch-down delays, never stalls).
      const bool touched = l.s >= rules.haptic_enable_phase && l.contact &&
                           l.contact_time >= rules.contact_confirm_time - 1e-9;
      const bool timed_out = !touched && l.s >= 1.0 + rules.touchdown_timeout_phase;
      if (touched || timed_out) {
        l.phase = LegPhase::Stance;
        l.time_in_phase = 0.0;
        l.since_touchdown = 0.0;
        ++touchdowns_;
        if (timed_out) ++late_touchdowns_;
        handler.on_touchdown(i, timed_out);
      }
      // A turn that comes while the leg still swings (a late touch-down) waits for it, as one
      // that finds it in stance too short does: dropped, it split the pair whose partner was
      // down in time (the partner lifted alone, the leg a cycle later).
      if (rules.queue_in_swing && triggers(i) && queue_unready) {
        if (!l.pending) l.pending_time = 0.0;
        l.pending = true;
      }
    } else if (triggers(i) && (queue_unready || l.time_in_phase >= min_stance)) {
      if (!l.pending) l.pending_time = 0.0;
      l.pending = true;
    }
    if (l.pending) l.pending_time += dt;
  }
  // Fig. 5: Stance -> Swing on the scheduler's trigger, once the leg has stood for (at least a
  // fraction of) its stance time: a late touch-down delays the lift-off instead of skipping it.
  // Legs triggered together lift together, and only if enough legs stay on the ground.
  auto ready = [&](const LegState& l) {
    return l.phase == LegPhase::Stance && l.pending && scheduler_running && l.time_in_phase >= min_stance;
  };
  // Whether the legs of `lift` (a bit mask) may lift off: enough legs stay, and two that stay
  // are a pair of the gait (see LegTransitionRules::liftoff_phase). `supported`: the legs that
  // stay stand on the ground, not only are scheduled to (a leg that touched down by the
  // time-out, or bounced off its touch-down, holds no weight yet), or a lifting leg has waited
  // support_wait_max for that.
  // Legs i and j lift off in the same phase of the gait (a pair of a trot); without the
  // gait's phases, every leg is its own.
  auto same_phase = [&](int i, int j) {
    return i == j || (rules.liftoff_phase != nullptr && static_cast<int>(rules.liftoff_phase->size()) == n &&
                      std::abs((*rules.liftoff_phase)[i] - (*rules.liftoff_phase)[j]) < 1e-9);
  };
  auto may_lift = [&](unsigned lift, bool& supported) {
    int stay = 0, on_ground = 0, a = -1, b = -1;
    bool waited_enough = false;
    for (int i = 0; i < n; ++i) {
      const LegState& l = legs_[i];
      if (l.phase != LegPhase::Stance) continue;
      if ((lift >> i) & 1u) {
        waited_enough = waited_enough || l.waited >= rules.support_wait_max;
        continue;
      }
      ++stay;
      on_ground += l.contact ? 1 : 0;
      (a < 0 ? a : b) = i;
    }
    if (stay < rules.min_stance_legs) return false;
    if (rules.liftoff_phase != nullptr && stay == 2 && !same_phase(a, b)) return false;
    supported = on_ground >= rules.min_stance_legs || waited_enough;
    return true;
  };
  unsigned all_ready = 0;
  for (int i = 0; i < n; ++i) {
    if (ready(legs_[i])) all_ready |= 1u << i;
  }
  unsigned lift = 0;
  bool supported = false;
  if (all_ready != 0 && !may_lift(all_ready, supported)) {
    // The ready legs of one lift-off phase that may lift alone, the longest pending first.
    unsigned best = 0;
    double best_time = -1.0;
    for (int i = 0; i < n; ++i) {
      if (!((all_ready >> i) & 1u)) continue;
      unsigned group = 0;
      double oldest = 0.0;
      for (int j = 0; j < n; ++j) {
        if (((all_ready >> j) & 1u) && same_phase(i, j)) {
          group |= 1u << j;
          oldest = std::max(oldest, legs_[j].pending_time);
        }
      }
      bool s = false;
      if (group != best && oldest > best_time && may_lift(group, s)) {
        best = group;
        best_time = oldest;
        supported = s;
      }
    }
    lift = best;
  } else {
    lift = all_ready;
  }
  for (int i = 0; i < n; ++i) {
    if (!((lift >> i) & 1u)) continue;
    LegState& l = legs_[i];
    if (!supported) {
      l.waited += dt;
      continue;
    }
    l.phase = LegPhase::Swing;
    l.s = 0.0;
    l.time_in_phase = 0.0;
    l.pending = false;
    l.pending_time = 0.0;
    l.waited = 0.0;
    handler.on_liftoff(i);
  }
  if (!scheduler_running) {
    for (auto& l : legs_) {
      l.pending = false;
      l.waited = 0.0;
    }
  }
  update_flags();
}

}  // namespace legato
