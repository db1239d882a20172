// gait/ (Sec. 3) and estimation/ (Sec. 2.4): the walking pattern generator's pieces as values
// and pure functions, each checkable against the paper's equations.
#include "common.hpp"

namespace legato::py {

void bind_gait(nb::module_& m) {
  nb::class_<Gait>(m, "Gait")
      .def(nb::init<>())
      .def("__init__", [](Gait* g, const std::string& name, double T, double df, const std::vector<double>& ph) {
             new (g) Gait();
             g->name = name; g->cycle_time = T; g->duty_factor = df; g->liftoff_phase = ph;
           }, "name"_a, "cycle_time"_a, "duty_factor"_a, "liftoff_phase"_a)
      .def_rw("name", &Gait::name)
      .def_rw("cycle_time", &Gait::cycle_time)
      .def_rw("duty_factor", &Gait::duty_factor)
      .def_rw("liftoff_phase", &Gait::liftoff_phase)
      .def_rw("max_speed", &Gait::max_speed)
      .def_rw("fast_speed", &Gait::fast_speed)
      .def_rw("fast_from_speed", &Gait::fast_from_speed)
      .def_rw("fast_cycle_time", &Gait::fast_cycle_time)
      .def_rw("fast_duty_factor", &Gait::fast_duty_factor)
      .def_prop_ro("speed_adapted", &Gait::speed_adapted)
      .def("timing_at", [](const Gait& g, double v) {
             double T, df;
             g.timing_at(v, T, df);
             return std::make_pair(T, df);
           }, "speed"_a, "(cycle_time [s], duty_factor) at speed [m/s] (|v_xy| + |yaw rate| r_hip).")
      .def("reach_speed", &Gait::reach_speed, "max_stride"_a, "limit"_a = 1e3,
           "The speed [m/s] the legs' reach lets through for a command of `limit`: the limit where a stance "
           "foot travels at most max_stride [m] in one stance at that speed's timing, else a boundary below it.")
      .def_prop_ro("swing_time", &Gait::swing_time)
      .def_prop_ro("stance_time", &Gait::stance_time)
      .def_prop_ro("swing_frequency", &Gait::swing_frequency)
      .def_prop_ro("max_concurrent_swings", &Gait::max_concurrent_swings)
      .def("validate", &Gait::validate, "n_legs"_a)
      .def_static("trot", &Gait::trot, "cycle_time"_a = 0.9, "duty_factor"_a = 0.55)
      .def_static("crawl", &Gait::crawl, "cycle_time"_a = 2.4, "duty_factor"_a = 0.8)
      .def("__repr__", [](const Gait& g) {
        return "Gait(name='" + g.name + "', cycle_time=" + std::to_string(g.cycle_time) +
               ", duty_factor=" + std::to_string(g.duty_factor) + ", liftoff_phase=" +
               format_vector(Eigen::Map<const Vector>(g.liftoff_phase.data(), g.liftoff_phase.size())) +
               (g.max_speed > 0.0 ? ", max_speed=" + std::to_string(g.max_speed) : std::string()) +
               (g.fast_speed > 0.0 ? ", fast_speed=" + std::to_string(g.fast_speed) + ", fast_from_speed=" +
                                         std::to_string(g.fast_from_speed) + ", fast_cycle_time=" +
                                         std::to_string(g.fast_cycle_time) + ", fast_duty_factor=" +
                                         std::to_string(g.fast_duty_factor)
                                   : std::string()) + ")";
      });
  nb::class_<GaitScheduler>(m, "GaitScheduler")
      .def(nb::init<int, const Gait&>(), "n_legs"_a, "gait"_a)
      .def("start", &GaitScheduler::start)
      .def("stop", &GaitScheduler::stop)
      .def_prop_ro("running", &GaitScheduler::running)
      .def("step", [](GaitScheduler& s, double dt) {
             Eigen::VectorXi t = Eigen::VectorXi::Zero(static_cast<int>(s.gait().liftoff_phase.size()));
             s.step(dt, t);
             return t;
           }, "dt"_a, "Advances the clock; returns 1 for each leg whose lift-off phase was crossed.")
      .def("set_gait", &GaitScheduler::set_gait, "gait"_a)
      .def("set_timing", &GaitScheduler::set_timing, "cycle_time"_a, "duty_factor"_a)
      .def("set_speed", &GaitScheduler::set_speed, "speed"_a)
      .def_prop_ro("gait", &GaitScheduler::gait, nb::rv_policy::copy)
      .def_prop_ro("nominal_gait", &GaitScheduler::nominal_gait, nb::rv_policy::copy)
      .def_prop_ro("gait_change_pending", &GaitScheduler::gait_change_pending)
      .def_prop_ro("phase", &GaitScheduler::phase)
      .def_prop_ro("cycles", &GaitScheduler::cycles);
  nb::enum_<LegPhase>(m, "LegPhase").value("STANCE", LegPhase::Stance).value("SWING", LegPhase::Swing);
  nb::class_<FootholdPlan>(m, "FootholdPlan")
      .def_ro("linear", &FootholdPlan::linear)
      .def_ro("angular", &FootholdPlan::angular)
      .def_ro("offset", &FootholdPlan::offset)
      .def_ro("feedback", &FootholdPlan::feedback)
      .def_ro("delta", &FootholdPlan::delta)
      .def_ro("length", &FootholdPlan::length)
      .def_ro("heading", &FootholdPlan::heading)
      .def("__repr__", [](const FootholdPlan& p) {
             return "FootholdPlan(delta=" + format_vector(p.delta) + ", length=" + std::to_string(p.length) +
                    ", heading=" + std::to_string(p.heading) + ")";
           });
  m.def("plan_foothold", &plan_foothold, "velocity"_a, "yaw_rate"_a, "swing_frequency"_a, "hip"_a,
        "virtual_foothold"_a, "foot"_a, "feedback"_a = Eigen::Vector2d::Zero(),
        "Eq. 19 to 25, in the horizontal frame H; `feedback` [m] is added to Delta L_xy (not in the paper).");
  m.def("swing_trajectory", [](double s, double L, double H, double f, double depth, double stride_end) {
          detail::check_fraction(stride_end, "swing_trajectory: stride_end");
          Eigen::Vector3d x, v;
          swing_trajectory(s, L, H, f, depth, x, v, stride_end);
          return std::make_pair(x, v);
        }, "s"_a, "step_length"_a, "step_height"_a, "swing_frequency"_a, "reach_depth"_a = 0.0,
        "stride_end"_a = 1.0,
        "Eq. 26 and 29 in the swing frame: (position, velocity) at swing phase s = f_sw t; the "
        "horizontal motion over [0, stride_end] (1: the paper).");
  m.def("step_reflex_trajectory", [](double s, double L, double H, double f, double depth, double phase,
                                     double hold, double lift, double rise) {
          if (!(rise > 0.0 && phase >= 0.0 && phase + rise < 1.0)) {
            throw InvalidParameterError("step_reflex_trajectory: phase >= 0 and rise > 0 with phase + rise < 1 expected, got " +
                                        std::to_string(phase) + " and " + std::to_string(rise));
          }
          Eigen::Vector3d x, v;
          swing_trajectory(s, L, H, f, depth + lift, x, v);
          step_reflex_trajectory(s, L, f, StepReflexShape{phase, hold, lift, rise}, x, v);
          return std::make_pair(x, v);
        }, "s"_a, "step_length"_a, "step_height"_a, "swing_frequency"_a, "reach_depth"_a, "phase"_a, "hold"_a,
        "lift"_a, "rise"_a = 0.2,
        "A swing after a step reflex at swing phase `phase` (not in the paper): (position, velocity) in the "
        "swing frame at s; the foot waits at x = hold while it rises by `lift` over `rise` phases, then moves on "
        "to step_length.");
  m.def("swing_frame_rotation", &swing_frame_rotation, "heading_world"_a, "terrain_roll"_a = 0.0,
        "terrain_pitch"_a = 0.0);

  // estimation/
  m.def("estimate_contact_force",
        nb::overload_cast<const RobotModel&, int, const RefV&>(&estimate_contact_force),
        "model"_a, "foot"_a, "tau_joints"_a, "Eq. 18 on the model's current update: the foot's contact force in W [N].");
  m.def("estimate_contact_force",
        nb::overload_cast<const RobotModel&, int, const RefV&, const RefV&>(&estimate_contact_force),
        "model"_a, "foot"_a, "tau_joints"_a, "qdd"_a, "Eq. 18 with the inertial term (M qdd)_leg.");
  m.def("estimate_base_height", &estimate_base_height, "model"_a, "stance"_a, "Eq. 16, 17 [m].");
}

}  // namespace legato::py
