#include "legato/estimation/base_velocity.hpp"

#include <algorithm>

#include "legato/estimation/filters.hpp"

namespace legato {

BaseVelocityEstimator::BaseVelocityEstimator(int n_feet)
    : foot_v_(n_feet, Eigen::Vector3d::Zero()), used_(n_feet, 0), scratch_(n_feet, 0.0), slipping_(n_feet, 0) {}

void BaseVelocityEstimator::update(const RobotModel& model, const std::vector<bool>& stance,
                                   const std::vector<bool>& contact, double dt, double filter_time,
                                   double gate) {
  if (consensus(model, stance, contact, filtered_, gate) == 0) return;
  low_pass(filtered_, raw_, dt, filter_time);
}

void BaseVelocityEstimator::update_fused(const RobotModel& model, const std::vector<bool>& stance,
                                         const std::vector<bool>& contact, const Eigen::Vector3d& specific_force,
                                         const Eigen::Vector3d& gravity_world, double dt, double fusion_time,
                                         double gate) {
  filtered_ += dt * (model.rotation_base_to_world() * specific_force + gravity_world);  // the prediction
  if (consensus(model, stance, contact, filtered_, gate) == 0) return;
  filtered_ += std::min(1.0, dt / fusion_time) * (raw_ - filtered_);
}

int BaseVelocityEstimator::consensus(const RobotModel& model, const std::vector<bool>& stance,
                                     const std::vector<bool>& contact, const Eigen::Vector3d& reference,
                                     double gate) {
  const int nf = model.n_feet();
  int n = 0;
  for (int pass = 0; pass < 2 && n == 0; ++pass) {  // contact-confirmed stance feet first
    for (int i = 0; i < nf; ++i) {
      if (!stance[i] || (pass == 0 && !contact[i])) continue;
      foot_v_[i] = -model.foot_velocity_world(i);
      used_[n++] = i;
    }
  }
  std::fill(slipping_.begin(), slipping_.end(), 0);
  feet_used_ = n;
  if (n == 0) return 0;
  if (n >= 3) {
    for (int k = 0; k < 3; ++k) {  // component-wise median (the mean of the middle two if even)
      for (int j = 0; j < n; ++j) scratch_[j] = foot_v_[used_[j]](k);
      auto mid = scratch_.begin() + n / 2;
      std::nth_element(scratch_.begin(), mid, scratch_.begin() + n);
      double m = *mid;
      if (n % 2 == 0) m = 0.5 * (m + *std::max_element(scratch_.begin(), mid));
      raw_(k) = m;
    }
  } else if (n == 2) {
    const Eigen::Vector3d& a = foot_v_[used_[0]];
    const Eigen::Vector3d& b = foot_v_[used_[1]];
    if ((a - b).norm() <= gate) {
      raw_ = 0.5 * (a + b);
    } else {
      raw_ = (a - reference).norm() <= (b - reference).norm() ? a : b;
    }
  } else {
    raw_ = foot_v_[used_[0]];
  }
  for (int j = 0; j < n; ++j) slipping_[used_[j]] = (foot_v_[used_[j]] - raw_).norm() > gate ? 1 : 0;
  return n;
}

void BaseVelocityEstimator::reset() {
  raw_.setZero();
  filtered_.setZero();
  feet_used_ = 0;
  std::fill(slipping_.begin(), slipping_.end(), 0);
}

}  // namespace legato
