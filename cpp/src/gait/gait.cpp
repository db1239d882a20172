#include "legato/gait/gait.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "legato/core/errors.hpp"

namespace legato {

namespace {

void check_cycle_time(const std::string& gait, const char* field, double value, const char* context = "") {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InvalidParameterError("gait '" + gait + "': " + context + field + " must be a finite number > 0 s, got " +
                                std::to_string(value));
  }
}

void check_duty_factor(const std::string& gait, const char* field, double value, const char* context = "") {
  if (!(value > 0.0 && value < 1.0)) {
    throw InvalidParameterError("gait '" + gait + "': " + context + field + " must be in (0, 1), got " +
                                std::to_string(value));
  }
}

}  // namespace

void Gait::validate(int n_legs) const {
  check_cycle_time(name, "cycle_time", cycle_time);
  check_duty_factor(name, "duty_factor", duty_factor);
  if (!(max_speed >= 0.0) || !std::isfinite(max_speed)) {
    throw InvalidParameterError("gait '" + name + "': max_speed must be a finite number >= 0 m/s (0: no cap), got " +
                                std::to_string(max_speed));
  }
  if (!(fast_speed >= 0.0) || !std::isfinite(fast_speed)) {
    throw InvalidParameterError("gait '" + name + "': fast_speed must be a finite number >= 0 m/s (0: fixed timing), got " +
                                std::to_string(fast_speed));
  }
  if (fast_speed > 0.0) {
    check_cycle_time(name, "fast_cycle_time", fast_cycle_time, "with fast_speed, ");
    check_duty_factor(name, "fast_duty_factor", fast_duty_factor, "with fast_speed, ");
    if (!(fast_from_speed >= 0.0 && fast_from_speed < fast_speed)) {
      throw InvalidParameterError("gait '" + name + "': fast_from_speed must be in [0, fast_speed = " +
                                  std::to_string(fast_speed) + ") m/s, got " + std::to_string(fast_from_speed));
    }
  }
  if (static_cast<int>(liftoff_phase.size()) != n_legs) {
    throw DimensionError("gait '" + name + "': liftoff_phase must have one entry per leg (" +
                         std::to_string(n_legs) + "), got " + std::to_string(liftoff_phase.size()));
  }
  for (size_t i = 0; i < liftoff_phase.size(); ++i) {
    const double p = liftoff_phase[i];
    if (!(p >= 0.0 && p < 1.0)) {
      throw InvalidParameterError("gait '" + name + "': liftoff_phase[" + std::to_string(i) +
                                  "] must be in [0, 1), got " + std::to_string(p));
    }
  }
}

void Gait::timing_at(double v, double& T, double& df) const {
  T = cycle_time;
  df = duty_factor;
  if (fast_speed <= 0.0 || v <= fast_from_speed) return;
  const double s = std::min(1.0, (v - fast_from_speed) / (fast_speed - fast_from_speed));
  T += s * (fast_cycle_time - cycle_time);
  df += s * (fast_duty_factor - duty_factor);
}

double Gait::reach_speed(double max_stride, double limit) const {
  if (max_speed > 0.0) limit = std::min(limit, max_speed);
  if (!speed_adapted()) return std::min(limit, max_stride / stance_time());
  auto fits = [&](double v) {
    double T, df;
    timing_at(v, T, df);
    return v * T * df <= max_stride;
  };
  if (fits(limit)) return limit;
  // Bisection for the boundary below `limit` (v T_stance(v) is continuous, 0 at v = 0).
  double lo = 0.0, hi = limit;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

int Gait::max_concurrent_swings() const {
  const double swing = 1.0 - duty_factor;  // of the cycle
  int most = 0;
  for (const double start : liftoff_phase) {  // the overlap is largest at some swing's start
    int n = 0;
    for (const double other : liftoff_phase) {
      const double since = std::fmod(start - other + 1.0, 1.0);  // how long `other` has been up
      n += since < swing ? 1 : 0;
    }
    most = std::max(most, n);
  }
  return most;
}

const std::vector<Gait>& validated(const std::vector<Gait>& gaits, int n_legs) {
  if (gaits.empty()) throw InvalidParameterError("a controller needs at least one gait, got none");
  for (size_t i = 0; i < gaits.size(); ++i) {
    gaits[i].validate(n_legs);
    for (size_t j = 0; j < i; ++j) {
      if (gaits[i].name == gaits[j].name) {
        throw InvalidParameterError("gait names must be distinct; '" + gaits[i].name + "' appears twice");
      }
    }
  }
  return gaits;
}

Gait Gait::trot(double cycle_time, double duty_factor) {
  return Gait{"trot", cycle_time, duty_factor, {0.0, 0.5, 0.5, 0.0}};  // LF+RH, then RF+LH
}

Gait Gait::crawl(double cycle_time, double duty_factor) {
  return Gait{"crawl", cycle_time, duty_factor, {0.25, 0.75, 0.0, 0.5}};  // LH, LF, RH, RF
}

}  // namespace legato
