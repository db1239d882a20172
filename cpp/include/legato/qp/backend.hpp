// One QP back-end interface for the cascade. "activeset" (Legato's own dual active-set solver,
// src/qp/active_set*.cpp) is the default; ProxQP (dense) and qpOASES (the paper's solver) are
// the others.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "legato/qp/problem.hpp"

namespace legato {

class QpBackend {
 public:
  virtual ~QpBackend() = default;
  virtual const char* name() const = 0;
  /// Solves `qp`, writes the solution in x (size n). Any |bound| >= kNoBound is no bound.
  virtual QpStatus solve(const QpProblem& qp, Eigen::Ref<Vector> x) = 0;
  /// Iterations of the last solve.
  virtual int iterations() const = 0;
  /// Forgets the warm start.
  virtual void reset() = 0;
  /// Whether solve() reads H and g; false for a back-end that works from F, f and reg.
  virtual bool needs_hessian() const { return true; }
  /// A cascade's level after `prev` (HierarchicalQp, S3): this back-end's problems start with
  /// the `shared_rows` equality rows of the problem `prev` solved just before, with the same
  /// bounds, so their elimination can be taken from `prev` and only the new rows eliminated.
  /// Returns whether the back-end uses it (false: it solves every problem from scratch).
  /// nullptr unchains.
  virtual bool chain_after(const QpBackend* /*prev*/, int /*shared_rows*/) { return false; }
};

/// "activeset", "proxqp" or "qpoases"; throws InvalidParameterError for another name or a
/// back-end that this build lacks.
std::unique_ptr<QpBackend> make_qp_backend(const std::string& name, int n, int n_eq, int n_in,
                                           const QpSettings& settings);
/// Back-ends compiled into this build.
std::vector<std::string> available_qp_backends();

}  // namespace legato
