// controller/: the locomotion controller of Fig. 3, its parameters, commands and run log.
#include "common.hpp"

namespace legato::py {

namespace {
/// `loco.parameters`: a copy that refuses changes (assigning to a copy would change nothing).
struct ParametersView : LocomotionParameters {};

LocomotionParameters with_changes(LocomotionParameters p, const nb::kwargs& changes) {
  nb::object obj = nb::cast(p);
  for (auto [key, value] : changes) {
    const std::string name = nb::cast<std::string>(key);
    if (name.empty() || name[0] == '_' || !nb::hasattr(obj, name.c_str()) ||
        PyCallable_Check(nb::getattr(obj, name.c_str()).ptr())) {
      throw UnknownNameError("unknown locomotion parameter '" + name + "'");
    }
    nb::setattr(obj, name.c_str(), value);
  }
  return nb::cast<LocomotionParameters>(obj);
}
}  // namespace

void bind_controller(nb::module_& m) {
  nb::enum_<LocomotionMode>(m, "LocomotionMode")
      .value("IDLE", LocomotionMode::Idle)
      .value("STANDING_UP", LocomotionMode::StandingUp)
      .value("STANDING", LocomotionMode::Standing)
      .value("WALKING", LocomotionMode::Walking)
      .value("STANDING_DOWN", LocomotionMode::StandingDown)
      .value("DOWN", LocomotionMode::Down)
      .value("DAMPING", LocomotionMode::Damping)
      .value("PASSIVE", LocomotionMode::Passive);
  nb::enum_<SafetyReason>(m, "SafetyReason")
      .value("NONE", SafetyReason::None)
      .value("REQUESTED", SafetyReason::Requested)
      .value("TILT", SafetyReason::Tilt)
      .value("HEIGHT_COLLAPSE", SafetyReason::HeightCollapse)
      .value("NO_CONTACT", SafetyReason::NoContact)
      .value("JOINT_VELOCITY", SafetyReason::JointVelocity)
      .value("JOINT_POSITION", SafetyReason::JointPosition)
      .value("TORQUE_SATURATION", SafetyReason::TorqueSaturation)
      .value("QP_FAILURE", SafetyReason::QpFailure)
      .value("SENSOR_FAULT", SafetyReason::SensorFault)
      .value("STALE_SENSORS", SafetyReason::StaleSensors);
  using P = LocomotionParameters;
  nb::class_<P>(m, "LocomotionParameters")
      .def(nb::init<>())
      .def_rw("dt", &P::dt)
      .def_rw("contact_threshold", &P::contact_threshold)
      .def_rw("haptic_enable_phase", &P::haptic_enable_phase)
      .def_rw("contact_confirm_time", &P::contact_confirm_time)
      .def_rw("min_normal_force", &P::min_normal_force)
      .def_rw("idle_damping", &P::idle_damping)
      .def_rw("min_height_fraction", &P::min_height_fraction)
      .def_rw("max_command_speed", &P::max_command_speed)
      .def_rw("tilt_envelope", &P::tilt_envelope)
      .def_rw("max_command_yaw_rate", &P::max_command_yaw_rate)
      .def_rw("max_height_fraction", &P::max_height_fraction)
      .def_rw("max_normal_force", &P::max_normal_force)
      .def_rw("step_height", &P::step_height)
      .def_rw("clik_gain", &P::clik_gain)
      .def_rw("reach_depth", &P::reach_depth)
      .def_rw("swing_joint_margin", &P::swing_joint_margin)
      .def_rw("end_stop_tolerance", &P::end_stop_tolerance)
      .def_rw("swing_joint_braking", &P::swing_joint_braking)
      .def_rw("swing_height_weight", &P::swing_height_weight)
      .def_rw("touchdown_timeout_phase", &P::touchdown_timeout_phase)
      .def_rw("load_time", &P::load_time)
      .def_rw("stand_up_time", &P::stand_up_time)
      .def_rw("stand_down_time", &P::stand_down_time)
      .def_rw("nominal_height", &P::nominal_height)
      .def_rw("yaw_tracking_window", &P::yaw_tracking_window)
      .def_rw("orientation_kp", &P::orientation_kp)
      .def_rw("orientation_kd", &P::orientation_kd)
      .def_rw("joint_acceleration_limit", &P::joint_acceleration_limit)
      .def_rw("height_rate", &P::height_rate)
      .def_rw("height_estimate_rate", &P::height_estimate_rate)
      .def_rw("max_height_correction", &P::max_height_correction)
      .def_rw("linear_acceleration_limit", &P::linear_acceleration_limit)
      .def_rw("max_stride", &P::max_stride)
      .def_rw("yaw_acceleration_limit", &P::yaw_acceleration_limit)
      .def_rw("orientation_rate", &P::orientation_rate)
      .def_rw("max_command_tilt", &P::max_command_tilt)
      .def_rw("max_step_height", &P::max_step_height)
      .def_rw("swing_impedance", &P::swing_impedance)
      .def_rw("min_stance_legs", &P::min_stance_legs)
      .def_rw("liftoff_min_stance_fraction", &P::liftoff_min_stance_fraction)
      .def_rw("liftoff_support_wait", &P::liftoff_support_wait)
      .def_rw("foothold_feedback_gain", &P::foothold_feedback_gain)
      .def_rw("swing_stride_end", &P::swing_stride_end)
      .def_rw("swing_stride_end_slope", &P::swing_stride_end_slope)
      .def_rw("step_reflex_height", &P::step_reflex_height)
      .def_rw("step_reflex_error", &P::step_reflex_error)
      .def_rw("step_reflex_retract", &P::step_reflex_retract)
      .def_rw("step_reflex_rise", &P::step_reflex_rise)
      .def_rw("step_reflex_max_phase", &P::step_reflex_max_phase)
      .def_rw("torque_limits_release_error", &P::torque_limits_release_error)
      .def_rw("torque_limits_release_time", &P::torque_limits_release_time)
      .def_rw("torque_limits_release_confirm_time", &P::torque_limits_release_confirm_time)
      .def_rw("torque_limits_speed", &P::torque_limits_speed)
      .def_rw("torque_limits_saturation", &P::torque_limits_saturation)
      .def_rw("torque_limits_saturation_time", &P::torque_limits_saturation_time)
      .def_rw("torque_limits_saturation_hold", &P::torque_limits_saturation_hold)
      .def_rw("torque_limits_walk_start", &P::torque_limits_walk_start)
      .def_rw("velocity_accelerometer", &P::velocity_accelerometer)
      .def_rw("velocity_fusion_time", &P::velocity_fusion_time)
      .def_rw("max_command_lateral_speed", &P::max_command_lateral_speed)
      .def_rw("foothold_feedback_max", &P::foothold_feedback_max)
      .def_rw("foothold_feedback_time", &P::foothold_feedback_time)
      .def_rw("velocity_filter_time", &P::velocity_filter_time)
      .def_rw("velocity_consensus_gate", &P::velocity_consensus_gate)
      .def_rw("contact_estimator_acceleration", &P::contact_estimator_acceleration)
      .def_rw("acceleration_filter_time", &P::acceleration_filter_time)
      .def_rw("torque_limits", &P::torque_limits)
      .def_rw("carry_stance_lag", &P::carry_stance_lag)
      .def_rw("max_stance_lag", &P::max_stance_lag)
      .def_rw("center_footholds_on_com", &P::center_footholds_on_com)
      .def_rw("liftoff_keep_pairs", &P::liftoff_keep_pairs)
      .def_rw("liftoff_queue_in_swing", &P::liftoff_queue_in_swing)
      .def_rw("heading_rate_filter_time", &P::heading_rate_filter_time)
      .def_rw("stance_kp", &P::stance_kp)
      .def_rw("stance_kd", &P::stance_kd)
      .def_rw("swing_kp", &P::swing_kp)
      .def_rw("swing_kd", &P::swing_kd)
      .def_rw("nominal_posture", &P::nominal_posture)
      .def_rw("rest_posture", &P::rest_posture)
      .def_rw("terrain_rpy", &P::terrain_rpy)
      .def_rw("terrain_estimation", &P::terrain_estimation)
      .def_rw("terrain_filter_time", &P::terrain_filter_time)
      .def_rw("terrain_max_inclination", &P::terrain_max_inclination)
      .def_rw("terrain_orientation_fraction", &P::terrain_orientation_fraction)
      .def_rw("friction_margin_gain", &P::friction_margin_gain)
      .def_rw("friction_margin_max", &P::friction_margin_max)
      .def_rw("friction_margin_distance", &P::friction_margin_distance)
      .def_rw("safety_supervisor", &P::safety_supervisor)
      .def_rw("safety_max_tilt", &P::safety_max_tilt)
      .def_rw("safety_min_height_fraction", &P::safety_min_height_fraction)
      .def_rw("safety_height_time", &P::safety_height_time)
      .def_rw("safety_no_contact_time", &P::safety_no_contact_time)
      .def_rw("safety_velocity_margin", &P::safety_velocity_margin)
      .def_rw("safety_velocity_time", &P::safety_velocity_time)
      .def_rw("safety_position_margin", &P::safety_position_margin)
      .def_rw("safety_position_time", &P::safety_position_time)
      .def_rw("safety_saturation_time", &P::safety_saturation_time)
      .def_rw("safety_qp_failure_time", &P::safety_qp_failure_time)
      .def_rw("safety_sensor_fault_time", &P::safety_sensor_fault_time)
      .def_rw("safety_stale_time", &P::safety_stale_time)
      .def_rw("damping_kd", &P::damping_kd)
      .def_rw("damping_torque_fraction", &P::damping_torque_fraction)
      .def_rw("safety_upright_tilt", &P::safety_upright_tilt)
      .def_rw("safety_still_speed", &P::safety_still_speed)
      .def_rw("safety_still_time", &P::safety_still_time)
      .def("validate", &P::validate, "n_joints"_a, "n_feet"_a)
      .def("__repr__", [](const P& p) {
             std::ostringstream os;
             os << "LocomotionParameters(dt=" << p.dt << ", step_height=" << p.step_height
                << ", nominal_height=" << p.nominal_height << ", contact_threshold=" << p.contact_threshold
                << ", stance_kp=" << p.stance_kp << ", stance_kd=" << p.stance_kd << ", ...)";
             return os.str();
           });
  nb::class_<ParametersView, P>(m, "ParametersView",
                                "A controller's parameters, read-only: change them with set_parameters().")
      .def("__setattr__", [](nb::handle, const std::string& name, nb::handle) {
             throw InvalidParameterError("loco.parameters is read-only; use loco.set_parameters(" + name +
                                         "=...) to change a parameter of a running controller");
           })
      .def("copy", [](const ParametersView& v) { return LocomotionParameters(v); },
           "A modifiable copy (for set_parameters or a new controller).");
  m.def("with_changes", &with_changes, "parameters"_a, "changes"_a,
        "A copy of the parameters with keyword changes; UnknownNameError for a name that is no field.");
  nb::class_<LocomotionCommand>(m, "LocomotionCommand")
      .def(nb::init<>())
      .def_rw("twist", &LocomotionCommand::twist)
      .def_rw("rpy", &LocomotionCommand::rpy)
      .def_rw("height", &LocomotionCommand::height)
      .def_rw("step_height", &LocomotionCommand::step_height)
      .def("validate", &LocomotionCommand::validate, "parameters"_a,
           "NonFiniteError or InvalidParameterError against the parameters' limits.")
      .def("__repr__", [](const LocomotionCommand& c) {
             std::ostringstream os;
             os << "LocomotionCommand(twist=" << format_vector(c.twist) << ", rpy=" << format_vector(c.rpy)
                << ", height=" << c.height << ", step_height=" << c.step_height << ")";
             return os.str();
           });
  nb::class_<LocomotionTimings>(m, "LocomotionTimings")
      .def_ro("model_us", &LocomotionTimings::model_us)
      .def_ro("wpg_us", &LocomotionTimings::wpg_us)
      .def_ro("wbc_us", &LocomotionTimings::wbc_us)
      .def_ro("total_us", &LocomotionTimings::total_us);

  using C = LocomotionController;
  nb::class_<C>(m, "LocomotionController", nb::dynamic_attr())
      .def(nb::init<std::shared_ptr<RobotModel>, const LocomotionParameters&, const std::vector<Gait>&,
                    const std::string&, const HqpSettings&, double, const S1Weights&>(),
           "model"_a.none(), "parameters"_a, "gaits"_a, "stack"_a = "S1", "settings"_a = HqpSettings(),
           "friction"_a = 0.8, "s1_weights"_a = S1Weights())
      .def("update",
           nb::overload_cast<const Eigen::Ref<const Eigen::Vector4d>&, const Eigen::Ref<const Eigen::Vector3d>&,
                             const Eigen::Ref<const legato::Vector>&, const Eigen::Ref<const legato::Vector>&,
                             const Eigen::Ref<const legato::Vector>&>(&C::update),
           "quat"_a, "gyro"_a, "q"_a, "dq"_a, "tau_measured"_a, nb::rv_policy::reference_internal,
           "One tick from the sensors; returns the torques (a read-only view, valid until the next tick).")
      .def("update",
           nb::overload_cast<const Eigen::Ref<const Eigen::Vector4d>&, const Eigen::Ref<const Eigen::Vector3d>&,
                             const Eigen::Ref<const Eigen::Vector3d>&, const Eigen::Ref<const legato::Vector>&,
                             const Eigen::Ref<const legato::Vector>&, const Eigen::Ref<const legato::Vector>&>(&C::update),
           "quat"_a, "gyro"_a, "accelerometer"_a, "q"_a, "dq"_a, "tau_measured"_a, nb::rv_policy::reference_internal,
           "One tick with the IMU's accelerometer too (specific force in the base frame [m/s^2], +g up at "
           "rest; used by velocity_accelerometer); returns the torques.")
      .def_prop_ro("accelerometer_rejected", &C::accelerometer_rejected,
                   "Accelerometer readings not used (non-finite or above kMaxSpecificForce) since construction.")
      .def("set_command", &C::set_command, "command"_a)
      .def_prop_ro("command", &C::command, nb::rv_policy::copy)
      .def_prop_ro("twist", &C::twist, nb::rv_policy::copy)
      .def("stand_up", &C::stand_up)
      .def("stand_down", &C::stand_down)
      .def("start_walking", &C::start_walking)
      .def("stop_walking", &C::stop_walking)
      .def("set_gait", &C::set_gait, "name"_a)
      .def("set_gait_timing", &C::set_gait_timing, "cycle_time"_a, "duty_factor"_a)
      .def("damp", &C::damp, "Safe mode Damping now: tau = -Kd dq, bounded.")
      .def("passive", &C::passive, "Safe mode Passive now: zero torques.")
      .def("reset", &C::reset, "Leaves a safe mode for Idle, the robot upright or lying still (else StateError).")
      .def_prop_ro("can_leave_safe_mode", &C::can_leave_safe_mode)
      .def_prop_ro("in_safe_mode", &C::in_safe_mode)
      .def_prop_ro("safety_reason", &C::safety_reason)
      .def_prop_ro("safety_time", &C::safety_time, "When the safe mode began [s of the controller's time].")
      .def_prop_ro("sensors_replaced", &C::sensors_replaced, "Readings replaced by their last good value this tick.")
      .def_prop_ro("parameters", [](const C& c) {
             ParametersView v;
             static_cast<LocomotionParameters&>(v) = c.parameters();
             return v;
           }, "The parameters in use (read-only; see set_parameters).")
      .def("set_parameters", [](C& c, std::optional<LocomotionParameters> p, nb::kwargs changes) {
             c.set_parameters(with_changes(p ? *p : c.parameters(), changes));
           }, "parameters"_a = nb::none(), "changes"_a,
           "New parameters (a LocomotionParameters, or keyword changes to the current ones), checked; "
           "dt, nominal_posture, rest_posture, torque_limits, torque_limits_speed's finiteness, whether torque_limits_saturation is 0, and center_footholds_on_com are fixed.")
      .def_prop_ro("mode", &C::mode)
      .def_prop_ro("stack", [](const C& c) { return std::string(to_string(c.stack_kind())); })
      .def_prop_ro("walk_requested", &C::walk_requested)
      .def_prop_ro("time", &C::time)
      .def_prop_ro("gait", &C::gait, nb::rv_policy::copy)
      .def_prop_ro("gait_index", &C::gait_index)
      .def_prop_ro("gaits", &C::gaits, nb::rv_policy::copy)
      .def_prop_ro("gait_phase", [](const C& c) { return c.scheduler().phase(); })
      .def_prop_ro("gait_change_pending", [](const C& c) { return c.scheduler().gait_change_pending(); })
      .def("leg_phase", &C::leg_phase, "leg"_a)
      .def("swing_phase", &C::swing_phase, "leg"_a)
      .def("contact_detected", &C::contact_detected, "leg"_a)
      .def("slip_detected", &C::slip_detected, "leg"_a)
      .def("foothold", &C::foothold, "leg"_a, nb::rv_policy::copy)
      .def_prop_ro("estimated_forces", &C::estimated_forces, nb::rv_policy::reference_internal)
      .def_prop_ro("estimated_height", &C::estimated_height)
      .def_prop_ro("height_reference", &C::height_reference)
      .def_prop_ro("foot_reference", &C::foot_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("foot_velocity_reference", &C::foot_velocity_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("joint_reference", &C::joint_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("joint_velocity_reference", &C::joint_velocity_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("orientation_reference_rpy", &C::orientation_reference_rpy, nb::rv_policy::copy)
      .def_prop_ro("terrain_inclination", &C::terrain_inclination, nb::rv_policy::copy)
      .def_prop_ro("estimated_velocity", &C::estimated_velocity, nb::rv_policy::copy)
      .def_prop_ro("released_ticks", &C::released_ticks)
      .def_prop_ro("torque_limits_engaged", &C::torque_limits_engaged)
      .def_prop_ro("saturation", &C::saturation,
                   "Low-pass fraction of the ticks with an output torque at its effort limit (torque_limits_saturation).")
      .def_prop_ro("torques", &C::torques, nb::rv_policy::reference_internal)
      .def_prop_ro("late_touchdowns", &C::late_touchdowns)
      .def_prop_ro("step_reflexes", &C::step_reflexes)
      .def_prop_ro("touchdowns", &C::touchdowns)
      .def_prop_ro("saturated_ticks", &C::saturated_ticks)
      .def_prop_ro("timings", &C::timings, nb::rv_policy::copy)
      .def_prop_ro("wbc", [](C& c) -> WholeBodyController& { return c.wbc(); }, nb::rv_policy::reference_internal)
      .def_prop_ro("model", [](C& c) { return c.wbc().model_ptr(); })
      .def_prop_ro("orientation_task", [](C& c) { return c.tasks().orientation; })
      .def_prop_ro("posture_task", [](C& c) { return c.tasks().posture; })
      .def_prop_ro("contacts", [](C& c) { return c.wbc().contacts_ptr(); })
      .def("log_fields", &C::log_fields, "Names of the columns write_log fills, in order.")
      .def_prop_ro("log_size", &C::log_size)
      .def("write_log", [](const C& c, nb::ndarray<double, nb::ndim<1>, nb::c_contig, nb::device::cpu> out) {
             c.write_log(Eigen::Map<Vector>(out.data(), static_cast<Eigen::Index>(out.shape(0))));
           }, "row"_a, "Writes this tick's diagnostics into a float64 row (see log_fields); no allocation.")
      .def("__repr__", [](const C& c) {
             return std::string("LocomotionController(stack=") + to_string(c.stack_kind()) + ", feet=" +
                    std::to_string(c.wbc().layout().n_feet) + ", mode=" + to_string(c.mode()) + ", gait='" +
                    c.gait().name + "')";
           });
}

}  // namespace legato::py
