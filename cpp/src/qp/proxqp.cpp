// ProxQP (dense), run cold with a fresh preconditioner each tick (see the README's back-end
// notes). Bounds of +-kNoBound reach it as they are: ProxQP takes them as inactive.
#include <proxsuite/proxqp/dense/dense.hpp>
#include <vector>

#include "legato/qp/backend.hpp"

namespace legato {

namespace {

namespace pq = proxsuite::proxqp;

class ProxQpBackend final : public QpBackend {
 public:
  ProxQpBackend(int n, int n_eq, int n_in, const QpSettings& s)
      : qp_(n, n_eq, n_in, /*box_constraints=*/true, pq::HessianType::Dense,
            pq::DenseBackend::PrimalDualLDLT) {
    qp_.settings.eps_abs = s.eps_abs;
    qp_.settings.eps_rel = 0.0;
    qp_.settings.max_iter = s.max_iter;
    qp_.settings.verbose = false;
    // ProxQP's infeasibility test fires on feasible whole-body QPs (forces at their bounds, swing
    // feet with bounds of zero): measured on 300 random HyQ instances that DAQP solves, the
    // default thresholds reported 4 of them infeasible; 1e-14 reported none.
    qp_.settings.eps_primal_inf = 1e-14;
    qp_.settings.eps_dual_inf = 1e-14;
    qp_.settings.initial_guess = s.warm_start ? pq::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT
                                              : pq::InitialGuessStatus::NO_INITIAL_GUESS;
  }
  const char* name() const override { return "proxqp"; }
  int iterations() const override { return static_cast<int>(qp_.results.info.iter); }
  void reset() override { initialized_ = false; }

  QpStatus solve(const QpProblem& p, Eigen::Ref<Vector> x) override {
    using OM = proxsuite::optional<pq::dense::MatRef<double>>;
    using OV = proxsuite::optional<pq::dense::VecRef<double>>;
    const bool eq = p.n_eq() > 0, in = p.n_in() > 0;
    const OM A = eq ? OM(p.A) : OM(proxsuite::nullopt);
    const OV b = eq ? OV(p.b) : OV(proxsuite::nullopt);
    const OM C = in ? OM(p.C) : OM(proxsuite::nullopt);
    const OV l = in ? OV(p.l) : OV(proxsuite::nullopt);
    const OV u = in ? OV(p.u) : OV(proxsuite::nullopt);
    try {
      if (!initialized_) {
        qp_.init(p.H, p.g, A, b, C, l, u, p.lb, p.ub, /*compute_preconditioner=*/true);
        initialized_ = true;
      } else {
        // The preconditioner is recomputed each tick: with a stale one, contact switches made
        // ProxQP stall or report infeasibility.
        // ProxQP's update() copies the vectors through a temporary (`.eval()`), a heap
        // allocation each; they are written into its model here instead, in place.
        qp_.model.g = p.g;
        if (eq) qp_.model.b = p.b;
        if (in) {
          qp_.model.l = p.l;
          qp_.model.u = p.u;
        }
        qp_.update(p.H, proxsuite::nullopt, A, proxsuite::nullopt, C, proxsuite::nullopt,
                   proxsuite::nullopt, p.lb, p.ub, /*update_preconditioner=*/true);
      }
      qp_.solve();
    } catch (const std::exception&) {
      initialized_ = false;
      return QpStatus::Failed;
    }
    const auto status = qp_.results.info.status;
    QpStatus out;
    switch (status) {
      case pq::QPSolverOutput::PROXQP_SOLVED: out = QpStatus::Solved; break;
      case pq::QPSolverOutput::PROXQP_MAX_ITER_REACHED: out = QpStatus::MaxIterations; break;
      case pq::QPSolverOutput::PROXQP_PRIMAL_INFEASIBLE: out = QpStatus::PrimalInfeasible; break;
      case pq::QPSolverOutput::PROXQP_DUAL_INFEASIBLE: out = QpStatus::DualInfeasible; break;
      default: out = QpStatus::Failed; break;
    }
    if (out == QpStatus::Solved && !qp_.results.x.allFinite()) out = QpStatus::NonFinite;
    if (out != QpStatus::Solved) {
      initialized_ = false;  // next tick starts cold, with a fresh preconditioner
      return out;
    }
    x = qp_.results.x;
    return out;
  }

 private:
  pq::dense::QP<double> qp_;
  bool initialized_ = false;
};

}  // namespace

std::unique_ptr<QpBackend> make_proxqp_backend(int n, int n_eq, int n_in, const QpSettings& s) {
  return std::make_unique<ProxQpBackend>(n, n_eq, n_in, s);
}

}  // namespace legato
