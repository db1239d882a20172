// A C++ program using Legato without Python: HyQ standing on four feet, one S3 tick.
//   legato_stand path/to/hyq_no_sensors.urdf
#include <cstdio>

#include "legato/whole_body_controller.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: legato_stand HYQ_URDF\n");
    return 2;
  }
  using namespace legato;
  try {
    auto model = RobotModel::from_urdf_file(argv[1], {"lf_foot", "rf_foot", "lh_foot", "rh_foot"});
    auto contacts = std::make_shared<ContactSet>(model->n_feet());
    StandardTasks tasks(*model);
    Vector q(12);
    q << -0.2, 0.75, -1.5, -0.2, -0.75, 1.5, -0.2, 0.75, -1.5, -0.2, -0.75, 1.5;
    tasks.posture->set_reference(q, Vector::Zero(12));
    // Eq. 14, written as in the paper.
    Stack s3 = tasks.all_contacts() / tasks.orientation / tasks.posture
               << tasks.dynamics << tasks.friction << tasks.joint_acceleration << tasks.force_bounds;
    WholeBodyController wbc(model, contacts, s3);
    TickStatus status = TickStatus::Failed;
    for (int i = 0; i < 3; ++i) {
      status = wbc.update(Eigen::Vector4d(0, 0, 0, 1), Eigen::Vector3d::Zero(), q, Vector::Zero(12));
    }
    const auto F = wbc.contact_forces();
    double fz = 0.0;
    for (int i = 0; i < 4; ++i) fz += F[3 * i + 2];
    std::printf("stack: %s\nstatus: %s\nsum of vertical forces: %.2f N (weight %.2f N)\n",
                wbc.stack().describe().c_str(), to_string(status), fz,
                model->total_mass() * model->gravity());
    std::printf("torques [N m]:");
    for (int j = 0; j < 12; ++j) std::printf(" %.2f", wbc.torques()[j]);
    std::printf("\ntime: model %.1f us, build %.1f us, solve %.1f us\n",
                wbc.timings().model_update_us, wbc.timings().qp_build_us, wbc.timings().qp_solve_us);
    const double err = std::abs(fz - model->total_mass() * model->gravity());
    return status == TickStatus::Ok && err < 1.0 ? 0 : 1;
  } catch (const legato::Error& e) {
    std::fprintf(stderr, "legato error: %s\n", e.what());
    return 1;
  }
}
