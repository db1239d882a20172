#include "legato/wpg.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "legato/errors.hpp"

namespace legato {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::string s = std::to_string(v);
  return s;
}
}  // namespace

void Gait::validate(int n_legs) const {
  if (!(cycle_time > 0.0) || !std::isfinite(cycle_time)) {
    throw InvalidParameterError("gait '" + name + "': cycle_time must be a finite number > 0 s, got " +
                                num(cycle_time));
  }
  if (!(duty_factor > 0.0 && duty_factor < 1.0)) {
    throw InvalidParameterError("gait '" + name + "': duty_factor must be in (0, 1), got " +
                                num(duty_factor));
  }
  if (static_cast<int>(liftoff_phase.size()) != n_legs) {
    throw DimensionError("gait '" + name + "': liftoff_phase must have one entry per leg (" +
                         std::to_string(n_legs) + "), got " + std::to_string(liftoff_phase.size()));
  }
  for (size_t i = 0; i < liftoff_phase.size(); ++i) {
    const double p = liftoff_phase[i];
    if (!(p >= 0.0 && p < 1.0)) {
      throw InvalidParameterError("gait '" + name + "': liftoff_phase[" + std::to_string(i) +
                                  "] must be in [0, 1), got " + num(p));
    }
  }
}

Gait Gait::trot(double cycle_time, double duty_factor) {
  Gait g;
  g.name = "trot";
  g.cycle_time = cycle_time;
  g.duty_factor = duty_factor;
  g.liftoff_phase = {0.0, 0.5, 0.5, 0.0};  // LF, RF, LH, RH
  return g;
}

Gait Gait::crawl(double cycle_time, double duty_factor) {
  Gait g;
  g.name = "crawl";
  g.cycle_time = cycle_time;
  g.duty_factor = duty_factor;
  g.liftoff_phase = {0.25, 0.75, 0.0, 0.5};  // LH, LF, RH, RF
  return g;
}

GaitScheduler::GaitScheduler(int n_legs, const Gait& gait) : n_(n_legs), gait_(gait), next_(gait) {
  gait.validate(n_legs);
}

void GaitScheduler::start() {
  if (running_) return;
  running_ = true;
  if (pending_) {
    gait_ = next_;
    pending_ = false;
  }
  // Just below 1: the first step wraps the clock, firing the legs whose phase is 0.
  phase_ = std::nextafter(1.0, 0.0);
  cycles_ = -1;
}

void GaitScheduler::stop() { running_ = false; }

void GaitScheduler::set_gait(const Gait& gait) {
  gait.validate(n_);
  if (running_) {
    next_ = gait;
    pending_ = true;
  } else {
    gait_ = gait;
    pending_ = false;
  }
}

void GaitScheduler::set_timing(double cycle_time, double duty_factor) {
  Gait g = gait_;
  g.cycle_time = cycle_time;
  g.duty_factor = duty_factor;
  g.validate(n_);
  gait_.cycle_time = cycle_time;
  gait_.duty_factor = duty_factor;
  if (pending_) {
    next_.cycle_time = cycle_time;
    next_.duty_factor = duty_factor;
  }
}

void GaitScheduler::step(double dt, Eigen::Ref<Eigen::VectorXi> triggers) {
  triggers.setZero();
  if (!running_) return;
  const double p0 = phase_;
  double p1 = p0 + dt / gait_.cycle_time;
  if (p1 >= 1.0) {
    // Cycle boundary: a pending gait starts here; its legs with phase in [0, p1 - 1] fire.
    p1 -= 1.0;
    ++cycles_;
    for (int i = 0; i < n_; ++i) {
      const double p = gait_.liftoff_phase[i];
      if (p > p0) triggers(i) = 1;
    }
    if (pending_) {
      gait_ = next_;
      pending_ = false;
    }
    for (int i = 0; i < n_; ++i) {
      if (gait_.liftoff_phase[i] <= p1) triggers(i) = 1;
    }
  } else {
    for (int i = 0; i < n_; ++i) {
      const double p = gait_.liftoff_phase[i];
      if (p > p0 && p <= p1) triggers(i) = 1;
    }
  }
  phase_ = p1;
}

FootholdPlan plan_foothold(const Eigen::Vector2d& velocity, double yaw_rate, double swing_frequency,
                           const Eigen::Vector2d& hip, const Eigen::Vector2d& virtual_foothold,
                           const Eigen::Vector2d& foot) {
  FootholdPlan p;
  const double t = 1.0 / swing_frequency;
  p.linear = velocity * t;                                   // Eq. 19
  p.angular = Eigen::Vector2d(-hip.y(), hip.x()) * (yaw_rate * t);  // Eq. 20: (0,0,psi_dot) x x_hip
  p.offset = virtual_foothold - foot;                        // Eq. 22
  p.delta = p.linear + p.angular + p.offset;                 // Eq. 21, 23
  p.length = p.delta.norm();                                 // Eq. 24
  p.heading = p.length > 0.0 ? std::atan2(p.delta.y(), p.delta.x()) : 0.0;  // Eq. 25
  return p;
}

void swing_trajectory(double s, double L, double H, double f, double reach_depth,
                      Eigen::Vector3d& x, Eigen::Vector3d& v) {
  const double w = kPi * f;  // d(pi s)/dt
  if (s <= 1.0) {
    const double a = kPi * std::max(s, 0.0);
    x << 0.5 * L * (1.0 - std::cos(a)), 0.0, H * std::sin(a);      // Eq. 26
    v << 0.5 * L * w * std::sin(a), 0.0, H * w * std::cos(a);      // Eq. 29
    return;
  }
  // Reaching (Sec. 3.3): the sine goes on below the lift-off height until contact.
  const double depth = std::max(reach_depth, 0.0);
  x.x() = L;
  x.y() = 0.0;
  v.setZero();
  if (H > 0.0 && depth > 0.0) {
    // z = H sin(pi s) until it reaches -depth (s = 1 + asin(depth / H) / pi when depth <= H),
    // beyond which it holds; when depth > H the sine's trough is followed by a hold at -H.
    const double z = H * std::sin(kPi * s);
    const double floor_z = -std::min(depth, H);
    if (s < 1.5 && z > floor_z) {
      x.z() = z;
      v.z() = H * w * std::cos(kPi * s);
    } else {
      x.z() = floor_z;
    }
  } else {
    x.z() = 0.0;
  }
}

Eigen::Matrix3d swing_frame_rotation(double heading, double roll, double pitch) {
  const double cz = std::cos(heading), sz = std::sin(heading);
  const double cy = std::cos(pitch), sy = std::sin(pitch);
  const double cx = std::cos(roll), sx = std::sin(roll);
  Eigen::Matrix3d Rz, Ry, Rx;
  Rz << cz, -sz, 0, sz, cz, 0, 0, 0, 1;
  Ry << cy, 0, sy, 0, 1, 0, -sy, 0, cy;
  Rx << 1, 0, 0, 0, cx, -sx, 0, sx, cx;
  return Rz * Ry * Rx;
}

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
  return contact_force_impl(model, foot, tau, nullptr);
}

Eigen::Vector3d estimate_contact_force(const RobotModel& model, int foot,
                                       const Eigen::Ref<const Vector>& tau,
                                       const Eigen::Ref<const Vector>& qdd) {
  if (qdd.size() != model.nv()) {
    throw DimensionError("qdd must have size nv = " + std::to_string(model.nv()) + ", got " +
                         std::to_string(qdd.size()));
  }
  return contact_force_impl(model, foot, tau, &qdd);
}

double estimate_base_height(const RobotModel& model, const std::vector<bool>& stance) {
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < model.n_feet(); ++i) {
    if (!stance[i]) continue;
    // Eq. 16: H x_c = H_R_B B x_c; its z equals the world-aligned z (H differs by a yaw only).
    sum += model.foot_position_world(i).z();
    ++n;
  }
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  return -sum / n;  // Eq. 17
}

}  // namespace legato
