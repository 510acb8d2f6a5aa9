// ocmb scan: per-set figures equal Analyze() on the same sets, thread counts and
// shards do not change the result, and the cubic hexapod's actuator scan is
// explained by its geometry.
#include "ocmb/faults/scan.hpp"

#include "ocmb/error.hpp"
#include "ocmb/faults/scan_merge.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;

namespace {

Mechanism PointingCube() {
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};
  return m;
}

}  // namespace

TEST_CASE("scan rows agree with Analyze on the same fault sets", "[scan]") {
  for (Granularity g : {Granularity::kJoint, Granularity::kAxis}) {
    const Mechanism m = PointingCube();
    ScanOptions o;
    o.max_faults = 2;
    o.granularity = g;
    const std::vector<Fault> universe = FaultUniverse(m, o);
    CHECK(universe.size() == (g == Granularity::kJoint ? 6u * 5 : 6u * 9));
    int compared = 0;
    Scan(m, o, [&](const SetResult& r) {
      if (r.index % 7 != 0) return;  // a sample keeps the test quick
      FaultSet faults;
      for (int i : r.faults) faults.push_back(universe[i]);
      if (r.skipped) {
        CHECK_FALSE(Contradiction(m, faults).empty());
        return;
      }
      const Analysis a = Analyze(m, faults);
      INFO(r.index);
      CHECK(r.stable == a.stable());
      CHECK(r.dof == a.dof());
      CHECK(r.redundant_constraints == a.redundant_constraints());
      CHECK(r.task_rank == a.task.rank.rank);
      CHECK(r.manipulability_ratio == Approx(a.task.manipulability_ratio).margin(1e-12));
      CHECK(r.velocity_ratio == Approx(a.manipulability.velocity_ratio).epsilon(1e-9).margin(1e-12));
      CHECK(r.force_ratio == Approx(a.manipulability.force_ratio).epsilon(1e-9).margin(1e-12));
      CHECK(r.tolerated() == a.verdict.tolerated());
      ++compared;
    });
    CHECK(compared > 50);
  }
}

TEST_CASE("one and two threads, dense and fast, give identical summaries", "[scan]") {
  const Mechanism m = PointingCube();
  ScanOptions o;
  o.max_faults = 3;
  o.granularity = Granularity::kAxis;
  o.only = {"strut1-*", "strut4-*", "strut5-*"};
  std::vector<SetResult> rows1, rows2;
  o.threads = 1;
  const FaultScan a = Scan(m, o, [&](const SetResult& r) { rows1.push_back(r); });
  o.threads = 2;
  const FaultScan b = Scan(m, o, [&](const SetResult& r) { rows2.push_back(r); });
  REQUIRE(rows1.size() == rows2.size());
  for (size_t i = 0; i < rows1.size(); ++i) {
    CHECK(rows1[i].index == rows2[i].index);
    CHECK(rows1[i].tolerated() == rows2[i].tolerated());
    CHECK(rows1[i].manipulability_ratio == rows2[i].manipulability_ratio);
  }
  CHECK(a.minimal_failing_sets == b.minimal_failing_sets);
  CHECK(a.fault_tolerance_order == b.fault_tolerance_order);
  o.analysis.method = Method::kDense;
  o.max_faults = 2;
  const FaultScan dense = Scan(m, o);
  o.analysis.method = Method::kFast;
  const FaultScan fast = Scan(m, o);
  CHECK(dense.minimal_failing_sets == fast.minimal_failing_sets);
  for (size_t k = 0; k < dense.by_size.size(); ++k) {
    CHECK(dense.by_size[k].tolerated == fast.by_size[k].tolerated);
    CHECK(dense.by_size[k].worst_manipulability_ratio() == Approx(fast.by_size[k].worst_manipulability_ratio()));
  }
}

TEST_CASE("shards together count every set once and find the same minimal failing sets", "[scan]") {
  const Mechanism m = PointingCube();
  ScanOptions o;
  o.max_faults = 3;
  const FaultScan whole = Scan(m, o);
  std::vector<std::vector<int>> minimal;
  std::vector<std::uint64_t> sets(3, 0), failing(3, 0);
  for (int s = 0; s < 3; ++s) {
    o.shard_index = s;
    o.shard_count = 3;
    const FaultScan part = Scan(m, o);
    for (size_t k = 0; k < 3; ++k) {
      sets[k] += part.by_size[k].sets;
      failing[k] += part.by_size[k].failing;
    }
    minimal.insert(minimal.end(), part.minimal_failing_sets.begin(), part.minimal_failing_sets.end());
  }
  std::sort(minimal.begin(), minimal.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  CHECK(minimal == whole.minimal_failing_sets);
  for (size_t k = 0; k < 3; ++k) {
    CHECK(sets[k] == whole.by_size[k].sets);
    CHECK(failing[k] == whole.by_size[k].failing);
  }
}

TEST_CASE("MergeShards of any shard count and order is the unsharded summary, to the bit", "[scan]") {
  // The mirror-like octopod with a load and rates: every worst case and exact sum is merged.
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};
  for (Chain& c : m.chains) c.joints[1].axes[0].force_limit = Range{-50, 60};
  PayloadLoad load;
  load.mass = 2;
  load.disturbance << 10, 10, 5, 1, 1, 1;
  m.load = load;
  ScanOptions o;
  o.max_faults = 3;
  const FaultScan whole = Scan(m, o);
  REQUIRE(whole.by_size[0].worst_load.found());
  for (int count : {2, 3, 7}) {
    std::vector<FaultScan> parts;
    for (int s = count - 1; s >= 0; --s) {  // in reverse: the order of the shards does not matter
      o.shard_index = s;
      o.shard_count = count;
      parts.push_back(Scan(m, o));
    }
    const FaultScan merged = MergeShards(parts);
    INFO(count);
    CHECK(merged.shard_count == 1);
    CHECK(merged.minimal_failing_sets == whole.minimal_failing_sets);
    CHECK(merged.fault_tolerance_order == whole.fault_tolerance_order);
    for (size_t k = 0; k < whole.by_size.size(); ++k) {
      const SizeResult &a = merged.by_size[k], &b = whole.by_size[k];
      CHECK(a.sets == b.sets);
      CHECK(a.tolerated == b.tolerated);
      CHECK(a.failing == b.failing);
      CHECK(a.indeterminate == b.indeterminate);
      CHECK(a.skipped == b.skipped);
      for (auto [x, y] : {std::pair{&a.worst, &b.worst}, {&a.worst_tolerated, &b.worst_tolerated},
                          {&a.worst_load, &b.worst_load}}) {
        CHECK(x->value == y->value);
        CHECK(x->set == y->set);
        CHECK(x->index == y->index);
      }
      CHECK(a.r2.sum.ToHex() == b.r2.sum.ToHex());
      CHECK(a.r2.Mean() == b.r2.Mean());
      CHECK(a.force_ratio.min == b.force_ratio.min);
    }
  }
  // A missing shard is bad input, not a bug.
  o.shard_index = 0;
  o.shard_count = 2;
  CHECK_THROWS_AS(MergeShards({Scan(m, o)}), InputError);
}

TEST_CASE("cubic hexapod, stuck actuators, task rx ry: order 3, failing sets leave two parallel struts",
          "[scan]") {
  // Counting says 6 − 4 = 2 DOF remain for 2 task coordinates, the paper's
  // "potential to tolerate up to 4 position failures". But the cube's struts come
  // in 3 parallel pairs; when two pairs are stuck, the two free struts are parallel
  // and the platform can no longer turn about both x and y.
  const Mechanism m = PointingCube();
  ScanOptions o;
  o.max_faults = 5;
  o.stuck = true;
  o.torque = o.lost = false;
  o.only = {"*-actuator"};
  const FaultScan s = Scan(m, o);
  REQUIRE(s.universe.size() == 6);
  CHECK(s.fault_tolerance_order == 3);
  CHECK(s.by_size[3].failing == 3);
  CHECK(s.by_size[4].failing == 6);  // one strut left: never two task coordinates
  std::vector<Vector3d> u;
  for (const StrutGeometry& g : m.hexapod->struts) u.push_back((g.p_BT_B - g.p_BB_B).normalized());
  int expected = 0;
  for (const auto& set : s.minimal_failing_sets) {
    REQUIRE(set.size() == 4);
    std::vector<int> free;
    for (int i = 0; i < 6; ++i)
      if (std::find(set.begin(), set.end(), i) == set.end()) free.push_back(i);
    CHECK(u[free[0]].cross(u[free[1]]).norm() < 1e-9);  // the two free struts are parallel
    ++expected;
  }
  CHECK(expected == 3);
}

TEST_CASE("torque failures and lost struts: order 0 on 6 struts, 2 on a generic 8-strut platform",
          "[scan]") {
  // Counting (paper §3.3): n = struts − 6 redundant constraints cover n failures,
  // and a generic geometry reaches that bound; three failures leave five struts.
  std::mt19937 rng(42);
  const HexapodSpec six = test::RandomPlatform(6, rng), eight = test::RandomPlatform(8, rng);
  for (const auto& [spec, order] : {std::pair{six, 0}, std::pair{eight, 2}}) {
    const Mechanism m = BuildHexapod(spec, spec.home);
    for (int kind = 0; kind < 2; ++kind) {
      ScanOptions o;
      o.max_faults = 3;
      o.stuck = false;
      o.torque = kind == 0;
      o.lost = kind == 1;
      const FaultScan s = Scan(m, o);
      INFO(spec.struts.size() << " struts, kind " << kind);
      CHECK(s.fault_tolerance_order == order);
    }
  }
}

TEST_CASE("globs match fault names", "[scan]") {
  CHECK(GlobMatch("*-actuator", "strut4-actuator"));
  CHECK_FALSE(GlobMatch("*-actuator", "strut4-actuator:torque"));
  CHECK(GlobMatch("strut?-top*", "strut4-top.2"));
  CHECK(GlobMatch("*", ""));
  CHECK_FALSE(GlobMatch("a*b", "acd"));
}

TEST_CASE("a design that fails with no fault has one minimal failing set, the empty set, in every shard layout",
          "[scan]") {
  Mechanism m = PointingCube();
  m.min_manipulability_ratio = 2;  // the nominal ratio is 1 by definition: the empty set fails
  ScanOptions o;
  o.max_faults = 2;
  const FaultScan whole = Scan(m, o);
  CHECK_FALSE(whole.nominal_tolerated);
  CHECK(whole.fault_tolerance_order == -1);
  CHECK(whole.minimal_failing_sets == std::vector<std::vector<int>>{{}});
  for (const SizeResult& z : whole.by_size) CHECK(z.failing + z.indeterminate + z.skipped == z.sets);
  std::vector<FaultScan> parts;
  for (int s = 0; s < 3; ++s) {
    o.shard_index = s;
    o.shard_count = 3;
    parts.push_back(Scan(m, o));
    CHECK(parts.back().minimal_failing_sets.size() == (s == 0 ? 1u : 0u));
  }
  CHECK(MergeShards(parts).minimal_failing_sets == whole.minimal_failing_sets);
}

TEST_CASE("an interrupted scan returns the sizes it finished, marked partial", "[scan]") {
  const Mechanism m = PointingCube();
  ScanOptions o;
  o.granularity = Granularity::kAxis;
  o.only = {"strut1-*", "strut4-*", "strut5-*"};
  o.max_faults = 2;
  const FaultScan two = Scan(m, o);
  REQUIRE_FALSE(two.partial);
  // Ctrl-C while the sets of size 2 are merged (one round): size 2 completes, size 3 never starts.
  std::atomic<bool> interrupt{false};
  o.interrupt = &interrupt;
  o.max_faults = 3;
  std::uint64_t rows = 0;
  const FaultScan a = Scan(m, o, [&](const SetResult& r) {
    ++rows;
    if (r.faults.size() == 2) interrupt = true;
  });
  CHECK(a.partial);
  REQUIRE(a.by_size.size() == 2);
  CHECK(rows == a.by_size[0].sets + a.by_size[1].sets);
  for (size_t k = 0; k < 2; ++k) {
    CHECK(a.by_size[k].complete);
    CHECK(a.by_size[k].sets == two.by_size[k].sets);
    CHECK(a.by_size[k].failing == two.by_size[k].failing);
  }
  CHECK(a.minimal_failing_sets == two.minimal_failing_sets);
  CHECK(a.fault_tolerance_order == two.fault_tolerance_order);
  // Interrupted before the first set: size 1 incomplete, nothing analysed, order 0 (not yet known to be 1).
  const FaultScan none = Scan(m, o);
  CHECK(none.partial);
  REQUIRE(none.by_size.size() == 1);
  CHECK_FALSE(none.by_size[0].complete);
  CHECK(none.by_size[0].sets == 0);
  CHECK(none.fault_tolerance_order == 0);
  CHECK(FaultToleranceOrder(none.by_size, true) == 0);
  // The order counts complete sizes only.
  std::vector<SizeResult> sizes = two.by_size;
  sizes[1].failing = sizes[1].indeterminate = 0;
  sizes[1].complete = false;
  CHECK(FaultToleranceOrder(sizes, true) == (sizes[0].failing + sizes[0].indeterminate == 0 ? 1 : 0));
}
