// Legato's active-set back-end, part 2: the reduced problem's one-sided rows and the dual
// active-set method of Goldfarb and Idnani (1983).
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "active_set.hpp"

namespace legato::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// Row i of C, two-sided, as one-sided rows in y.
void ActiveSetBackend::add_row(int row, int i, double lo, double hi) {
  const int nz = nz_;
  const double cx = cx_[row];
  const bool has_lo = lo > -kNoBound, has_hi = hi < kNoBound;
  if (!has_lo && !has_hi) return;
  const auto cz = CZ_.row(row).head(nz);
  if (cz.squaredNorm() < 1e-24) {  // the row does not depend on y
    if ((has_lo && lo - cx > 1e-9 * (1.0 + std::abs(lo))) ||
        (has_hi && cx - hi > 1e-9 * (1.0 + std::abs(hi)))) {
      infeasible_rows_ = true;
    }
    return;
  }
  if (has_lo) {
    N_.row(m_).head(nz) = cz;
    dkey_[m_] = 2 * i;
    bn_[m_++] = lo - cx;
  }
  if (has_hi) {
    N_.row(m_).head(nz) = -cz;
    dkey_[m_] = 2 * i + 1;
    bn_[m_++] = cx - hi;
  }
}

// Bound on variable i. A non-basic variable is one coordinate of y (x_i = xp_i + y_j): its
// rows are kept as unit rows, whose slack and J^T n cost O(1) and O(nz) instead of O(nz) and
// O(nz^2). A basic variable's row of Z is dense (-K's row).
void ActiveSetBackend::add_unit_row(int i, double lo, double hi) {
  const int nz = nz_;
  const bool has_lo = lo > -kNoBound, has_hi = hi < kNoBound;
  const int j = yidx_[i];
  const int key = 2 * (n_in_ + i);
  if (j >= 0) {
    if (has_lo) {
      uj_[mu_] = j;
      usg_[mu_] = 1.0;
      ukey_[mu_] = key;
      bu_[mu_++] = lo - xp_[i];
    }
    if (has_hi) {
      uj_[mu_] = j;
      usg_[mu_] = -1.0;
      ukey_[mu_] = key + 1;
      bu_[mu_++] = xp_[i] - hi;
    }
    return;
  }
  const int b = bidx_[i];  // Z's row of a basic variable: -K's row
  if (has_lo) {
    N_.row(m_).head(nz) = -K_.row(b).head(nz);
    dkey_[m_] = key;
    bn_[m_++] = lo - xp_[i];
  }
  if (has_hi) {
    N_.row(m_).head(nz) = K_.row(b).head(nz);
    dkey_[m_] = key + 1;
    bn_[m_++] = xp_[i] - hi;
  }
}

QpStatus ActiveSetBackend::goldfarb_idnani(int nz) {
  // G = L L^T in place (Eigen's LLT on a view allocates nothing).
  Eigen::Ref<Matrix> G = G_.topLeftCorner(nz, nz);
  Eigen::LLT<Eigen::Ref<Matrix>> llt(G);
  if (llt.info() != Eigen::Success) return QpStatus::Failed;
  const int n_hints = collect_hints();
  const QpStatus status = dual_iterations(nz, n_hints);
  // The hints change only the order in which violated constraints are added; at a degenerate
  // vertex (a lower level held by Eq. 13 where the level above left it) that order can end in
  // a step the rounding calls infeasible. Then the solve is redone in the most-violated order.
  if (status == QpStatus::Solved || n_hints == 0) return status;
  return dual_iterations(nz, 0);
}

int ActiveSetBackend::collect_hints() {
  const bool from_above = settings_.active_set_hints && prev_ != nullptr && prev_->n_last_ > 0;
  const bool from_last = settings_.active_set_warm_start && n_last_ > 0;
  if (!from_above && !from_last) return 0;
  for (int c = 0; c < m_; ++c) c_of_key_[dkey_[c]] = c;
  for (int k = 0; k < mu_; ++k) c_of_key_[ukey_[k]] = m_ + k;
  int n_hints = 0;
  auto add = [&](const ActiveSetBackend& src) {
    for (int h = 0; h < src.n_last_; ++h) {
      int& c = c_of_key_[src.last_keys_[h]];
      if (c >= 0) {  // a constraint of this problem, not yet hinted
        hints_[n_hints++] = c;
        c = -1;
      }
    }
  };
  if (from_above) add(*prev_);
  if (from_last) add(*this);
  for (int c = 0; c < m_; ++c) c_of_key_[dkey_[c]] = -1;
  for (int k = 0; k < mu_; ++k) c_of_key_[ukey_[k]] = -1;
  return n_hints;
}

QpStatus ActiveSetBackend::dual_iterations(int nz, int n_hints) {
  const auto& L = G_;  // its lower triangle holds L
  // J = L^-T: column c of J is row c of X = L^-1, and L X = I gives, row after row,
  // X(c, :) = (e_c - sum_{k<c} L(c, k) X(k, :)) / L(c, c): axpys over the contiguous columns
  // of J already computed (vectorized; a dot-product back substitution is latency-bound and
  // 4x slower at these sizes, Eigen's blocked triangular solver slower still).
  for (int c = 0; c < nz; ++c) {
    double* x = &J_(0, c);
    for (int i = 0; i < c; ++i) x[i] = 0.0;
    x[c] = 1.0;
    for (int k = 0; k < c; ++k) {
      const double l = L(c, k);
      const double* xk = &J_(0, k);
      for (int i = 0; i <= k; ++i) x[i] -= l * xk[i];
    }
    const double inv = 1.0 / L(c, c);
    for (int i = 0; i <= c; ++i) x[i] *= inv;
    for (int i = c + 1; i < nz; ++i) x[i] = 0.0;
  }
  // Unconstrained minimum y = -G^-1 a = -J J^T a.
  tmp_.head(nz).noalias() = J_.topLeftCorner(nz, nz).transpose() * a_.head(nz);
  y_.head(nz).noalias() = -J_.topLeftCorner(nz, nz) * tmp_.head(nz);
  int q = 0;
  const int m_all = m_ + mu_;
  for (int i = 0; i < m_all; ++i) is_active_[i] = 0;
  const int max_iter = settings_.max_iter;
  auto Jq = [&]() { return J_.topLeftCorner(nz, nz); };
  auto finish = [&]() {
    for (int j = 0; j < q; ++j) last_keys_[j] = active_[j] < m_ ? dkey_[active_[j]] : ukey_[active_[j] - m_];
    n_last_ = q;
    return QpStatus::Solved;
  };
  n_last_ = 0;  // until this solve succeeds

  while (true) {
    // Step 1: a hinted violated constraint, else the most violated one.
    int p = -1;
    double worst = 0.0;
    slack_.head(m_).noalias() = N_.topLeftCorner(m_, nz) * y_.head(nz);
    slack_.head(m_) -= bn_.head(m_);
    for (int k = 0; k < mu_; ++k) slack_[m_ + k] = usg_[k] * y_[uj_[k]] - bu_[k];
    for (int h = 0; h < n_hints && p < 0; ++h) {
      const int c = hints_[h];
      if (!is_active_[c] && slack_[c] < -feas_tol(c)) p = c;
    }
    if (p < 0) {
      for (int i = 0; i < m_all; ++i) {
        if (is_active_[i]) continue;
        const double s = slack_[i];
        if (s < -feas_tol(i) && s < worst) {
          worst = s;
          p = i;
        }
      }
    }
    if (p < 0) return finish();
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

}  // namespace legato::detail
