// Composition of tasks into priority levels and of constraints on every level, in the paper's
// notation (Eq. 14, 15; OpenSoT's AutoStack):
//   a + b          same level, costs summed (soft priority)
//   w * a          task a weighted by w inside its level
//   a / b          b has strictly lower priority than a (hard priority, null-space relation)
//   stack << c     constraint c on all levels
// S3 = (c_lf + c_rf + c_lh + c_rh) / orientation / posture << dynamics << friction << ...
// S1 = (1e6 * (c_lf + ...) + 1e3 * orientation + posture) << dynamics << ...
// In C++ as in Python, '/' binds tighter than '+', and '<<' looser than both (as in OpenSoT).
#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "legato/wbc/constraint.hpp"
#include "legato/wbc/task.hpp"

namespace legato {

/// A task inside a level with its level weight (1 by default).
struct Term {
  std::shared_ptr<Task> task;
  double scale = 1.0;
};

/// One priority level: a weighted sum of tasks.
struct Level {
  std::vector<Term> terms;
  Level() = default;
  template <typename T, typename = std::enable_if_t<std::is_base_of_v<Task, T>>>
  Level(std::shared_ptr<T> task) : terms{Term{std::move(task), 1.0}} {}  // NOLINT: implicit
  int rows() const;
};

/// Levels, highest priority first, and the constraints applied to all of them.
struct Stack {
  std::vector<Level> levels;
  std::vector<std::shared_ptr<Constraint>> constraints;
  Stack() = default;
  Stack(Level level) : levels{std::move(level)} {}  // NOLINT: implicit
  template <typename T, typename = std::enable_if_t<std::is_base_of_v<Task, T>>>
  Stack(std::shared_ptr<T> task) : levels{Level(std::move(task))} {}  // NOLINT: implicit

  Stack& add_level(Level level);
  Stack& add_constraint(std::shared_ptr<Constraint> constraint);
  int n_levels() const { return static_cast<int>(levels.size()); }
  /// Throws StackError when a level is empty, a task appears twice, or sizes disagree.
  void validate(const VariableLayout& layout) const;
  std::string describe() const;  ///< "(contact_lf + contact_rf) / orientation << dynamics"
};

namespace detail {
template <typename T>
struct is_level_like : std::false_type {};
template <>
struct is_level_like<Level> : std::true_type {};
template <typename T>
struct is_level_like<std::shared_ptr<T>> : std::is_base_of<Task, T> {};
template <typename T>
struct is_stack_like : is_level_like<T> {};
template <>
struct is_stack_like<Stack> : std::true_type {};
template <typename T>
struct is_constraint_ptr : std::false_type {};
template <typename T>
struct is_constraint_ptr<std::shared_ptr<T>> : std::is_base_of<Constraint, T> {};
}  // namespace detail

Level sum(const Level& a, const Level& b);
Level scale(double w, const Level& a);
Stack priority(const Stack& high, const Stack& low);

template <typename A, typename B,
          typename = std::enable_if_t<detail::is_level_like<A>::value && detail::is_level_like<B>::value>>
Level operator+(const A& a, const B& b) {
  return sum(Level(a), Level(b));
}

template <typename A, typename = std::enable_if_t<detail::is_level_like<A>::value>>
Level operator*(double w, const A& a) {
  return scale(w, Level(a));
}

template <typename A, typename B,
          typename = std::enable_if_t<detail::is_stack_like<A>::value && detail::is_stack_like<B>::value>>
Stack operator/(const A& a, const B& b) {
  return priority(Stack(a), Stack(b));
}

template <typename A, typename C,
          typename = std::enable_if_t<detail::is_stack_like<A>::value && detail::is_constraint_ptr<C>::value>>
Stack operator<<(const A& a, const C& c) {
  Stack s(a);
  s.add_constraint(c);
  return s;
}

}  // namespace legato
