#include "legato/wbc/standard_stacks.hpp"

#include <cctype>

#include "legato/core/errors.hpp"

namespace legato {

StackKind parse_stack_kind(const std::string& name) {
  std::string upper = name;
  for (auto& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "S1") return StackKind::S1;
  if (upper == "S3") return StackKind::S3;
  throw UnknownNameError("stack must be 'S1' or 'S3', got '" + name + "'");
}

const char* to_string(StackKind kind) { return kind == StackKind::S1 ? "S1" : "S3"; }

StandardTasks::StandardTasks(const RobotModel& model)
    : orientation(std::make_shared<OrientationTask>(model)),
      posture(std::make_shared<PosturalTask>(model)),
      dynamics(std::make_shared<DynamicsConstraint>(model)),
      friction(std::make_shared<FrictionConeConstraint>(model)),
      joint_acceleration(std::make_shared<JointAccelerationBounds>(model)),
      force_bounds(std::make_shared<ForceBoundsConstraint>(model)) {
  for (int i = 0; i < model.n_feet(); ++i) contacts.push_back(std::make_shared<ContactTask>(model, i));
}

Level StandardTasks::all_contacts() const {
  Level level;
  for (const auto& c : contacts) level = sum(level, Level(c));
  return level;
}

std::vector<std::shared_ptr<Constraint>> StandardTasks::constraints() const {
  return {dynamics, friction, joint_acceleration, force_bounds};
}

Stack StandardTasks::s3() const {
  return all_contacts() / orientation / posture << dynamics << friction << joint_acceleration
                                                << force_bounds;
}

Stack StandardTasks::s1(const S1Weights& w) const {
  return (w.contact * all_contacts() + w.orientation * orientation + w.posture * posture)
         << dynamics << friction << joint_acceleration << force_bounds;
}

Stack StandardTasks::stack(StackKind kind, const S1Weights& weights) const {
  return kind == StackKind::S1 ? s1(weights) : s3();
}

}  // namespace legato
