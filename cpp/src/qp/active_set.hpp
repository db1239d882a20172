// Legato's own dense QP back-end for the whole-body QPs: small (tens of variables), strictly
// convex (the regularization makes H positive definite), with equalities (Eq. 4 and the higher
// levels of Eq. 13), general two-sided inequalities (Eq. 10) and bounds (Eq. 11, 12), some of
// them fixed (swing feet).
//
// 1. Equalities are eliminated: fixed variables (lb = ub) by index, the rest by a full-pivoting
//    LU that picks basic variables, x = x_p + Z y with Z = [-U11^-1 U12; I] on (basic,
//    non-basic). Redundant rows, such as a swing foot's zero contact rows, are allowed when
//    consistent. A level of a cascade (chain_after) starts from the elimination of the level
//    above and eliminates only its new rows, on the reduced coordinates.
// 2. The reduced problem  min 1/2 y^T (Z^T H Z) y + (Z^T (H x_p + g))^T y  s.t. one-sided rows
//    n_i^T y >= b_i  is solved by the dual active-set method of Goldfarb and Idnani (1983): it
//    starts at the unconstrained minimum and adds the most violated constraint at a time, keeping
//    J = L^-T Q (L the Cholesky factor of the reduced Hessian) and the triangular R of the active
//    normals updated by Givens rotations, so no factorization is redone per iteration.
//    Z^T H Z is formed from the least-squares form F when the problem carries it.
// All buffers are sized by the constructor (those of the least-squares rows at the first solve);
// solve() allocates nothing after that.
//
// Internal header: the class is made by make_qp_backend("activeset", ...).
#pragma once

#include <cmath>
#include <vector>

#include "legato/qp/backend.hpp"

namespace legato::detail {

class ActiveSetBackend final : public QpBackend {
 public:
  ActiveSetBackend(int n, int n_eq, int n_in, const QpSettings& s);
  const char* name() const override { return "activeset"; }
  int iterations() const override { return iterations_; }
  void reset() override { n_last_ = 0; }
  bool needs_hessian() const override { return false; }
  QpStatus solve(const QpProblem& p, Eigen::Ref<Vector> x) override;
  bool chain_after(const QpBackend* prev, int shared_rows) override;

 private:
  // active_set.cpp: the equality elimination and the reduced cost.
  // Reduced cost from H, using Z's structure (identity on N, -K on B): H Z = H_N - H_B K and
  // Z^T (H Z) = (H Z)_N - K^T (H Z)_B. H is symmetric, so its columns are its rows.
  void reduced_cost_hessian(const QpProblem& p);
  // Reduced cost from the least-squares form: with FZ = F_N - F_B K,
  // Z^T H Z = FZ^T FZ + diag(reg_N) + K^T diag(reg_B) K, and the gradient at x_p is
  // F^T (F x_p - f) + reg o x_p. Forming H (n^2 r) is never needed.
  void reduced_cost_least_squares(const QpProblem& p);
  // X -= Y K_(0:r, 0:nz), as axpys over Y's columns.
  template <typename XT, typename YT>
  void subtract_product(XT& X, const YT& Y, int r, int nz) const;
  // a = Z^T tmp = tmp_N - K^T tmp_B.
  void reduce_gradient();
  // x = x_p + Z y spans the solutions of A x = b with the fixed variables (lb = ub) at their
  // value, Z = [-K; I] on (basic, non-basic). From scratch, all rows are eliminated on the
  // free variables; a chained level (prev_) starts from prev_'s elimination of the first
  // shared_rows_ rows, x = xp0 + Z0 y, and eliminates the new rows R x = b_R as M y = c with
  // M = R Z0 = R_N0 - R_B0 K0, c = b_R - R xp0 (eliminate_rows).
  bool eliminate_equalities(const QpProblem& p);
  // Eliminates rows [row0, n_eq) of p.A x = p.b on x = xp0 + Z0 y, Z0 = [-K0; I] on
  // (basic0[0..r0), nonbasic0[0..nz0)).
  bool eliminate_rows(const QpProblem& p, int row0, int nz0, int r0, const int* nonbasic0, const int* basic0,
                      const Matrix& K0, const Vector& xp0);
  // active_set_dual.cpp: the reduced problem's one-sided rows and the dual method.
  // Row i of C, two-sided, as one-sided rows in y; `row` is its row of CZ_ and cx_.
  void add_row(int row, int i, double lo, double hi);
  // Bound on variable i. A non-basic variable is one coordinate of y (x_i = xp_i + y_j): its
  // rows are kept as unit rows, whose slack and J^T n cost O(1) and O(nz) instead of O(nz) and
  // O(nz^2). A basic variable's row of Z is dense.
  void add_unit_row(int i, double lo, double hi);
  QpStatus goldfarb_idnani(int nz);
  // Hints, as constraints of this problem, into hints_: the level above's active constraints
  // (active_set_hints, a chained level), then those of this back-end's previous solve
  // (active_set_warm_start), each once. Returns their count.
  int collect_hints();
  // J = L^-T from G_'s factor, the unconstrained minimum, then the dual steps (the first
  // n_hints of hints_ tried first).
  QpStatus dual_iterations(int nz, int n_hints);

  double feas_tol(int c) const { return 1e-9 * (1.0 + std::abs(bound(c))); }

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


  int n_, n_eq_, n_in_, m_max_;
  QpSettings settings_;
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
  Vector reg_eff_, lin_;     // reduced_cost_least_squares: reg plus F's one-nonzero rows; their f terms
  std::vector<int> drow_;    // the other rows of F
  std::vector<int> active_;
  std::vector<char> is_active_;
  const ActiveSetBackend* prev_ = nullptr;
  int shared_rows_ = 0;
  RowMatrix M_;   // eliminate_rows: M (new rows x nz0), then its LU (row-major: the pivot search runs along rows)
  RowMatrix Kp_;  // K' (rank' x nz')
  Vector cm_;
  std::vector<int> pc_, free_, bidx_;  // its column permutation; the free variables; i -> its basic position
  // Active-set hints: the key of each constraint (2 i + side for row i of C, then
  // 2 (n_in + i) + side for variable i's bound), the constraint of each key in this solve, and
  // the keys active at the last solution, in the order they were added.
  std::vector<int> dkey_, ukey_, c_of_key_, last_keys_, hints_;
  int n_last_ = 0;
  // The last solve's C Z and C xp are valid (cz_valid_) for the elimination it made; the next
  // level of a cascade continues them when its C equals last_C_'s. new_rank_: the rows that
  // eliminate_rows eliminated last (rank').
  bool cz_valid_ = false;
  const RowMatrix* last_C_ = nullptr;
  int new_rank_ = 0;
  std::vector<int> live_;  // the rows of C with a bound in this solve (row k of CZ_ and cx_)
  int n_live_ = 0;
  int nz_ = 0, rank_ = 0, m_ = 0, mu_ = 0, iterations_ = 0;
  bool infeasible_rows_ = false;
};

}  // namespace legato::detail
