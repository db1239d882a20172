// One QP of the cascade, its settings and its outcome:
//   minimize 1/2 x^T H x + g^T x  s.t.  A x = b,  l <= C x <= u,  lb <= x <= ub.
#pragma once

#include "legato/core/types.hpp"

namespace legato {

/// A bound whose magnitude is kNoBound or more is no bound. HierarchicalQp writes +-kNoBound
/// (never infinity, which some solvers' scaling cannot take) for a free side, and every back-end
/// reads any |bound| >= kNoBound as absent (qpOASES's INFTY is the same number).
constexpr double kNoBound = 1e20;

enum class QpStatus {
  Solved = 0,
  MaxIterations,     ///< stopped before reaching the tolerance
  PrimalInfeasible,  ///< the constraints cannot be met
  DualInfeasible,    ///< unbounded
  NonFinite,         ///< the problem data or the solution holds NaN or inf
  Failed,            ///< any other back-end error
  NotRun,            ///< not solved this tick (a higher level failed)
};
const char* to_string(QpStatus status);

/// One QP of fixed dimensions; buffers are sized by the constructor.
/// The cost may also be given in least-squares form, H = F^T F + diag(reg), g = -F^T f, which
/// HierarchicalQp always fills; a back-end that reads it (has_least_squares) spares the caller
/// forming H.
struct QpProblem {
  QpProblem(int n, int n_eq, int n_in, int n_ls = 0);
  int n() const { return static_cast<int>(g.size()); }
  int n_eq() const { return static_cast<int>(b.size()); }
  int n_in() const { return static_cast<int>(l.size()); }
  RowMatrix H;
  Vector g;
  RowMatrix A;
  Vector b;
  RowMatrix C;
  Vector l, u;
  Vector lb, ub;
  RowMatrix F;  ///< n_ls x n
  Vector f;     ///< n_ls
  Vector reg;   ///< n
  bool has_least_squares = false;
  /// Fills H and g from the least-squares form.
  void form_hessian();
};

struct QpSettings {
  double eps_abs = 1e-7;  ///< absolute tolerance on the KKT residuals
  int max_iter = 1000;
  /// Start from the previous tick's solution. Off by default: with ProxQP, warm starts across
  /// contact switches took more iterations and failed more often than cold starts (measured).
  bool warm_start = false;
  /// activeset: a cascade's level (chain_after) first adds, among the violated constraints,
  /// those active at the level above's solution, in their order, before searching for the most
  /// violated one. Any violated constraint is a valid step of the dual method, so the solution
  /// is the same; the search is shorter. (A hinted solve that fails is redone without hints.)
  bool active_set_hints = true;
  /// activeset: then tries the constraints active at this back-end's own previous solution (the
  /// last tick's, in a closed loop), in their order. Same solution; in a closed-loop HyQ trot S1
  /// takes 1.27 dual steps per tick instead of 1.87 and its p99 solve time drops by a fifth, the
  /// median is unchanged. Unrelated consecutive problems (random states) should
  /// reset() the back-end (HierarchicalQp::reset_warm_start) instead: wrong hints cost steps.
  bool active_set_warm_start = true;
};

}  // namespace legato
