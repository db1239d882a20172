#include "legato/qp/problem.hpp"

namespace legato {

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::Solved: return "solved";
    case QpStatus::MaxIterations: return "max_iterations";
    case QpStatus::PrimalInfeasible: return "primal_infeasible";
    case QpStatus::DualInfeasible: return "dual_infeasible";
    case QpStatus::NonFinite: return "non_finite";
    case QpStatus::Failed: return "failed";
    case QpStatus::NotRun: return "not_run";
  }
  return "unknown";
}

QpProblem::QpProblem(int n, int n_eq, int n_in, int n_ls)
    : H(RowMatrix::Zero(n, n)),
      g(Vector::Zero(n)),
      A(RowMatrix::Zero(n_eq, n)),
      b(Vector::Zero(n_eq)),
      C(RowMatrix::Zero(n_in, n)),
      l(Vector::Zero(n_in)),
      u(Vector::Zero(n_in)),
      lb(Vector::Zero(n)),
      ub(Vector::Zero(n)),
      F(RowMatrix::Zero(n_ls, n)),
      f(Vector::Zero(n_ls)),
      reg(Vector::Zero(n)) {}

void QpProblem::form_hessian() {
  // Cost ||F x - f||^2 + x^T diag(reg) x  ->  1/2 x^T H x + g^T x.
  H.noalias() = F.transpose() * F;
  H.diagonal() += reg;
  g.noalias() = -F.transpose() * f;
}

}  // namespace legato
