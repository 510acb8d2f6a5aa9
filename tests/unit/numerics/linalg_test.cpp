#include "ocmb/numerics/linalg.hpp"

#include <catch2/catch.hpp>
#include <random>

using namespace ocmb;

namespace {
MatrixXd RandomMatrix(int rows, int cols, int rank, std::mt19937& rng) {
  std::normal_distribution<double> g;
  MatrixXd A = MatrixXd::NullaryExpr(rows, rank, [&] { return g(rng); });
  MatrixXd B = MatrixXd::NullaryExpr(rank, cols, [&] { return g(rng); });
  return A * B;
}
}  // namespace

TEST_CASE("annihilators are orthonormal and annihilate", "[linalg]") {
  std::mt19937 rng(7);
  for (auto [m, n, r] : {std::tuple{8, 5, 3}, {5, 8, 4}, {6, 6, 6}, {4, 7, 0}}) {
    const MatrixXd A = RandomMatrix(m, n, r, rng);
    const Svd svd = FullSvd(A);
    const RankDecision d = DecideRank("A", "A", svd.s, SpectralNorm(A), 1e-9);
    REQUIRE(d.rank == r);
    const MatrixXd L = LeftAnnihilator(svd, d.rank), R = RightAnnihilator(svd, d.rank);
    CHECK(L.rows() == m - r);
    CHECK(R.cols() == n - r);
    if (r > 0) {
      CHECK((L * A).norm() < 1e-12 * A.norm());
      CHECK((A * R).norm() < 1e-12 * A.norm());
    }
    CHECK((L * L.transpose() - MatrixXd::Identity(m - r, m - r)).norm() < 1e-12);
    CHECK((R.transpose() * R - MatrixXd::Identity(n - r, n - r)).norm() < 1e-12);
  }
}

TEST_CASE("pseudo-inverse satisfies the four Moore-Penrose conditions", "[linalg]") {
  std::mt19937 rng(11);
  const MatrixXd A = RandomMatrix(7, 5, 3, rng);
  const Svd svd = FullSvd(A);
  const MatrixXd P = PseudoInverse(svd, 3);
  CHECK((A * P * A - A).norm() < 1e-12 * A.norm());
  CHECK((P * A * P - P).norm() < 1e-12 * P.norm());
  CHECK(((A * P).transpose() - A * P).norm() < 1e-12);
  CHECK(((P * A).transpose() - P * A).norm() < 1e-12);
  // Full column rank: the pseudo-inverse is a left inverse.
  const MatrixXd B = RandomMatrix(7, 4, 4, rng);
  CHECK((PseudoInverse(FullSvd(B), 4) * B - MatrixXd::Identity(4, 4)).norm() < 1e-12);
}

TEST_CASE("a product that should be zero has rank 0 under the product rule", "[linalg]") {
  // L A = 0 exactly in theory; numerically it is tiny, but relative to its own
  // largest singular value it looks full rank. Scaled by the factors' norms it is 0.
  std::mt19937 rng(3);
  const MatrixXd A = 1e6 * RandomMatrix(9, 4, 2, rng);
  const Svd svd = FullSvd(A);
  const MatrixXd L = LeftAnnihilator(svd, 2);
  const MatrixXd product = L * A;
  const Svd svd_p = FullSvd(product);
  CHECK(DecideRank("L*A", "L*A", svd_p.s, SpectralNorm(product), 1e-9).rank > 0);  // the wrong rule
  const RankDecision d = DecideRank("L*A", "L*A", svd_p.s, SpectralNorm(A), 1e-9);  // ‖L‖ = 1
  CHECK(d.rank == 0);
  CHECK(d.largest_dropped < 1e-12);
}

TEST_CASE("rank margins and ill-conditioning flags", "[linalg]") {
  VectorXd s(4);
  s << 1.0, 0.5, 1e-3, 1e-17;
  RankDecision d = DecideRank("x", "x", s, 1.0, 1e-9);
  CHECK(d.rank == 3);
  CHECK(d.smallest_kept == Approx(1e-3));
  CHECK(d.largest_dropped == Approx(1e-17));
  CHECK_FALSE(d.ill_conditioned);
  s << 1.0, 0.5, 1e-7, 1e-17;  // kept, but within 1e3 × rank_tol
  CHECK(DecideRank("x", "x", s, 1.0, 1e-9).ill_conditioned);
  s << 1.0, 0.5, 1e-3, 1e-11;  // dropped, but within 1e3 × rank_tol
  CHECK(DecideRank("x", "x", s, 1.0, 1e-9).ill_conditioned);
  CHECK(DecideRank("x", "x", s, 0.0, 1e-9).rank == 0);
}

TEST_CASE("empty matrices are handled", "[linalg]") {
  const Svd svd = FullSvd(MatrixXd(0, 5));
  CHECK(RightAnnihilator(svd, 0).cols() == 5);
  CHECK(LeftAnnihilator(svd, 0).rows() == 0);
  CHECK(SpectralNorm(MatrixXd(3, 0)) == 0);
}

TEST_CASE("sign fixing makes the largest entry positive", "[linalg]") {
  MatrixXd D(3, 2);
  D << 0.1, 0.9, -0.8, 0.1, 0.3, -0.2;
  FixSigns(D);
  CHECK(D(1, 0) == Approx(0.8));
  CHECK(D(0, 1) == Approx(0.9));
}

TEST_CASE("LeftAnnihilatorTimes = LeftAnnihilator of the full SVD times B, up to the left basis", "[linalg]") {
  // The Gram (ᴸÃ B)ᵀ(ᴸÃ B) = Bᵀ(I − U_r U_rᵀ)B fixes everything a right null
  // space and the singular values depend on; the row count is m − rank.
  std::mt19937 rng(8);
  std::normal_distribution<double> normal;
  int checked = 0;
  for (const auto& [m, rank_A] : {std::pair{40, 6}, {40, 4}, {6, 6}, {5, 5}, {60, 3}, {12, 6}}) {
    const int n = 6;
    MatrixXd A = MatrixXd::NullaryExpr(m, rank_A, [&] { return normal(rng); }) *
                 MatrixXd::NullaryExpr(rank_A, n, [&] { return normal(rng); });
    const MatrixXd B = MatrixXd::NullaryExpr(m, 9, [&] { return normal(rng); });
    const Svd full = FullSvd(A), thin = ThinSvd(A);
    INFO(m << " rows, rank " << rank_A);
    CHECK(thin.U.cols() == std::min(m, n));
    CHECK((thin.s - full.s).cwiseAbs().maxCoeff() < 1e-12 * full.s(0));
    const int rank = DecideRank("test", "A", thin.s, thin.s(0), 1e-9).rank;
    CHECK(rank == rank_A);
    const MatrixXd expected = LeftAnnihilator(full, rank) * B, got = LeftAnnihilatorTimes(thin, rank, B);
    REQUIRE(got.rows() == m - rank);
    CHECK((got.transpose() * got - expected.transpose() * expected).cwiseAbs().maxCoeff() < 1e-10);
    // And it annihilates A: ᴸÃ A = 0 (B = A).
    CHECK(LeftAnnihilatorTimes(thin, rank, A).norm() < 1e-10 * full.s(0));  // norm: 0 rows when rank = m
    ++checked;
  }
  CHECK(checked == 6);
}
