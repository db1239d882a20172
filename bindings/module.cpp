// nanobind bindings of Legato's C++ core: a thin layer. Python's legato package adds the
// argument checking that needs Python (names, profiles) and the composition sugar.
#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "legato/locomotion.hpp"
#include "legato/whole_body_controller.hpp"
#include "legato/wpg.hpp"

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
      .def("leg_joints", &RobotModel::leg_joints, "foot"_a)
      .def("hip_position_base", &RobotModel::hip_position_base, "foot"_a)
      .def("com_base", &RobotModel::com_base, "q_joints"_a)
      .def("reference_kinematics", [](const RobotModel& r, const RefV& q) {
             if (q.size() != r.n_joints()) {
               throw DimensionError("q_joints must have size " + std::to_string(r.n_joints()) +
                                    ", got " + std::to_string(q.size()));
             }
             Matrix3X p(3, r.n_feet());
             Matrix J(3 * r.n_feet(), 3);
             r.reference_kinematics(q, p, J);
             return std::make_pair(Matrix(p), J);
           }, "q_joints"_a, "Feet in the base frame (3 x n_feet) and 3 x 3 leg Jacobians (stacked).")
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

  // ---- walking pattern generator (Sec. 3) and estimators (Sec. 2.4)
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
      .def_prop_ro("swing_time", &Gait::swing_time)
      .def_prop_ro("stance_time", &Gait::stance_time)
      .def_prop_ro("swing_frequency", &Gait::swing_frequency)
      .def("validate", &Gait::validate, "n_legs"_a)
      .def_static("trot", &Gait::trot, "cycle_time"_a = 0.9, "duty_factor"_a = 0.55)
      .def_static("crawl", &Gait::crawl, "cycle_time"_a = 2.4, "duty_factor"_a = 0.8)
      .def("__repr__", [](const Gait& g) {
        return "Gait(name='" + g.name + "', cycle_time=" + std::to_string(g.cycle_time) +
               ", duty_factor=" + std::to_string(g.duty_factor) + ")";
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
      .def_prop_ro("gait", &GaitScheduler::gait, nb::rv_policy::copy)
      .def_prop_ro("gait_change_pending", &GaitScheduler::gait_change_pending)
      .def_prop_ro("phase", &GaitScheduler::phase)
      .def_prop_ro("cycles", &GaitScheduler::cycles);
  nb::class_<FootholdPlan>(m, "FootholdPlan")
      .def_ro("linear", &FootholdPlan::linear)
      .def_ro("angular", &FootholdPlan::angular)
      .def_ro("offset", &FootholdPlan::offset)
      .def_ro("delta", &FootholdPlan::delta)
      .def_ro("length", &FootholdPlan::length)
      .def_ro("heading", &FootholdPlan::heading);
  m.def("plan_foothold", &plan_foothold, "velocity"_a, "yaw_rate"_a, "swing_frequency"_a, "hip"_a,
        "virtual_foothold"_a, "foot"_a, "Eq. 19 to 25, in the horizontal frame H.");
  m.def("swing_trajectory", [](double s, double L, double H, double f, double depth) {
          Eigen::Vector3d x, v;
          swing_trajectory(s, L, H, f, depth, x, v);
          return std::make_pair(x, v);
        }, "s"_a, "step_length"_a, "step_height"_a, "swing_frequency"_a, "reach_depth"_a = 0.0,
        "Eq. 26 and 29 in the swing frame: (position, velocity) at swing phase s = f_sw t.");
  m.def("swing_frame_rotation", &swing_frame_rotation, "heading_world"_a, "terrain_roll"_a = 0.0,
        "terrain_pitch"_a = 0.0);
  m.def("estimate_contact_force",
        nb::overload_cast<const RobotModel&, int, const Eigen::Ref<const Vector>&>(&estimate_contact_force),
        "model"_a, "foot"_a, "tau_joints"_a, "Eq. 18 on the model's current update: the foot's contact force in W [N].");
  m.def("estimate_contact_force",
        nb::overload_cast<const RobotModel&, int, const Eigen::Ref<const Vector>&, const Eigen::Ref<const Vector>&>(&estimate_contact_force),
        "model"_a, "foot"_a, "tau_joints"_a, "qdd"_a, "Eq. 18 with the inertial term (M qdd)_leg.");
  m.def("estimate_base_height", &estimate_base_height, "model"_a, "stance"_a, "Eq. 16, 17 [m].");

  nb::enum_<LegPhase>(m, "LegPhase").value("STANCE", LegPhase::Stance).value("SWING", LegPhase::Swing);
  nb::enum_<LocomotionMode>(m, "LocomotionMode")
      .value("IDLE", LocomotionMode::Idle)
      .value("STANDING_UP", LocomotionMode::StandingUp)
      .value("STANDING", LocomotionMode::Standing)
      .value("WALKING", LocomotionMode::Walking)
      .value("STANDING_DOWN", LocomotionMode::StandingDown)
      .value("DOWN", LocomotionMode::Down);
  nb::class_<LocomotionParameters>(m, "LocomotionParameters")
      .def(nb::init<>())
      .def_rw("dt", &LocomotionParameters::dt)
      .def_rw("contact_threshold", &LocomotionParameters::contact_threshold)
      .def_rw("haptic_enable_phase", &LocomotionParameters::haptic_enable_phase)
      .def_rw("step_height", &LocomotionParameters::step_height)
      .def_rw("clik_gain", &LocomotionParameters::clik_gain)
      .def_rw("reach_depth", &LocomotionParameters::reach_depth)
      .def_rw("touchdown_timeout_phase", &LocomotionParameters::touchdown_timeout_phase)
      .def_rw("load_time", &LocomotionParameters::load_time)
      .def_rw("stand_up_time", &LocomotionParameters::stand_up_time)
      .def_rw("stand_down_time", &LocomotionParameters::stand_down_time)
      .def_rw("nominal_height", &LocomotionParameters::nominal_height)
      .def_rw("yaw_tracking_window", &LocomotionParameters::yaw_tracking_window)
      .def_rw("orientation_kp", &LocomotionParameters::orientation_kp)
      .def_rw("orientation_kd", &LocomotionParameters::orientation_kd)
      .def_rw("joint_acceleration_limit", &LocomotionParameters::joint_acceleration_limit)
      .def_rw("height_rate", &LocomotionParameters::height_rate)
      .def_rw("height_estimate_rate", &LocomotionParameters::height_estimate_rate)
      .def_rw("max_height_correction", &LocomotionParameters::max_height_correction)
      .def_rw("linear_acceleration_limit", &LocomotionParameters::linear_acceleration_limit)
      .def_rw("max_stride", &LocomotionParameters::max_stride)
      .def_rw("yaw_acceleration_limit", &LocomotionParameters::yaw_acceleration_limit)
      .def_rw("orientation_rate", &LocomotionParameters::orientation_rate)
      .def_rw("stance_kp", &LocomotionParameters::stance_kp)
      .def_rw("stance_kd", &LocomotionParameters::stance_kd)
      .def_rw("swing_kp", &LocomotionParameters::swing_kp)
      .def_rw("swing_kd", &LocomotionParameters::swing_kd)
      .def_rw("nominal_posture", &LocomotionParameters::nominal_posture)
      .def_rw("rest_posture", &LocomotionParameters::rest_posture)
      .def_rw("terrain_rpy", &LocomotionParameters::terrain_rpy)
      .def_rw("swing_impedance", &LocomotionParameters::swing_impedance)
      .def_rw("min_stance_legs", &LocomotionParameters::min_stance_legs)
      .def_rw("center_footholds_on_com", &LocomotionParameters::center_footholds_on_com)
      .def_rw("contact_estimator_acceleration", &LocomotionParameters::contact_estimator_acceleration)
      .def_rw("acceleration_filter_time", &LocomotionParameters::acceleration_filter_time)
      .def_rw("carry_stance_lag", &LocomotionParameters::carry_stance_lag)
      .def_rw("torque_limits", &LocomotionParameters::torque_limits)
      .def_rw("terrain_estimation", &LocomotionParameters::terrain_estimation)
      .def_rw("terrain_filter_time", &LocomotionParameters::terrain_filter_time)
      .def_rw("terrain_max_inclination", &LocomotionParameters::terrain_max_inclination);
  nb::class_<LocomotionCommand>(m, "LocomotionCommand")
      .def(nb::init<>())
      .def_rw("twist", &LocomotionCommand::twist)
      .def_rw("rpy", &LocomotionCommand::rpy)
      .def_rw("height", &LocomotionCommand::height)
      .def_rw("step_height", &LocomotionCommand::step_height);
  nb::class_<LocomotionTimings>(m, "LocomotionTimings")
      .def_ro("model_us", &LocomotionTimings::model_us)
      .def_ro("wpg_us", &LocomotionTimings::wpg_us)
      .def_ro("wbc_us", &LocomotionTimings::wbc_us)
      .def_ro("total_us", &LocomotionTimings::total_us);
  nb::class_<LocomotionController>(m, "LocomotionController", nb::dynamic_attr())
      .def(nb::init<std::shared_ptr<RobotModel>, const LocomotionParameters&, const std::vector<Gait>&,
                    const std::string&, const HqpSettings&, double, double, double>(),
           "model"_a, "parameters"_a, "gaits"_a, "stack"_a = "S1", "settings"_a = HqpSettings(),
           "friction"_a = 0.8, "s1_contact_weight"_a = 1e6, "s1_orientation_weight"_a = 1e3)
      .def("update", &LocomotionController::update, "quat"_a, "gyro"_a, "q"_a, "dq"_a, "tau_measured"_a,
           nb::rv_policy::reference_internal,
           "One tick from the sensors; returns the torques (a view, valid until the next tick).")
      .def("set_command", &LocomotionController::set_command, "command"_a)
      .def_prop_ro("command", &LocomotionController::command, nb::rv_policy::copy)
      .def_prop_ro("twist", &LocomotionController::twist, nb::rv_policy::copy)
      .def("stand_up", &LocomotionController::stand_up)
      .def("stand_down", &LocomotionController::stand_down)
      .def("start_walking", &LocomotionController::start_walking)
      .def("stop_walking", &LocomotionController::stop_walking)
      .def("set_gait", &LocomotionController::set_gait, "name"_a)
      .def("set_gait_timing", &LocomotionController::set_gait_timing, "cycle_time"_a, "duty_factor"_a)
      .def_prop_ro("mode", &LocomotionController::mode)
      .def_prop_ro("walk_requested", &LocomotionController::walk_requested)
      .def_prop_ro("time", &LocomotionController::time)
      .def_prop_ro("gait", &LocomotionController::gait, nb::rv_policy::copy)
      .def_prop_ro("gait_index", &LocomotionController::gait_index)
      .def_prop_ro("gaits", &LocomotionController::gaits, nb::rv_policy::copy)
      .def_prop_ro("gait_phase", [](const LocomotionController& c) { return c.scheduler().phase(); })
      .def_prop_ro("gait_change_pending", [](const LocomotionController& c) { return c.scheduler().gait_change_pending(); })
      .def("leg_phase", &LocomotionController::leg_phase, "leg"_a)
      .def("swing_phase", &LocomotionController::swing_phase, "leg"_a)
      .def("contact_detected", &LocomotionController::contact_detected, "leg"_a)
      .def("foothold", &LocomotionController::foothold, "leg"_a, nb::rv_policy::copy)
      .def_prop_ro("estimated_forces", &LocomotionController::estimated_forces, nb::rv_policy::reference_internal)
      .def_prop_ro("estimated_height", &LocomotionController::estimated_height)
      .def_prop_ro("height_reference", &LocomotionController::height_reference)
      .def_prop_ro("foot_reference", &LocomotionController::foot_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("foot_velocity_reference", &LocomotionController::foot_velocity_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("joint_reference", &LocomotionController::joint_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("joint_velocity_reference", &LocomotionController::joint_velocity_reference, nb::rv_policy::reference_internal)
      .def_prop_ro("orientation_reference_rpy", &LocomotionController::orientation_reference_rpy, nb::rv_policy::copy)
      .def_prop_ro("terrain_inclination", &LocomotionController::terrain_inclination, nb::rv_policy::copy)
      .def_prop_ro("torques", &LocomotionController::torques, nb::rv_policy::reference_internal)
      .def_prop_ro("late_touchdowns", &LocomotionController::late_touchdowns)
      .def_prop_ro("touchdowns", &LocomotionController::touchdowns)
      .def_prop_ro("saturated_ticks", &LocomotionController::saturated_ticks)
      .def_prop_ro("timings", &LocomotionController::timings, nb::rv_policy::copy)
      .def_prop_ro("parameters", [](const LocomotionController& c) { return c.parameters(); })
      .def_prop_ro("wbc", [](LocomotionController& c) -> WholeBodyController& { return c.wbc(); },
                   nb::rv_policy::reference_internal)
      .def_prop_ro("orientation_task", [](LocomotionController& c) { return c.tasks().orientation; })
      .def_prop_ro("posture_task", [](LocomotionController& c) { return c.tasks().posture; })
      .def_prop_ro("contacts", [](LocomotionController& c) { return c.wbc().contacts_ptr(); })
      .def("log_fields", [](const LocomotionController& c) {
             std::vector<std::string> f = {"mode", "gait_index", "gait_phase", "height_estimate", "height_reference",
                                           "roll_reference", "pitch_reference", "yaw_reference"};
             const int nf = c.wbc().layout().n_feet, n = c.wbc().layout().nv - 6;
             const char* xyz[3] = {"x", "y", "z"};
             for (int i = 0; i < nf; ++i) f.push_back("leg_phase_" + std::to_string(i));
             for (int i = 0; i < nf; ++i) f.push_back("swing_phase_" + std::to_string(i));
             for (int i = 0; i < nf; ++i) f.push_back("contact_detected_" + std::to_string(i));
             for (int i = 0; i < nf; ++i) for (int k = 0; k < 3; ++k) f.push_back("force_estimate_" + std::to_string(i) + "_" + xyz[k]);
             for (int i = 0; i < nf; ++i) for (int k = 0; k < 3; ++k) f.push_back("foot_reference_" + std::to_string(i) + "_" + xyz[k]);
             for (int i = 0; i < nf; ++i) for (int k = 0; k < 3; ++k) f.push_back("wbc_force_" + std::to_string(i) + "_" + xyz[k]);
             for (int j = 0; j < n; ++j) f.push_back("q_reference_" + std::to_string(j));
             for (int j = 0; j < n; ++j) f.push_back("dq_reference_" + std::to_string(j));
             for (int j = 0; j < n; ++j) f.push_back("tau_" + std::to_string(j));
             for (const char* s : {"wbc_status", "time_total_us", "time_wpg_us", "time_wbc_us",
                                   "time_model_us", "time_qp_solve_us", "terrain_roll", "terrain_pitch"}) f.push_back(s);
             return f;
           }, "Names of the columns write_log fills, in order.")
      .def("write_log", [](const LocomotionController& c, nb::ndarray<double, nb::ndim<1>, nb::c_contig, nb::device::cpu> out) {
             const int nf = c.wbc().layout().n_feet, n = c.wbc().layout().nv - 6;
             const size_t size = 8 + 3 * nf + 9 * nf + 3 * n + 8;
             if (out.shape(0) != size) {
               throw DimensionError("write_log: the row must have " + std::to_string(size) + " entries, got " +
                                    std::to_string(out.shape(0)));
             }
             double* o = out.data();
             *o++ = static_cast<double>(c.mode());
             *o++ = static_cast<double>(c.gait_index());
             *o++ = c.scheduler().phase();
             *o++ = c.estimated_height();
             *o++ = c.height_reference();
             for (int k = 0; k < 3; ++k) *o++ = c.orientation_reference_rpy()(k);
             for (int i = 0; i < nf; ++i) *o++ = static_cast<double>(c.leg_phase(i));
             for (int i = 0; i < nf; ++i) *o++ = c.swing_phase(i);
             for (int i = 0; i < nf; ++i) *o++ = c.contact_detected(i) ? 1.0 : 0.0;
             for (int i = 0; i < nf; ++i) for (int k = 0; k < 3; ++k) *o++ = c.estimated_forces()(k, i);
             for (int i = 0; i < nf; ++i) for (int k = 0; k < 3; ++k) *o++ = c.foot_reference()(k, i);
             const auto F = c.wbc().contact_forces();
             for (int i = 0; i < 3 * nf; ++i) *o++ = F(i);
             for (int j = 0; j < n; ++j) *o++ = c.joint_reference()(j);
             for (int j = 0; j < n; ++j) *o++ = c.joint_velocity_reference()(j);
             for (int j = 0; j < n; ++j) *o++ = c.torques()(j);
             *o++ = static_cast<double>(c.wbc().status());
             *o++ = c.timings().total_us;
             *o++ = c.timings().wpg_us;
             *o++ = c.timings().wbc_us;
             *o++ = c.timings().model_us;
             *o++ = c.wbc().timings().qp_solve_us;
             *o++ = c.terrain_inclination().x();
             *o++ = c.terrain_inclination().y();
           }, "row"_a, "Writes this tick's diagnostics into a float64 row (see log_fields); no allocation.");
}
