// The dense path on a platform of 55 struts, where Eigen 3.4.0's BDCSVD returned
// a U that is not orthogonal (seed 2), or read outside its index array and
// crashed (seed 0), on the rank-deficient J_Cp: the dense path reported 1 DOF
// and no redundancy for a platform that has 6 and 49. FullSvd is LAPACK's
// dgesvd now (linalg.cpp): the dense and fast paths agree on every rank
// decision and on range(J̄), and FullSvd's factors are orthogonal and
// reproduce J_Cp.
#include <catch2/catch.hpp>

#include <array>
#include <random>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/reciprocal_wrench.hpp"
#include "ocmb/numerics/linalg.hpp"
#include "test_util.hpp"

using namespace ocmb;

TEST_CASE("the dense path agrees with the fast path on a 55-strut platform", "[dense]") {
  int compared = 0;
  const int struts = 55;
  for (int seed : {0, 2}) {  // seed 0: an index read outside its array; 2: a U that is not orthogonal
      std::mt19937 rng(seed);
      const HexapodSpec spec = test::RandomPlatform(struts, rng);
      const Mechanism m = BuildHexapod(spec, spec.home, "platform");
      Options dense_options;
      dense_options.method = Method::kDense;
      const Analysis dense = Analyze(m, {}, dense_options), fast = Analyze(m, {});
      INFO(struts << " struts, seed " << seed);
      const Kinematics &d = dense.dimensionless, &f = fast.dimensionless;
      CHECK(d.dof == 6);
      CHECK(d.dof == f.dof);
      CHECK(d.redundant_constraints == struts - 6);
      CHECK(d.redundant_constraints == f.redundant_constraints);
      CHECK(d.stable == f.stable);
      CHECK(dense.task.available == fast.task.available);
      CHECK(test::Gap(d.Jbar, f.Jbar) < 1e-9);
      // FullSvd of J_Cp (the passive columns of J_C): orthogonal factors that reproduce it.
      const MatrixXd J_C = d.J_C;
      MatrixXd J_Cp(J_C.rows(), static_cast<Eigen::Index>(d.passive_ids.size()));
      for (size_t i = 0; i < d.passive_ids.size(); ++i) J_Cp.col(static_cast<Eigen::Index>(i)) = J_C.col(d.passive_ids[i]);
      const Svd svd = FullSvd(J_Cp);
      const Eigen::Index r = svd.s.size();
      CHECK((svd.U.transpose() * svd.U - MatrixXd::Identity(svd.U.cols(), svd.U.cols())).cwiseAbs().maxCoeff() < 1e-9);
      CHECK((svd.V.transpose() * svd.V - MatrixXd::Identity(svd.V.cols(), svd.V.cols())).cwiseAbs().maxCoeff() < 1e-9);
      CHECK((J_Cp - svd.U.leftCols(r) * svd.s.asDiagonal() * svd.V.leftCols(r).transpose()).cwiseAbs().maxCoeff() <
            1e-9 * J_Cp.cwiseAbs().maxCoeff());
      ++compared;
    }
  CHECK(compared == 2);
}

TEST_CASE("ApplySvd's factors applied equal the formed ones (dgebrd, dormbr, dbdsqr)", "[dense]") {
  // With C = I and D = I, Uᵀ C and D V are Uᵀ and V themselves: orthogonal,
  // reproducing A, with FullSvd's singular values; with other C and D, the same
  // factors applied. Tall, wide, square and rank-deficient, all past the Jacobi size.
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  int checked = 0;
  for (const auto& [m, n, rank] : {std::array<int, 3>{40, 30, 30}, {30, 40, 30}, {60, 60, 60}, {70, 24, 12},
                                   {24, 70, 9}, {48, 16, 16}}) {
    MatrixXd A = MatrixXd::NullaryExpr(m, rank, [&] { return normal(rng); }) *
                 MatrixXd::NullaryExpr(rank, n, [&] { return normal(rng); });
    INFO(m << " × " << n << ", rank " << rank);
    const AppliedSvd unit = ApplySvd(MatrixXd(A), MatrixXd::Identity(m, m), MatrixXd::Identity(n, n));
    const MatrixXd U = unit.Ut_C.transpose(), &V = unit.D_V;
    const Eigen::Index q = std::min(m, n);
    CHECK((U.transpose() * U - MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((V.transpose() * V - MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((A - U.leftCols(q) * unit.s.asDiagonal() * V.leftCols(q).transpose()).cwiseAbs().maxCoeff() <
          1e-12 * unit.s(0));
    const VectorXd s_full = FullSvd(A).s;
    CHECK((unit.s - s_full).cwiseAbs().maxCoeff() < 1e-12 * s_full(0));
    for (Eigen::Index i = 1; i < q; ++i) CHECK(unit.s(i) <= unit.s(i - 1));
    CHECK(unit.s(rank - 1) > 1e-8 * unit.s(0));  // random factors: σ_min of a square one is small, not zero
    if (rank < q) CHECK(unit.s(rank) < 1e-12 * unit.s(0));
    const MatrixXd C = MatrixXd::NullaryExpr(m, 7, [&] { return normal(rng); });
    const MatrixXd D = MatrixXd::NullaryExpr(6, n, [&] { return normal(rng); });
    const AppliedSvd applied = ApplySvd(MatrixXd(A), C, D);
    CHECK((applied.s - unit.s).norm() == 0);  // the same steps on the same matrix
    CHECK((applied.Ut_C - U.transpose() * C).cwiseAbs().maxCoeff() < 1e-12 * C.cwiseAbs().maxCoeff() * m);
    CHECK((applied.D_V - D * V).cwiseAbs().maxCoeff() < 1e-12 * D.cwiseAbs().maxCoeff() * n);
    ++checked;
  }
  CHECK(checked == 6);
}

TEST_CASE("the dense path agrees with the fast path on a 150-strut platform, faulted", "[dense]") {
  // Past the stack and the Jacobi size everywhere: J_C sparse, J_Cp's factors applied.
  std::mt19937 rng(11);
  const HexapodSpec spec = test::RandomPlatform(150, rng);
  const Mechanism m = BuildHexapod(spec, spec.home, "platform");
  int compared = 0;
  for (const char* faults : {"", "strut4-actuator", "strut2:lost,strut9-top", "strut1-actuator,strut3-actuator,strut70:lost"}) {
    INFO("faults: " << faults);
    const FaultedState state = ApplyFaults(m, ParseFaultList(m, faults));
    const Kinematics d = SolveDense(m, state, {}), f = Solve(m, state, {});
    CHECK(d.J_C.nonZeros() <= 2 * 42 * 149 + 10);  // two 6 × 7 blocks a row block, plus stuck rows
    CHECK(d.stable == f.stable);
    CHECK(d.dof == f.dof);
    CHECK(d.redundant_constraints == f.redundant_constraints);
    CHECK(d.dependent_constraints == f.dependent_constraints);
    CHECK(d.rank_J_Cp.ill_conditioned == false);
    CHECK(test::Gap(d.Jbar, f.Jbar) < 1e-9);
    CHECK((d.T * d.T.transpose() - f.T * f.T.transpose()).norm() < 1e-9);
    ++compared;
  }
  CHECK(compared == 4);
}
