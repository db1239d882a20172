// The QP problem container, the status names and the back-end registry.
#include "legato/qp_backend.hpp"

#include "legato/errors.hpp"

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

std::unique_ptr<QpBackend> make_active_set_backend(int n, int n_eq, int n_in, const QpSettings& s);
std::unique_ptr<QpBackend> make_proxqp_backend(int n, int n_eq, int n_in, const QpSettings& s);
#ifdef LEGATO_WITH_QPOASES
std::unique_ptr<QpBackend> make_qpoases_backend(int n, int n_eq, int n_in, const QpSettings& s);
#endif

std::vector<std::string> available_qp_backends() {
#ifdef LEGATO_WITH_QPOASES
  return {"activeset", "proxqp", "qpoases"};
#else
  return {"activeset", "proxqp"};
#endif
}

std::unique_ptr<QpBackend> make_qp_backend(const std::string& name, int n, int n_eq, int n_in,
                                           const QpSettings& settings) {
  if (name == "activeset") return make_active_set_backend(n, n_eq, n_in, settings);
  if (name == "proxqp") return make_proxqp_backend(n, n_eq, n_in, settings);
#ifdef LEGATO_WITH_QPOASES
  if (name == "qpoases") return make_qpoases_backend(n, n_eq, n_in, settings);
#endif
  std::string known;
  for (const auto& b : available_qp_backends()) known += (known.empty() ? "" : ", ") + b;
  throw InvalidParameterError("unknown QP back-end '" + name + "'; this build has: " + known);
}

}  // namespace legato
