// Legato's active-set back-end, part 1: construction, the solve's outline, the elimination of
// the equalities and the reduced cost (the dual method is in active_set_dual.cpp).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "active_set.hpp"

namespace legato {

namespace detail {

ActiveSetBackend::ActiveSetBackend(int n, int n_eq, int n_in, const QpSettings& s)
    : n_(n),
      n_eq_(n_eq),
      n_in_(n_in),
      m_max_(2 * (n_in + n)),
      settings_(s),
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
      reg_eff_(Vector::Zero(n)),
      lin_(Vector::Zero(n)),
      active_(n + 1, -1),
      is_active_(m_max_, 0),
      M_(RowMatrix::Zero(n_eq, n)),
      Kp_(RowMatrix::Zero(n, n)),
      cm_(Vector::Zero(n_eq)),
      pc_(n, 0),
      free_(n, 0),
      bidx_(n, -1),
      dkey_(2 * (n_in + n), -1),
      ukey_(2 * n, -1),
      c_of_key_(2 * (n_in + n), -1),
      last_keys_(n + 1, -1),
      hints_(2 * (n + 1), -1),
      live_(n_in, 0) {
}

bool ActiveSetBackend::chain_after(const QpBackend* prev, int shared_rows) {
  const auto* p = dynamic_cast<const ActiveSetBackend*>(prev);
  if (p == nullptr || p->n_ != n_ || shared_rows != p->n_eq_ || shared_rows > n_eq_) {
    prev_ = nullptr;
    shared_rows_ = 0;
    return false;
  }
  prev_ = p;
  shared_rows_ = shared_rows;
  return true;
}

QpStatus ActiveSetBackend::solve(const QpProblem& p, Eigen::Ref<Vector> x) {
  iterations_ = 0;
  cz_valid_ = false;
  if (!eliminate_equalities(p)) return QpStatus::PrimalInfeasible;
  const int nz = nz_;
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
  // Only the rows with a bound enter C Z (a disabled constraint's rows have none, e.g. released
  // torque limits): row k of CZ_ and cx_ is row live_[k] of C.
  n_live_ = 0;
  for (int i = 0; i < n_in_; ++i) {
    if (p.l[i] > -kNoBound || p.u[i] < kNoBound) live_[n_live_++] = i;
  }
  const int nl = n_live_;
  if (nl > 0) {
    const ActiveSetBackend* q = prev_;
    if (q != nullptr && q->cz_valid_ && q->last_C_ != nullptr && q->last_C_->rows() == p.C.rows() &&
        q->n_live_ == nl && std::equal(live_.begin(), live_.begin() + nl, q->live_.begin()) &&
        *q->last_C_ == p.C) {
      // A chained level with the level above's inequalities (a cascade's levels share them):
      // Z = Z0 Z' with Z' = [-K'; I] on (pc_[0, rank'), pc_[rank', nz0)), so C Z = (C Z0) Z'
      // and C xp = C xp0 + (C Z0) y_p, from the level above's C Z0 and C xp0. Costs
      // n_in rank' nz instead of n_in r nz (S3's lower levels: r up to 21, rank' 3 to 12).
      const int rk = new_rank_;
      cx_.head(nl) = q->cx_.head(nl);
      for (int b = 0; b < rk; ++b) cx_.head(nl).noalias() += w_[b] * q->CZ_.col(pc_[b]).head(nl);
      for (int jj = 0; jj < nz; ++jj) {
        auto c = CZ_.col(jj).head(nl);
        c = q->CZ_.col(pc_[rk + jj]).head(nl);
        for (int b = 0; b < rk; ++b) {
          const double k = Kp_(b, jj);
          if (k != 0.0) c.noalias() -= k * q->CZ_.col(pc_[b]).head(nl);
        }
      }
    } else if (nl == n_in_) {  // every row bounded (the common case): C's whole columns
      for (int j = 0; j < nz; ++j) CZ_.col(j) = p.C.col(nonbasic_[j]);
      if (r > 0) {
        for (int i = 0; i < r; ++i) CB_.col(i) = p.C.col(basic_[i]);
        auto CZ = CZ_.leftCols(nz);
        subtract_product(CZ, CB_.leftCols(r), r, nz);
      }
      cx_.noalias() = p.C * xp_;
    } else {  // the live rows gathered
      for (int j = 0; j < nz; ++j) {
        for (int k = 0; k < nl; ++k) CZ_(k, j) = p.C(live_[k], nonbasic_[j]);
      }
      if (r > 0) {
        for (int i = 0; i < r; ++i) {
          for (int k = 0; k < nl; ++k) CB_(k, i) = p.C(live_[k], basic_[i]);
        }
        auto CZ = CZ_.topLeftCorner(nl, nz);
        subtract_product(CZ, CB_.topLeftCorner(nl, r), r, nz);
      }
      for (int k = 0; k < nl; ++k) cx_[k] = p.C.row(live_[k]).dot(xp_);
    }
    cz_valid_ = true;
    last_C_ = &p.C;
  }
  for (int k = 0; k < nl; ++k) add_row(k, live_[k], p.l[live_[k]], p.u[live_[k]]);
  for (int i = 0; i < n_; ++i) {
    if (p.lb[i] == p.ub[i]) continue;  // fixed: an equality, already eliminated
    add_unit_row(i, p.lb[i], p.ub[i]);
  }
  if (infeasible_rows_) return QpStatus::PrimalInfeasible;
  if (nz == 0) {
    n_last_ = 0;
    // Fully determined by the equalities: only check feasibility.
    for (int c = 0; c < m_ + mu_; ++c) {
      if (bound(c) > feas_tol(c)) return QpStatus::PrimalInfeasible;
    }
    x = xp_;
    return QpStatus::Solved;
  }
  const QpStatus status = goldfarb_idnani(nz);
  if (status != QpStatus::Solved) return status;
  // x = xp + Z y, Z = [-K; I] on (B, N).
  x = xp_;
  for (int j = 0; j < nz; ++j) x[nonbasic_[j]] += y_[j];
  for (int b = 0; b < r; ++b) x[basic_[b]] -= K_.row(b).head(nz).dot(y_.head(nz));
  if (!x.allFinite()) return QpStatus::NonFinite;
  return QpStatus::Solved;
}

// X -= Y K (Y: rows x r, K_'s top r x nz), column by column as axpys over Y's contiguous columns.
// Eigen's general product packs and blocks at these sizes (rows + r + nz > 20), which costs more
// than the product itself (2.7 % of a closed-loop run, measured).
template <typename XT, typename YT>
void ActiveSetBackend::subtract_product(XT& X, const YT& Y, int r, int nz) const {
  for (int j = 0; j < nz; ++j) {
    auto x = X.col(j);
    for (int i = 0; i < r; ++i) {
      const double k = K_(i, j);
      if (k != 0.0) x.noalias() -= k * Y.col(i);
    }
  }
}

// Reduced cost from H, using Z's structure (identity on N, -K on B): H Z = H_N - H_B K and
// Z^T (H Z) = (H Z)_N - K^T (H Z)_B. H is symmetric, so its columns are its rows.
void ActiveSetBackend::reduced_cost_hessian(const QpProblem& p) {
  const int nz = nz_, r = rank_;
  for (int j = 0; j < nz; ++j) HZ_.col(j) = p.H.row(nonbasic_[j]).transpose();
  if (r > 0) {
    for (int i = 0; i < r; ++i) HB_.col(i) = p.H.row(basic_[i]).transpose();
    auto HZ = HZ_.leftCols(nz);
    subtract_product(HZ, HB_.leftCols(r), r, nz);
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
// A row of F with one nonzero a, at column c (a postural task's row, a force's own task), adds
// a^2 to H_cc and -a f_i to g_c: it joins the diagonal term (reg_eff) and a linear term, and
// only the other rows go through FZ (in S1, 12 of HyQ's 27 rows; all of S3's postural level).
void ActiveSetBackend::reduced_cost_least_squares(const QpProblem& p) {
  const int nz = nz_, r = rank_, nr = static_cast<int>(p.f.size());
  if (FZ_.rows() < nr) {  // sized at the first solve: a level's row count never changes
    FZ_.resize(nr, n_);
    FB_.resize(nr, n_);
    res_.resize(nr);
  }
  if (static_cast<int>(drow_.size()) < nr) drow_.resize(nr);  // also at the first solve only
  reg_eff_ = p.reg;
  lin_.setZero();
  int nd = 0;
  for (int i = 0; i < nr; ++i) {
    const double* row = &p.F(i, 0);
    int c = -1, count = 0;
    for (int j = 0; j < n_ && count < 2; ++j) {
      if (row[j] != 0.0) {
        c = j;
        ++count;
      }
    }
    if (count == 1) {
      reg_eff_[c] += row[c] * row[c];
      lin_[c] += row[c] * p.f[i];
    } else if (count == 2) {
      drow_[nd++] = i;
    }  // a zero row adds a constant
  }
  auto FZ = FZ_.topLeftCorner(nd, nz);
  for (int k = 0; k < nd; ++k) {
    const double* row = &p.F(drow_[k], 0);
    for (int j = 0; j < nz; ++j) FZ(k, j) = row[nonbasic_[j]];
  }
  if (r > 0 && nd > 0) {
    auto FB = FB_.topLeftCorner(nd, r);
    for (int k = 0; k < nd; ++k) {
      const double* row = &p.F(drow_[k], 0);
      for (int i = 0; i < r; ++i) FB(k, i) = row[basic_[i]];
    }
    subtract_product(FZ, FB, r, nz);
  }
  // Only the lower triangle: the Cholesky factorization reads nothing else.
  // (Dot products of FZ's contiguous columns: twice as fast as Eigen's rankUpdate at these sizes.)
  auto G = G_.topLeftCorner(nz, nz);
  for (int j = 0; j < nz; ++j) {
    for (int i = j; i < nz; ++i) G(i, j) = FZ.col(i).dot(FZ.col(j));
    G(j, j) += reg_eff_[nonbasic_[j]];
  }
  if (r > 0) {
    auto KD = HZB_.topLeftCorner(r, nz);  // diag(sqrt(reg_eff_B)) K
    for (int i = 0; i < r; ++i) KD.row(i) = std::sqrt(reg_eff_[basic_[i]]) * K_.row(i).head(nz);
    for (int j = 0; j < nz; ++j) {
      for (int i = j; i < nz; ++i) G(i, j) += KD.col(i).dot(KD.col(j));
    }
  }
  // tmp = F^T (F x_p - f) + reg o x_p: the dense rows' part, then the diagonal's.
  tmp_ = reg_eff_.cwiseProduct(xp_) - lin_;
  for (int k = 0; k < nd; ++k) {
    const auto row = p.F.row(drow_[k]);
    const double res = row.dot(xp_) - p.f[drow_[k]];
    tmp_ += res * row.transpose();
  }
  reduce_gradient();
}

// a = Z^T tmp = tmp_N - K^T tmp_B.
void ActiveSetBackend::reduce_gradient() {
  const int nz = nz_, r = rank_;
  for (int j = 0; j < nz; ++j) a_[j] = tmp_[nonbasic_[j]];
  if (r > 0) {
    for (int i = 0; i < r; ++i) ws_[i] = tmp_[basic_[i]];
    a_.head(nz).noalias() -= K_.topLeftCorner(r, nz).transpose() * ws_.head(r);
  }
}

bool ActiveSetBackend::eliminate_equalities(const QpProblem& p) {
  for (int i = 0; i < n_; ++i) fixed_[i] = p.lb[i] == p.ub[i];
  if (prev_ != nullptr) {
    const ActiveSetBackend& q = *prev_;
    return eliminate_rows(p, shared_rows_, q.nz_, q.rank_, q.nonbasic_.data(), q.basic_.data(), q.K_, q.xp_);
  }
  // From scratch: x0 = the fixed values, Z0 the identity on the free variables.
  int nf = 0;
  for (int i = 0; i < n_; ++i) {
    xfix_[i] = fixed_[i] ? p.lb[i] : 0.0;
    if (!fixed_[i]) free_[nf++] = i;
  }
  return eliminate_rows(p, 0, nf, 0, free_.data(), basic_.data(), K_, xfix_);
}

bool ActiveSetBackend::eliminate_rows(const QpProblem& p, int row0, int nz0, int r0, const int* nonbasic0,
                                      const int* basic0, const Matrix& K0, const Vector& xp0) {
  const int r = n_eq_ - row0;
  // M = R_N0 - R_B0 K0 and c = b_R - R xp0 (R's fixed columns meet zero rows of Z0).
  double scale = 1.0;
  for (int i = 0; i < r; ++i) {
    const auto row = p.A.row(row0 + i);
    auto m = M_.row(i);
    for (int j = 0; j < nz0; ++j) m[j] = row[nonbasic0[j]];
    for (int b = 0; b < r0; ++b) {
      const double a = row[basic0[b]];
      if (a != 0.0) m.head(nz0) -= a * K0.row(b).head(nz0);
    }
    cm_[i] = p.b[row0 + i] - row.dot(xp0);
    scale = std::max(scale, std::abs(p.b[row0 + i]));
  }
  // Full-pivoting LU of M in place: P M Q = L U; stops at the first pivot below 1e-10 x the first.
  for (int j = 0; j < nz0; ++j) pc_[j] = j;
  int rank = 0;
  double first = 0.0;
  const int kmax = std::min(r, nz0);
  for (int k = 0; k < kmax; ++k) {
    // The pivot: the first entry of largest magnitude, rows first. Two passes: the largest
    // magnitude with four independent maxima (a single running maximum with its index is one
    // chain of dependent compares, 35 % of this function), then its first position.
    double best = 0.0;
    {
      double m0 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0;
      for (int i = k; i < r; ++i) {
        const double* row = &M_(i, 0);
        int j = k;
        for (; j + 3 < nz0; j += 4) {
          m0 = std::max(m0, std::abs(row[j]));
          m1 = std::max(m1, std::abs(row[j + 1]));
          m2 = std::max(m2, std::abs(row[j + 2]));
          m3 = std::max(m3, std::abs(row[j + 3]));
        }
        for (; j < nz0; ++j) m0 = std::max(m0, std::abs(row[j]));
      }
      best = std::max(std::max(m0, m1), std::max(m2, m3));
    }
    int bi = k, bj = k;
    if (best > 0.0) {
      bool found = false;
      for (int i = k; i < r && !found; ++i) {
        const double* row = &M_(i, 0);
        for (int j = k; j < nz0; ++j) {
          if (std::abs(row[j]) == best) {
            bi = i;
            bj = j;
            found = true;
            break;
          }
        }
      }
    }
    if (k == 0) first = best;
    if (!(best > 1e-10 * first) || best == 0.0) break;
    if (bi != k) {
      M_.row(k).head(nz0).swap(M_.row(bi).head(nz0));
      std::swap(cm_[k], cm_[bi]);
    }
    if (bj != k) {
      M_.col(k).head(r).swap(M_.col(bj).head(r));
      std::swap(pc_[k], pc_[bj]);
    }
    const double piv = M_(k, k);
    for (int i = k + 1; i < r; ++i) {
      const double l = M_(i, k) / piv;
      M_(i, k) = l;
      if (l != 0.0) {
        for (int j = k + 1; j < nz0; ++j) M_(i, j) -= l * M_(k, j);
        cm_[i] -= l * cm_[k];
      }
    }
    ++rank;
  }
  // Rows beyond the rank must be consistent (a swing foot's zero rows, a repeated task row).
  for (int i = rank; i < r; ++i) {
    if (std::abs(cm_[i]) > 1e-7 * scale) return false;
  }
  // y_B' = U11^-1 c_1 (y_N' = 0), then K' = U11^-1 U12, column by column.
  for (int i = rank - 1; i >= 0; --i) {
    double s = cm_[i];
    for (int k = i + 1; k < rank; ++k) s -= M_(i, k) * w_[k];
    w_[i] = s / M_(i, i);
  }
  xp_ = xp0;  // xp = xp0 + Z0 y_p
  for (int b = 0; b < rank; ++b) {
    const int yj = pc_[b];
    const double yb = w_[b];
    xp_[nonbasic0[yj]] += yb;
    for (int i = 0; i < r0; ++i) xp_[basic0[i]] -= K0(i, yj) * yb;
  }
  const int nz = nz0 - rank;
  // Row by row (K' row-major: axpys over its contiguous rows, one division per row).
  for (int i = rank - 1; i >= 0; --i) {
    double* ki = &Kp_(i, 0);
    for (int jj = 0; jj < nz; ++jj) ki[jj] = M_(i, rank + jj);
    for (int k = i + 1; k < rank; ++k) {
      const double m = M_(i, k);
      const double* kk = &Kp_(k, 0);
      for (int jj = 0; jj < nz; ++jj) ki[jj] -= m * kk[jj];
    }
    const double inv = 1.0 / M_(i, i);
    for (int jj = 0; jj < nz; ++jj) ki[jj] *= inv;
  }
  // Compose: B = B0 + B', N = N' (in the order of Q); K = [K0_N' - K0_B' K'; K'].
  rank_ = r0 + rank;
  new_rank_ = rank;
  for (int i = 0; i < r0; ++i) basic_[i] = basic0[i];
  for (int b = 0; b < rank; ++b) basic_[r0 + b] = nonbasic0[pc_[b]];
  for (int i = 0; i < n_; ++i) yidx_[i] = -1;
  for (int jj = 0; jj < nz; ++jj) {
    const int yj = pc_[rank + jj];
    nonbasic_[jj] = nonbasic0[yj];
    yidx_[nonbasic_[jj]] = jj;
    // K0_N' - K0_B' K', column by column (axpys over K0's contiguous columns).
    double* kc = &K_(0, jj);
    const double* k0y = &K0(0, yj);
    for (int i = 0; i < r0; ++i) kc[i] = k0y[i];
    for (int b = 0; b < rank; ++b) {
      const double kb = Kp_(b, jj);
      const double* k0b = &K0(0, pc_[b]);
      for (int i = 0; i < r0; ++i) kc[i] -= k0b[i] * kb;
    }
    for (int b = 0; b < rank; ++b) kc[r0 + b] = Kp_(b, jj);
  }
  for (int i = 0; i < n_; ++i) bidx_[i] = -1;
  for (int b = 0; b < rank_; ++b) bidx_[basic_[b]] = b;
  nz_ = nz;
  return true;
}

}  // namespace detail

std::unique_ptr<QpBackend> make_active_set_backend(int n, int n_eq, int n_in, const QpSettings& s) {
  return std::make_unique<detail::ActiveSetBackend>(n, n_eq, n_in, s);
}

}  // namespace legato
