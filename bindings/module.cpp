// nanobind bindings of Legato's C++ core: a thin layer, one file per room of the core. Arrays
// are checked and converted by arrays.hpp's casters; Python's legato package adds what needs
// Python (robot profiles, the simulation).
#include "common.hpp"

NB_MODULE(_core, m) {
  using namespace legato;
  m.doc() = "Legato C++ core: whole-body locomotion for quadrupeds (Raiola et al. 2020)";
  m.attr("__version__") = version();

  // ---- errors: one root, LegatoError, and a subclass per C++ class
  static nb::exception<Error> exc_error(m, "LegatoError", PyExc_RuntimeError);
  static nb::exception<DimensionError> exc_dim(m, "DimensionError", exc_error.ptr());
  static nb::exception<NonFiniteError> exc_nf(m, "NonFiniteError", exc_error.ptr());
  static nb::exception<InvalidParameterError> exc_par(m, "InvalidParameterError", exc_error.ptr());
  static nb::exception<UnknownNameError> exc_name(m, "UnknownNameError", exc_error.ptr());
  static nb::exception<ModelError> exc_model(m, "ModelError", exc_error.ptr());
  static nb::exception<StackError> exc_stack(m, "StackError", exc_error.ptr());
  static nb::exception<StateError> exc_state(m, "StateError", exc_error.ptr());

  m.def("rotation_from_rpy", &rotation_from_rpy, "roll"_a, "pitch"_a, "yaw"_a,
        "R = Rz(yaw) Ry(pitch) Rx(roll), the URDF's and the paper's ZYX convention [rad].");
  m.def("quaternion_from_rpy", [](double r, double p, double y) -> Eigen::Vector4d {
          return quaternion_from_rpy(r, p, y).coeffs();
        }, "roll"_a, "pitch"_a, "yaw"_a, "The same rotation as rotation_from_rpy, as a quaternion (x, y, z, w).");

  py::bind_model(m);
  py::bind_qp(m);
  py::bind_wbc(m);
  py::bind_gait(m);
  py::bind_controller(m);
  py::bind_sim_loop(m);
}
