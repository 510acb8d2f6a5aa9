// The dense path on a platform of 55 struts, where Eigen 3.4.0's BDCSVD returned
// a U that is not orthogonal (seed 2), or read outside its index array and
// crashed (seed 0), on the rank-deficient J_Cp: the dense path reported 1 DOF
// and no redundancy for a platform that has 6 and 49. FullSvd is LAPACK's
// dgesvd now (linalg.cpp): the dense and fast paths agree on every rank
// decision and on range(J̄), and FullSvd's factors are orthogonal and
// reproduce J_Cp.
#include <catch2/catch.hpp>

#include <random>

#include "ocmb/kinematics/fast.hpp"
#include "ocmb/kinematics/linalg.hpp"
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
      MatrixXd J_Cp(d.J_C.rows(), static_cast<Eigen::Index>(d.passive_ids.size()));
      for (size_t i = 0; i < d.passive_ids.size(); ++i) J_Cp.col(static_cast<Eigen::Index>(i)) = d.J_C.col(d.passive_ids[i]);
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
