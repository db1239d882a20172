#include "legato/gait/swing_planner.hpp"

#include <cmath>
#include <limits>

#include "legato/core/math.hpp"
#include "legato/estimation/filters.hpp"
#include "legato/gait/swing_trajectory.hpp"

namespace legato {

SwingPlanner::SwingPlanner(const Matrix3X& hips, const Matrix3X& virtual_footholds)
    : hips_(hips),
      virtual_footholds_(virtual_footholds),
      swings_(hips.cols()),
      plans_(hips.cols()) {}

Matrix3X SwingPlanner::hips(const RobotModel& model) {
  Matrix3X hips(3, model.n_feet());
  for (int i = 0; i < model.n_feet(); ++i) hips.col(i) = model.hip_position_base(i);
  return hips;
}

Matrix3X SwingPlanner::virtual_footholds(const RobotModel& model, const Vector& nominal, bool center_on_com) {
  Matrix3X feet(3, model.n_feet());
  Matrix jac(3 * model.n_feet(), 3);
  model.reference_kinematics(nominal, feet, jac);
  if (center_on_com) {
    const Eigen::Vector3d com = model.com_base(nominal);
    for (int i = 0; i < model.n_feet(); ++i) feet.col(i).head<2>() += com.head<2>();
  }
  return feet;
}

void SwingPlanner::start_swing(int leg, const Eigen::Vector3d& foot_world) {
  Swing& w = swings_[leg];
  w.origin = foot_world;
  w.heading = std::numeric_limits<double>::quiet_NaN();
  w.heading_rate = 0.0;
  w.planned = false;
  w.reflex = false;
}

void SwingPlanner::plan(const RobotModel& model, const LegStateMachines& legs,
                        const Eigen::Vector3d& twist, double f_sw, double dt, const Parameters& p,
                        Matrix3X& foot_ref, Matrix3X& foot_vel_ref) {
  const Eigen::Matrix3d& R_wh = model.rotation_horizontal_to_world();
  const double yaw = model.base_yaw();
  const Eigen::Vector2d v(twist.x(), twist.y());
  for (int i = 0; i < legs.size(); ++i) {
    if (legs[i].phase != LegPhase::Swing) continue;
    Swing& w = swings_[i];
    const Eigen::Vector3d origin_h = R_wh.transpose() * w.origin;
    // Eq. 19 to 25, re-planned every tick from the current command and base yaw.
    FootholdPlan& fp = plans_[i];
    fp = plan_foothold(v, twist.z(), f_sw, hips_.col(i).head<2>(), virtual_footholds_.col(i).head<2>(),
                       origin_h.head<2>(), p.foothold_feedback);
    if (fp.length < 1e-6 && std::isfinite(w.heading)) fp.heading = wrap_angle(w.heading - yaw);
    const double heading_w = wrap_angle(fp.heading + yaw);
    if (std::isfinite(w.heading)) {
      // W_R_S's rate for Eq. 28, low-passed: the heading is re-planned every tick.
      low_pass(w.heading_rate, wrap_angle(heading_w - w.heading) / dt, dt, p.heading_rate_filter_time);
    }
    w.heading = heading_w;
    // The terrain's roll and pitch are in H; S also carries the step heading: rotate them.
    const double t_roll = p.terrain_roll_pitch.x(), t_pitch = p.terrain_roll_pitch.y();
    const double c = std::cos(fp.heading), sn = std::sin(fp.heading);
    const double step_pitch = -sn * t_roll + c * t_pitch;  // > 0: the ground falls away along the step
    const Eigen::Matrix3d R_ws = swing_frame_rotation(heading_w, c * t_roll + sn * t_pitch, step_pitch);
    // Downhill, the stride ends before the swing (swing_trajectory): from half stride_end_slope
    // on (level ground, its estimate's noise included, keeps Eq. 26), fully from stride_end_slope.
    const double downhill = std::clamp(2.0 * step_pitch / p.stride_end_slope - 1.0, 0.0, 1.0);
    const double stride_end = 1.0 - downhill * (1.0 - p.stride_end);
    const double s = legs[i].s;
    if (p.reflex_lift > 0.0 && !w.reflex && w.planned && s >= p.reflex_min_phase && s <= p.reflex_max_phase) {
      const Eigen::Ref<const Eigen::Vector3d> foot = model.foot_position_world(i);
      // Held below its path, and behind it along the step: an obstacle in front (a kicked or a
      // fast swing lags too, but sideways, or along the step and not below).
      const Eigen::Vector3d lag = R_ws.transpose() * (w.last_ref - foot);
      if (w.last_ref.z() - foot.z() > p.reflex_error && lag.x() > 0.5 * p.reflex_error) {
        w.reflex = true;
        w.shape.phase = s;
        w.shape.hold = (R_ws.transpose() * (foot - w.origin)).x() - p.reflex_retract;
        w.shape.lift = p.reflex_lift;
        w.shape.rise = p.reflex_rise;
        ++reflexes_;
      }
    }
    Eigen::Vector3d xs, vs;
    if (w.reflex) {
      swing_trajectory(s, fp.length, p.step_height, f_sw, p.reach_depth + w.shape.lift, xs, vs);
      step_reflex_trajectory(s, fp.length, f_sw, w.shape, xs, vs);
    } else {
      swing_trajectory(s, fp.length, p.step_height, f_sw, p.reach_depth, xs, vs, stride_end);  // Eq. 26, 29
    }
    const Eigen::Vector3d rxs = R_ws * xs;
    foot_ref.col(i) = w.origin + rxs;                                                     // Eq. 27
    foot_vel_ref.col(i) = Eigen::Vector3d(0.0, 0.0, w.heading_rate).cross(rxs) + R_ws * vs;  // Eq. 28
    w.last_ref = foot_ref.col(i);
    w.planned = true;
  }
}

}  // namespace legato
