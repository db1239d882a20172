#include "legato/gait/leg_state_machine.hpp"

#include <cmath>
#include <limits>

namespace legato {

namespace {
constexpr double kLoaded = std::numeric_limits<double>::infinity();  // touched down long ago
}  // namespace

const char* to_string(LegPhase phase) { return phase == LegPhase::Stance ? "stance" : "swing"; }

LegStateMachines::LegStateMachines(int n_legs) : legs_(n_legs), stance_(n_legs, true) {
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
    } else if (triggers(i) && (queue_unready || l.time_in_phase >= min_stance)) {
      l.pending = true;
    }
  }
  // Fig. 5: Stance -> Swing on the scheduler's trigger, once the leg has stood for (at least a
  // fraction of) its stance time: a late touch-down delays the lift-off instead of skipping it.
  // Legs triggered together lift together, and only if enough legs stay on the ground.
  auto ready = [&](const LegState& l) {
    return l.phase == LegPhase::Stance && l.pending && scheduler_running && l.time_in_phase >= min_stance;
  };
  int stance = 0, n_ready = 0, supporting = 0;
  bool waited_enough = false;
  for (const auto& l : legs_) {
    const bool r = ready(l);
    stance += l.phase == LegPhase::Stance ? 1 : 0;
    n_ready += r ? 1 : 0;
    supporting += l.phase == LegPhase::Stance && !r && l.contact ? 1 : 0;
    waited_enough = waited_enough || (r && l.waited >= rules.support_wait_max);
  }
  // The legs that stay must stand on the ground, not only be scheduled to: a leg that touched
  // down by the time-out, or bounced off its touch-down, holds no weight yet.
  const bool supported = supporting >= rules.min_stance_legs || waited_enough;
  bool paired = true;  // the support left is the gait's own (see LegTransitionRules::liftoff_phase)
  if (rules.liftoff_phase != nullptr && n_ready > 0 && stance - n_ready == 2 &&
      static_cast<int>(rules.liftoff_phase->size()) == n) {
    int a = -1, b = -1;
    for (int i = 0; i < n; ++i) {
      if (legs_[i].phase != LegPhase::Stance || ready(legs_[i])) continue;
      (a < 0 ? a : b) = i;
    }
    paired = std::abs((*rules.liftoff_phase)[a] - (*rules.liftoff_phase)[b]) < 1e-9;
  }
  if (n_ready > 0 && stance - n_ready >= rules.min_stance_legs && paired) {
    for (int i = 0; i < n; ++i) {
      LegState& l = legs_[i];
      if (!ready(l)) continue;
      if (!supported) {
        l.waited += dt;
        continue;
      }
      l.phase = LegPhase::Swing;
      l.s = 0.0;
      l.time_in_phase = 0.0;
      l.pending = false;
      l.waited = 0.0;
      handler.on_liftoff(i);
    }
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
