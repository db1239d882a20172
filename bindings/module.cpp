// nanobind bindings of Legato's C++ core: a thin layer. Python's legato package adds the
// argument checking that needs Python (names, profiles) and the composition sugar.
#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "legato/whole_body_controller.hpp"

namespace nb = nanobind;
using namespace nb::literals;
using namespace legato;

namespace {
using RefV = Eigen::Ref<const Vector>;
using RefM = Eigen::Ref<const Matrix>;
}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "Legato C++ core: whole-body inverse-dynamics controller for quadrupeds";

  // ---- errors: one root, LegatoError, and a subclass per C++ class
  static nb::exception<Error> exc_error(m, "LegatoError", PyExc_RuntimeError);
  static nb::exception<DimensionError> exc_dim(m, "DimensionError", exc_error.ptr());
  static nb::exception<NonFiniteError> exc_nf(m, "NonFiniteError", exc_error.ptr());
  static nb::exception<InvalidParameterError> exc_par(m, "InvalidParameterError", exc_error.ptr());
  static nb::exception<UnknownNameError> exc_name(m, "UnknownNameError", exc_error.ptr());
  static nb::exception<ModelError> exc_model(m, "ModelError", exc_error.ptr());
  static nb::exception<StackError> exc_stack(m, "StackError", exc_error.ptr());
  (void)exc_dim; (void)exc_nf; (void)exc_par; (void)exc_name; (void)exc_model; (void)exc_stack;

  // ---- model
  nb::class_<RobotModel>(m, "RobotModel")
      .def_static("from_urdf_file", &RobotModel::from_urdf_file, "urdf_path"_a, "foot_frames"_a)
      .def_static("from_urdf_string", &RobotModel::from_urdf_string, "urdf_xml"_a, "foot_frames"_a)
      .def_prop_ro("nq", &RobotModel::nq)
      .def_prop_ro("nv", &RobotModel::nv)
      .def_prop_ro("n_joints", &RobotModel::n_joints)
      .def_prop_ro("n_feet", &RobotModel::n_feet)
      .def_prop_ro("joint_names", &RobotModel::joint_names)
      .def_prop_ro("foot_names", &RobotModel::foot_names)
      .def("joint_index", &RobotModel::joint_index, "name"_a)
      .def("foot_index", &RobotModel::foot_index, "name"_a)
      .def_prop_ro("total_mass", &RobotModel::total_mass)
      .def_prop_ro("gravity", &RobotModel::gravity)
      .def_prop_ro("joint_position_lower", &RobotModel::joint_position_lower, nb::rv_policy::copy)
      .def_prop_ro("joint_position_upper", &RobotModel::joint_position_upper, nb::rv_policy::copy)
      .def_prop_ro("joint_torque_limit", &RobotModel::joint_torque_limit, nb::rv_policy::copy)
      .def("update", &RobotModel::update, "quat_base_to_world"_a, "omega_base_local"_a,
           "q_joints"_a, "v_joints"_a)
      .def_prop_ro("q", &RobotModel::q, nb::rv_policy::copy)
      .def_prop_ro("v", &RobotModel::v, nb::rv_policy::copy)
      .def_prop_ro("mass_matrix", &RobotModel::mass_matrix, nb::rv_policy::copy)
      .def_prop_ro("nonlinear_effects", &RobotModel::nonlinear_effects, nb::rv_policy::copy)
      .def_prop_ro("rotation_base_to_world", &RobotModel::rotation_base_to_world, nb::rv_policy::copy)
      .def_prop_ro("rotation_horizontal_to_world", &RobotModel::rotation_horizontal_to_world,
                   nb::rv_policy::copy)
      .def_prop_ro("base_yaw", &RobotModel::base_yaw)
      .def_prop_ro("base_angular_velocity_world", &RobotModel::base_angular_velocity_world)
      .def_prop_ro("feet_jacobian", &RobotModel::feet_jacobian, nb::rv_policy::copy)
      .def_prop_ro("base_orientation_jacobian", &RobotModel::base_orientation_jacobian,
                   nb::rv_policy::copy)
      .def_prop_ro("base_orientation_drift", &RobotModel::base_orientation_drift, nb::rv_policy::copy)
      .def("foot_position_world", [](const RobotModel& r, int i) -> Eigen::Vector3d { return r.foot_position_world(i); }, "foot"_a)
      .def("foot_position_base", &RobotModel::foot_position_base, "foot"_a)
      .def("foot_position_horizontal", &RobotModel::foot_position_horizontal, "foot"_a)
      .def("foot_velocity_world", &RobotModel::foot_velocity_world, "foot"_a)
      .def("foot_jacobian", [](const RobotModel& r, int i) -> Matrix { return r.foot_jacobian(i); }, "foot"_a)
      .def("foot_drift", [](const RobotModel& r, int i) -> Eigen::Vector3d { return r.foot_drift(i); }, "foot"_a)
      .def("inverse_dynamics", [](const RobotModel& r, const RefV& a, const RefV& f) {
             Vector tau(r.nv());
             r.inverse_dynamics(a, f, tau);
             return tau;
           }, "a"_a, "forces"_a);

  // ---- contacts
  nb::class_<ContactParameters>(m, "ContactParameters")
      .def_ro("friction", &ContactParameters::friction)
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
      .def("set_normal", &ContactSet::set_normal, "foot"_a, "normal_world"_a)
      .def("set_force_bounds", &ContactSet::set_force_bounds, "foot"_a, "force_min"_a, "force_max"_a)
      .def("set_normal_force_limit", &ContactSet::set_normal_force_limit, "foot"_a, "value"_a)
      .def("normal_force_limit", &ContactSet::normal_force_limit, "foot"_a)
      .def("parameters", &ContactSet::parameters, "foot"_a, nb::rv_policy::copy)
      .def("effective_bounds", [](const ContactSet& c, int i) {
             Eigen::Vector3d lo, hi;
             c.effective_bounds(i, lo, hi);
             return std::make_pair(lo, hi);
           }, "foot"_a);

  // ---- tasks
  nb::class_<VariableLayout>(m, "VariableLayout")
      .def(nb::init<>())
      .def_static("of", &VariableLayout::of, "model"_a)
      .def_rw("nv", &VariableLayout::nv)
      .def_rw("n_feet", &VariableLayout::n_feet)
      .def_prop_ro("nx", &VariableLayout::nx);

  nb::class_<Task>(m, "Task")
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
      .def("cost", &Task::cost, "x"_a);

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
      .value("IMPEDANCE", PosturalGainMode::Impedance);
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
      .def_prop_rw("gain_mode", &PosturalTask::gain_mode, &PosturalTask::set_gain_mode);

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
      .def("violation", &Constraint::violation, "x"_a);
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
      .def("set_limits", &JointAccelerationBounds::set_limits, "limits"_a);
  nb::class_<TorqueLimitsConstraint, Constraint>(m, "TorqueLimitsConstraint")
      .def(nb::init<const RobotModel&, std::string>(), "model"_a, "name"_a = "torque_limits")
      .def("set_limits", &TorqueLimitsConstraint::set_limits, "limits"_a)
      .def_prop_ro("limits", &TorqueLimitsConstraint::limits, nb::rv_policy::copy);
  nb::class_<LinearConstraint, Constraint>(m, "LinearConstraint")
      .def(nb::init<const VariableLayout&, Constraint::Type, int, std::string>(), "layout"_a,
           "type"_a, "rows"_a, "name"_a = "linear")
      .def("set", &LinearConstraint::set, "C"_a, "lower"_a, "upper"_a);

  // ---- stack (composition sugar lives in Python on top of these)
  nb::class_<Term>(m, "Term")
      .def(nb::init<std::shared_ptr<Task>, double>(), "task"_a, "scale"_a = 1.0)
      .def_rw("task", &Term::task)
      .def_rw("scale", &Term::scale);
  nb::class_<Level>(m, "Level")
      .def(nb::init<>())
      .def_rw("terms", &Level::terms)
      .def_prop_ro("rows", &Level::rows);
  nb::class_<Stack>(m, "Stack")
      .def(nb::init<>())
      .def_rw("levels", &Stack::levels)
      .def_rw("constraints", &Stack::constraints)
      .def_prop_ro("n_levels", &Stack::n_levels)
      .def("describe", &Stack::describe);

  // ---- solver
  nb::enum_<QpStatus>(m, "QpStatus")
      .value("SOLVED", QpStatus::Solved)
      .value("MAX_ITERATIONS", QpStatus::MaxIterations)
      .value("PRIMAL_INFEASIBLE", QpStatus::PrimalInfeasible)
      .value("DUAL_INFEASIBLE", QpStatus::DualInfeasible)
      .value("NON_FINITE", QpStatus::NonFinite)
      .value("FAILED", QpStatus::Failed)
      .value("NOT_RUN", QpStatus::NotRun);
  nb::class_<QpSettings>(m, "QpSettings")
      .def(nb::init<>())
      .def_rw("eps_abs", &QpSettings::eps_abs)
      .def_rw("max_iter", &QpSettings::max_iter)
      .def_rw("warm_start", &QpSettings::warm_start);
  nb::class_<HqpSettings>(m, "HqpSettings")
      .def(nb::init<>())
      .def_rw("regularization", &HqpSettings::regularization)
      .def_rw("force_regularization", &HqpSettings::force_regularization)
      .def_rw("backend", &HqpSettings::backend)
      .def_rw("qp", &HqpSettings::qp);
  nb::class_<QpProblem>(m, "QpProblem")
      .def_ro("H", &QpProblem::H).def_ro("g", &QpProblem::g)
      .def_ro("A", &QpProblem::A).def_ro("b", &QpProblem::b)
      .def_ro("C", &QpProblem::C).def_ro("l", &QpProblem::l).def_ro("u", &QpProblem::u)
      .def_ro("lb", &QpProblem::lb).def_ro("ub", &QpProblem::ub);
  nb::class_<LevelResult>(m, "LevelResult")
      .def_ro("status", &LevelResult::status)
      .def_ro("iterations", &LevelResult::iterations)
      .def_ro("cost", &LevelResult::cost);
  m.def("available_qp_backends", &available_qp_backends);
  m.def(
      "solve_qp",
      [](const RowMatrix& H, const Vector& g, const RowMatrix& A, const Vector& b, const RowMatrix& C,
         const Vector& l, const Vector& u, const Vector& lb, const Vector& ub,
         const std::string& backend, const QpSettings& settings) {
        const int n = static_cast<int>(g.size());
        if (H.rows() != n || H.cols() != n || A.cols() != n || C.cols() != n || b.size() != A.rows() ||
            l.size() != C.rows() || u.size() != C.rows() || lb.size() != n || ub.size() != n) {
          throw DimensionError("solve_qp: H must be n x n, A m_eq x n, C m_in x n, with matching "
                               "b, l, u and bounds of size n = " + std::to_string(n));
        }
        QpProblem p(n, static_cast<int>(A.rows()), static_cast<int>(C.rows()));
        p.H = H; p.g = g; p.A = A; p.b = b; p.C = C; p.l = l; p.u = u; p.lb = lb; p.ub = ub;
        auto solver = make_qp_backend(backend, p.n(), p.n_eq(), p.n_in(), settings);
        Vector x = Vector::Zero(n);
        const QpStatus status = solver->solve(p, x);
        return std::make_pair(status, x);
      },
      "H"_a, "g"_a, "A"_a, "b"_a, "C"_a, "l"_a, "u"_a, "lb"_a, "ub"_a, "backend"_a = "activeset",
      "settings"_a = QpSettings(),
      "Solves one QP with a back-end: min 1/2 x'Hx + g'x s.t. Ax = b, l <= Cx <= u, lb <= x <= ub.");

  nb::enum_<TickStatus>(m, "TickStatus")
      .value("OK", TickStatus::Ok)
      .value("DEGRADED", TickStatus::Degraded)
      .value("FAILED", TickStatus::Failed);
  nb::class_<TickTimings>(m, "TickTimings")
      .def_ro("model_update_us", &TickTimings::model_update_us)
      .def_ro("tasks_us", &TickTimings::tasks_us)
      .def_ro("qp_build_us", &TickTimings::qp_build_us)
      .def_ro("qp_solve_us", &TickTimings::qp_solve_us)
      .def_ro("total_us", &TickTimings::total_us);

  nb::class_<WholeBodyController>(m, "WholeBodyController")
      .def(nb::init<std::shared_ptr<RobotModel>, std::shared_ptr<ContactSet>, Stack, const HqpSettings&>(),
           "model"_a, "contacts"_a, "stack"_a, "settings"_a = HqpSettings())
      .def("update", &WholeBodyController::update, "quat_base_to_world"_a, "omega_base_local"_a,
           "q_joints"_a, "v_joints"_a)
      .def("compute", &WholeBodyController::compute)
      .def_prop_ro("status", &WholeBodyController::status)
      .def_prop_ro("solution", &WholeBodyController::solution, nb::rv_policy::copy)
      .def_prop_ro("joint_accelerations", [](const WholeBodyController& w) -> Vector { return w.joint_accelerations(); })
      .def_prop_ro("contact_forces", [](const WholeBodyController& w) -> Vector { return w.contact_forces(); })
      .def_prop_ro("torques", &WholeBodyController::torques, nb::rv_policy::copy)
      .def_prop_ro("generalized_forces", &WholeBodyController::generalized_forces, nb::rv_policy::copy)
      .def_prop_ro("timings", &WholeBodyController::timings, nb::rv_policy::copy)
      .def_prop_ro("ticks", &WholeBodyController::ticks)
      .def_prop_ro("model", &WholeBodyController::model_ptr)
      .def_prop_ro("contacts", &WholeBodyController::contacts_ptr)
      .def_prop_ro("stack", &WholeBodyController::stack, nb::rv_policy::copy)
      .def_prop_ro("n_levels", [](const WholeBodyController& w) { return w.hqp().n_levels(); })
      .def("level_result", [](const WholeBodyController& w, int k) { return w.hqp().level_result(k); }, "k"_a)
      .def("level_solution", [](const WholeBodyController& w, int k) { return w.hqp().level_solution(k); }, "k"_a)
      .def("problem", [](const WholeBodyController& w, int k) { return w.hqp().problem(k); }, "k"_a)
      .def_prop_ro("backend", [](const WholeBodyController& w) { return std::string(w.hqp().backend_name()); })
      .def("reset_warm_start", [](WholeBodyController& w) { w.hqp().reset_warm_start(); })
      .def("task", &WholeBodyController::task, "name"_a);
}
