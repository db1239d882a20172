// qpOASES, the paper's own solver, as a third back-end (online active set with hot start).
// Note: qpOASES allocates on every hot start; the allocation-free guarantee of the tick holds
// for the default back-end ("activeset") only.
#include <qpOASES.hpp>

#include "legato/qp/backend.hpp"

namespace legato {

namespace {

class QpOasesBackend final : public QpBackend {
 public:
  QpOasesBackend(int n, int n_eq, int n_in, const QpSettings& s)
      : n_(n), n_eq_(n_eq), nc_(n_eq + n_in), qp_(n, n_eq + n_in), settings_(s) {
    qpOASES::Options options;
    options.setToMPC();
    options.printLevel = qpOASES::PL_NONE;
    options.terminationTolerance = std::max(s.eps_abs * 1e-3, 1e-12);
    qp_.setOptions(options);
    H_.resize(n, n);
    A_.resize(nc_, n);
    lbA_.resize(nc_);
    ubA_.resize(nc_);
    lb_.resize(n);
    ub_.resize(n);
    x_.resize(n);
  }
  const char* name() const override { return "qpoases"; }
  int iterations() const override { return iterations_; }
  void reset() override { initialized_ = false; }

  QpStatus solve(const QpProblem& p, Eigen::Ref<Vector> x) override {
    // qpOASES reads |bound| >= INFTY (1e20, kNoBound's value) as none.
    const double inf = qpOASES::INFTY;
    H_ = p.H;
    A_.topRows(n_eq_) = p.A;
    A_.bottomRows(nc_ - n_eq_) = p.C;
    lbA_.head(n_eq_) = p.b;
    ubA_.head(n_eq_) = p.b;
    lbA_.tail(nc_ - n_eq_) = p.l.cwiseMax(-inf);
    ubA_.tail(nc_ - n_eq_) = p.u.cwiseMin(inf);
    lb_ = p.lb.cwiseMax(-inf);
    ub_ = p.ub.cwiseMin(inf);
    qpOASES::int_t nwsr = settings_.max_iter;
    qpOASES::returnValue rv;
    if (initialized_ && settings_.warm_start) {
      rv = qp_.hotstart(H_.data(), p.g.data(), A_.data(), lb_.data(), ub_.data(), lbA_.data(),
                        ubA_.data(), nwsr);
    } else {
      qp_.reset();
      rv = qp_.init(H_.data(), p.g.data(), A_.data(), lb_.data(), ub_.data(), lbA_.data(),
                    ubA_.data(), nwsr);
    }
    iterations_ = static_cast<int>(nwsr);
    if (rv != qpOASES::SUCCESSFUL_RETURN) {
      initialized_ = false;
      if (rv == qpOASES::RET_MAX_NWSR_REACHED) return QpStatus::MaxIterations;
      if (qp_.isInfeasible()) return QpStatus::PrimalInfeasible;
      if (qp_.isUnbounded()) return QpStatus::DualInfeasible;
      return QpStatus::Failed;
    }
    initialized_ = true;
    qp_.getPrimalSolution(x_.data());
    if (!x_.allFinite()) return QpStatus::NonFinite;
    x = x_;
    return QpStatus::Solved;
  }

 private:
  int n_, n_eq_, nc_;
  qpOASES::SQProblem qp_;
  QpSettings settings_;
  RowMatrix H_, A_;
  Vector lbA_, ubA_, lb_, ub_, x_;
  bool initialized_ = false;
  int iterations_ = 0;
};

}  // namespace

std::unique_ptr<QpBackend> make_qpoases_backend(int n, int n_eq, int n_in, const QpSettings& s) {
  return std::make_unique<QpOasesBackend>(n, n_eq, n_in, s);
}

}  // namespace legato
