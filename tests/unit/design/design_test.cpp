// ocmb optimize's problem (src/design): the variables map to strut points and
// back, the symmetric family is what it says, a candidate the model rejects is
// infeasible rather than an error, and r2-spread is 0 exactly when every
// k-set's r² is equal.
#include "design/design_problem.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;
using namespace ocmb::design;

namespace {

Problem LostStrutProblem(const HexapodSpec& spec, int max_faults) {
  Problem p;
  p.file = BuildHexapod(spec, spec.home, "platform");
  p.pose = spec.home;
  p.variables.start = spec;
  p.variables.half_width = 0.1;
  p.scan.max_faults = max_faults;
  SelectKinds(p.scan, {"lost"}, "--kinds", "");
  p.scan.threads = 1;
  p.min_strut_length = 0.1 * p.file.characteristic_length;
  return p;
}

}  // namespace

TEST_CASE("points: the start maps to the file's struts, the box is ±D", "[design]") {
  std::mt19937 rng(5);
  const HexapodSpec spec = test::RandomPlatform(8, rng);
  const Problem p = LostStrutProblem(spec, 1);
  const std::vector<double> x = p.variables.Start(), lo = p.variables.Lower(), hi = p.variables.Upper();
  REQUIRE(x.size() == 48);
  const HexapodSpec back = p.variables.ToSpec(x);
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    CHECK(back.struts[i].p_BB_B == spec.struts[i].p_BB_B);
    CHECK(back.struts[i].p_PT_P == spec.struts[i].p_PT_P);
  }
  CHECK(x[3] == spec.struts[0].p_PT_P.x());
  for (size_t i = 0; i < x.size(); ++i) {
    CHECK(hi[i] - x[i] == Approx(0.1));
    CHECK(x[i] - lo[i] == Approx(0.1));
  }
}

TEST_CASE("symmetric: equal radii, paired angles, one height, and the fit recovers the parameters", "[design]") {
  std::mt19937 rng(6);
  const HexapodSpec spec = test::RandomPlatform(8, rng);
  Variables v = Variables::Symmetric(spec, spec.home.p_BP_B.z());
  const std::vector<double> p = {0.9, 0.5, 0.3, 0.4, 0.7};  // R_b, R_t, β, τ, h
  const HexapodSpec s = v.ToSpec(p);
  for (size_t i = 0; i < 8; ++i) {
    CHECK(s.struts[i].p_BB_B.head<2>().norm() == Approx(0.9));
    CHECK(s.struts[i].p_PT_P.head<2>().norm() == Approx(0.5));
    CHECK(spec.home.p_BP_B.z() + s.struts[i].p_PT_P.z() - s.struts[i].p_BB_B.z() == Approx(0.7));
  }
  // Base pair (strut 1, 2) β apart; top pair (strut 2, 3) τ apart.
  const auto angle = [](const Vector3d& a, const Vector3d& b) { return std::acos(a.head<2>().normalized().dot(b.head<2>().normalized())); };
  CHECK(angle(s.struts[0].p_BB_B, s.struts[1].p_BB_B) == Approx(0.3));
  CHECK(angle(s.struts[1].p_PT_P, s.struts[2].p_PT_P) == Approx(0.4));
  const Variables refit = Variables::Symmetric(s, spec.home.p_BP_B.z());
  for (size_t i = 0; i < p.size(); ++i) CHECK(refit.Start()[i] == Approx(p[i]).epsilon(1e-12));
  // Every strut of a symmetric platform has the same length (the CLI test's check).
  const Eigen::VectorXd lengths = StrutLengths(*BuildHexapod(s, s.home).hexapod);
  CHECK(lengths.maxCoeff() - lengths.minCoeff() < 1e-12);
}

TEST_CASE("a candidate the model rejects is infeasible, not an error", "[design]") {
  std::mt19937 rng(7);
  HexapodSpec spec = test::RandomPlatform(8, rng);
  const Problem p = LostStrutProblem(spec, 1);
  // Strut 1's top point on its base point at the pose: zero length.
  spec.struts[0].p_PT_P = spec.struts[0].p_BB_B - spec.home.p_BP_B;
  Figures f;
  REQUIRE_NOTHROW(f = Evaluate(p, spec));
  CHECK(f.violation > 0);
  CHECK(std::isinf(f.objective));
  // A short strut, above zero: the L/10 constraint.
  spec.struts[0].p_PT_P += Vector3d(0, 0, 0.02);
  f = Evaluate(p, spec);
  CHECK(f.violation > 0);
  REQUIRE_FALSE(f.violations.empty());
  CHECK(f.violations[0] == "strut1 shorter than L/10 at the pose");
}

TEST_CASE("r2-spread is 0 on an optimally fault tolerant platform and positive on a generic one", "[design]") {
  std::mt19937 rng(8);
  const HexapodSpec generic = test::RandomPlatform(8, rng);
  Problem p = LostStrutProblem(generic, 2);
  const Figures g = Evaluate(p, generic);
  REQUIRE(g.violation == 0);
  CHECK(g.r2_cv2[0] > 1e-3);
  CHECK(g.objective == Approx(g.r2_cv2[0] + g.r2_cv2[1]));
  // The mirror-symmetric octopod of test_util's kind: every single lost strut leaves r² = 1/4.
  Variables v = Variables::Symmetric(generic, generic.home.p_BP_B.z());
  const HexapodSpec symmetric = v.ToSpec({1.0, 0.6, 0.4, 0.4, 0.8});
  p = LostStrutProblem(symmetric, 1);
  const Figures s = Evaluate(p, symmetric);
  REQUIRE(s.violation == 0);
  CHECK(s.scan.by_size[0].r2.min == Approx(0.25).epsilon(1e-9));
  CHECK(s.objective < 1e-18);
  p.objective = Objective::kWorstForceRatio;
  CHECK(Evaluate(p, symmetric).objective == Approx(-0.5).epsilon(1e-9));  // maximised: negated
  CHECK(Reported(p.objective, -0.5) == 0.5);
}
