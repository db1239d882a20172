// model/: RobotModel.
#include "common.hpp"

namespace legato::py {

void bind_model(nb::module_& m) {
  nb::class_<RobotModel>(m, "RobotModel",
                         "The floating-base model of a quadruped from its URDF (Pinocchio), evaluated "
                         "from the IMU and the joint sensors only.")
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
      .def_prop_ro("joint_velocity_limit", &RobotModel::joint_velocity_limit, nb::rv_policy::copy)
      .def_prop_rw("armature", &RobotModel::armature,
                   [](RobotModel& r, const RefV& a) { r.set_armature(a); },
                   "Rotor inertia at each joint [kg m^2], added to M's diagonal")
      .def("set_joint_torque_limit", &RobotModel::set_joint_torque_limit, "limit"_a,
           "Replaces the URDF's effort limits [N m]")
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
      .def("leg_jacobian", &RobotModel::leg_jacobian, "foot"_a)
      .def("leg_mass_matrix", &RobotModel::leg_mass_matrix, "foot"_a)
      .def("legs_to_joints", &RobotModel::legs_to_joints, "per_leg"_a,
           "A joint vector (model order) from one (hip, thigh, knee) triple per foot (feet order).")
      .def("hip_position_base", &RobotModel::hip_position_base, "foot"_a)
      .def("com_base", &RobotModel::com_base, "q_joints"_a)
      .def("reference_kinematics", [](const RobotModel& r, const RefV& q) {
             detail::check_vector(q, r.n_joints(), "q_joints");
             Matrix3X p(3, r.n_feet());
             Matrix J(3 * r.n_feet(), 3);
             r.reference_kinematics(q, p, J);
             return std::make_pair(Matrix(p), J);
           }, "q_joints"_a, "Feet in the base frame (3 x n_feet) and 3 x 3 leg Jacobians (stacked).")
      .def("inverse_dynamics", [](const RobotModel& r, const RefV& a, const RefV& f) {
             detail::check_vector(a, r.nv(), "a");
             detail::check_vector(f, 3 * r.n_feet(), "forces");
             Vector tau(r.nv());
             r.inverse_dynamics(a, f, tau);
             return tau;
           }, "a"_a, "forces"_a)
      .def("__repr__", [](const RobotModel& r) {
             std::ostringstream os;
             os << "RobotModel(joints=" << r.n_joints() << ", feet=[";
             for (int i = 0; i < r.n_feet(); ++i) os << (i ? ", " : "") << "'" << r.foot_names()[i] << "'";
             os << "], mass=" << r.total_mass() << " kg)";
             return os.str();
           });
}

}  // namespace legato::py
