// What the C++ programs (examples, benchmark, allocation test) share about HyQ: its feet and its
// nominal posture per leg, as a robot profile (src/legato/robots/hyq.toml) states them.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "legato/legato.hpp"

namespace legato::examples {

/// main() of a program taking HyQ's URDF: the usage line, and Legato's errors as exit status 1.
template <typename Body>
int run_main(int argc, char** argv, const char* usage, Body&& body) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s\n", usage);
    return 2;
  }
  try {
    return body(argc, argv);
  } catch (const Error& e) {
    std::fprintf(stderr, "legato error: %s\n", e.what());
    return 1;
  }
}

/// HyQ's feet in Legato's order (LF, RF, LH, RH).
inline std::shared_ptr<RobotModel> load_hyq(const std::string& urdf) {
  return RobotModel::from_urdf_file(urdf, {"lf_foot", "rf_foot", "lh_foot", "rh_foot"});
}

/// The nominal posture (Fig. 2; HAA, HFE, KFE of each leg in the feet's order), in the model's
/// joint order.
inline Vector hyq_nominal_posture(const RobotModel& model) {
  return model.legs_to_joints({{-0.2, 0.75, -1.5}, {-0.2, 0.75, -1.5}, {-0.2, -0.75, 1.5}, {-0.2, -0.75, 1.5}});
}

/// HyQ's standard tasks and stack S1 or S3, the posture task at the nominal posture.
struct HyqWbc {
  std::shared_ptr<RobotModel> model;
  std::shared_ptr<ContactSet> contacts;
  StandardTasks tasks;
  Vector q0;
  WholeBodyController wbc;

  HyqWbc(const std::string& urdf, StackKind stack, const HqpSettings& settings)
      : HyqWbc(load_hyq(urdf), stack, settings) {}
  HyqWbc(std::shared_ptr<RobotModel> m, StackKind stack, const HqpSettings& settings)
      : model(m),
        contacts(std::make_shared<ContactSet>(m->n_feet())),
        tasks(*m),
        q0(hyq_nominal_posture(*m)),
        wbc(m, contacts, standing_stack(tasks, q0, stack), settings) {}

 private:
  static Stack standing_stack(StandardTasks& tasks, const Vector& q0, StackKind stack) {
    tasks.posture->set_reference(q0, Vector::Zero(q0.size()));
    return tasks.stack(stack);
  }
};

}  // namespace legato::examples
