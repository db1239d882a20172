#include "legato/wbc/task.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "legato/core/checks.hpp"
#include "legato/core/errors.hpp"

namespace legato {

Task::Task(std::string name, int rows, const VariableLayout& layout)
    : A_(Matrix::Zero(rows, layout.nx())),
      b_(Vector::Zero(rows)),
      name_(std::move(name)),
      layout_(layout),
      W_(Matrix::Identity(rows, rows)),
      S_(Matrix::Identity(rows, rows)),
      s_diag_(Vector::Ones(rows)) {}

void Task::set_weight(double w) {
  if (!(w >= 0.0) || !std::isfinite(w)) {
    throw InvalidParameterError("weight of task '" + name_ + "' must be finite and >= 0, got " +
                                std::to_string(w));
  }
  set_weight_diagonal(Vector::Constant(rows(), w));
}

void Task::set_weight_diagonal(const Eigen::Ref<const Vector>& w) {
  detail::check_gain(w, rows(), ("weight of task '" + name_ + "'").c_str(), false);
  W_ = w.asDiagonal();
  s_diag_ = w.cwiseSqrt();
  S_ = s_diag_.asDiagonal();
  diagonal_ = true;
}

void Task::set_weight_matrix(const Eigen::Ref<const Matrix>& W) {
  const std::string what = "weight matrix of task '" + name_ + "'";
  detail::check_shape(W, rows(), rows(), what.c_str());
  detail::check_finite(W, what.c_str());
  if (!W.isApprox(W.transpose(), 1e-12)) {
    throw InvalidParameterError(what + " must be symmetric");
  }
  Eigen::SelfAdjointEigenSolver<Matrix> eig(W);
  const double min_eig = eig.eigenvalues().minCoeff();
  if (min_eig < -1e-12 * std::max(1.0, eig.eigenvalues().maxCoeff())) {
    throw InvalidParameterError(what + " must be positive semi-definite, got eigenvalue " +
                                std::to_string(min_eig));
  }
  W_ = W;
  // S = diag(sqrt(lambda)) V^T, so S^T S = V diag(lambda) V^T = W.
  S_ = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  diagonal_ = W.isDiagonal(0.0);
  s_diag_ = W.diagonal().cwiseMax(0.0).cwiseSqrt();
}

namespace {
template <typename Out>
void write_weighted_rows(bool diagonal, const Vector& s_diag, const Matrix& S, const Matrix& A, const Vector& b,
                         Out& A_out, Eigen::Ref<Vector>& b_out) {
  if (diagonal) {
    A_out = s_diag.asDiagonal() * A;
    b_out = s_diag.cwiseProduct(b);
  } else {
    A_out.noalias() = S * A;
    b_out.noalias() = S * b;
  }
}
}  // namespace

void Task::write_weighted(Eigen::Ref<Matrix> A_out, Eigen::Ref<Vector> b_out) const {
  write_weighted_rows(diagonal_, s_diag_, S_, A_, b_, A_out, b_out);
}

void Task::write_weighted(Eigen::Ref<RowMatrix> A_out, Eigen::Ref<Vector> b_out) const {
  write_weighted_rows(diagonal_, s_diag_, S_, A_, b_, A_out, b_out);
}

double Task::cost(const Eigen::Ref<const Vector>& x) const {
  const Vector r = A_ * x - b_;
  return r.dot(W_ * r);
}

}  // namespace legato
