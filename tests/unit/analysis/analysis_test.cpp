// Analyze(): verdicts and their reasons, ellipsoids, physical units, counting
// estimate, and that nothing non-finite reaches a result.
#include "ocmb/analysis/analysis.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;

TEST_CASE("force ellipsoid: reciprocal semi-axes, unbounded outside range(J̄)", "[analysis]") {
  const Mechanism m = test::CubicHexapod();
  const Analysis a = Analyze(m, ParseFaultList(m, "strut4-top"));
  REQUIRE(a.velocity.semi_axes.size() == 4);
  for (int i = 0; i < 4; ++i) CHECK(a.force.semi_axes[i] == Approx(1 / a.velocity.semi_axes[i]));
  CHECK(a.force.unbounded_axes.cols() == 2);
  // Unbounded directions: J̄ᵀ f = 0, a force the structure holds without torque.
  CHECK((a.dimensionless.Jbar.transpose() * a.force.unbounded_axes).norm() < 1e-10);
  // Velocity ellipsoid: the semi-axes are J̄'s singular values, axes in its range.
  CHECK(test::Gap(a.velocity.axes, a.dimensionless.Jbar) < 1e-9);
}

TEST_CASE("verdict reasons are codes, and a lost DOF without a task fails", "[analysis]") {
  const Mechanism m = test::CubicHexapod();
  const Analysis a = Analyze(m, ParseFaultList(m, "strut4-top"));
  CHECK_FALSE(a.task.given);
  CHECK_FALSE(a.verdict.tolerated());
  REQUIRE(a.verdict.reasons.size() >= 2);
  CHECK(a.verdict.reasons[1] == Reason::kDofDropped);
  CHECK(a.dof() == 4);
  CHECK(a.verdict.status == VerdictStatus::kNotTolerated);
  Mechanism with_task = m;
  with_task.task_required = {2};  // rz only
  CHECK(Analyze(with_task, ParseFaultList(m, "strut4-top")).verdict.tolerated());
}

TEST_CASE("a manipulability threshold adds a failing reason", "[analysis]") {
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};
  m.min_manipulability_ratio = 0.99;
  const Analysis a = Analyze(m, ParseFaultList(m, "strut4-top"));
  CHECK(a.task.available);
  CHECK_FALSE(a.verdict.tolerated());
  CHECK(a.verdict.reasons.back() == Reason::kManipulabilityTooLow);
}

TEST_CASE("task semi-axes in physical units for homogeneous rows and actuators", "[analysis]") {
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};
  const Analysis a = Analyze(m, {});
  CHECK(a.task.physical_unit == "rad/mm");
  // Independent: rows rx, ry of the physical J̄ (rad per mm of strut motion).
  const MatrixXd SJ = a.Jbar_file.topRows(2);
  const VectorXd s = SJ.jacobiSvd().singularValues();
  CHECK(a.task.semi_axes_physical[0] == Approx(s[0]).epsilon(1e-9));
  CHECK(a.task.semi_axes_physical[1] == Approx(s[1]).epsilon(1e-9));
}

TEST_CASE("strut stroke is checked at the pose", "[analysis]") {
  HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  for (StrutSpec& s : spec.struts) s.stroke = std::array<double, 2>{-0.5, 0.5};
  Pose pose = spec.home;
  CHECK(Analyze(BuildHexapod(spec, pose), {}).hexapod->within_stroke);
  pose.p_BP_B.z() += 2;  // every strut lengthens by about 2/√3
  const Analysis a = Analyze(BuildHexapod(spec, pose), {});
  CHECK_FALSE(a.hexapod->within_stroke);
  CHECK_FALSE(a.verdict.tolerated());
  CHECK(a.hexapod->out_of_stroke.size() == 6);
}

TEST_CASE("random mechanisms never produce non-finite results", "[analysis]") {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const Analysis a = Analyze(m, test::RandomFaults(m, rng));
    CHECK(a.T_file.allFinite());
    CHECK(a.Jbar_file.allFinite());
    CHECK(a.velocity.semi_axes.allFinite());
    CHECK(a.force.semi_axes.allFinite());
    CHECK(a.task.semi_axes.allFinite());
    CHECK(std::isfinite(a.task.manipulability_ratio));
    CHECK(a.redundant_constraints() == a.active() - a.T_file.cols());
    CHECK_FALSE(a.verdict.reasons.empty());
  }
}

TEST_CASE("mixed actuators: T is orthonormal in physical rates and spans the same motions",
          "[analysis]") {
  std::mt19937 rng(1234);
  for (int trial = 0; trial < 40; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const Analysis a = Analyze(m, {});
    const Eigen::Index n = a.T_file.cols();
    CHECK((a.T_file.transpose() * a.T_file - MatrixXd::Identity(n, n)).norm() < 1e-10);
    // Physical ⇄ dimensionless: range(T_phys) = D_a range(T).
    VectorXd D_a(a.active());
    for (int i = 0; i < a.active(); ++i) D_a[i] = a.dimensionless.active_is_prismatic[i] ? m.characteristic_length : 1;
    CHECK(test::Gap(a.T_file, D_a.asDiagonal() * a.dimensionless.T) < 1e-8);
  }
}

TEST_CASE("no chains left: unstable in every direction", "[analysis]") {
  const Mechanism m = test::CubicHexapod();
  const Analysis a = Analyze(m, ParseFaultList(m, "strut1:lost,strut2:lost,strut3:lost,strut4:lost,strut5:lost,strut6:lost"));
  CHECK_FALSE(a.stable());
  CHECK(a.dimensionless.unactuated_task_motion.cols() == 6);
  CHECK(a.dof() == 0);
  CHECK_FALSE(a.verdict.tolerated());
}

TEST_CASE("lost motion: one basis for the subspace, whichever method or chain order found it", "[analysis]") {
  // The cubic hexapod's lost subspaces have equal singular values, so an SVD's
  // vectors there are whatever rounding makes them; the report's are not.
  const Mechanism m = test::CubicHexapod();
  Mechanism reversed = m;
  std::reverse(reversed.chains.begin(), reversed.chains.end());
  for (const char* faults : {"strut4-top", "strut1-top,strut2-base", "strut3-actuator"}) {
    Options fast, dense;
    dense.method = Method::kDense;
    const Analysis a = Analyze(m, ParseFaultList(m, faults), fast);
    const Analysis b = Analyze(m, ParseFaultList(m, faults), dense);
    const Analysis c = Analyze(reversed, ParseFaultList(reversed, faults), fast);
    REQUIRE(a.lost_motion.cols() > 0);
    REQUIRE(b.lost_motion.cols() == a.lost_motion.cols());
    REQUIRE(c.lost_motion.cols() == a.lost_motion.cols());
    CHECK((a.lost_motion - b.lost_motion).norm() < 1e-9);
    CHECK((a.lost_motion - c.lost_motion).norm() < 1e-9);
    CHECK((a.lost_motion.transpose() * a.lost_motion - MatrixXd::Identity(a.lost_motion.cols(), a.lost_motion.cols()))
              .norm() < 1e-12);
  }
}
