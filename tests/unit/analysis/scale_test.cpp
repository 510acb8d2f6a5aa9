// Large platforms (docs/performance.md): the chain route (reciprocal_wrench_chains.cpp,
// O(n) a fault set) gives the SVD route's decisions and figures on seeded
// random platforms of 24–120 struts and grasps of 10–60 chains with random
// fault sets, capacity included, and leaves the sets near a finger's
// singularity to the SVD route; and an analyzer reused across fault sets and poses (its per-chain
// cache) gives what a fresh analyzer gives.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/model/hexapod.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

bool Near(double a, double b, double rtol) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= rtol * std::max(std::abs(a), std::abs(b)) + 1e-14;
}

// 0–4 faults among lost struts, stuck or free actuators, and stuck end joints
// (a whole joint or one axis of it: chains of two to four wrench rows).
FaultSet RandomStrutFaults(int struts, std::mt19937& rng, const Mechanism& m) {
  FaultSet faults;
  const int count = std::uniform_int_distribution<int>(0, 4)(rng);
  for (int tries = 0; static_cast<int>(faults.size()) < count && tries < 20; ++tries) {
    Fault f;
    f.chain = std::uniform_int_distribution<int>(0, struts - 1)(rng);
    const int kind = std::uniform_int_distribution<int>(0, 11)(rng);
    f.kind = kind < 3 ? FaultKind::kLost : kind >= 6 && kind < 9 ? FaultKind::kTorque : FaultKind::kStuck;
    f.joint = kind < 3 ? -1 : kind < 9 ? 1 : kind == 9 ? 2 : kind == 10 ? 0 : 2;  // the prismatic, top, base joint
    if (kind == 11) f.axis = std::uniform_int_distribution<int>(0, 1)(rng);  // one axis of the top joint
    FaultSet candidate = faults;
    candidate.push_back(f);
    if (Contradiction(m, candidate).empty()) faults = candidate;
  }
  return faults;
}

void CheckSame(const SetFigures& a, const SetFigures& b, double rtol) {
  CHECK(a.stable == b.stable);
  CHECK(a.dof == b.dof);
  CHECK(a.redundant_constraints == b.redundant_constraints);
  CHECK(a.task_rank == b.task_rank);
  CHECK(a.status == b.status);
  CHECK(a.ill_conditioned == b.ill_conditioned);
  CHECK(Near(a.manipulability_ratio, b.manipulability_ratio, rtol));
  CHECK(Near(a.velocity_volume, b.velocity_volume, rtol));
  CHECK(Near(a.load_utilization, b.load_utilization, 1e-6));
  CHECK(Near(a.rate_utilization, b.rate_utilization, 1e-6));
}

// Each set twice per pose (the second from the cache), the poses after the first
// reached by `move` (the mechanism edited in place) and Refresh: the reused
// analyzer against a fresh one each time. Returns the evaluations compared.
// Evaluates `state` by the route Evaluate picks and by the SVD route, checks the
// figures agree, and says whether the clear (chain) route decided it.
struct RoutePair {
  SetFigures figures, svd;
  bool by_clear_route = false;
};
RoutePair CompareWithSvdRoute(SetEvaluator& analyzer, const FaultedState& state, const TaskReference& ref) {
  RoutePair pair;
  const std::uint64_t before = analyzer.solver().clear_evaluations();
  pair.figures = analyzer.Evaluate(state, ref);
  pair.by_clear_route = analyzer.solver().clear_evaluations() > before;
  pair.svd = analyzer.Evaluate(state, ref, SetEvaluator::Route::kSvd);
  CheckSame(pair.figures, pair.svd, 1e-9);
  return pair;
}

template <class Move>
int CompareReusedWithFresh(Mechanism& m, SetEvaluator& reused, const TaskReference& ref,
                           const std::vector<FaultSet>& sets, Move move) {
  int compared = 0;
  for (int pose = 0; pose < 3; ++pose) {
    if (pose > 0) {
      move();
      reused.Refresh();
    }
    for (int round = 0; round < 2; ++round) {
      for (const FaultSet& faults : sets) {
        const FaultedState state = ApplyFaults(m, faults);
        const SetFigures a = reused.Evaluate(state, ref);
        SetEvaluator fresh(m, {});
        const SetFigures b = fresh.Evaluate(state, ref);
        INFO("pose " << pose << ", round " << round << ", " << faults.size() << " faults");
        CheckSame(a, b, 1e-9);
        ++compared;
      }
    }
  }
  return compared;
}

}  // namespace

TEST_CASE("the chain route gives the SVD route's figures on platforms of 24–120 struts", "[scale]") {
  std::mt19937 rng(20261220);
  int compared = 0, by_struts = 0, with_capacity = 0, failing = 0, unstable = 0, stuck_sets = 0, end_joints = 0;
  for (int platform = 0; platform < 8; ++platform) {
    const int struts = std::vector<int>{24, 49, 80, 120}[static_cast<size_t>(platform % 4)];
    const HexapodSpec spec =
        test::RandomPlatform(struts, rng, platform % 2 ? JointType::kUniversal : JointType::kSpherical);
    Mechanism m = BuildHexapod(spec, spec.home, "platform");
    const bool capacity = platform % 4 == 1;  // the linear programme's route beyond 48 actuators
    if (capacity) test::RandomRequirements(m, rng);
    if (platform % 4 == 2) m.task_required = {0, 1};
    SetEvaluator analyzer(m, {});
    const TaskReference ref = analyzer.Reference();
    const int sets = capacity ? 12 : 40;
    for (int s = 0; s < sets; ++s) {
      const FaultSet faults = RandomStrutFaults(struts, rng, m);
      INFO("platform " << platform << " (" << struts << " struts), set " << s << ", " << faults.size() << " faults");
      const RoutePair pair = CompareWithSvdRoute(analyzer, ApplyFaults(m, faults), ref);
      const SetFigures& a = pair.figures;
      by_struts += pair.by_clear_route ? 1 : 0;
      ++compared;
      with_capacity += capacity ? 1 : 0;
      failing += a.tolerated() ? 0 : 1;
      unstable += a.stable ? 0 : 1;
      for (const Fault& f : faults) {
        stuck_sets += f.kind == FaultKind::kStuck && f.joint == 1 ? 1 : 0;
        end_joints += f.kind == FaultKind::kStuck && f.joint != 1 ? 1 : 0;
      }
    }
  }
  INFO(compared << " sets, " << by_struts << " by the chain route, " << with_capacity << " with capacity, "
                << stuck_sets << " stuck actuators, " << end_joints << " stuck end joints, " << failing << " failing");
  CHECK(compared == 4 * 40 + 2 * 40 + 2 * 12);
  CHECK(by_struts > compared * 9 / 10);  // the chain route decides almost every set, stuck end joints too
  CHECK(with_capacity == 24);
  CHECK(failing > 0);                // capacity and task verdicts that fail
  CHECK(stuck_sets > 40);
  CHECK(end_joints > 40);
  CHECK(unstable == 0);
}

TEST_CASE("the chain route gives the SVD route's figures on grasps and teams of 10–60 chains", "[scale]") {
  // Chains of several actuators (fingers, arms) and passive links, beyond the
  // 48-row stack from 10 chains on: the chain route against the general path.
  std::mt19937 rng(20261221);
  int compared = 0, by_chains = 0, with_capacity = 0, failing = 0, stuck = 0, actuators = 0;
  for (int mechanism = 0; mechanism < 6; ++mechanism) {
    const int chains = std::vector<int>{10, 25, 60}[static_cast<size_t>(mechanism % 3)];
    Mechanism m = test::RandomGrasp(chains, rng);
    const bool capacity = mechanism == 1 || mechanism == 5;
    if (capacity) test::RandomRequirements(m, rng);
    if (mechanism == 2) m.task_required = {0, 1, 2};
    SetEvaluator analyzer(m, {});
    const TaskReference ref = analyzer.Reference();
    const int sets = capacity ? 10 : 30;
    for (int s = 0; s < sets; ++s) {
      const FaultSet faults = test::RandomFaults(m, rng);
      INFO("mechanism " << mechanism << " (" << chains << " chains), set " << s << ", " << faults.size() << " faults");
      const RoutePair pair = CompareWithSvdRoute(analyzer, ApplyFaults(m, faults), ref);
      const SetFigures& a = pair.figures;
      by_chains += pair.by_clear_route ? 1 : 0;
      ++compared;
      with_capacity += capacity ? 1 : 0;
      failing += a.tolerated() ? 0 : 1;
      for (const Fault& f : faults) {
        const Chain& chain = m.chains[static_cast<size_t>(f.chain)];
        const bool on_actuator = f.joint >= 0 && chain.joints[static_cast<size_t>(f.joint)].IsActive();
        stuck += f.kind == FaultKind::kStuck ? 1 : 0;
        actuators += f.kind == FaultKind::kStuck && on_actuator ? 1 : 0;
      }
    }
  }
  INFO(compared << " sets, " << by_chains << " by the chain route, " << with_capacity << " with capacity, " << stuck
                << " stuck joints (" << actuators << " actuators), " << failing << " failing");
  CHECK(compared == 4 * 30 + 2 * 10);
  CHECK(by_chains > compared * 8 / 10);
  CHECK(with_capacity == 20);
  CHECK(failing > 0);
  CHECK(actuators > 20);
}

TEST_CASE("the chain route leaves a finger near its singularity to the SVD route", "[scale]") {
  // Finger 1 made planar (three parallel revolute axes: its tip cannot leave the
  // plane, B_1 singular), then one axis tilted by ε: σ_min(B_1) ∝ ε sweeps through
  // the ill-conditioned band. Every decision must be the SVD route's, the band's
  // ill-conditioned flag included: there the chain route must not decide.
  std::mt19937 rng(5);
  Mechanism m = test::RandomGrasp(30, rng);
  Chain& finger = m.chains[0];
  const Vector3d axis(0, 0, 1), contact = finger.joints.back().axes[0].p_BQ_B;
  const Vector3d across = axis.cross(test::RandomUnit(rng)).normalized();
  int compared = 0, by_chains = 0, ill = 0, ill_by_chains = 0;
  for (int e = 0; e <= 40; ++e) {
    const double eps = std::pow(10.0, -14 + 0.3 * e);  // 1e-14 … 1e-2
    for (int j = 0; j < 3; ++j) {
      const Vector3d u = j == 2 ? (axis + eps * across).normalized() : axis;
      const Vector3d p = contact + 0.1 * (j + 1) * across + 0.05 * j * axis.cross(across);
      finger.joints[static_cast<size_t>(j)] = MakeRevolute("j" + std::to_string(j + 1), u, p, true);
    }
    SetEvaluator analyzer(m, {});
    const TaskReference ref = analyzer.Reference();
    for (const FaultSet& faults : {FaultSet{}, ParseFaultList(m, "c3-j1"), ParseFaultList(m, "c1-j1")}) {
      INFO("ε = " << eps << ", " << faults.size() << " faults");
      const RoutePair pair = CompareWithSvdRoute(analyzer, ApplyFaults(m, faults), ref);
      const SetFigures& b = pair.svd;
      const bool chains = pair.by_clear_route;
      ++compared;
      by_chains += chains ? 1 : 0;
      ill += b.ill_conditioned ? 1 : 0;
      ill_by_chains += b.ill_conditioned && chains ? 1 : 0;
    }
  }
  INFO(compared << " sets, " << by_chains << " by the chain route, " << ill << " ill-conditioned");
  CHECK(compared == 41 * 3);
  CHECK(ill > 6);               // the sweep crosses the band
  CHECK(ill_by_chains == 0);    // which the chain route leaves alone
  CHECK(by_chains > compared / 3);  // and decides clear of it
}

TEST_CASE("the chain route counts where a grasp's smallest kept value lies between the band's edge and keep", "[scale]") {
  // Seed 18's 30-chain grasp: an ill-conditioned finger makes the product bound
  // fail on every set, and σ_{k+1}([ᴸW̃ B; E]) lies between the band's edge
  // (1e3 · tol · scale) and keep (2e3 · tol · scale), so the count below keep
  // is k + 1: the count below the band's edge (KeptByCount) decides it, kept
  // clear of the band, as the SVD route does. Every stuck joint and 40 random sets.
  std::mt19937 rng(18);
  const Mechanism m = test::RandomGrasp(30, rng);
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  std::vector<FaultSet> sets;
  for (int c = 0; c < static_cast<int>(m.chains.size()); ++c)
    for (int j = 0; j < static_cast<int>(m.chains[static_cast<size_t>(c)].joints.size()); ++j)
      sets.push_back({Fault{FaultKind::kStuck, c, j, -1}});
  for (int s = 0; s < 40; ++s) sets.push_back(test::RandomFaults(m, rng));
  int compared = 0, by_chains = 0, ill = 0;
  for (const FaultSet& faults : sets) {
    if (!Contradiction(m, faults).empty()) continue;
    INFO(faults.size() << " faults" << (faults.empty() ? "" : ", the first on chain " + std::to_string(faults.front().chain + 1)));
    const RoutePair pair = CompareWithSvdRoute(analyzer, ApplyFaults(m, faults), ref);
    ++compared;
    by_chains += pair.by_clear_route ? 1 : 0;
    ill += pair.svd.ill_conditioned ? 1 : 0;
  }
  INFO(compared << " sets, " << by_chains << " by the chain route, " << ill << " ill-conditioned");
  CHECK(compared > 170);
  CHECK(by_chains > compared * 9 / 10);  // with the keep count alone: none
}

TEST_CASE("an analyzer reused across fault sets and poses gives a fresh analyzer's figures", "[scale]") {
  std::mt19937 rng(7);
  const int struts = 100;
  const HexapodSpec spec = test::RandomPlatform(struts, rng);
  Mechanism m = BuildHexapod(spec, spec.home, "platform");
  SetEvaluator reused(m, {});
  const TaskReference ref = reused.Reference();
  std::vector<FaultSet> sets;
  for (int s = 0; s < 40; ++s) sets.push_back(RandomStrutFaults(struts, rng, m));
  std::uniform_real_distribution<double> shift(-0.02, 0.02);
  const int compared = CompareReusedWithFresh(m, reused, ref, sets, [&] {  // move the platform in place
    Pose p = spec.home;
    p.p_BP_B += Vector3d(shift(rng), shift(rng), shift(rng));
    p.rpy = Vector3d(shift(rng), shift(rng), shift(rng));
    SetHexapodPose(spec, p, m);
  });
  CHECK(compared == 240);
}

TEST_CASE("an analyzer reused across fault sets and poses of a grasp gives a fresh analyzer's figures", "[scale]") {
  // Chains of several actuators through the chain route: the cached variants
  // redone after the mechanism moved in place (every axis point shifted and
  // every axis turned a little, then Refresh).
  std::mt19937 rng(17);
  Mechanism m = test::RandomGrasp(40, rng);
  SetEvaluator reused(m, {});
  const TaskReference ref = reused.Reference();
  std::vector<FaultSet> sets;
  for (int s = 0; s < 30; ++s) sets.push_back(test::RandomFaults(m, rng));
  std::uniform_real_distribution<double> shift(-0.005, 0.005);
  const int compared = CompareReusedWithFresh(m, reused, ref, sets, [&] {
    for (Chain& c : m.chains)
      for (Joint& j : c.joints)
        for (Axis& a : j.axes) {
          a.p_BQ_B += Vector3d(shift(rng), shift(rng), shift(rng));
          a.u_B = (a.u_B + Vector3d(shift(rng), shift(rng), shift(rng))).normalized();
        }
  });
  CHECK(compared == 180);
  CHECK(reused.solver().svd_evaluations() < 18);  // the chain route, almost always
}

TEST_CASE("a large mechanism unstable from the start: the chain route defers to the SVD route", "[scale]") {
  // 60 S-P-S struts whose lines all pass through the payload origin: their forces
  // span no moment about it, so W has rank 3 and the nominal design already fails
  // (the payload turns unactuated). Beyond the stack, the chain route must refuse.
  std::mt19937 rng(23);
  Mechanism m;
  m.name = "concurrent struts";
  m.p_BO_B = Vector3d(0, 0, 0.5);
  for (int c = 0; c < 60; ++c) {
    const Vector3d u = test::RandomUnit(rng);
    Chain chain;
    chain.name = "s" + std::to_string(c + 1);
    chain.joints = {MakeSpherical("base", m.p_BO_B + 0.6 * u), MakePrismatic("act", -u, true),
                    MakeSpherical("top", m.p_BO_B + 0.1 * u)};
    m.chains.push_back(chain);
  }
  m.characteristic_length = DefaultCharacteristicLength(m);
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  for (const FaultSet& faults : {FaultSet{}, ParseFaultList(m, "s3-act"), ParseFaultList(m, "s5:lost")}) {
    const FaultedState state = ApplyFaults(m, faults);
    const std::uint64_t before = analyzer.solver().svd_evaluations();
    const SetFigures a = analyzer.Evaluate(state, ref);
    CHECK(analyzer.solver().svd_evaluations() == before + 1);  // not the chain route
    const SetFigures b = analyzer.Evaluate(state, ref, SetEvaluator::Route::kSvd);
    INFO(faults.size() << " faults");
    CheckSame(a, b, 1e-9);
    // The paper's dense form (J_Cp's factors applied, LAPACK-sized and rank-deficient:
    // each S-S strut spins about its line) says the same: the three rotations unactuated.
    const Kinematics dense = SolveDense(m, state, {}), fast = analyzer.solver().Solve(state);
    CHECK_FALSE(dense.stable);
    CHECK(dense.unactuated_task_motion.cols() == 3);
    CHECK(test::Gap(dense.unactuated_task_motion, fast.unactuated_task_motion) < 1e-9);
    CHECK(dense.dof == fast.dof);
    CHECK_FALSE(a.stable);
    CHECK_FALSE(a.tolerated());
    CHECK(a.manipulability_ratio == 0);
  }
}

TEST_CASE("more stuck actuators than the chain route's stack holds: the SVD route decides", "[scale]") {
  std::mt19937 rng(11);
  const int struts = 60;
  const HexapodSpec spec = test::RandomPlatform(struts, rng);
  const Mechanism m = BuildHexapod(spec, spec.home, "platform");
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  FaultSet faults;
  for (int c = 0; c < 50; ++c) faults.push_back(Fault{FaultKind::kStuck, c, 1, -1});  // 50 stuck actuators
  const FaultedState state = ApplyFaults(m, faults);
  const SetFigures a = analyzer.Evaluate(state, ref);
  const SetFigures b = analyzer.Evaluate(state, ref, SetEvaluator::Route::kSvd);
  CheckSame(a, b, 1e-9);
  CHECK(a.dof == 0);  // 50 strut lengths held: nothing moves
  CHECK(analyzer.solver().clear_evaluations() == 1);  // the nominal reference only
}
