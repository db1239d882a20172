#include "legato/estimation/contact_force.hpp"

#include <Eigen/Dense>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/estimation/filters.hpp"

namespace legato {

namespace {
Eigen::Vector3d contact_force_impl(const RobotModel& model, int foot,
                                   const Eigen::Ref<const Vector>& tau,
                                   const Eigen::Ref<const Vector>* qdd) {
  const auto& leg = model.leg_joints(foot);
  const auto J = model.foot_jacobian(foot);
  const auto& h = model.nonlinear_effects();
  const auto& M = model.mass_matrix();
  if (leg.size() == 3) {
    Eigen::Matrix3d Jl;
    Eigen::Vector3d r;
    for (int k = 0; k < 3; ++k) {
      Jl.col(k) = J.col(6 + leg[k]);
      r(k) = tau(leg[k]) - h(6 + leg[k]);
      if (qdd) r(k) -= M.row(6 + leg[k]).dot(*qdd);
    }
    // J_l^T F = -(tau - h); solve with a pivoting LU, least squares if singular.
    Eigen::FullPivLU<Eigen::Matrix3d> lu(Jl.transpose());
    if (lu.isInvertible()) return -lu.solve(r);
    return -(Jl.transpose().completeOrthogonalDecomposition().solve(r));
  }
  // Legs with other than three joints: least squares over the leg's columns.
  const int k = static_cast<int>(leg.size());
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 6, 3> JtT(k, 3);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> r(k);
  for (int j = 0; j < k; ++j) {
    JtT.row(j) = J.col(6 + leg[j]).transpose();
    r(j) = tau(leg[j]) - h(6 + leg[j]);
    if (qdd) r(j) -= M.row(6 + leg[j]).dot(*qdd);
  }
  return -(JtT.completeOrthogonalDecomposition().solve(r));
}
}  // namespace

Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau) {
  detail::check_size(tau, model.n_joints(), "tau_joints");
  return contact_force_impl(model, foot, tau, nullptr);
}

Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau,
                                       const Eigen::Ref<const Vector>& qdd) {
  detail::check_size(tau, model.n_joints(), "tau_joints");
  detail::check_size(qdd, model.nv(), "qdd");
  return contact_force_impl(model, foot, tau, &qdd);
}


ContactEstimator::ContactEstimator(const RobotModel& model)
    : forces_(Matrix3X::Zero(3, model.n_feet())),
      contact_(model.n_feet(), 0),
      dq_prev_(Vector::Zero(model.n_joints())),
      acc_filtered_(Vector::Zero(model.nv())) {}

void ContactEstimator::update(const RobotModel& model, const ContactSet& contacts,
                              const Eigen::Ref<const Vector>& tau_measured, double dt,
                              const Parameters& p) {
  const int n = model.n_joints();
  const Eigen::Vector3d gyro = model.v().segment<3>(3);
  if (have_previous_) {
    low_pass(acc_filtered_.segment<3>(3), (gyro - gyro_prev_) / dt, dt, p.acceleration_filter_time);
    low_pass(acc_filtered_.tail(n), (model.v().tail(n) - dq_prev_) / dt, dt, p.acceleration_filter_time);
  }
  gyro_prev_ = gyro;
  dq_prev_ = model.v().tail(n);
  have_previous_ = true;
  for (int i = 0; i < model.n_feet(); ++i) {
    // The light, fast swing legs of a trot otherwise read tens of newtons of inertia as contact.
    forces_.col(i) = p.use_acceleration ? estimate_contact_force(model, i, tau_measured, acc_filtered_)
                                        : estimate_contact_force(model, i, tau_measured);
    contact_[i] = forces_.col(i).dot(contacts.parameters(i).normal) > p.threshold;
  }
}

}  // namespace legato
