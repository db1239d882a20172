#include "legato/controller/parameters.hpp"

#include <cmath>
#include <string>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"
#include "legato/wbc/standard_stacks.hpp"

namespace legato {

void LocomotionParameters::validate(int n, int n_feet) const {
  struct Named {
    double value;
    const char* name;
  };
  const Named strictly_positive[] = {
      {dt, "LocomotionParameters.dt"},
      {contact_threshold, "LocomotionParameters.contact_threshold"},
      {clik_gain, "LocomotionParameters.clik_gain"},
      {stand_up_time, "LocomotionParameters.stand_up_time"},
      {stand_down_time, "LocomotionParameters.stand_down_time"},
      {nominal_height, "LocomotionParameters.nominal_height"},
      {height_rate, "LocomotionParameters.height_rate"},
      {height_estimate_rate, "LocomotionParameters.height_estimate_rate"},
      {max_stride, "LocomotionParameters.max_stride"},
      {max_height_correction, "LocomotionParameters.max_height_correction"},
      {linear_acceleration_limit, "LocomotionParameters.linear_acceleration_limit"},
      {yaw_acceleration_limit, "LocomotionParameters.yaw_acceleration_limit"},
      {orientation_rate, "LocomotionParameters.orientation_rate"},
      {stance_kp, "LocomotionParameters.stance_kp"},
      {stance_kd, "LocomotionParameters.stance_kd"},
      {swing_kp, "LocomotionParameters.swing_kp"},
      {orientation_kp, "LocomotionParameters.orientation_kp"},
      {orientation_kd, "LocomotionParameters.orientation_kd"},
      {joint_acceleration_limit, "LocomotionParameters.joint_acceleration_limit"},
      {max_command_tilt, "LocomotionParameters.max_command_tilt"},
      {tilt_envelope, "LocomotionParameters.tilt_envelope"},
      {max_step_height, "LocomotionParameters.max_step_height"},
      {max_stance_lag, "LocomotionParameters.max_stance_lag"},
      {heading_rate_filter_time, "LocomotionParameters.heading_rate_filter_time"},
      {acceleration_filter_time, "LocomotionParameters.acceleration_filter_time"},
      {terrain_filter_time, "LocomotionParameters.terrain_filter_time"},
      {terrain_max_inclination, "LocomotionParameters.terrain_max_inclination"},
      {friction_margin_distance, "LocomotionParameters.friction_margin_distance"},
      {yaw_tracking_window, "LocomotionParameters.yaw_tracking_window"},
      {safety_max_tilt, "LocomotionParameters.safety_max_tilt"},
      {safety_no_contact_time, "LocomotionParameters.safety_no_contact_time"},
      {safety_position_margin, "LocomotionParameters.safety_position_margin"},
      {safety_saturation_time, "LocomotionParameters.safety_saturation_time"},
      {safety_qp_failure_time, "LocomotionParameters.safety_qp_failure_time"},
      {safety_sensor_fault_time, "LocomotionParameters.safety_sensor_fault_time"},
      {safety_stale_time, "LocomotionParameters.safety_stale_time"},
      {safety_upright_tilt, "LocomotionParameters.safety_upright_tilt"},
      {safety_still_speed, "LocomotionParameters.safety_still_speed"},
      {damping_kd, "LocomotionParameters.damping_kd"},
      {max_normal_force, "LocomotionParameters.max_normal_force"},
      {torque_limits_saturation_time, "LocomotionParameters.torque_limits_saturation_time"},
  };
  for (const auto& p : strictly_positive) detail::check_positive(p.value, p.name);
  for (int k = 0; k < 3; ++k) detail::check_positive(swing_kd(k), "LocomotionParameters.swing_kd");
  detail::check_non_negative(step_height, "LocomotionParameters.step_height", "m");
  detail::check_non_negative(reach_depth, "LocomotionParameters.reach_depth", "m");
  detail::check_non_negative(swing_joint_margin, "LocomotionParameters.swing_joint_margin", "rad");
  detail::check_non_negative(end_stop_tolerance, "LocomotionParameters.end_stop_tolerance", "rad");
  detail::check_positive(swing_joint_braking, "LocomotionParameters.swing_joint_braking");
  if (!(swing_height_weight >= 1.0 && std::isfinite(swing_height_weight))) {
    throw InvalidParameterError("LocomotionParameters.swing_height_weight must be finite and >= 1, got " +
                                std::to_string(swing_height_weight));
  }
  detail::check_non_negative(touchdown_timeout_phase, "LocomotionParameters.touchdown_timeout_phase");
  detail::check_non_negative(load_time, "LocomotionParameters.load_time", "s");
  if (!(max_command_speed > 0.0) || !(max_command_yaw_rate > 0.0)) {
    throw InvalidParameterError("LocomotionParameters.max_command_speed and max_command_yaw_rate must be > 0 "
                                "(infinity: no bound), got " + std::to_string(max_command_speed) + " and " +
                                std::to_string(max_command_yaw_rate));
  }
  if (!(min_height_fraction > 0.0 && min_height_fraction <= 1.0 && max_height_fraction >= 1.0 &&
        std::isfinite(max_height_fraction))) {
    throw InvalidParameterError("LocomotionParameters.min_height_fraction must be in (0, 1] and max_height_fraction "
                                "finite and >= 1, got " + std::to_string(min_height_fraction) + " and " +
                                std::to_string(max_height_fraction));
  }
  detail::check_non_negative(min_normal_force, "LocomotionParameters.min_normal_force", "N");
  if (!(min_normal_force < max_normal_force)) {
    throw InvalidParameterError("LocomotionParameters.min_normal_force must be below max_normal_force (" +
                                std::to_string(max_normal_force) + " N), got " +
                                std::to_string(min_normal_force));
  }
  detail::check_non_negative(torque_limits_release_error, "LocomotionParameters.torque_limits_release_error", "m/s");
  detail::check_positive(torque_limits_release_time, "LocomotionParameters.torque_limits_release_time");
  detail::check_non_negative(torque_limits_release_confirm_time, "LocomotionParameters.torque_limits_release_confirm_time", "s");
  if (!(max_command_lateral_speed > 0.0)) {
    throw InvalidParameterError("LocomotionParameters.max_command_lateral_speed must be > 0 m/s (infinity: no bound), got " +
                                std::to_string(max_command_lateral_speed));
  }
  if (!(torque_limits_speed > 0.0)) {
    throw InvalidParameterError("LocomotionParameters.torque_limits_speed must be > 0 m/s (infinity: never), got " +
                                std::to_string(torque_limits_speed));
  }
  if (!(torque_limits_saturation >= 0.0 && torque_limits_saturation < 1.0)) {
    throw InvalidParameterError("LocomotionParameters.torque_limits_saturation must be in [0, 1) (a fraction of the ticks; 0: never), got " +
                                std::to_string(torque_limits_saturation));
  }
  detail::check_range(terrain_orientation_fraction, 0.0, 1.0, "LocomotionParameters.terrain_orientation_fraction");
  detail::check_non_negative(friction_margin_gain, "LocomotionParameters.friction_margin_gain", "");
  detail::check_range(friction_margin_max, 0.0, 1.5, "LocomotionParameters.friction_margin_max");
  detail::check_non_negative(torque_limits_saturation_hold, "LocomotionParameters.torque_limits_saturation_hold", "s");
  detail::check_fraction(swing_stride_end, "LocomotionParameters.swing_stride_end");
  detail::check_positive(swing_stride_end_slope, "LocomotionParameters.swing_stride_end_slope");
  detail::check_non_negative(step_reflex_height, "LocomotionParameters.step_reflex_height", "m");
  detail::check_positive(step_reflex_error, "LocomotionParameters.step_reflex_error");
  detail::check_non_negative(step_reflex_retract, "LocomotionParameters.step_reflex_retract", "m");
  if (!(step_reflex_rise > 0.0 && step_reflex_max_phase >= 0.0 && step_reflex_max_phase + step_reflex_rise < 1.0)) {
    throw InvalidParameterError(
        "LocomotionParameters.step_reflex_rise must be > 0 and step_reflex_max_phase >= 0 with their sum below 1 "
        "(the swing's rest moves the foot on), got " + std::to_string(step_reflex_rise) + " and " +
        std::to_string(step_reflex_max_phase));
  }
  detail::check_non_negative(foothold_feedback_gain, "LocomotionParameters.foothold_feedback_gain", "s");
  detail::check_non_negative(foothold_feedback_max, "LocomotionParameters.foothold_feedback_max", "m");
  detail::check_positive(foothold_feedback_time, "LocomotionParameters.foothold_feedback_time");
  detail::check_positive(velocity_fusion_time, "LocomotionParameters.velocity_fusion_time");
  detail::check_positive(velocity_filter_time, "LocomotionParameters.velocity_filter_time");
  detail::check_positive(velocity_consensus_gate, "LocomotionParameters.velocity_consensus_gate");
  detail::check_non_negative(contact_confirm_time, "LocomotionParameters.contact_confirm_time", "s");
  detail::check_non_negative(liftoff_support_wait, "LocomotionParameters.liftoff_support_wait", "s");
  detail::check_range(haptic_enable_phase, 0.0, 1.0, "LocomotionParameters.haptic_enable_phase");
  detail::check_range(safety_min_height_fraction, 0.0, 1.0, "LocomotionParameters.safety_min_height_fraction");
  detail::check_range(damping_torque_fraction, 0.0, 1.0, "LocomotionParameters.damping_torque_fraction");
  detail::check_non_negative(safety_velocity_margin, "LocomotionParameters.safety_velocity_margin");
  for (const double t : {safety_height_time, safety_velocity_time, safety_position_time, safety_still_time}) {
    detail::check_non_negative(t, "LocomotionParameters.safety_*_time", "s");
  }
  detail::check_range(liftoff_min_stance_fraction, 0.0, 1.0,
                      "LocomotionParameters.liftoff_min_stance_fraction");
  if (min_stance_legs < 1 || min_stance_legs >= n_feet) {
    throw InvalidParameterError("LocomotionParameters.min_stance_legs must be in [1, " +
                                std::to_string(n_feet - 1) + "] (fewer than the " +
                                std::to_string(n_feet) + " feet), got " +
                                std::to_string(min_stance_legs));
  }
  if (nominal_posture.size() != 0) detail::check_vector(nominal_posture, n, "LocomotionParameters.nominal_posture");
  if (rest_posture.size() != 0) detail::check_vector(rest_posture, n, "LocomotionParameters.rest_posture");
  detail::check_finite(terrain_rpy, "LocomotionParameters.terrain_rpy");
}

void LocomotionParameters::validate_for_weight(double weight, int n_feet) const {
  if (!(contact_threshold < weight)) {
    throw InvalidParameterError("LocomotionParameters.contact_threshold must be below the robot's weight (" +
                                std::to_string(weight) + " N): no foot could read a contact, got " +
                                std::to_string(contact_threshold));
  }
  if (!(min_normal_force * n_feet < weight)) {
    throw InvalidParameterError("LocomotionParameters.min_normal_force x " + std::to_string(n_feet) +
                                " feet must be below the robot's weight (" + std::to_string(weight) +
                                " N): the QP would push the robot up, got " + std::to_string(min_normal_force) +
                                " N");
  }
}

LocomotionParameters LocomotionParameters::prepared(int n, int n_feet) const {
  LocomotionParameters p = *this;
  if (p.nominal_posture.size() == 0) p.nominal_posture = Vector::Zero(n);
  p.validate(n, n_feet);
  return p;
}

void configure_tasks(StandardTasks& tasks, const LocomotionParameters& p) {
  const int n = static_cast<int>(tasks.posture->rows());
  tasks.posture->set_gains(Vector::Constant(n, p.stance_kp), Vector::Constant(n, p.stance_kd));
  if (p.nominal_posture.size() == n) tasks.posture->set_reference(p.nominal_posture, Vector::Zero(n));
  tasks.orientation->set_gains(Eigen::Vector3d::Constant(p.orientation_kp),
                               Eigen::Vector3d::Constant(p.orientation_kd));
  tasks.joint_acceleration->set_limit(p.joint_acceleration_limit);
  tasks.joint_acceleration->set_end_stops(p.end_stop_tolerance);
}

void LocomotionCommand::validate(const LocomotionParameters& p) const {
  detail::check_finite(twist, "LocomotionCommand.twist");
  detail::check_finite(rpy, "LocomotionCommand.rpy");
  if (!std::isfinite(height)) {
    throw NonFiniteError("LocomotionCommand.height must be finite, got " + std::to_string(height));
  }
  if (!std::isfinite(step_height)) {
    throw NonFiniteError("LocomotionCommand.step_height must be finite, got " + std::to_string(step_height));
  }
  if (std::abs(rpy.x()) > p.max_command_tilt || std::abs(rpy.y()) > p.max_command_tilt) {
    throw InvalidParameterError("LocomotionCommand.rpy roll and pitch must be within +-" +
                                std::to_string(p.max_command_tilt) + " rad, got (" +
                                std::to_string(rpy.x()) + ", " + std::to_string(rpy.y()) + ")");
  }
  if (step_height > p.max_step_height) {
    throw InvalidParameterError("LocomotionCommand.step_height must be <= " +
                                std::to_string(p.max_step_height) + " m, got " +
                                std::to_string(step_height));
  }
}

}  // namespace legato
