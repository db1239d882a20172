// One QP back-end interface for the cascade:
//   minimize 1/2 x^T H x + g^T x  s.t.  A x = b,  l <= C x <= u,  lb <= x <= ub.
// "activeset" (Legato's own dual active-set solver, qp_backend_active_set.cpp) is the default;
// ProxQP (dense) and qpOASES (the paper's solver) are the others.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace legato {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
/// Row-major, as ProxQP's dense API and qpOASES take their matrices (no copy when passed).
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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
};

class QpBackend {
 public:
  virtual ~QpBackend() = default;
  virtual const char* name() const = 0;
  /// Solves `qp`, writes the solution in x (size n). Allocates nothing for ProxQP.
  virtual QpStatus solve(const QpProblem& qp, Eigen::Ref<Vector> x) = 0;
  /// Iterations of the last solve.
  virtual int iterations() const = 0;
  /// Forgets the warm start.
  virtual void reset() = 0;
  /// Whether solve() reads H and g; false for a back-end that works from F, f and reg.
  virtual bool needs_hessian() const { return true; }
};

/// "activeset", "proxqp" or "qpoases"; throws InvalidParameterError for another name or a back-end that this
/// build lacks.
std::unique_ptr<QpBackend> make_qp_backend(const std::string& name, int n, int n_eq, int n_in,
                                           const QpSettings& settings);
/// Back-ends compiled into this build.
std::vector<std::string> available_qp_backends();

}  // namespace legato
