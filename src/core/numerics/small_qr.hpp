#pragma once
// Householder QR for the fast path's small stack matrices, written as plain
// column loops: for 6–12 rows Eigen's general reflector code (blocked, through
// matrix-vector kernels) costs several times the arithmetic.
//
// Convention (LAPACK's): H_j = I − τ_j v_j v_jᵀ with v_j(0) = 1; after
// FactorColumns, R is in the upper triangle and v_j(1:) below the diagonal.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace ocmb::small {

constexpr int kMax = 48;  ///< the largest row or column count on the stack
/// General stack matrices, and the narrow shapes most of the work has (six
/// rows or six columns): small stack frames keep the inner loop in cache.
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
using SixRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMax>;
using SixCols = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, 6>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;
/// Columns of a chain Jacobian: six rows known at compile time, so the
/// reflector loops below unroll.
using SixByN = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMax>;
using Eigen::Index;

/// One Householder step: reflects column j of X onto e_j (from row j down) and
/// applies the reflector to the columns after it.
template <class M>
inline void ReflectColumn(M& X, Index j, Vector& tau) {
  const Index m = X.rows(), n = X.cols();
  double* v = &X(j, j);  // v[0] is the diagonal entry, v[1..m−j) the rest of the column
  const Index len = m - j;
  double sigma = 0;
  for (Index i = 1; i < len; ++i) sigma += v[i] * v[i];
  if (sigma == 0) {
    tau[j] = 0;  // already triangular in this column
    return;
  }
  const double alpha = v[0], norm = std::sqrt(alpha * alpha + sigma);
  const double beta = alpha <= 0 ? norm : -norm, scale = 1 / (alpha - beta);
  for (Index i = 1; i < len; ++i) v[i] *= scale;
  tau[j] = (beta - alpha) / beta;
  v[0] = beta;
  for (Index c = j + 1; c < n; ++c) {
    double* x = &X(j, c);
    double w = x[0];
    for (Index i = 1; i < len; ++i) w += v[i] * x[i];
    w *= tau[j];
    x[0] -= w;
    for (Index i = 1; i < len; ++i) x[i] -= w * v[i];
  }
}

/// Reduces the first `k` columns of X (X.rows() ≥ k) to upper-triangular form;
/// the reflectors also act on the columns after them, so for X = [W B] the
/// result holds R and Qᵀ B. `tau` gets the k reflector coefficients.
template <class M>
inline void FactorColumns(M& X, Index k, Vector& tau) {
  tau.resize(k);
  for (Index j = 0; j < k; ++j) ReflectColumn(X, j, tau);
}

/// ‖X(j:, c)‖²: what remains of column c below row j.
template <class M>
inline double TailNorm2(const M& X, Index j, Index c) {
  const double* x = &X(j, c);
  double norm = 0;
  for (Index i = 0; i < X.rows() - j; ++i) norm += x[i] * x[i];
  return norm;
}

/// QR with column pivoting, X P = Q [R11 R12; 0 X22], the largest remaining
/// column first. Stops before step r when every remaining column norm is at
/// most `negligible` (or no rows or columns remain); returns r and sets
/// `rest` = ‖X22‖_F, an upper bound on σ_{r+1}(X). `order[j]` is the original
/// index of column j.
template <class M>
inline Index FactorPivoted(M& X, double negligible, Vector& tau,
                           Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMax, 1>& order, double* rest) {
  const Index m = X.rows(), n = X.cols(), k = std::min(m, n);
  tau.resize(k);
  order.resize(n);
  for (Index c = 0; c < n; ++c) order[c] = static_cast<int>(c);
  Index j = 0;
  for (; j < k; ++j) {
    Index best = j;
    double best_norm = 0, total = 0;
    for (Index c = j; c < n; ++c) {
      const double norm = TailNorm2(X, j, c);
      total += norm;
      if (norm > best_norm) {
        best_norm = norm;
        best = c;
      }
    }
    *rest = std::sqrt(total);
    if (!(std::sqrt(best_norm) > negligible)) return j;
    if (best != j) {
      double *a = &X(0, j), *b = &X(0, best);
      for (Index i = 0; i < m; ++i) std::swap(a[i], b[i]);
      std::swap(order[j], order[best]);
    }
    ReflectColumn(X, j, tau);
  }
  *rest = 0;
  return j;
}

/// The same without pivoting, which is cheaper when the dependent columns come
/// last (as in most chains): stops before the first column whose remaining
/// norm is at most `negligible`, and succeeds when every remaining column is
/// that small too (then r and `rest` as for FactorPivoted). Returns −1 when a
/// negligible column comes before others that are not: pivoting is needed.
template <class M>
inline Index FactorUnpivoted(M& X, double negligible, Vector& tau, double* rest) {
  const Index m = X.rows(), n = X.cols(), k = std::min(m, n);
  tau.resize(k);
  for (Index j = 0; j < k; ++j) {
    if (!(std::sqrt(TailNorm2(X, j, j)) > negligible)) {
      double total = 0, largest = 0;
      for (Index c = j; c < n; ++c) {
        const double column = TailNorm2(X, j, c);
        total += column;
        largest = std::max(largest, column);
      }
      *rest = std::sqrt(total);
      return std::sqrt(largest) > negligible ? -1 : j;
    }
    ReflectColumn(X, j, tau);
  }
  *rest = 0;
  return k;
}

/// M ← M H_0 H_1 … H_{k−1} = M Q for the reflectors FactorColumns left in X
/// (M has X.rows() columns).
template <class MX, class MM>
inline void MultiplyByQ(const MX& X, Index k, const Vector& tau, MM& M) {
  const Index m = X.rows(), rows = M.rows();
  double u[kMax];
  for (Index j = 0; j < k; ++j) {
    if (tau[j] == 0) continue;
    const double* v = &X(j, j);
    for (Index r = 0; r < rows; ++r) u[r] = M(r, j);
    for (Index i = 1; i < m - j; ++i) {
      const double* col = &M(0, j + i);
      for (Index r = 0; r < rows; ++r) u[r] += v[i] * col[r];
    }
    for (Index r = 0; r < rows; ++r) u[r] *= tau[j];
    for (Index r = 0; r < rows; ++r) M(r, j) -= u[r];
    for (Index i = 1; i < m - j; ++i) {
      double* col = &M(0, j + i);
      for (Index r = 0; r < rows; ++r) col[r] -= v[i] * u[r];
    }
  }
}

/// Y ← Q Y = H_0 H_1 … H_{k−1} Y for the reflectors FactorColumns left in X
/// (Y has X.rows() rows).
template <class MX, class MY>
inline void MultiplyQ(const MX& X, Index k, const Vector& tau, MY& Y) {
  const Index m = X.rows();
  for (Index j = k - 1; j >= 0; --j) {
    if (tau[j] == 0) continue;
    const double* v = &X(j, j);
    for (Index c = 0; c < Y.cols(); ++c) {
      double* y = &Y(j, c);
      double w = y[0];
      for (Index i = 1; i < m - j; ++i) w += v[i] * y[i];
      w *= tau[j];
      y[0] -= w;
      for (Index i = 1; i < m - j; ++i) y[i] -= w * v[i];
    }
  }
}

/// R⁻¹ of the k×k upper triangle of X, and the certificate 1/‖R⁻¹‖_F ≤ σ_min(R)
/// (0 when R is singular or R⁻¹ overflows).
template <class MX, class MR>
inline double InvertTriangle(const MX& X, Index k, MR& R_inverse) {
  R_inverse.setZero(k, k);
  double inverse_diagonal[kMax];
  for (Index i = 0; i < k; ++i) inverse_diagonal[i] = 1 / X(i, i);
  double norm2 = 0;
  for (Index j = 0; j < k; ++j) {  // column j of R⁻¹: back substitution of e_j
    R_inverse(j, j) = inverse_diagonal[j];
    norm2 += inverse_diagonal[j] * inverse_diagonal[j];
    for (Index i = j - 1; i >= 0; --i) {
      double s = 0;
      for (Index l = i + 1; l <= j; ++l) s += X(i, l) * R_inverse(l, j);
      R_inverse(i, j) = -s * inverse_diagonal[i];
      norm2 += R_inverse(i, j) * R_inverse(i, j);
    }
  }
  const double norm = std::sqrt(norm2);
  return std::isfinite(norm) && norm > 0 ? 1 / norm : 0.0;
}

/// |det R| = Π σ_i for the k×k upper triangle of X.
template <class MX>
inline double TriangleDeterminant(const MX& X, Index k) {
  return std::abs(X.diagonal().head(k).prod());
}

}  // namespace ocmb::small
