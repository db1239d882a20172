// One whole-body tick of HyQ standing, from an installed Legato; prints a JSON line.
//   legato_consumer HYQ_URDF
#include <cstdio>

#include <legato/legato.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: legato_consumer HYQ_URDF\n");
    return 2;
  }
  using namespace legato;
  try {
    auto model = RobotModel::from_urdf_file(argv[1], {"lf_foot", "rf_foot", "lh_foot", "rh_foot"});
    auto contacts = std::make_shared<ContactSet>(model->n_feet());
    StandardTasks tasks(*model);
    const Vector q = model->legs_to_joints({{-0.2, 0.75, -1.5}, {-0.2, 0.75, -1.5}, {-0.2, -0.75, 1.5}, {-0.2, -0.75, 1.5}});
    tasks.posture->set_reference(q, Vector::Zero(q.size()));
    WholeBodyController wbc(model, contacts, tasks.s1());
    const TickStatus status = wbc.update(Eigen::Vector4d(0, 0, 0, 1), Eigen::Vector3d::Zero(), q, Vector::Zero(q.size()));
    std::printf("{\"version\": \"%s\", \"status\": \"%s\"}\n", version(), to_string(status));
    return status == TickStatus::Ok ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "legato error: %s\n", e.what());
    return 1;
  }
}
