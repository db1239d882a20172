#include "legato/wbc/contacts.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

ContactSet::ContactSet(int n_feet)
    : params_(n_feet), stance_(n_feet, true), limit_(n_feet, std::numeric_limits<double>::infinity()) {}

void ContactSet::check_foot(int foot) const {
  if (foot < 0 || foot >= size()) {
    throw UnknownNameError("foot index must be in [0, " + std::to_string(size()) + "), got " +
                           std::to_string(foot));
  }
}

void ContactSet::set_stance(int foot, bool in_stance) {
  check_foot(foot);
  stance_[foot] = in_stance;
}

int ContactSet::n_stance() const {
  int n = 0;
  for (bool s : stance_) n += s ? 1 : 0;
  return n;
}

void ContactSet::set_friction(int foot, double mu) {
  check_foot(foot);
  if (!(mu > 0.0) || !std::isfinite(mu)) {
    throw InvalidParameterError("friction coefficient must be a finite value > 0, got " +
                                std::to_string(mu));
  }
  ContactParameters& p = params_[foot];
  p.friction = mu;
  p.cone_half_angle = std::atan(mu);
  if (p.friction_margin >= p.cone_half_angle) p.friction_margin = 0.0;
  p.effective_friction = p.friction_margin > 0.0 ? std::tan(p.cone_half_angle - p.friction_margin) : mu;
}

void ContactSet::set_friction_margin(int foot, double angle) {
  check_foot(foot);
  ContactParameters& p = params_[foot];
  if (!(angle >= 0.0 && angle < p.cone_half_angle)) {
    throw InvalidParameterError("friction margin must be in [0, atan(mu) = " + std::to_string(p.cone_half_angle) +
                                ") rad, got " + std::to_string(angle));
  }
  p.friction_margin = angle;
  p.effective_friction = angle > 0.0 ? std::tan(p.cone_half_angle - angle) : p.friction;
}

void ContactSet::set_normal(int foot, const Eigen::Vector3d& normal) {
  check_foot(foot);
  detail::check_finite(normal, "contact normal");
  const double norm = normal.norm();
  if (!(norm > 1e-9)) {
    throw InvalidParameterError("contact normal must be a non-zero vector, got norm " +
                                std::to_string(norm));
  }
  params_[foot].normal = normal / norm;
}

void ContactSet::set_force_bounds(int foot, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  check_foot(foot);
  detail::check_finite(lo, "force_min");
  detail::check_finite(hi, "force_max");
  for (int k = 0; k < 3; ++k) {
    if (lo[k] > hi[k]) {
      throw InvalidParameterError("force_min must be <= force_max componentwise, got " +
                                  std::to_string(lo[k]) + " > " + std::to_string(hi[k]) +
                                  " on axis " + std::to_string(k));
    }
  }
  params_[foot].force_min = lo;
  params_[foot].force_max = hi;
}

void ContactSet::set_normal_force_limit(int foot, double value) {
  check_foot(foot);
  if (std::isnan(value) || value < 0.0) {
    throw InvalidParameterError("normal force limit must be >= 0 (or infinity), got " +
                                std::to_string(value));
  }
  limit_[foot] = value;
}

void ContactSet::effective_bounds(int foot, Eigen::Vector3d& lower, Eigen::Vector3d& upper) const {
  if (!stance_[foot]) {
    lower.setZero();
    upper.setZero();
    return;
  }
  const auto& p = params_[foot];
  lower = p.force_min;
  upper = p.force_max;
  const double limit = limit_[foot];
  if (limit < upper.z()) {
    // Unloading: the normal force may not exceed `limit`; the tangential force is capped by what
    // the friction cone admits at that load, so the bounds stay consistent with Eq. 10.
    upper.z() = limit;
    lower.z() = std::min(lower.z(), limit);
    const double t = std::sqrt(0.5) * p.effective_friction * limit;
    upper.x() = std::min(upper.x(), t);
    upper.y() = std::min(upper.y(), t);
    lower.x() = std::max(lower.x(), -t);
    lower.y() = std::max(lower.y(), -t);
  }
}

}  // namespace legato
