// Legato's own dense QP back-end for the whole-body QPs: small (tens of variables), strictly
// convex (the regularization makes H positive definite), with equalities (Eq. 4 and the higher
// levels of Eq. 13), general two-sided inequalities (Eq. 10) and bounds (Eq. 11, 12), some of
// them fixed (swing feet).
//
// 1. Equalities are eliminated: fixed variables (lb = ub) by index, the rest by a full-pivoting
//    LU that picks basic variables, x = x_p + Z y with Z = [-U11^-1 U12; I] on (basic,
//    non-basic). Redundant rows, such as a swing foot's zero contact rows, are allowed when
//    consistent.
// 2. The reduced problem  min 1/2 y^T (Z^T H Z) y + (Z^T (H x_p + g))^T y  s.t. one-sided rows
//    n_i^T y >= b_i  is solved by the dual active-set method of Goldfarb and Idnani (1983): it
//    starts at the unconstrained minimum and adds the most violated constraint at a time, keeping
//    J = L^-T Q (L the Cholesky factor of the reduced Hessian) and the triangular R of the active
//    normals updated by Givens rotations, so no factorization is redone per iteration.
//    Z^T H Z is formed from the least-squares form F when the problem carries it.
// All buffers are sized by the constructor (those of the least-squares rows at the first solve);
// solve() allocates nothing after that.
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "legato/qp_backend.hpp"

namespace legato {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoBound = 1e19;  // |bound| >= this: no bound

class ActiveSetBackend final : public QpBackend {
 public:
  ActiveSetBackend(int n, int n_eq, int n_in, const QpSettings& s)
      : n_(n),
        n_eq_(n_eq),
        n_in_(n_in),
        m_max_(2 * (n_in + n)),
        settings_(s),
        Af_(RowMatrix::Zero(n_eq, n)),
        beq_(Vector::Zero(n_eq)),
        c_(Vector::Zero(n_eq)),
        lu_(n_eq, n),
        Z_(Matrix::Zero(n, n)),
        xfix_(Vector::Zero(n)),
        slack_(Vector::Zero(2 * (n_in + n))),
        fixed_(n, 0),
        w_(Vector::Zero(n)),
        xp_(Vector::Zero(n)),
        HZ_(Matrix::Zero(n, n)),
        HB_(Matrix::Zero(n, n)),
        HZB_(Matrix::Zero(n, n)),
        K_(Matrix::Zero(n, n)),
        CZ_(Matrix::Zero(n_in, n)),
        FZ_(Matrix::Zero(n, n)),
        FB_(Matrix::Zero(n, n)),
        CB_(Matrix::Zero(n_in, n)),
        cx_(Vector::Zero(n_in)),
        ws_(Vector::Zero(n)),
        res_(Vector::Zero(n)),
        basic_(n, 0),
        nonbasic_(n, 0),
        yidx_(n, -1),
        uj_(2 * n, 0),
        usg_(Vector::Zero(2 * n)),
        bu_(Vector::Zero(2 * n)),
        G_(Matrix::Zero(n, n)),
        a_(Vector::Zero(n)),
        J_(Matrix::Zero(n, n)),
        R_(Matrix::Zero(n, n)),
        N_(Matrix::Zero(m_max_, n)),
        bn_(Vector::Zero(m_max_)),
        y_(Vector::Zero(n)),
        d_(Vector::Zero(n)),
        zdir_(Vector::Zero(n)),
        r_(Vector::Zero(n)),
        u_(Vector::Zero(n + 1)),
        tmp_(Vector::Zero(n)),
        active_(n + 1, -1),
        is_active_(m_max_, 0) {
    lu_.setThreshold(1e-10);
  }

  const char* name() const override { return "activeset"; }
  int iterations() const override { return iterations_; }
  void reset() override {}
  bool needs_hessian() const override { return false; }

  QpStatus solve(const QpProblem& p, Eigen::Ref<Vector> x) override {
    iterations_ = 0;
    if (!eliminate_equalities(p)) return QpStatus::PrimalInfeasible;
    const int nz = nz_;
    const auto Z = Z_.leftCols(nz);
    const int r = rank_;
    if (p.has_least_squares) {
      reduced_cost_least_squares(p);
    } else {
      reduced_cost_hessian(p);
    }
    // One-sided constraints n^T y >= b in the reduced variables; general rows C Z = C_N - C_B K.
    m_ = 0;
    mu_ = 0;
    infeasible_rows_ = false;
    if (n_in_ > 0) {
      for (int j = 0; j < nz; ++j) CZ_.col(j) = p.C.col(nonbasic_[j]);
      if (r > 0) {
        for (int i = 0; i < r; ++i) CB_.col(i) = p.C.col(basic_[i]);
        CZ_.leftCols(nz).noalias() -= CB_.leftCols(r) * K_.topLeftCorner(r, nz);
      }
      cx_.noalias() = p.C * xp_;
    }
    for (int i = 0; i < n_in_; ++i) add_row(i, p.l[i], p.u[i]);
    for (int i = 0; i < n_; ++i) {
      if (p.lb[i] == p.ub[i]) continue;  // fixed: an equality, already eliminated
      add_unit_row(i, p.lb[i], p.ub[i]);
    }
    if (infeasible_rows_) return QpStatus::PrimalInfeasible;
    if (nz == 0) {
      // Fully determined by the equalities: only check feasibility.
      for (int c = 0; c < m_ + mu_; ++c) {
        if (bound(c) > feas_tol(c)) return QpStatus::PrimalInfeasible;
      }
      x = xp_;
      return QpStatus::Solved;
    }
    const QpStatus status = goldfarb_idnani(nz);
    if (status != QpStatus::Solved) return status;
    x = xp_;
    x.noalias() += Z * y_.head(nz);
    if (!x.allFinite()) return QpStatus::NonFinite;
    return QpStatus::Solved;
  }

 private:
  // Reduced cost from H, using Z's structure (identity on N, -K on B): H Z = H_N - H_B K and
  // Z^T (H Z) = (H Z)_N - K^T (H Z)_B. H is symmetric, so its columns are its rows.
  void reduced_cost_hessian(const QpProblem& p) {
    const int nz = nz_, r = rank_;
    for (int j = 0; j < nz; ++j) HZ_.col(j) = p.H.row(nonbasic_[j]).transpose();
    if (r > 0) {
      for (int i = 0; i < r; ++i) HB_.col(i) = p.H.row(basic_[i]).transpose();
      HZ_.leftCols(nz).noalias() -= HB_.leftCols(r) * K_.topLeftCorner(r, nz);
    }
    for (int j = 0; j < nz; ++j) G_.row(j).head(nz) = HZ_.row(nonbasic_[j]).head(nz);
    tmp_.noalias() = p.H * xp_;
    tmp_ += p.g;
    reduce_gradient();
    if (r > 0) {
      for (int i = 0; i < r; ++i) HZB_.row(i).head(nz) = HZ_.row(basic_[i]).head(nz);
      G_.topLeftCorner(nz, nz).noalias() -= K_.topLeftCorner(r, nz).transpose() * HZB_.topLeftCorner(r, nz);
    }
  }

  // Reduced cost from the least-squares form: with FZ = F_N - F_B K,
  // Z^T H Z = FZ^T FZ + diag(reg_N) + K^T diag(reg_B) K, and the gradient at x_p is
  // F^T (F x_p - f) + reg o x_p. Forming H (n^2 r) is never needed.
  void reduced_cost_least_squares(const QpProblem& p) {
    const int nz = nz_, r = rank_, nr = static_cast<int>(p.f.size());
    if (FZ_.rows() < nr) {  // sized at the first solve: a level's row count never changes
      FZ_.resize(nr, n_);
      FB_.resize(nr, n_);
      res_.resize(nr);
    }
    auto FZ = FZ_.topLeftCorner(nr, nz);
    for (int j = 0; j < nz; ++j) FZ.col(j) = p.F.col(nonbasic_[j]);
    if (r > 0) {
      auto FB = FB_.topLeftCorner(nr, r);
      for (int i = 0; i < r; ++i) FB.col(i) = p.F.col(basic_[i]);
      FZ.noalias() -= FB * K_.topLeftCorner(r, nz);
    }
    // Only the lower triangle: the Cholesky factorization reads nothing else.
    auto G = G_.topLeftCorner(nz, nz);
    G.setZero();
    G.selfadjointView<Eigen::Lower>().rankUpdate(FZ.transpose());
    for (int j = 0; j < nz; ++j) G(j, j) += p.reg[nonbasic_[j]];
    if (r > 0) {
      auto KD = HZB_.topLeftCorner(r, nz);  // diag(sqrt(reg_B)) K
      for (int i = 0; i < r; ++i) KD.row(i) = std::sqrt(p.reg[basic_[i]]) * K_.row(i).head(nz);
      G.selfadjointView<Eigen::Lower>().rankUpdate(KD.transpose());
    }
    res_.head(nr).noalias() = p.F * xp_;
    res_.head(nr) -= p.f;
    tmp_.noalias() = p.F.transpose() * res_.head(nr);
    tmp_ += p.reg.cwiseProduct(xp_);
    reduce_gradient();
  }

  // a = Z^T tmp = tmp_N - K^T tmp_B.
  void reduce_gradient() {
    const int nz = nz_, r = rank_;
    for (int j = 0; j < nz; ++j) a_[j] = tmp_[nonbasic_[j]];
    if (r > 0) {
      for (int i = 0; i < r; ++i) ws_[i] = tmp_[basic_[i]];
      a_.head(nz).noalias() -= K_.topLeftCorner(r, nz).transpose() * ws_.head(r);
    }
  }

  double feas_tol(int c) const { return 1e-9 * (1.0 + std::abs(bound(c))); }

  // x = x_p + Z y spans the solutions of A x = b with the fixed variables (lb = ub) at their
  // value. A full-pivoting LU of the equality rows picks `rank` basic variables x_B; the free
  // non-basic ones x_N parametrize the rest: x_B = U11^-1 (c - U12 x_N), so
  // Z = [-U11^-1 U12; I] on (B, N). Cheaper than an orthonormal basis, and as good for a QP.
  bool eliminate_equalities(const QpProblem& p) {
    for (int i = 0; i < n_; ++i) fixed_[i] = p.lb[i] == p.ub[i];
    for (int i = 0; i < n_; ++i) yidx_[i] = -1;
    for (int i = 0; i < n_; ++i) xfix_[i] = fixed_[i] ? p.lb[i] : 0.0;
    int rank = 0;
    if (n_eq_ > 0) {
      // Equalities on the free variables: A_f x_f = b - A x_fix (fixed columns zeroed, so the
      // matrix keeps its size and Eigen reallocates nothing).
      beq_ = p.b;
      beq_.noalias() -= p.A * xfix_;
      Af_ = p.A;
      for (int i = 0; i < n_; ++i) {
        if (fixed_[i]) Af_.col(i).setZero();
      }
      double scale = 1.0;
      for (int i = 0; i < n_eq_; ++i) scale = std::max(scale, std::abs(beq_[i]));
      lu_.compute(Af_);
      rank = static_cast<int>(lu_.rank());
      const auto& LU = lu_.matrixLU();
      const auto& rowp = lu_.permutationP().indices();
      const auto& colq = lu_.permutationQ().indices();
      // c = L^-1 P b (L unit lower triangular): P A Q = L U.
      for (int i = 0; i < n_eq_; ++i) c_[rowp[i]] = beq_[i];
      for (int i = 0; i < n_eq_; ++i) {
        const int kmax = std::min(i, static_cast<int>(LU.cols()));
        for (int k = 0; k < kmax; ++k) c_[i] -= LU(i, k) * c_[k];
      }
      for (int i = rank; i < n_eq_; ++i) {
        if (std::abs(c_[i]) > 1e-7 * scale) return false;  // inconsistent equalities
      }
      // x_B = U11^-1 c_1 (back substitution), the particular solution with x_N = 0.
      for (int i = rank - 1; i >= 0; --i) {
        double s = c_[i];
        for (int k = i + 1; k < rank; ++k) s -= LU(i, k) * w_[k];
        w_[i] = s / LU(i, i);
      }
      xp_ = xfix_;
      for (int i = 0; i < rank; ++i) xp_[colq[i]] += w_[i];
      // Z: one column per free non-basic variable j: e_j - sum_B (U11^-1 U12[:, j]).
      rank_ = rank;
      for (int i = 0; i < rank; ++i) basic_[i] = colq[i];
      nz_ = 0;
      for (int jj = rank; jj < n_; ++jj) {
        const int j = colq[jj];
        if (fixed_[j]) continue;
        auto z = Z_.col(nz_);
        z.setZero();
        z[j] = 1.0;
        for (int i = rank - 1; i >= 0; --i) {
          double s = LU(i, jj);
          for (int k = i + 1; k < rank; ++k) s -= LU(i, k) * w_[k];
          w_[i] = s / LU(i, i);
        }
        for (int i = 0; i < rank; ++i) {
          z[colq[i]] = -w_[i];
          K_(i, nz_) = w_[i];
        }
        nonbasic_[nz_] = j;
        yidx_[j] = nz_;
        ++nz_;
      }
    } else {
      xp_ = xfix_;
      rank_ = 0;
      nz_ = 0;
      for (int j = 0; j < n_; ++j) {
        if (fixed_[j]) continue;
        auto z = Z_.col(nz_);
        z.setZero();
        z[j] = 1.0;
        yidx_[j] = nz_;
        nonbasic_[nz_++] = j;
      }
    }
    return true;
  }

  // Row i of C, two-sided, as one-sided rows in y.
  void add_row(int i, double lo, double hi) {
    const int nz = nz_;
    const double cx = cx_[i];
    const bool has_lo = lo > -kNoBound, has_hi = hi < kNoBound;
    if (!has_lo && !has_hi) return;
    const auto cz = CZ_.row(i).head(nz);
    if (cz.squaredNorm() < 1e-24) {  // the row does not depend on y
      if ((has_lo && lo - cx > 1e-9 * (1.0 + std::abs(lo))) ||
          (has_hi && cx - hi > 1e-9 * (1.0 + std::abs(hi)))) {
        infeasible_rows_ = true;
      }
      return;
    }
    if (has_lo) {
      N_.row(m_).head(nz) = cz;
      bn_[m_++] = lo - cx;
    }
    if (has_hi) {
      N_.row(m_).head(nz) = -cz;
      bn_[m_++] = cx - hi;
    }
  }

  // Bound on variable i. A non-basic variable is one coordinate of y (x_i = xp_i + y_j): its
  // rows are kept as unit rows, whose slack and J^T n cost O(1) and O(nz) instead of O(nz) and
  // O(nz^2). A basic variable's row of Z is dense.
  void add_unit_row(int i, double lo, double hi) {
    const int nz = nz_;
    const bool has_lo = lo > -kNoBound, has_hi = hi < kNoBound;
    const int j = yidx_[i];
    if (j >= 0) {
      if (has_lo) {
        uj_[mu_] = j;
        usg_[mu_] = 1.0;
        bu_[mu_++] = lo - xp_[i];
      }
      if (has_hi) {
        uj_[mu_] = j;
        usg_[mu_] = -1.0;
        bu_[mu_++] = xp_[i] - hi;
      }
      return;
    }
    if (has_lo) {
      N_.row(m_).head(nz) = Z_.row(i).head(nz);
      bn_[m_++] = lo - xp_[i];
    }
    if (has_hi) {
      N_.row(m_).head(nz) = -Z_.row(i).head(nz);
      bn_[m_++] = xp_[i] - hi;
    }
  }

  // Constraint c of the reduced problem: dense rows [0, m_), then unit rows.
  double bound(int c) const { return c < m_ ? bn_[c] : bu_[c - m_]; }
  double row_dot(int c, const Vector& v) const {
    return c < m_ ? N_.row(c).head(nz_).dot(v.head(nz_)) : usg_[c - m_] * v[uj_[c - m_]];
  }

  // Rotation (c, s) with [c s; -s c] [a; b] = [h; 0].
  static void givens(double a, double b, double& c, double& s, double& h) {
    h = std::sqrt(a * a + b * b);  // no overflow at these magnitudes; std::hypot is ~10x slower
    if (h == 0.0) {
      c = 1.0;
      s = 0.0;
    } else {
      c = a / h;
      s = b / h;
    }
  }
  // Columns j, k of J  <-  (c J_j + s J_k, -s J_j + c J_k).
  void rotate_columns(int nz, int j, int k, double c, double s) {
    for (int i = 0; i < nz; ++i) {
      const double a = J_(i, j), b = J_(i, k);
      J_(i, j) = c * a + s * b;
      J_(i, k) = -s * a + c * b;
    }
  }

  QpStatus goldfarb_idnani(int nz) {
    // G = L L^T in place (Eigen's LLT on a view allocates nothing), then J = L^-T.
    Eigen::Ref<Matrix> G = G_.topLeftCorner(nz, nz);
    Eigen::LLT<Eigen::Ref<Matrix>> llt(G);
    if (llt.info() != Eigen::Success) return QpStatus::Failed;
    // L^T J = I by columns, back substitution over contiguous columns of L (Eigen's blocked
    // triangular solver costs several times more at these sizes).
    const auto& L = G;
    J_.topLeftCorner(nz, nz).setZero();
    for (int c = 0; c < nz; ++c) {
      double* x = &J_(0, c);
      for (int i = c; i >= 0; --i) {
        double s = (i == c) ? 1.0 : 0.0;
        const double* li = &L(0, i);
        for (int k = i + 1; k <= c; ++k) s -= li[k] * x[k];
        x[i] = s / li[i];
      }
    }
    // Unconstrained minimum y = -G^-1 a = -J J^T a.
    tmp_.head(nz).noalias() = J_.topLeftCorner(nz, nz).transpose() * a_.head(nz);
    y_.head(nz).noalias() = -J_.topLeftCorner(nz, nz) * tmp_.head(nz);
    int q = 0;
    const int m_all = m_ + mu_;
    for (int i = 0; i < m_all; ++i) is_active_[i] = 0;
    const int max_iter = settings_.max_iter;
    auto Jq = [&]() { return J_.topLeftCorner(nz, nz); };

    while (true) {
      // Step 1: the most violated constraint.
      int p = -1;
      double worst = 0.0;
      slack_.head(m_).noalias() = N_.topLeftCorner(m_, nz) * y_.head(nz);
      slack_.head(m_) -= bn_.head(m_);
      for (int k = 0; k < mu_; ++k) slack_[m_ + k] = usg_[k] * y_[uj_[k]] - bu_[k];
      for (int i = 0; i < m_all; ++i) {
        if (is_active_[i]) continue;
        const double s = slack_[i];
        if (s < -feas_tol(i) && s < worst) {
          worst = s;
          p = i;
        }
      }
      if (p < 0) return QpStatus::Solved;
      double u_p = 0.0;
      // Step 2: move until p is satisfied (full step) or an active constraint must go.
      while (true) {
        if (++iterations_ > max_iter) return QpStatus::MaxIterations;
        if (p < m_) {
          d_.head(nz).noalias() = Jq().transpose() * N_.row(p).head(nz).transpose();
        } else {
          d_.head(nz) = usg_[p - m_] * J_.row(uj_[p - m_]).head(nz).transpose();
        }
        zdir_.head(nz).noalias() = J_.block(0, q, nz, nz - q) * d_.segment(q, nz - q);
        for (int i = q - 1; i >= 0; --i) {  // r = R^-1 d_1
          double s = d_[i];
          for (int k = i + 1; k < q; ++k) s -= R_(i, k) * r_[k];
          r_[i] = s / R_(i, i);
        }
        double t1 = kInf;
        int l = -1;
        for (int j = 0; j < q; ++j) {
          if (r_[j] > 1e-14 && u_[j] / r_[j] < t1) {
            t1 = u_[j] / r_[j];
            l = j;
          }
        }
        const double zn = row_dot(p, zdir_);
        const double sp = row_dot(p, y_) - bound(p);
        const double t2 = (zdir_.head(nz).squaredNorm() > 1e-28 && zn > 0.0) ? -sp / zn : kInf;
        const double t = std::min(t1, t2);
        if (t == kInf) {
          // n_p depends on the active normals and no dual step helps: infeasible, unless the
          // violation is at the level of the rounding left by the elimination (a degenerate
          // vertex shared with a higher level); then p is set aside for this solve.
          if (sp > -1e-6 * (1.0 + std::abs(bound(p)))) {
            is_active_[p] = 2;
            break;
          }
          return QpStatus::PrimalInfeasible;
        }
        for (int j = 0; j < q; ++j) u_[j] -= t * r_[j];
        u_p += t;
        if (t2 < kInf) y_.head(nz) += t * zdir_.head(nz);
        if (t == t2) {
          // Add p: rotate d's tail into d_q, so that J^T n_p = [R(:, q); 0]. (Givens: fewer
          // instructions than one Householder reflection at these sizes, measured.)
          for (int j = nz - 1; j > q; --j) {
            double c, s, h;
            givens(d_[j - 1], d_[j], c, s, h);
            d_[j - 1] = h;
            d_[j] = 0.0;
            rotate_columns(nz, j - 1, j, c, s);
          }
          R_.col(q).head(q + 1) = d_.head(q + 1);
          active_[q] = p;
          u_[q] = u_p;
          is_active_[p] = 1;
          ++q;
          break;
        }
        // Partial step: drop active constraint l and retriangularize R.
        is_active_[active_[l]] = 0;
        for (int j = l; j < q - 1; ++j) {
          active_[j] = active_[j + 1];
          u_[j] = u_[j + 1];
          R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
        }
        --q;
        for (int j = l; j < q; ++j) {
          double c, s, h;
          givens(R_(j, j), R_(j + 1, j), c, s, h);
          for (int k = j; k < q; ++k) {
            const double a = R_(j, k), b = R_(j + 1, k);
            R_(j, k) = c * a + s * b;
            R_(j + 1, k) = -s * a + c * b;
          }
          rotate_columns(nz, j, j + 1, c, s);
        }
      }
    }
  }

  int n_, n_eq_, n_in_, m_max_;
  QpSettings settings_;
  RowMatrix Af_;
  Vector beq_, c_;
  Eigen::FullPivLU<RowMatrix> lu_;
  Matrix Z_;  // Z in its first nz columns
  Vector xfix_, slack_;
  std::vector<char> fixed_;
  Vector w_, xp_;
  Matrix HZ_, HB_, HZB_, K_, CZ_, FZ_, FB_, CB_;
  Vector cx_, ws_, res_;
  std::vector<int> basic_, nonbasic_, yidx_, uj_;
  Vector usg_, bu_;
  Matrix G_;
  Vector a_;
  Matrix J_, R_, N_;
  Vector bn_, y_, d_, zdir_, r_, u_, tmp_;
  std::vector<int> active_;
  std::vector<char> is_active_;
  int nz_ = 0, rank_ = 0, m_ = 0, mu_ = 0, iterations_ = 0;
  bool infeasible_rows_ = false;
};

}  // namespace

std::unique_ptr<QpBackend> make_active_set_backend(int n, int n_eq, int n_in, const QpSettings& s) {
  return std::make_unique<ActiveSetBackend>(n, n_eq, n_in, s);
}

}  // namespace legato
