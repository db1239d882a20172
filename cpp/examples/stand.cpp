// A C++ program using Legato without Python: HyQ standing on four feet, one S3 tick.
//   legato_stand path/to/hyq_no_sensors.urdf
#include <cmath>
#include <cstdio>

#include "hyq.hpp"

int main(int argc, char** argv) {
  using namespace legato;
  return examples::run_main(argc, argv, "legato_stand HYQ_URDF", [](int, char** args) {
    examples::HyqWbc hyq(args[1], StackKind::S3, HqpSettings());
    auto& t = hyq.tasks;
    // Eq. 14, written as in the paper (the same as t.s3()).
    Stack s3 = t.all_contacts() / t.orientation / t.posture
               << t.dynamics << t.friction << t.joint_acceleration << t.force_bounds;
    WholeBodyController wbc(hyq.model, hyq.contacts, s3);
    const Vector& q = hyq.q0;
    TickStatus status = TickStatus::Failed;
    for (int i = 0; i < 3; ++i) {
      status = wbc.update(Eigen::Vector4d(0, 0, 0, 1), Eigen::Vector3d::Zero(), q, Vector::Zero(12));
    }
    const auto F = wbc.contact_forces();
    double fz = 0.0;
    for (int i = 0; i < 4; ++i) fz += F[3 * i + 2];
    const double weight = hyq.model->total_mass() * hyq.model->gravity();
    std::printf("stack: %s\nstatus: %s\nsum of vertical forces: %.2f N (weight %.2f N)\n",
                wbc.stack().describe().c_str(), to_string(status), fz, weight);
    std::printf("torques [N m]:");
    for (int j = 0; j < 12; ++j) std::printf(" %.2f", wbc.torques()[j]);
    std::printf("\ntime: model %.1f us, build %.1f us, solve %.1f us\n",
                wbc.timings().model_update_us, wbc.timings().qp_build_us, wbc.timings().qp_solve_us);
    return status == TickStatus::Ok && std::abs(fz - weight) < 1.0 ? 0 : 1;
  });
}
