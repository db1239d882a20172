#include "legato/wbc/stack.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "legato/core/errors.hpp"

namespace legato {

int Level::rows() const {
  int r = 0;
  for (const auto& t : terms) r += t.task->rows();
  return r;
}

Level sum(const Level& a, const Level& b) {
  Level out = a;
  out.terms.insert(out.terms.end(), b.terms.begin(), b.terms.end());
  return out;
}

Level scale(double w, const Level& a) {
  if (!(w >= 0.0) || !std::isfinite(w)) {
    throw InvalidParameterError("a task weight must be finite and >= 0, got " + std::to_string(w));
  }
  Level out = a;
  for (auto& t : out.terms) t.scale *= w;
  return out;
}

Stack priority(const Stack& high, const Stack& low) {
  Stack out = high;
  out.levels.insert(out.levels.end(), low.levels.begin(), low.levels.end());
  for (const auto& c : low.constraints) out.add_constraint(c);
  return out;
}

Stack& Stack::add_level(Level level) {
  levels.push_back(std::move(level));
  return *this;
}

Stack& Stack::add_constraint(std::shared_ptr<Constraint> constraint) {
  if (!constraint) throw StackError("cannot add a null constraint to a stack");
  for (const auto& c : constraints) {
    if (c == constraint) return *this;  // already there: '<<' is idempotent
  }
  constraints.push_back(std::move(constraint));
  return *this;
}

void Stack::validate(const VariableLayout& layout) const {
  if (levels.empty()) throw StackError("a stack needs at least one level, got none");
  std::set<const Task*> seen;
  for (size_t k = 0; k < levels.size(); ++k) {
    if (levels[k].terms.empty()) {
      throw StackError("level " + std::to_string(k) + " of the stack has no task");
    }
    for (const auto& term : levels[k].terms) {
      if (!term.task) throw StackError("level " + std::to_string(k) + " holds a null task");
      if (!seen.insert(term.task.get()).second) {
        throw StackError("task '" + term.task->name() + "' appears twice in the stack");
      }
      if (term.task->layout().nx() != layout.nx() || term.task->layout().nv != layout.nv) {
        throw StackError("task '" + term.task->name() + "' has " +
                         std::to_string(term.task->layout().nx()) + " variables, the controller " +
                         std::to_string(layout.nx()) + " (a task of another robot?)");
      }
    }
  }
  for (const auto& c : constraints) {
    if (c->layout().nx() != layout.nx() || c->layout().nv != layout.nv) {
      throw StackError("constraint '" + c->name() + "' has " + std::to_string(c->layout().nx()) +
                       " variables, the controller " + std::to_string(layout.nx()));
    }
  }
}

std::string Stack::describe() const {
  std::ostringstream os;
  for (size_t k = 0; k < levels.size(); ++k) {
    if (k) os << " / ";
    const auto& terms = levels[k].terms;
    if (terms.size() > 1 && levels.size() > 1) os << "(";
    for (size_t i = 0; i < terms.size(); ++i) {
      if (i) os << " + ";
      if (terms[i].scale != 1.0) os << terms[i].scale << "*";
      os << terms[i].task->name();
    }
    if (terms.size() > 1 && levels.size() > 1) os << ")";
  }
  for (const auto& c : constraints) os << " << " << c->name();
  return os.str();
}

}  // namespace legato
