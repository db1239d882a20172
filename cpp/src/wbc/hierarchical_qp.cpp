#include "legato/wbc/hierarchical_qp.hpp"

#include <cmath>

#include "legato/core/errors.hpp"
#include "legato/core/timing.hpp"

namespace legato {

HierarchicalQp::HierarchicalQp(const VariableLayout& layout, Stack stack, const HqpSettings& s)
    : layout_(layout), stack_(std::move(stack)), settings_(s) {
  stack_.validate(layout_);
  if (!(s.force_regularization > 0.0) || !std::isfinite(s.force_regularization)) {
    throw InvalidParameterError(
        "force regularization must be > 0 (Sec. 2.2: it keeps the Hessian well conditioned), got " +
        std::to_string(s.force_regularization));
  }
  if (!(s.regularization >= 0.0) || !std::isfinite(s.regularization)) {
    throw InvalidParameterError("regularization must be finite and >= 0, got " +
                                std::to_string(s.regularization));
  }
  if (!(s.qp.eps_abs > 0.0) || s.qp.max_iter <= 0) {
    throw InvalidParameterError("QP tolerance must be > 0 and max_iter > 0");
  }
  const int nx = layout_.nx();
  for (const auto& c : stack_.constraints) {
    if (c->type() == Constraint::Type::Equality) n_eq_c_ += c->rows();
    if (c->type() == Constraint::Type::Inequality) n_in_ += c->rows();
  }
  Vector reg(nx);  // Eq. 13's regularization, the same at every tick
  reg.head(layout_.nv).setConstant(s.regularization);
  reg.tail(nx - layout_.nv).setConstant(s.force_regularization);
  int prior_rows = 0;
  for (int k = 0; k < stack_.n_levels(); ++k) {
    const int rows = stack_.levels[k].rows();
    level_rows_.push_back(rows);
    problems_.emplace_back(nx, n_eq_c_ + prior_rows, n_in_, rows);
    problems_.back().has_least_squares = true;
    problems_.back().reg = reg;
    hessian_formed_.push_back(0);
    backends_.push_back(make_qp_backend(s.backend, nx, n_eq_c_ + prior_rows, n_in_, s.qp));
    results_.emplace_back();
    solutions_.emplace_back(Vector::Zero(nx));
    residuals_.emplace_back(Vector::Zero(rows));
    prior_rows += rows;
  }
  chain_levels();
}

void HierarchicalQp::chain_levels() {
  for (int k = 0; k < n_levels(); ++k) {
    const bool chain = settings_.incremental_elimination && k > 0;
    backends_[k]->chain_after(chain ? backends_[k - 1].get() : nullptr, problems_[k - (k > 0)].n_eq());
  }
}

void HierarchicalQp::reset_warm_start() {
  for (auto& b : backends_) b->reset();
}

void HierarchicalQp::set_backend(int k, std::unique_ptr<QpBackend> backend) {
  if (k < 0 || k >= n_levels()) {
    throw InvalidParameterError("level must be in [0, " + std::to_string(n_levels()) + "), got " +
                                std::to_string(k));
  }
  if (!backend) throw InvalidParameterError("a QP back-end cannot be null");
  backends_[k] = std::move(backend);
  chain_levels();
}

void HierarchicalQp::build_common() {
  // The constraints, into level 0's QP (the first n_eq_c_ rows of A are the constraints').
  QpProblem& p0 = problems_[0];
  int eq = 0, in = 0;
  p0.lb.setConstant(-kNoBound);
  p0.ub.setConstant(kNoBound);
  for (const auto& c : stack_.constraints) {
    const int r = c->rows();
    switch (c->type()) {
      case Constraint::Type::Equality:
        p0.A.middleRows(eq, r) = c->C();
        p0.b.segment(eq, r) = c->lower();
        eq += r;
        break;
      case Constraint::Type::Inequality:
        p0.C.middleRows(in, r) = c->C();
        p0.l.segment(in, r) = c->lower().cwiseMax(-kNoBound);
        p0.u.segment(in, r) = c->upper().cwiseMin(kNoBound);
        in += r;
        break;
      case Constraint::Type::Bounds:
        p0.lb = p0.lb.cwiseMax(c->lower());
        p0.ub = p0.ub.cwiseMin(c->upper());
        break;
    }
  }
  // Weighted task rows of every level, into its least-squares form: S A, S b, times the square
  // root of each term's scale.
  for (int k = 0; k < stack_.n_levels(); ++k) {
    int row = 0;
    for (const auto& term : stack_.levels[k].terms) {
      const int r = term.task->rows();
      auto A = problems_[k].F.middleRows(row, r);
      auto b = problems_[k].f.segment(row, r);
      term.task->write_weighted(A, b);
      if (term.scale != 1.0) {
        const double s = std::sqrt(term.scale);
        A *= s;
        b *= s;
      }
      row += r;
    }
  }
}

const QpProblem& HierarchicalQp::problem(int k) const {
  QpProblem& p = problems_.at(k);
  if (!hessian_formed_[k]) {
    p.form_hessian();
    hessian_formed_[k] = 1;
  }
  return p;
}

void HierarchicalQp::build_level(int k) {
  QpProblem& p = problems_[k];
  // Cost ||A x - b||^2 + x^T diag(reg) x, in least-squares form (written by build_common); H
  // and g only when the back-end reads them.
  if (backends_[k]->needs_hessian()) {
    p.form_hessian();
    hessian_formed_[k] = 1;
  } else {
    hessian_formed_[k] = 0;
  }
  if (k == 0) return;  // its constraints are in place
  const QpProblem& p0 = problems_[0];
  p.A.topRows(n_eq_c_) = p0.A;
  p.b.head(n_eq_c_) = p0.b;
  int row = n_eq_c_;
  for (int j = 0; j < k; ++j) {  // Eq. 13: A_j x = A_j x*_j
    const int r = level_rows_[j];
    p.A.middleRows(row, r) = problems_[j].F;
    p.b.segment(row, r).noalias() = problems_[j].F * solutions_[j];
    row += r;
  }
  p.C = p0.C;
  p.l = p0.l;
  p.u = p0.u;
  p.lb = p0.lb;
  p.ub = p0.ub;
}

int HierarchicalQp::solve(Eigen::Ref<Vector> x) {
  build_us_ = 0.0;
  solve_us_ = 0.0;
  auto t0 = Clock::now();
  build_common();
  build_us_ += us_since(t0);
  int solved = 0;
  bool crossed = false;
  for (int i = 0; i < layout_.nx(); ++i) crossed = crossed || problems_[0].lb[i] > problems_[0].ub[i];
  for (int k = 0; k < stack_.n_levels(); ++k) {
    LevelResult& r = results_[k];
    if (solved < k || crossed) {  // a higher level failed: this one is not run
      r = LevelResult{crossed ? QpStatus::PrimalInfeasible : QpStatus::NotRun, 0, 0.0};
      crossed = false;
      continue;
    }
    t0 = Clock::now();
    build_level(k);
    const QpProblem& p = problems_[k];
    // NaN in H, A or C reaches g, b, the bounds or the solution, which the back-ends check.
    const bool finite = p.f.allFinite() && p.b.allFinite() && !p.l.hasNaN() && !p.u.hasNaN();
    build_us_ += us_since(t0);
    t0 = Clock::now();
    r.status = finite ? backends_[k]->solve(p, solutions_[k]) : QpStatus::NonFinite;
    solve_us_ += us_since(t0);
    r.iterations = finite ? backends_[k]->iterations() : 0;
    if (r.status != QpStatus::Solved) continue;
    residuals_[k].noalias() = problems_[k].F * solutions_[k];
    residuals_[k] -= problems_[k].f;
    r.cost = residuals_[k].squaredNorm();
    solved = k + 1;
  }
  if (solved > 0) x = solutions_[solved - 1];
  return solved;
}

}  // namespace legato
