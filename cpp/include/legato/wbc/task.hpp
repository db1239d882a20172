// Acceleration-level tasks (Eq. 5, 6): each yields rows A x = b on x = [qdd (nv), F (3 n_feet)]
// and a weight matrix W, so that the cost is ||A x - b||^2_W. The paper's tasks are in tasks/.
#pragma once

#include <string>

#include "legato/model/robot_model.hpp"
#include "legato/wbc/contacts.hpp"
#include "legato/wbc/variable_layout.hpp"

namespace legato {

class Task {
 public:
  Task(std::string name, int rows, const VariableLayout& layout);
  virtual ~Task() = default;

  const std::string& name() const { return name_; }
  int rows() const { return static_cast<int>(b_.size()); }
  const VariableLayout& layout() const { return layout_; }

  /// Fills A and b from the model's current state. Allocates nothing.
  virtual void update(const RobotModel& model, const ContactSet& contacts) = 0;

  const Matrix& A() const { return A_; }
  const Vector& b() const { return b_; }

  /// Scalar weight w >= 0: W = w I.
  void set_weight(double w);
  /// Diagonal weight, every entry >= 0.
  void set_weight_diagonal(const Eigen::Ref<const Vector>& w);
  /// Full symmetric positive semi-definite weight matrix (rows x rows).
  void set_weight_matrix(const Eigen::Ref<const Matrix>& W);
  const Matrix& weight() const { return W_; }
  /// Square root S of the weight, W = S^T S: the solver stacks S A and S b.
  const Matrix& weight_sqrt() const { return S_; }
  bool weight_is_diagonal() const { return diagonal_; }
  const Vector& weight_sqrt_diagonal() const { return s_diag_; }

  /// Writes S A and S b into the given blocks (rows() x nx, rows()).
  void write_weighted(Eigen::Ref<Matrix> A_out, Eigen::Ref<Vector> b_out) const;
  /// Same, into row-major rows (a QP's least-squares rows, written in place).
  void write_weighted(Eigen::Ref<RowMatrix> A_out, Eigen::Ref<Vector> b_out) const;
  /// ||A x - b||^2_W at the last update.
  double cost(const Eigen::Ref<const Vector>& x) const;

 protected:
  Matrix A_;
  Vector b_;

 private:
  std::string name_;
  VariableLayout layout_;
  Matrix W_, S_;
  Vector s_diag_;
  bool diagonal_ = true;
};

}  // namespace legato
