// The fast per-chain path against the paper's dense form on seeded random
// mechanisms and fault sets, near-singular ones included (docs/conventions.md: invariants
// agree to 1e-9 relative).
#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/reciprocal_wrench.hpp"

#include <catch2/catch.hpp>

#include "ocmb/faults/scan.hpp"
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
  SetEvaluator fast_analyzer(m, {});
  const Kinematics fast = fast_analyzer.solver().Solve(state);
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
  SetEvaluator shared(m, {});
  for (const char* f : {"strut4-top", "", "strut4-top", "strut2:lost,strut4-top", "strut4-top.1"}) {
    const FaultedState s = ApplyFaults(m, ParseFaultList(m, f));
    const Kinematics a = shared.solver().Solve(s);
    SetEvaluator fresh(m, {});
    const Kinematics b = fresh.solver().Solve(s);
    CHECK(a.dof == b.dof);
    CHECK((a.T - b.T).norm() == 0);
    CHECK((a.Jbar - b.Jbar).norm() == 0);
  }
}

namespace {

struct RouteCounts {
  int compared = 0, clear = 0, unstable_clear = 0, redundant_clear = 0;
};

// Evaluate by the certified QR route (when it holds) and by the SVD route, and
// the dense form's Solve + EvaluateTask + Tolerated: the same figures.
void CompareRoutes(const Mechanism& m, const FaultSet& faults, RouteCounts& counts) {
  const TaskReference ref = MakeTaskReference(m, SolveDense(m, ApplyFaults(m, {}), {}), 1e-9);
  const FaultedState state = ApplyFaults(m, faults);
  SetEvaluator analyzer(m, {});
  const SetFigures a = analyzer.Evaluate(state, ref);
  const bool clear = analyzer.solver().clear_evaluations() == 1;
  const SetFigures b = analyzer.Evaluate(state, ref, SetEvaluator::Route::kSvd);
  REQUIRE(analyzer.solver().clear_evaluations() + analyzer.solver().svd_evaluations() == 2u);
  const Kinematics k = SolveDense(m, state, {});
  const TaskFigures t = EvaluateTask(k, ref, 1e-9);
  const bool dense_ill = VerdictIllConditioned(k, t);
  // A certified case is never one the SVD route finds fragile (beyond the
  // per-chain passive decisions, which both routes share). The dense form
  // decides on other matrices, so its margins can differ near a threshold.
  if (clear) CHECK(a.ill_conditioned == b.ill_conditioned);
  if (dense_ill || b.ill_conditioned) return;
  ++counts.compared;
  counts.clear += clear ? 1 : 0;
  counts.unstable_clear += clear && !a.stable ? 1 : 0;
  counts.redundant_clear += clear && a.redundant_constraints > 0 ? 1 : 0;
  for (const SetFigures* f : {&a, &b}) {
    CHECK(f->stable == k.stable);
    CHECK(f->dof == k.dof);
    CHECK(f->redundant_constraints == k.redundant_constraints);
    CHECK(f->task_rank == t.rank.rank);
    CHECK(f->status == DecideVerdict(Criteria(k, t, ref, nullptr)));
    CHECK(f->ill_conditioned == false);
    CHECK(std::abs(f->manipulability_ratio - t.manipulability_ratio) <= 1e-9 * (1 + t.manipulability_ratio));
  }
}

}  // namespace

TEST_CASE("Evaluate: the certified QR route and the SVD route give the dense form's figures", "[fast]") {
  RouteCounts random, platforms, near;
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 1000; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    INFO("random trial " << trial);
    CompareRoutes(m, test::RandomFaults(m, rng), random);
  }
  for (int trial = 0; trial < 300; ++trial) {
    const int struts = 6 + 2 * (trial % 4);
    const HexapodSpec spec = test::RandomPlatform(struts, rng, trial % 2 ? JointType::kUniversal : JointType::kSpherical);
    Mechanism m = BuildHexapod(spec, spec.home);
    if (trial % 3 == 0) m.task_required = {0, 1};
    INFO("platform trial " << trial);
    CompareRoutes(m, test::RandomFaults(m, rng), platforms);
  }
  for (double epsilon : {1e-3, 1e-5, 1e-7, 1e-9}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Mechanism m = NearSingular(test::RandomMechanism(rng), rng, epsilon);
      INFO("near-singular trial " << trial << " epsilon " << epsilon);
      CompareRoutes(m, test::RandomFaults(m, rng), near);
    }
  }
  INFO("random " << random.clear << "/" << random.compared << ", platforms " << platforms.clear << "/"
                 << platforms.compared << ", near-singular " << near.clear << "/" << near.compared);
  CHECK(random.compared > 900);
  CHECK(platforms.compared > 290);
  // Both routes are exercised, and the certified one on stable, unstable and redundant cases.
  CHECK(random.clear > 300);
  CHECK(random.clear < random.compared);
  CHECK(random.unstable_clear > 50);
  CHECK(random.redundant_clear > 50);
  CHECK(platforms.clear > 200);
  CHECK(near.compared > 200);
}

TEST_CASE("Evaluate: both routes agree on every fault set of size ≤ 2 of the cubic hexapod", "[fast]") {
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};
  ScanOptions o;
  o.granularity = Granularity::kAxis;
  const std::vector<Fault> universe = FaultUniverse(m, o);
  const TaskReference ref = MakeTaskReference(m, SolveDense(m, ApplyFaults(m, {}), {}), 1e-9);
  SetEvaluator analyzer(m, {});
  int sets = 0;
  for (size_t i = 0; i < universe.size(); ++i) {
    for (size_t j = i; j < universe.size(); ++j) {
      const FaultSet faults = i == j ? FaultSet{universe[i]} : FaultSet{universe[i], universe[j]};
      if (!Contradiction(m, faults).empty()) continue;
      const FaultedState state = ApplyFaults(m, faults);
      const SetFigures a = analyzer.Evaluate(state, ref);
      const SetFigures b = analyzer.Evaluate(state, ref, SetEvaluator::Route::kSvd);
      INFO(FaultName(m, faults[0]) << " " << FaultName(m, faults.back()));
      CHECK(a.stable == b.stable);
      CHECK(a.dof == b.dof);
      CHECK(a.redundant_constraints == b.redundant_constraints);
      CHECK(a.task_rank == b.task_rank);
      CHECK(a.tolerated() == b.tolerated());
      CHECK(a.ill_conditioned == b.ill_conditioned);
      CHECK(std::abs(a.manipulability_ratio - b.manipulability_ratio) <= 1e-12 * (1 + b.manipulability_ratio));
      ++sets;
    }
  }
  CHECK(sets > 1400);
  // Most of a scan takes the certified route.
  CHECK(static_cast<double>(analyzer.solver().clear_evaluations()) > 0.8 * static_cast<double>(sets));
}

TEST_CASE("Reference: the nominal task figures of Evaluate equal MakeTaskReference of the dense form", "[fast]") {
  std::mt19937 rng(515);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Mechanism m = trial % 2 ? test::RandomMechanism(rng) : [&] {
      const HexapodSpec spec = test::RandomPlatform(6 + 2 * (trial % 3), rng);
      return BuildHexapod(spec, spec.home);
    }();
    if (trial % 4 == 1) m.task_required = {0, 1};
    if (trial % 4 == 3) m.task_required = {3, 4, 5};
    const Kinematics nominal = SolveDense(m, ApplyFaults(m, {}), {});
    const TaskReference expected = MakeTaskReference(m, nominal, 1e-9);
    if (VerdictIllConditioned(nominal, EvaluateTask(nominal, expected, 1e-9))) continue;
    SetEvaluator analyzer(m, {});
    const TaskReference ref = analyzer.Reference();
    INFO("trial " << trial);
    CHECK(ref.rows == expected.rows);
    CHECK(ref.given == expected.given);
    CHECK(ref.nominal_dof == expected.nominal_dof);
    CHECK(ref.nominal_rank == expected.nominal_rank);
    CHECK(std::abs(ref.nominal_manipulability - expected.nominal_manipulability) <=
          1e-9 * (1 + expected.nominal_manipulability));
    CHECK(ref.min_ratio == expected.min_ratio);
    ++compared;
  }
  CHECK(compared > 250);
}
