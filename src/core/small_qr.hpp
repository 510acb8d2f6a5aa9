#pragma once
// Householder QR for the fast path's small stack matrices, written as plain
// column loops: for 6–12 rows Eigen's general reflector code (blocked, through
// matrix-vector kernels) costs several times the arithmetic.
//
// Convention (LAPACK's): H_j = I − τ_j v_j v_jᵀ with v_j(0) = 1; after
// FactorColumns, R is in the upper triangle and v_j(1:) below the diagonal.
#include <Eigen/Core>
#include <cmath>

namespace ocmb::small {

constexpr int kMax = 48;  ///< the largest row or column count on the stack
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;
using Eigen::Index;

/// Reduces the first `k` columns of X (X.rows() ≥ k) to upper-triangular form;
/// the reflectors also act on the columns after them, so for X = [W B] the
/// result holds R and Qᵀ B. `tau` gets the k reflector coefficients.
inline void FactorColumns(Matrix& X, Index k, Vector& tau) {
  const Index m = X.rows(), n = X.cols();
  tau.resize(k);
  for (Index j = 0; j < k; ++j) {
    const Index len = m - j - 1;
    const double alpha = X(j, j);
    const double sigma = len > 0 ? X.col(j).tail(len).squaredNorm() : 0.0;
    if (sigma == 0) {
      tau[j] = 0;  // already triangular in this column
      continue;
    }
    const double norm = std::sqrt(alpha * alpha + sigma);
    const double beta = alpha <= 0 ? norm : -norm;
    X.col(j).tail(len) /= alpha - beta;
    tau[j] = (beta - alpha) / beta;
    X(j, j) = beta;
    for (Index c = j + 1; c < n; ++c) {
      const double w = tau[j] * (X(j, c) + X.col(j).tail(len).dot(X.col(c).tail(len)));
      X(j, c) -= w;
      X.col(c).tail(len) -= w * X.col(j).tail(len);
    }
  }
}

/// M ← M H_0 H_1 … H_{k−1} = M Q for the reflectors FactorColumns left in X
/// (M has X.rows() columns).
inline void MultiplyByQ(const Matrix& X, Index k, const Vector& tau, Matrix& M) {
  const Index m = X.rows();
  Vector u(M.rows());
  for (Index j = 0; j < k; ++j) {
    if (tau[j] == 0) continue;
    const Index len = m - j - 1;
    u = M.col(j);
    for (Index i = 0; i < len; ++i) u += X(j + 1 + i, j) * M.col(j + 1 + i);
    u *= tau[j];
    M.col(j) -= u;
    for (Index i = 0; i < len; ++i) M.col(j + 1 + i) -= X(j + 1 + i, j) * u;
  }
}

/// Y ← Q Y = H_0 H_1 … H_{k−1} Y for the reflectors FactorColumns left in X
/// (Y has X.rows() rows).
inline void MultiplyQ(const Matrix& X, Index k, const Vector& tau, Matrix& Y) {
  const Index m = X.rows();
  for (Index j = k - 1; j >= 0; --j) {
    if (tau[j] == 0) continue;
    const Index len = m - j - 1;
    for (Index c = 0; c < Y.cols(); ++c) {
      const double w = tau[j] * (Y(j, c) + X.col(j).tail(len).dot(Y.col(c).tail(len)));
      Y(j, c) -= w;
      Y.col(c).tail(len) -= w * X.col(j).tail(len);
    }
  }
}

/// R⁻¹ of the k×k upper triangle of X, and the certificate 1/‖R⁻¹‖_F ≤ σ_min(R)
/// (0 when R is singular or R⁻¹ overflows).
inline double InvertTriangle(const Matrix& X, Index k, Matrix& R_inverse) {
  R_inverse.setZero(k, k);
  for (Index j = 0; j < k; ++j) {  // column j of R⁻¹: back substitution of e_j
    R_inverse(j, j) = 1 / X(j, j);
    for (Index i = j - 1; i >= 0; --i) {
      double s = 0;
      for (Index l = i + 1; l <= j; ++l) s += X(i, l) * R_inverse(l, j);
      R_inverse(i, j) = -s / X(i, i);
    }
  }
  const double norm = R_inverse.norm();
  return std::isfinite(norm) && norm > 0 ? 1 / norm : 0.0;
}

/// |det R| = Π σ_i for the k×k upper triangle of X.
inline double TriangleDeterminant(const Matrix& X, Index k) {
  return std::abs(X.diagonal().head(k).prod());
}

}  // namespace ocmb::small
