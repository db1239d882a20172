// The numeric types every part of Legato's core uses.
#pragma once

#include <Eigen/Core>

namespace legato {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
/// 3 x n, one column per foot (positions, forces).
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
/// Row-major, as ProxQP's dense API and qpOASES take their matrices (no copy when passed).
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace legato
