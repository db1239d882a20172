// The run log's `controller` array: the controller's diagnostics of one tick as a row of
// numbers. The schema is defined once, by visit() below: the column names and the writer walk
// the same list, so they cannot disagree.
#include <string>
#include <vector>

#include "legato/controller/locomotion_controller.hpp"
#include "legato/core/checks.hpp"

namespace legato {

namespace {

template <typename V>
void visit(const LocomotionController& c, V& v) {
  const int nf = c.model().n_feet(), n = c.model().n_joints();
  const auto F = c.wbc().contact_forces();
  v.scalar("mode", [&] { return static_cast<double>(c.mode()); });
  v.scalar("gait_index", [&] { return static_cast<double>(c.gait_index()); });
  v.scalar("gait_phase", [&] { return c.scheduler().phase(); });
  v.scalar("height_estimate", [&] { return c.estimated_height(); });
  v.scalar("height_reference", [&] { return c.height_reference(); });
  v.scalar("roll_reference", [&] { return c.orientation_reference_rpy().x(); });
  v.scalar("pitch_reference", [&] { return c.orientation_reference_rpy().y(); });
  v.scalar("yaw_reference", [&] { return c.orientation_reference_rpy().z(); });
  v.per_foot("leg_phase", nf, [&](int i) { return static_cast<double>(c.leg_phase(i)); });
  v.per_foot("swing_phase", nf, [&](int i) { return c.swing_phase(i); });
  v.per_foot("contact_detected", nf, [&](int i) { return c.contact_detected(i) ? 1.0 : 0.0; });
  v.per_foot("slip_detected", nf, [&](int i) { return c.slip_detected(i) ? 1.0 : 0.0; });
  v.per_foot("step_reflex", nf, [&](int i) { return c.step_reflex(i) ? 1.0 : 0.0; });
  v.per_foot_xyz("force_estimate", nf, [&](int i, int k) { return c.estimated_forces()(k, i); });
  v.per_foot_xyz("foot_reference", nf, [&](int i, int k) { return c.foot_reference()(k, i); });
  v.per_foot_xyz("wbc_force", nf, [&](int i, int k) { return F(3 * i + k); });
  v.per_joint("q_reference", n, [&](int j) { return c.joint_reference()(j); });
  v.per_joint("dq_reference", n, [&](int j) { return c.joint_velocity_reference()(j); });
  v.per_joint("tau", n, [&](int j) { return c.torques()(j); });
  v.scalar("wbc_status", [&] { return static_cast<double>(c.wbc().status()); });
  v.scalar("safety_reason", [&] { return static_cast<double>(c.safety_reason()); });
  v.scalar("sensors_replaced", [&] { return static_cast<double>(c.sensors_replaced()); });
  v.scalar("time_total_us", [&] { return c.timings().total_us; });
  v.scalar("time_wpg_us", [&] { return c.timings().wpg_us; });
  v.scalar("time_wbc_us", [&] { return c.timings().wbc_us; });
  v.scalar("time_model_us", [&] { return c.timings().model_us; });
  v.scalar("time_qp_solve_us", [&] { return c.wbc().timings().qp_solve_us; });
  v.scalar("terrain_roll", [&] { return c.terrain_inclination().x(); });
  v.scalar("terrain_pitch", [&] { return c.terrain_inclination().y(); });
  v.scalar("velocity_estimate_x", [&] { return c.estimated_velocity().x(); });
  v.scalar("velocity_estimate_y", [&] { return c.estimated_velocity().y(); });
  v.scalar("velocity_estimate_z", [&] { return c.estimated_velocity().z(); });
  v.scalar("command_clamped", [&] { return static_cast<double>(c.command_clamped()); });
  v.scalar("torque_limits_engaged", [&] { return c.torque_limits_engaged() ? 1.0 : 0.0; });
  v.scalar("torque_saturation", [&] { return c.saturation(); });
}

/// Collects the names ("leg_phase_2", "force_estimate_0_z", "tau_11").
struct Names {
  std::vector<std::string> out;
  template <typename F>
  void scalar(const char* name, F&&) { out.emplace_back(name); }
  template <typename F>
  void per_foot(const char* name, int nf, F&&) {
    for (int i = 0; i < nf; ++i) out.push_back(std::string(name) + "_" + std::to_string(i));
  }
  template <typename F>
  void per_foot_xyz(const char* name, int nf, F&&) {
    for (int i = 0; i < nf; ++i) {
      for (const char* axis : {"x", "y", "z"}) out.push_back(std::string(name) + "_" + std::to_string(i) + "_" + axis);
    }
  }
  template <typename F>
  void per_joint(const char* name, int n, F&& f) { per_foot(name, n, f); }
};

/// Writes the values in the same order, without allocating.
struct Writer {
  double* o;
  template <typename F>
  void scalar(const char*, F&& f) { *o++ = f(); }
  template <typename F>
  void per_foot(const char*, int nf, F&& f) {
    for (int i = 0; i < nf; ++i) *o++ = f(i);
  }
  template <typename F>
  void per_foot_xyz(const char*, int nf, F&& f) {
    for (int i = 0; i < nf; ++i) {
      for (int k = 0; k < 3; ++k) *o++ = f(i, k);
    }
  }
  template <typename F>
  void per_joint(const char* name, int n, F&& f) { per_foot(name, n, f); }
};

}  // namespace

std::vector<std::string> LocomotionController::log_fields() const {
  Names names;
  visit(*this, names);
  return names.out;
}

void LocomotionController::write_log(Eigen::Ref<Vector> row) const {
  detail::check_size(row, log_size_, "the log row");
  Writer w{row.data()};
  visit(*this, w);
}

}  // namespace legato
