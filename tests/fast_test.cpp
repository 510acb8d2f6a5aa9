// The fast per-chain path against the paper's dense form on seeded random
// mechanisms and fault sets, near-singular ones included (SPEC §2: invariants
// agree to 1e-9 relative).
#include "ocmb/fast.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;
using test::Gap;

namespace {

bool IllConditioned(const Kinematics& k) {
  for (const RankDecision* d : {&k.rank_J_Cp, &k.rank_unactuated, &k.rank_constrained, &k.rank_Jbar})
    if (d->ill_conditioned) return true;
  return false;
}

VectorXd SingularValues(const MatrixXd& A) {
  if (A.cols() == 0 || A.rows() == 0) return VectorXd(0);
  return A.jacobiSvd().singularValues();
}

// Compares every invariant; returns false when the case is too close to a rank
// threshold for either method to be decisive (then nothing is compared).
bool CompareMethods(const Mechanism& m, const FaultSet& faults) {
  const FaultedState state = ApplyFaults(m, faults);
  const Kinematics dense = SolveDense(m, state, {});
  FastAnalyzer fast_analyzer(m, {});
  const Kinematics fast = fast_analyzer.Solve(state);
  if (IllConditioned(dense) || IllConditioned(fast)) return false;
  CHECK(fast.joint_names == dense.joint_names);
  CHECK(fast.active_ids == dense.active_ids);
  CHECK(fast.constraints() == dense.constraints());
  REQUIRE(fast.stable == dense.stable);
  CHECK(fast.redundant_constraints == dense.redundant_constraints);
  CHECK(fast.case_number == dense.case_number);
  CHECK(fast.dof == dense.dof);
  CHECK(fast.dependent_constraints == dense.dependent_constraints);
  CHECK(Gap(fast.unactuated_task_motion, dense.unactuated_task_motion) < 1e-9);
  CHECK((fast.T * fast.T.transpose() - dense.T * dense.T.transpose()).norm() < 1e-9);
  CHECK(Gap(fast.Jbar, dense.Jbar) < 1e-9);
  CHECK(Gap(fast.tau_eta_directions, dense.tau_eta_directions) < 1e-9);
  // J̄ in the same T basis: J̄_fast Tᵀ_fast = J̄_dense Tᵀ_dense (both are the map θ̇_a ↦ V on range T).
  const MatrixXd map_fast = fast.Jbar * fast.T.transpose(), map_dense = dense.Jbar * dense.T.transpose();
  CHECK((map_fast - map_dense).norm() <= 1e-9 * (1 + map_dense.norm()));
  const VectorXd sf = SingularValues(fast.Jbar), sd = SingularValues(dense.Jbar);
  REQUIRE(sf.size() == sd.size());
  CHECK((sf - sd).norm() <= 1e-9 * (1 + sd.norm()));
  return true;
}

// A copy of `m` in which one joint axis nearly repeats another of its chain.
Mechanism NearSingular(Mechanism m, std::mt19937& rng, double epsilon) {
  for (Chain& c : m.chains) {
    std::vector<Axis*> axes;
    for (Joint& j : c.joints)
      for (Axis& a : j.axes) axes.push_back(&a);
    if (axes.size() < 2) continue;
    const Axis& source = *axes[0];
    Axis& target = *axes[1];
    target.kind = source.kind;
    target.u_B = (source.u_B + epsilon * test::RandomUnit(rng)).normalized();
    target.p_BQ_B = source.p_BQ_B + epsilon * test::RandomUnit(rng);
    break;
  }
  return m;
}

}  // namespace

TEST_CASE("fast path = dense paper form on 1000 random mechanisms and fault sets", "[fast]") {
  std::mt19937 rng(20261213);
  int compared = 0, stable = 0, unstable = 0, redundant = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    INFO("trial " << trial);
    if (!CompareMethods(m, faults)) continue;
    ++compared;
    const Kinematics k = SolveDense(m, ApplyFaults(m, faults), {});
    (k.stable ? stable : unstable)++;
    redundant += k.redundant_constraints > 0 ? 1 : 0;
  }
  CHECK(compared > 950);
  CHECK(stable > 100);     // both branches are exercised
  CHECK(unstable > 100);
  CHECK(redundant > 100);
}

TEST_CASE("fast path = dense form on hexapods and 8-strut platforms with random faults", "[fast]") {
  std::mt19937 rng(77);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int struts = trial % 3 == 0 ? 8 : 6;
    const JointType base = trial % 2 ? JointType::kUniversal : JointType::kSpherical;
    const HexapodSpec spec = test::RandomPlatform(struts, rng, base);
    const Mechanism m = BuildHexapod(spec, spec.home);
    INFO("trial " << trial);
    compared += CompareMethods(m, test::RandomFaults(m, rng)) ? 1 : 0;
  }
  CHECK(compared > 290);
  const Mechanism cubic = test::CubicHexapod();
  for (const char* f : {"", "strut4-top", "strut4-top.2", "strut4-actuator", "strut4:lost",
                        "strut4-actuator:torque", "strut1-actuator,strut4-actuator,strut5-top"})
    CHECK(CompareMethods(cubic, ParseFaultList(cubic, f)));
}

TEST_CASE("fast path = dense form near singular configurations", "[fast]") {
  std::mt19937 rng(31337);
  int compared = 0, total = 0;
  for (double epsilon : {1e-3, 1e-5}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Mechanism m = NearSingular(test::RandomMechanism(rng), rng, epsilon);
      ++total;
      compared += CompareMethods(m, test::RandomFaults(m, rng)) ? 1 : 0;
    }
  }
  CHECK(compared > total / 2);
}

TEST_CASE("the fast path's per-chain cache gives the same answer as a fresh analyzer", "[fast]") {
  const Mechanism m = test::CubicHexapod();
  FastAnalyzer shared(m, {});
  for (const char* f : {"strut4-top", "", "strut4-top", "strut2:lost,strut4-top", "strut4-top.1"}) {
    const FaultedState s = ApplyFaults(m, ParseFaultList(m, f));
    const Kinematics a = shared.Solve(s);
    FastAnalyzer fresh(m, {});
    const Kinematics b = fresh.Solve(s);
    CHECK(a.dof == b.dof);
    CHECK((a.T - b.T).norm() == 0);
    CHECK((a.Jbar - b.Jbar).norm() == 0);
  }
}
