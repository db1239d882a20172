// wbc/: contacts, tasks, constraints, the stack algebra (Eq. 14, 15 in the paper's notation),
// the standard stacks S1 and S3, and the whole-body controller.
#include <optional>

#include "common.hpp"

namespace legato::py {

namespace {

std::optional<Level> as_level(nb::handle h) {
  if (nb::isinstance<Level>(h)) return nb::cast<Level>(h);
  if (nb::isinstance<Task>(h)) return Level(nb::cast<std::shared_ptr<Task>>(h));
  return std::nullopt;
}

std::optional<Stack> as_stack(nb::handle h) {
  if (nb::isinstance<Stack>(h)) return nb::cast<Stack>(h);
  if (auto level = as_level(h)) return Stack(*level);
  return std::nullopt;
}

std::optional<double> as_weight(nb::handle h) {
  if (PyBool_Check(h.ptr()) || !(PyFloat_Check(h.ptr()) || PyLong_Check(h.ptr()))) return std::nullopt;
  return nb::cast<double>(h);
}

std::string py_type_name(nb::handle h) { return Py_TYPE(h.ptr())->tp_name; }

/// The operators of the paper's notation on Task, Level and Stack: `+` same level, `w *` a
/// weight inside the level, `/` a lower priority, `<<` a constraint on every level. Python's
/// precedence is C++'s: `/` binds tighter than `+`, `<<` looser than both.
template <typename Class>
void add_stack_operators(Class& cls, bool level_like) {
  if (level_like) {
    cls.def("__add__", [](nb::handle a, nb::handle b) -> nb::object {
      auto lb = as_level(b);
      if (!lb) return nb::borrow(Py_NotImplemented);
      return nb::cast(sum(*as_level(a), *lb));
    });
    cls.def("__mul__", [](nb::handle a, nb::handle w) -> nb::object {
      auto weight = as_weight(w);
      if (!weight) return nb::borrow(Py_NotImplemented);
      return nb::cast(scale(*weight, *as_level(a)));
    });
    cls.def("__rmul__", [](nb::handle a, nb::handle w) -> nb::object {
      auto weight = as_weight(w);
      if (!weight) return nb::borrow(Py_NotImplemented);
      return nb::cast(scale(*weight, *as_level(a)));
    });
  }
  cls.def("__truediv__", [](nb::handle a, nb::handle b) -> nb::object {
    auto sb = as_stack(b);
    if (!sb) return nb::borrow(Py_NotImplemented);
    return nb::cast(priority(*as_stack(a), *sb));
  });
  cls.def("__lshift__", [](nb::handle a, nb::handle c) {
    if (!nb::isinstance<Constraint>(c)) {
      throw StackError("'<<' expects a Constraint, got " + py_type_name(c));
    }
    Stack s = *as_stack(a);
    s.add_constraint(nb::cast<std::shared_ptr<Constraint>>(c));
    return s;
  });
}

std::string describe_level(const Level& level) {
  Stack s(level);
  return s.describe();
}

}  // namespace

void bind_wbc(nb::module_& m) {
  // ---- contacts
  nb::class_<ContactParameters>(m, "ContactParameters")
      .def_ro("friction", &ContactParameters::friction)
      .def_ro("friction_margin", &ContactParameters::friction_margin)
      .def_ro("effective_friction", &ContactParameters::effective_friction)
      .def_ro("normal", &ContactParameters::normal)
      .def_ro("force_min", &ContactParameters::force_min)
      .def_ro("force_max", &ContactParameters::force_max);
  nb::class_<ContactSet>(m, "ContactSet")
      .def(nb::init<int>(), "n_feet"_a)
      .def_prop_ro("size", &ContactSet::size)
      .def("set_stance", &ContactSet::set_stance, "foot"_a, "in_stance"_a)
      .def("in_stance", &ContactSet::in_stance, "foot"_a)
      .def_prop_ro("n_stance", &ContactSet::n_stance)
      .def("set_friction", &ContactSet::set_friction, "foot"_a, "mu"_a)
      .def("set_friction_margin", &ContactSet::set_friction_margin, "foot"_a, "angle"_a)
      .def("set_normal", &ContactSet::set_normal, "foot"_a, "normal_world"_a)
      .def("set_force_bounds", &ContactSet::set_force_bounds, "foot"_a, "force_min"_a, "force_max"_a)
      .def("set_normal_force_limit", &ContactSet::set_normal_force_limit, "foot"_a, "value"_a)
      .def("normal_force_limit", &ContactSet::normal_force_limit, "foot"_a)
      .def("parameters", &ContactSet::parameters, "foot"_a, nb::rv_policy::copy)
      .def("effective_bounds", [](const ContactSet& c, int i) {
             Eigen::Vector3d lo, hi;
             c.effective_bounds(i, lo, hi);
             return std::make_pair(lo, hi);
           }, "foot"_a)
      .def("__repr__", [](const ContactSet& c) {
             std::string s = "ContactSet(stance=[";
             for (int i = 0; i < c.size(); ++i) s += std::string(i ? ", " : "") + (c.in_stance(i) ? "True" : "False");
             return s + "])";
           });

  // ---- tasks
  nb::class_<VariableLayout>(m, "VariableLayout")
      .def(nb::init<>())
      .def_static("of", &VariableLayout::of, "model"_a)
      .def_rw("nv", &VariableLayout::nv)
      .def_rw("n_feet", &VariableLayout::n_feet)
      .def_prop_ro("nx", &VariableLayout::nx)
      .def("__repr__", [](const VariableLayout& l) {
             return "VariableLayout(nv=" + std::to_string(l.nv) + ", n_feet=" + std::to_string(l.n_feet) +
                    ", nx=" + std::to_string(l.nx()) + ")";
           });

  auto task = nb::class_<Task>(m, "Task")
      .def_prop_ro("name", &Task::name)
      .def_prop_ro("rows", &Task::rows)
      .def_prop_ro("layout", &Task::layout)
      .def("update", &Task::update, "model"_a, "contacts"_a)
      .def_prop_ro("A", &Task::A, nb::rv_policy::copy)
      .def_prop_ro("b", &Task::b, nb::rv_policy::copy)
      .def("set_weight", &Task::set_weight, "w"_a)
      .def("set_weight_diagonal", &Task::set_weight_diagonal, "w"_a)
      .def("set_weight_matrix", &Task::set_weight_matrix, "W"_a)
      .def_prop_ro("weight", &Task::weight, nb::rv_policy::copy)
      .def("cost", &Task::cost, "x"_a)
      .def("__repr__", [](nb::handle self) {
             const Task& t = nb::cast<const Task&>(self);
             return py_type_name(self) + "('" + t.name() + "', rows=" + std::to_string(t.rows()) + ")";
           });
  add_stack_operators(task, true);

  nb::class_<ContactTask, Task>(m, "ContactTask")
      .def(nb::init<const RobotModel&, int, std::string>(), "model"_a, "foot"_a, "name"_a = "")
      .def_prop_ro("foot", &ContactTask::foot);

  nb::enum_<OrientationFrame>(m, "OrientationFrame")
      .value("WORLD", OrientationFrame::World)
      .value("HORIZONTAL", OrientationFrame::Horizontal);
  nb::class_<OrientationTask, Task>(m, "OrientationTask")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "orientation")
      .def("set_gains", &OrientationTask::set_gains, "kp"_a, "kd"_a)
      .def_prop_ro("kp", &OrientationTask::kp)
      .def_prop_ro("kd", &OrientationTask::kd)
      .def("set_reference", &OrientationTask::set_reference, "quat_xyzw"_a, "frame"_a,
           "omega_d"_a, "omegadot_d"_a)
      .def("set_reference_rpy", &OrientationTask::set_reference_rpy, "roll"_a, "pitch"_a, "yaw"_a,
           "frame"_a = OrientationFrame::Horizontal)
      .def_prop_ro("error", &OrientationTask::error)
      .def_prop_ro("desired_rotation_world", &OrientationTask::desired_rotation_world);
  m.def("orientation_error_world", [](const Eigen::Vector4d& actual, const Eigen::Vector4d& desired) {
          return orientation_error_world(Eigen::Quaterniond(actual[3], actual[0], actual[1], actual[2]).normalized(),
                                         Eigen::Quaterniond(desired[3], desired[0], desired[1], desired[2]).normalized());
        }, "actual_xyzw"_a, "desired_xyzw"_a);

  nb::enum_<PosturalGainMode>(m, "PosturalGainMode")
      .value("ACCELERATION", PosturalGainMode::Acceleration)
      .value("IMPEDANCE", PosturalGainMode::Impedance)
      .value("MIXED", PosturalGainMode::Mixed);
  nb::class_<PosturalTask, Task>(m, "PosturalTask")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "posture")
      .def("set_gains", &PosturalTask::set_gains, "kp"_a, "kd"_a)
      .def("set_joint_gains", &PosturalTask::set_joint_gains, "joint"_a, "kp"_a, "kd"_a)
      .def_prop_ro("kp", &PosturalTask::kp, nb::rv_policy::copy)
      .def_prop_ro("kd", &PosturalTask::kd, nb::rv_policy::copy)
      .def("set_reference", nb::overload_cast<const RefV&, const RefV&>(&PosturalTask::set_reference),
           "q_d"_a, "dq_d"_a)
      .def("set_reference",
           nb::overload_cast<const RefV&, const RefV&, const RefV&>(&PosturalTask::set_reference),
           "q_d"_a, "dq_d"_a, "ddq_d"_a)
      .def_prop_ro("q_reference", &PosturalTask::q_reference, nb::rv_policy::copy)
      .def_prop_ro("dq_reference", &PosturalTask::dq_reference, nb::rv_policy::copy)
      .def_prop_rw("gain_mode", &PosturalTask::gain_mode, &PosturalTask::set_gain_mode,
                   "Every leg's gain mode (MIXED when legs differ).")
      .def("set_leg_gain_mode", &PosturalTask::set_leg_gain_mode, "foot"_a, "mode"_a)
      .def("leg_gain_mode", &PosturalTask::leg_gain_mode, "foot"_a);
  m.def("leg_impedance_acceleration", &leg_impedance_acceleration, "model"_a, "foot"_a, "tau_r"_a,
        "Eq. A3 on one leg: M_ll^-1 tau_r, the leg's own inertia block at the model's update.");

  nb::class_<LinearTask, Task>(m, "LinearTask")
      .def(nb::init<const VariableLayout&, int, std::string>(), "layout"_a, "rows"_a, "name"_a = "linear")
      .def("set", &LinearTask::set, "A"_a, "b"_a);

  // ---- constraints
  nb::class_<Constraint> cons(m, "Constraint");
  nb::enum_<Constraint::Type>(cons, "Type")
      .value("EQUALITY", Constraint::Type::Equality)
      .value("INEQUALITY", Constraint::Type::Inequality)
      .value("BOUNDS", Constraint::Type::Bounds);
  cons.def_prop_ro("name", &Constraint::name)
      .def_prop_ro("type", &Constraint::type)
      .def_prop_ro("rows", &Constraint::rows)
      .def("update", &Constraint::update, "model"_a, "contacts"_a)
      .def_prop_ro("C", &Constraint::C, nb::rv_policy::copy)
      .def_prop_ro("lower", &Constraint::lower, nb::rv_policy::copy)
      .def_prop_ro("upper", &Constraint::upper, nb::rv_policy::copy)
      .def("violation", &Constraint::violation, "x"_a)
      .def("__repr__", [](nb::handle self) {
             const Constraint& c = nb::cast<const Constraint&>(self);
             return py_type_name(self) + "('" + c.name() + "', rows=" + std::to_string(c.rows()) + ")";
           });
  nb::class_<DynamicsConstraint, Constraint>(m, "DynamicsConstraint")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "dynamics");
  nb::class_<FrictionConeConstraint, Constraint>(m, "FrictionConeConstraint")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "friction_cone");
  nb::class_<ForceBoundsConstraint, Constraint>(m, "ForceBoundsConstraint")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "force_bounds");
  nb::class_<JointAccelerationBounds, Constraint>(m, "JointAccelerationBounds")
      .def(nb::init<const RobotModel&, double, std::string>(), "model"_a, "limit"_a = 500.0,
           "name"_a = "joint_acceleration")
      .def("set_limit", &JointAccelerationBounds::set_limit, "limit"_a)
      .def("set_limits", &JointAccelerationBounds::set_limits, "limits"_a)
      .def("set_end_stops", &JointAccelerationBounds::set_end_stops, "tolerance"_a)
      .def_prop_ro("end_stop_tolerance", &JointAccelerationBounds::end_stop_tolerance);
  nb::class_<TorqueLimitsConstraint, Constraint>(m, "TorqueLimitsConstraint")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "torque_limits")
      .def("set_limits", &TorqueLimitsConstraint::set_limits, "limits"_a)
      .def_prop_rw("scale", &TorqueLimitsConstraint::scale, &TorqueLimitsConstraint::set_scale)
      .def_prop_rw("enabled", &TorqueLimitsConstraint::enabled, &TorqueLimitsConstraint::set_enabled)
      .def_prop_ro("limits", &TorqueLimitsConstraint::limits, nb::rv_policy::copy);
  nb::class_<LinearConstraint, Constraint>(m, "LinearConstraint")
      .def(nb::init<const VariableLayout&, Constraint::Type, int, std::string>(), "layout"_a,
           "type"_a, "rows"_a, "name"_a = "linear")
      .def("set", &LinearConstraint::set, "C"_a, "lower"_a, "upper"_a);

  // ---- the stack and its notation
  nb::class_<Term>(m, "Term")
      .def(nb::init<std::shared_ptr<Task>, double>(), "task"_a, "scale"_a = 1.0)
      .def_rw("task", &Term::task)
      .def_rw("scale", &Term::scale);
  auto level = nb::class_<Level>(m, "Level")
      .def(nb::init<>())
      .def("__init__", [](Level* l, std::shared_ptr<Task> t) { new (l) Level(std::move(t)); }, "task"_a)
      .def_rw("terms", &Level::terms)
      .def_prop_ro("rows", &Level::rows)
      .def("__repr__", [](const Level& l) { return "Level(" + describe_level(l) + ")"; });
  add_stack_operators(level, true);
  auto stack = nb::class_<Stack>(m, "Stack")
      .def(nb::init<>())
      .def("__init__", [](Stack* s, const Level& l) { new (s) Stack(l); }, "level"_a)
      .def_rw("levels", &Stack::levels)
      .def_rw("constraints", &Stack::constraints)
      .def_prop_ro("n_levels", &Stack::n_levels)
      .def("describe", &Stack::describe)
      .def("__repr__", [](const Stack& s) { return "Stack(" + s.describe() + ")"; });
  add_stack_operators(stack, false);

  nb::enum_<StackKind>(m, "StackKind").value("S1", StackKind::S1).value("S3", StackKind::S3);
  m.def("parse_stack_kind", &parse_stack_kind, "name"_a, "'S1' or 'S3' (either case); UnknownNameError otherwise.");
  nb::class_<S1Weights>(m, "S1Weights")
      .def(nb::init<>())
      .def("__init__", [](S1Weights* w, double c, double o, double p) { new (w) S1Weights{c, o, p}; },
           "contact"_a, "orientation"_a, "posture"_a = 1.0)
      .def_rw("contact", &S1Weights::contact)
      .def_rw("orientation", &S1Weights::orientation)
      .def_rw("posture", &S1Weights::posture)
      .def("__repr__", [](const S1Weights& w) {
             std::ostringstream os;
             os << "S1Weights(contact=" << w.contact << ", orientation=" << w.orientation
                << ", posture=" << w.posture << ")";
             return os.str();
           });
  nb::class_<StandardTasks>(m, "StandardTasks", "The paper's tasks (Eq. 7-9) and constraints (Eq. 4, 10-12) for a robot.")
      .def(nb::init<const RobotModel&>(), "model"_a)
      .def_ro("contacts", &StandardTasks::contacts)
      .def_ro("orientation", &StandardTasks::orientation)
      .def_ro("posture", &StandardTasks::posture)
      .def_ro("dynamics", &StandardTasks::dynamics)
      .def_ro("friction", &StandardTasks::friction)
      .def_ro("joint_acceleration", &StandardTasks::joint_acceleration)
      .def_ro("force_bounds", &StandardTasks::force_bounds)
      .def("all_contacts", &StandardTasks::all_contacts)
      .def("constraints", &StandardTasks::constraints)
      .def("s3", &StandardTasks::s3, "Eq. 14: contacts / orientation / posture << C_fb << C_fc << C_qdd << C_Fc.")
      .def("s1", &StandardTasks::s1, "weights"_a = S1Weights(),
           "Eq. 15: one level, w_c contacts + w_o orientation + w_p posture, the same constraints.")
      .def("stack", [](const StandardTasks& t, const std::string& name, const S1Weights& w) {
             return t.stack(parse_stack_kind(name), w);
           }, "name"_a, "weights"_a = S1Weights(), "The stack named 'S1' or 'S3'.");
  m.def("configure_tasks", &configure_tasks, "tasks"_a, "parameters"_a,
        "Stance postural gains, nominal posture, orientation gains, joint acceleration bound.");

  // ---- the whole-body controller
  nb::enum_<TickStatus>(m, "TickStatus")
      .value("OK", TickStatus::Ok)
      .value("DEGRADED", TickStatus::Degraded)
      .value("FAILED", TickStatus::Failed)
      .value("CLIPPED", TickStatus::Clipped);
  nb::class_<TickTimings>(m, "TickTimings")
      .def_ro("model_update_us", &TickTimings::model_update_us)
      .def_ro("tasks_us", &TickTimings::tasks_us)
      .def_ro("qp_build_us", &TickTimings::qp_build_us)
      .def_ro("qp_solve_us", &TickTimings::qp_solve_us)
      .def_ro("total_us", &TickTimings::total_us);
  nb::class_<WholeBodyController>(m, "WholeBodyController")
      .def(nb::init<std::shared_ptr<RobotModel>, std::shared_ptr<ContactSet>, Stack, const HqpSettings&>(),
           "model"_a.none(), "contacts"_a.none(), "stack"_a, "settings"_a = HqpSettings())
      .def("update", &WholeBodyController::update, "quat_base_to_world"_a, "omega_base_local"_a,
           "q_joints"_a, "v_joints"_a)
      .def("compute", &WholeBodyController::compute)
      .def_prop_ro("status", &WholeBodyController::status)
      .def_prop_ro("solution", &WholeBodyController::solution, nb::rv_policy::copy)
      .def_prop_ro("joint_accelerations", [](const WholeBodyController& w) -> Vector { return w.joint_accelerations(); })
      .def_prop_ro("contact_forces", [](const WholeBodyController& w) -> Vector { return w.contact_forces(); })
      .def_prop_ro("torques", &WholeBodyController::torques, nb::rv_policy::copy)
      .def_prop_ro("clip_excess", &WholeBodyController::clip_excess)
      .def_prop_ro("clipped_ticks", &WholeBodyController::clipped_ticks)
      .def_prop_rw("clip_tolerance", &WholeBodyController::clip_tolerance, &WholeBodyController::set_clip_tolerance)
      .def_prop_ro("generalized_forces", &WholeBodyController::generalized_forces, nb::rv_policy::copy)
      .def_prop_ro("timings", &WholeBodyController::timings, nb::rv_policy::copy)
      .def_prop_ro("ticks", &WholeBodyController::ticks)
      .def_prop_ro("model", &WholeBodyController::model_ptr)
      .def_prop_ro("contacts", &WholeBodyController::contacts_ptr)
      .def_prop_ro("layout", &WholeBodyController::layout)
      .def_prop_ro("stack", &WholeBodyController::stack, nb::rv_policy::copy)
      .def_prop_ro("n_levels", [](const WholeBodyController& w) { return w.hqp().n_levels(); })
      .def("level_result", [](const WholeBodyController& w, int k) { return w.hqp().level_result(k); }, "k"_a)
      .def("level_solution", [](const WholeBodyController& w, int k) { return w.hqp().level_solution(k); }, "k"_a)
      .def("problem", [](const WholeBodyController& w, int k) { return w.hqp().problem(k); }, "k"_a)
      .def_prop_ro("backend", [](const WholeBodyController& w) { return std::string(w.hqp().backend_name()); })
      .def("reset_warm_start", [](WholeBodyController& w) { w.hqp().reset_warm_start(); })
      .def("task", &WholeBodyController::task, "name"_a)
      .def("__repr__", [](const WholeBodyController& w) {
             return "WholeBodyController(stack='" + w.stack().describe() + "', backend='" +
                    w.hqp().backend_name() + "', status=" + to_string(w.status()) + ")";
           });
}

}  // namespace legato::py
