// The cascade of QPs of Eq. 13. Level k solves
//   min_x ||A_k x - b_k||^2_W + lambda^T (x o x)
//   s.t.  the stack's constraints, and A_j x = A_j x*_j for every earlier level j,
// where x*_j is level j's solution. One QP of constant size per level (Sec. 4.2).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "legato/qp/backend.hpp"
#include "legato/wbc/stack.hpp"

namespace legato {

struct HqpSettings {
  double regularization = 1e-6;        ///< eta on qdd (Eq. 13 second term, Table 2)
  double force_regularization = 1e-6;  ///< eta on F, mandatory (> 0)
  std::string backend = "activeset";   ///< "activeset" (Legato's own), "proxqp" or "qpoases"
  /// S3: each level takes the equality elimination of the level above and eliminates only its
  /// new rows (Eq. 13's A_j x = A_j x*_j), instead of all the stacked rows again (activeset).
  bool incremental_elimination = true;
  QpSettings qp;
};

struct LevelResult {
  QpStatus status = QpStatus::NotRun;
  int iterations = 0;
  double cost = 0.0;  ///< ||A_k x*_k - b_k||^2_W, the level's task cost at its optimum
};

class HierarchicalQp {
 public:
  HierarchicalQp(const VariableLayout& layout, Stack stack, const HqpSettings& settings);
  HierarchicalQp(const HierarchicalQp&) = delete;
  HierarchicalQp& operator=(const HierarchicalQp&) = delete;

  /// Builds and solves every level from the tasks' and constraints' current rows (their update()
  /// must have run). Writes the deepest successful level's solution in x; returns the number of
  /// levels solved (0: level 0 failed and x is left as it was).
  int solve(Eigen::Ref<Vector> x);

  const Stack& stack() const { return stack_; }
  const VariableLayout& layout() const { return layout_; }
  const HqpSettings& settings() const { return settings_; }
  int n_levels() const { return stack_.n_levels(); }
  /// The QP of level k as built at the last solve (for inspection and independent checks),
  /// with H and g formed (a back-end that reads the least-squares form does not need them).
  const QpProblem& problem(int k) const;
  const LevelResult& level_result(int k) const { return results_.at(k); }
  const Vector& level_solution(int k) const { return solutions_.at(k); }
  const char* backend_name() const { return backends_.front()->name(); }
  double build_time_us() const { return build_us_; }  ///< last solve
  double solve_time_us() const { return solve_us_; }  ///< last solve
  void reset_warm_start();
  /// Replaces the back-end of level k (a custom solver, or a decorator that instruments one);
  /// its QP has the dimensions of problem(k).
  void set_backend(int k, std::unique_ptr<QpBackend> backend);

 private:
  void build_common();
  void build_level(int k);

  VariableLayout layout_;
  Stack stack_;
  HqpSettings settings_;
  int n_eq_c_ = 0, n_in_ = 0;
  std::vector<int> level_rows_;
  // Each level's QP. build_common() writes the weighted task rows of level k into its own F and
  // f, and the constraints shared by every level into level 0's A, b, C, l, u, lb and ub, in
  // place; build_level(k > 0) copies those and stacks the levels above (Eq. 13).
  mutable std::vector<QpProblem> problems_;
  mutable std::vector<char> hessian_formed_;
  std::vector<std::unique_ptr<QpBackend>> backends_;
  void chain_levels();  // each level's back-end after the one above (incremental_elimination)
  std::vector<LevelResult> results_;
  std::vector<Vector> solutions_, residuals_;
  double build_us_ = 0.0, solve_us_ = 0.0;
};

}  // namespace legato
