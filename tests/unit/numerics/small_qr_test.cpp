// The fast path's stack QR (src/core/numerics/small_qr.hpp) against Eigen's
// factorisations and the properties the certificates rely on.
#include "core/numerics/small_qr.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

using namespace ocmb;

namespace {

small::Matrix Random(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> g;
  small::Matrix X(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) X(r, c) = g(rng);
  return X;
}

// Q of the first k reflectors, explicitly (Q I).
small::Matrix ExplicitQ(const small::Matrix& X, Eigen::Index k, const small::Vector& tau) {
  small::Matrix Q = small::Matrix::Identity(X.rows(), X.rows());
  small::MultiplyQ(X, k, tau, Q);
  return Q;
}

}  // namespace

TEST_CASE("FactorColumns: Q orthogonal, Q R = X, Qᵀ applied to the columns after k", "[small_qr]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const int m = 1 + trial % 9, k = 1 + trial % std::min(m, 6), extra = trial % 4;
    const small::Matrix X0 = Random(m, k + extra, rng);
    small::Matrix X = X0;
    small::Vector tau;
    small::FactorColumns(X, k, tau);
    const small::Matrix Q = ExplicitQ(X, k, tau);
    CHECK((Q.transpose() * Q - small::Matrix::Identity(m, m)).norm() < 1e-13);
    small::Matrix R = small::Matrix::Zero(m, k);
    R.topRows(k) = X.topLeftCorner(k, k).triangularView<Eigen::Upper>();
    CHECK((Q * R - X0.leftCols(k)).norm() < 1e-12);
    CHECK((Q.transpose() * X0.rightCols(extra) - X.rightCols(extra)).norm() < 1e-12);
    // M Q by MultiplyByQ equals the explicit product.
    small::Matrix M = Random(3, m, rng), MQ = M;
    small::MultiplyByQ(X, k, tau, MQ);
    CHECK((MQ - M * Q).norm() < 1e-12);
    // R⁻¹ and the certificate 1/‖R⁻¹‖_F ≤ σ_min(R).
    small::Matrix R_inverse;
    const double bound = small::InvertTriangle(X, k, R_inverse);
    const Eigen::MatrixXd Rk = X.topLeftCorner(k, k).triangularView<Eigen::Upper>();
    CHECK((Rk * Eigen::MatrixXd(R_inverse) - Eigen::MatrixXd::Identity(k, k)).norm() < 1e-9);
    const double sigma_min = Rk.jacobiSvd().singularValues()(k - 1);
    CHECK(bound <= sigma_min * (1 + 1e-12));
    CHECK(bound >= sigma_min / std::sqrt(static_cast<double>(k)) * (1 - 1e-12));
    CHECK(std::abs(small::TriangleDeterminant(X, k) - std::abs(Rk.determinant())) <= 1e-12 * (1 + std::abs(Rk.determinant())));
  }
}

TEST_CASE("Rank-revealing QR: rank and remainder bound on rank-deficient matrices", "[small_qr]") {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const int rank = 1 + trial % 5, cols = rank + 1 + trial % 3;
    // 6 × cols of the given rank; the dependent column first or last.
    const small::Matrix basis = Random(6, rank, rng);
    small::Matrix X = basis * Random(rank, cols, rng);
    const bool dependent_first = trial % 2 == 0;
    if (dependent_first) X.col(0) = X.col(cols - 1) * 0.5 + X.col(1) * 0.5;
    X += 1e-11 * Random(6, cols, rng);  // dropped singular values well above rounding
    const double negligible = 1e-9 * X.colwise().norm().maxCoeff();
    const Eigen::VectorXd s = Eigen::MatrixXd(X).jacobiSvd().singularValues();
    small::Vector tau;
    double rest = -1;
    small::Matrix Y = X;
    Eigen::Matrix<int, Eigen::Dynamic, 1, 0, small::kMax, 1> order;
    const Eigen::Index r = small::FactorPivoted(Y, negligible, tau, order, &rest);
    INFO("trial " << trial << " rank " << rank << " cols " << cols);
    CHECK(r == rank);
    CHECK(rest >= s(rank) * (1 - 1e-6));  // ‖X22‖_F bounds the largest dropped singular value
    CHECK(s(rank) > 1e-13);
    CHECK(rest < negligible);
    // The left null space from Q's last columns annihilates X.
    small::Matrix Q2 = small::Matrix::Zero(6, 6 - r);
    Q2.bottomRows(6 - r).setIdentity();
    small::MultiplyQ(Y, r, tau, Q2);
    CHECK((Q2.transpose() * X).norm() < 1e-9 * (1 + X.norm()));
    CHECK((Q2.transpose() * Q2 - small::Matrix::Identity(6 - r, 6 - r)).norm() < 1e-13);
    // Without pivoting: the same answer when the dependent columns come last,
    // a request to pivot (−1) or the same rank otherwise.
    small::Matrix Z = X;
    double rest_unpivoted = -1;
    const Eigen::Index u = small::FactorUnpivoted(Z, negligible, tau, &rest_unpivoted);
    if (u >= 0) {
      CHECK(u == rank);
      CHECK(rest_unpivoted < negligible);
    }
    if (!dependent_first && rank < cols) CHECK(u == rank);
  }
  // A zero column first needs pivoting.
  small::Matrix X = small::Matrix::Zero(6, 3);
  X(0, 1) = 1;
  X(1, 2) = 1;
  small::Vector tau;
  double rest = 0;
  CHECK(small::FactorUnpivoted(X, 1e-9, tau, &rest) == -1);
}
