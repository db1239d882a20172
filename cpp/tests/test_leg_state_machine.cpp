// The legs' state machines (Fig. 5) with the transition rules of issue 10, driven tick by tick:
// a touch-down needs an unbroken contact for contact_confirm_time (a one-tick spike of Eq. 18
// does not end a swing), a lift-off waits for the staying legs' contacts up to support_wait_max,
// and a trigger that finds its leg not ready is dropped when queue_unready is false.
#include <cstdio>
#include <initializer_list>
#include <vector>

#include "legato/gait/leg_state_machine.hpp"

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::printf("FAILED: %s\n", what);
    ++failures;
  }
}

struct Recorder final : legato::LegTransitionHandler {
  std::vector<int> touchdowns, liftoffs;
  void on_touchdown(int leg, bool) override { touchdowns.push_back(leg); }
  void on_liftoff(int leg) override { liftoffs.push_back(leg); }
};

constexpr double kDt = 0.001;

/// Lifts `leg` of a 4-leg set off: the others stand with contact.
void lift(legato::LegStateMachines& legs, int leg, const legato::LegTransitionRules& rules, Recorder& rec) {
  Eigen::VectorXi trig = Eigen::VectorXi::Zero(4);
  trig(leg) = 1;
  for (int i = 0; i < 4; ++i) legs.set_contact(i, i != leg, kDt);
  legs.advance_clocks(1.0);  // every leg has stood long enough
  legs.step(kDt, 2.0, 0.5, trig, true, rules, rec);
}

void touchdown_needs_an_unbroken_contact() {
  legato::LegTransitionRules rules;
  rules.contact_confirm_time = 0.003;
  legato::LegStateMachines legs(4);
  Recorder rec;
  lift(legs, 0, rules, rec);
  check(legs[0].phase == legato::LegPhase::Swing, "leg 0 lifts off");
  const Eigen::VectorXi none = Eigen::VectorXi::Zero(4);
  // Past the haptic phase (s >= 0.5 at 2 Hz: 250 ticks), a contact for one tick, then none.
  for (int k = 0; k < 260; ++k) legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
  legs.set_contact(0, true, kDt);
  legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
  legs.set_contact(0, false, kDt);
  legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
  check(legs[0].phase == legato::LegPhase::Swing, "a one-tick contact does not end the swing");
  check(legs[0].contact_time == 0.0, "a broken contact restarts its clock");
  // Three unbroken ticks do.
  for (int k = 0; k < 3; ++k) {
    legs.set_contact(0, true, kDt);
    legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
    check((k < 2) == (legs[0].phase == legato::LegPhase::Swing), "touch-down on the third tick of contact");
  }
  check(rec.touchdowns.size() == 1 && legs.late_touchdowns() == 0, "one haptic touch-down");
  // Without the rule (0 s), a single tick is enough: the paper's Fig. 5.
  rules.contact_confirm_time = 0.0;
  lift(legs, 1, rules, rec);
  for (int k = 0; k < 260; ++k) legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
  legs.set_contact(1, true, kDt);
  legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
  check(legs[1].phase == legato::LegPhase::Stance, "contact_confirm_time 0: one tick ends the swing");
}

void liftoff_waits_for_the_supporting_contacts() {
  legato::LegTransitionRules rules;
  rules.min_stance_legs = 2;
  rules.support_wait_max = 0.01;
  legato::LegStateMachines legs(4);
  Recorder rec;
  Eigen::VectorXi trig = Eigen::VectorXi::Zero(4);
  trig(0) = trig(3) = 1;  // a trot's diagonal pair
  legs.advance_clocks(1.0);
  // The staying legs (1, 2): only one has a contact.
  legs.set_contact(0, true, kDt);
  legs.set_contact(1, true, kDt);
  legs.set_contact(2, false, kDt);
  legs.set_contact(3, true, kDt);
  legs.step(kDt, 2.0, 0.5, trig, true, rules, rec);
  check(legs[0].phase == legato::LegPhase::Stance && legs[3].phase == legato::LegPhase::Stance,
        "the pair waits while one staying leg has no contact");
  const Eigen::VectorXi none = Eigen::VectorXi::Zero(4);
  int ticks = 1;
  while (legs[0].phase == legato::LegPhase::Stance && ticks < 100) {
    legs.step(kDt, 2.0, 0.5, none, true, rules, rec);
    ++ticks;
  }
  check(ticks >= 10 && ticks <= 12, "it waits support_wait_max (10 ticks), then lifts off");
  check(legs[3].phase == legato::LegPhase::Swing, "the pair lifts off together");
  // With the contact, no wait.
  legato::LegStateMachines again(4);
  again.advance_clocks(1.0);
  for (int i = 0; i < 4; ++i) again.set_contact(i, true, kDt);
  again.step(kDt, 2.0, 0.5, trig, true, rules, rec);
  check(again[0].phase == legato::LegPhase::Swing, "supported: lifts off at once");
}

void an_unready_trigger_is_dropped_when_asked() {
  legato::LegTransitionRules rules;
  Eigen::VectorXi trig = Eigen::VectorXi::Zero(4);
  trig(0) = 1;
  Recorder rec;
  for (bool queue : {true, false}) {
    legato::LegStateMachines legs(4);  // time in stance 0 < min_stance_fraction x 0.5 s
    for (int i = 0; i < 4; ++i) legs.set_contact(i, true, kDt);
    legs.step(kDt, 2.0, 0.5, trig, true, rules, rec, queue);
    check(legs[0].pending == queue, queue ? "queued" : "dropped");
  }
}

void a_split_pair_never_leaves_one_side_standing() {
  // A trot (LF+RH, RF+LH; legs 0-3) whose RF touched down by the time-out, late: when RF+LH are
  // triggered again, LH has stood long enough and RF not, and LF still swings. LH alone would
  // leave RF and RH, the two right legs. With the gait's phases it waits until LF is down.
  const std::vector<double> trot{0.0, 0.5, 0.5, 0.0};
  const double f_sw = 2.0, T_st = 1.0;  // min stance 0.5 x 1.0 s
  for (const bool pairs : {false, true}) {
    legato::LegTransitionRules rules;
    rules.liftoff_phase = pairs ? &trot : nullptr;
    legato::LegStateMachines legs(4);
    Recorder rec;
    bool contact[4] = {true, true, true, true};
    auto tick = [&](int rf, int lh) {  // triggers for RF+LH (rf) or LF+RH (lh), as 0/1
      Eigen::VectorXi trig = Eigen::VectorXi::Zero(4);
      trig(1) = trig(2) = rf;
      trig(0) = trig(3) = lh;
      for (int i = 0; i < 4; ++i) legs.set_contact(i, contact[i], kDt);
      legs.advance_clocks(kDt);
      legs.step(kDt, f_sw, T_st, trig, true, rules, rec);
    };
    auto swinging = [&](int i) { return legs[i].phase == legato::LegPhase::Swing; };
    legs.advance_clocks(1.0);
    contact[1] = contact[2] = false;
    tick(1, 0);
    check(swinging(1) && swinging(2), "RF+LH lift off");
    for (int k = 0; k < 300; ++k) tick(0, 0);
    contact[2] = true;  // LH lands at s = 0.6, RF swings to its time-out (s = 2, 1 s)
    for (int k = 0; k < 800 && swinging(1); ++k) tick(0, 0);
    check(!swinging(1) && !swinging(2), "RF down by its time-out, LH by contact");
    contact[1] = true;
    contact[0] = contact[3] = false;
    tick(0, 1);
    check(swinging(0) && swinging(3), "LF+RH lift off (RF, LH stay: the other diagonal)");
    for (int k = 0; k < 300; ++k) tick(0, 0);
    contact[3] = true;  // RH lands at s = 0.6; LF swings on
    tick(0, 0);
    tick(0, 0);
    check(!swinging(3) && swinging(0), "RH down, LF still up");
    tick(1, 0);  // RF (stood 0.3 s) and LH (stood 0.75 s) triggered
    check(!swinging(1), "RF, not ready, stays");
    check(swinging(2) == !pairs, pairs ? "with the gait's pairs, LH waits (RF and RH would stay)"
                                       : "without, LH lifts alone (the two right legs stay)");
    if (!pairs) continue;
    contact[0] = true;  // LF lands: LH may go (LF, RF, RH stay)
    tick(0, 0);
    tick(0, 0);
    check(!swinging(0) && swinging(2), "LH lifts once LF is down");
  }
}

/// A trot's four legs (LF+RH, RF+LH) driven tick by tick: each leg's contact flag, the turns
/// given per tick; swing frequency 2 Hz, stance 0.4 s (min stance 0.2 s). Every leg starts in
/// stance, having stood long enough.
struct TrotLegs {
  std::vector<double> phases{0.0, 0.5, 0.5, 0.0};
  legato::LegTransitionRules rules;
  legato::LegStateMachines legs{4};
  Recorder rec;
  bool contact[4] = {true, true, true, true};
  TrotLegs() {
    rules.liftoff_phase = &phases;
    legs.advance_clocks(1.0);
  }
  TrotLegs(const TrotLegs&) = delete;  // rules points at phases
  TrotLegs& operator=(const TrotLegs&) = delete;
  void tick(std::initializer_list<int> triggered) {
    Eigen::VectorXi trig = Eigen::VectorXi::Zero(4);
    for (const int i : triggered) trig(i) = 1;
    for (int i = 0; i < 4; ++i) legs.set_contact(i, contact[i], kDt);
    legs.advance_clocks(kDt);
    legs.step(kDt, 2.0, 0.4, trig, true, rules, rec);
  }
  bool swinging(int i) const { return legs[i].phase == legato::LegPhase::Swing; }
};

void two_pending_legs_of_different_pairs_do_not_wait_for_each_other() {
  // Seen in HyQ's ten-minute run (seed 71, 98.6 s): RH swung alone (a late touch-down had split
  // the pairs), LH was pending and ready but could not go (LF and RF would stay); RH landed on
  // the tick LF's turn came (RH's turn, in swing, dropped). Then all four stood with LF and LH
  // ready: together they would leave RF and RH, the two right legs, so neither lifted, for ever,
  // while the trunk was driven on. Now LH, pending the longest, lifts alone (three legs stay)
  // and LF waits for it.
  TrotLegs t;
  auto& legs = t.legs;
  auto& contact = t.contact;
  auto tick = [&](std::initializer_list<int> triggered) { t.tick(triggered); };
  auto swinging = [&](int i) { return t.swinging(i); };
  contact[3] = false;
  tick({3});
  check(swinging(3), "RH lifts off alone (three legs stay)");
  for (int k = 0; k < 50; ++k) tick({});
  tick({2});
  check(!swinging(2) && legs[2].pending, "LH pending: it would leave LF and RF");
  for (int k = 0; k < 250; ++k) tick({});
  contact[3] = true;
  tick({0, 3});  // RH lands on the tick LF's (and its own) turn comes
  check(!swinging(3) && !legs[3].pending, "RH down, its turn dropped");
  check(legs[0].pending, "LF pending: LF and LH are ready together");
  contact[2] = false;  // LH, once up, swings on
  bool lf_up = swinging(0), lh_up = swinging(2);
  for (int k = 0; k < 300; ++k) {
    tick({});
    lf_up = lf_up || swinging(0);
    lh_up = lh_up || swinging(2);
  }
  check(lh_up, "LH, pending the longest, lifts off alone");
  check(!lf_up, "LF waits while LH swings (RF and RH would stay)");
}

void a_turn_that_finds_its_leg_swinging_waits_for_it() {
  // LF+RH lift off; LF lands in time, RH swings on (a late touch-down) when their next turn
  // comes. Dropped, RH's turn leaves it standing a whole cycle after it lands; kept
  // (queue_in_swing), RH lifts off once it has stood min_stance_fraction of its stance.
  for (const bool keep : {false, true}) {
    TrotLegs t;
    t.rules.queue_in_swing = keep;
    auto& legs = t.legs;
    auto& contact = t.contact;
    auto tick = [&](std::initializer_list<int> triggered) { t.tick(triggered); };
    auto swinging = [&](int i) { return t.swinging(i); };
    contact[0] = contact[3] = false;
    tick({0, 3});
    check(swinging(0) && swinging(3), "LF+RH lift off");
    for (int k = 0; k < 300; ++k) tick({});
    contact[0] = true;  // LF lands at s = 0.6; RH swings on
    for (int k = 0; k < 250; ++k) tick({});
    check(!swinging(0) && swinging(3), "LF down, RH late");
    contact[0] = false;  // LF, once up again, swings on
    tick({0, 3});        // their next turn
    check(swinging(0), "LF lifts off (RF and LH stay)");
    check(legs[3].pending == keep, keep ? "RH's turn kept" : "RH's turn dropped");
    contact[3] = true;  // RH lands
    tick({});
    check(!swinging(3), "RH down");
    int lifted_after = -1;
    for (int k = 1; k < 400 && lifted_after < 0; ++k) {
      tick({});
      if (swinging(3)) lifted_after = k;
    }
    if (keep) {
      check(lifted_after >= 199 && lifted_after <= 202, "RH lifts off 0.2 s after its touch-down");
    } else {
      check(lifted_after < 0, "RH waits for its next turn");
    }
  }
}

}  // namespace

int main() {
  touchdown_needs_an_unbroken_contact();
  liftoff_waits_for_the_supporting_contacts();
  an_unready_trigger_is_dropped_when_asked();
  a_split_pair_never_leaves_one_side_standing();
  two_pending_legs_of_different_pairs_do_not_wait_for_each_other();
  a_turn_that_finds_its_leg_swinging_waits_for_it();
  if (failures == 0) std::printf("leg state machine: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
