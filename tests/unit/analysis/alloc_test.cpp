// Issue 5: no heap allocation in the inner loop. Every operator new of this
// binary is counted; once the per-chain variants are cached, Evaluate (both
// routes) must not allocate.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <catch2/catch.hpp>

#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/control/controller.hpp"
#include "test_util.hpp"

namespace {
std::atomic<long> allocations{0};
}

// Every unaligned form, so that each new is paired with the matching delete
// (also under AddressSanitizer, which checks the pairing).
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace ocmb;

TEST_CASE("Evaluate does not allocate once the chain variants are cached", "[fast]") {
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};
  SetEvaluator analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  std::vector<FaultedState> states;
  for (const char* f : {"strut4-top", "", "strut2:lost", "strut1-actuator,strut2-actuator,strut3-actuator",
                        "strut5-actuator:torque", "strut4-top.2,strut6-base"})
    states.push_back(ApplyFaults(m, ParseFaultList(m, f)));
  for (const FaultedState& s : states) {  // warm: variants built, scratch sized
    analyzer.Evaluate(s, ref);
    analyzer.Evaluate(s, ref, SetEvaluator::Route::kSvd);
  }
  const long before = allocations.load();
  int dof = 0;
  for (int i = 0; i < 100; ++i)
    for (const FaultedState& s : states) dof += analyzer.Evaluate(s, ref).dof;
  CHECK(allocations.load() - before == 0);
  CHECK(dof > 0);
  // With limits, a load box and rates (docs/capacity.md) it allocates nothing either.
  Mechanism loaded = m;
  for (Chain& c : loaded.chains) {
    c.joints[1].axes[0].force_limit = Range{-50, 60};
    c.joints[1].axes[0].velocity_limit = Range{-1, 1};
  }
  test::AddLoadAndRates(loaded);
  SetEvaluator capacity(loaded, {});
  const TaskReference loaded_ref = capacity.Reference();
  for (const FaultedState& s : states) capacity.Evaluate(s, loaded_ref);
  const long warm = allocations.load();
  double utilization = 0;
  for (int i = 0; i < 100; ++i)
    for (const FaultedState& s : states) utilization += capacity.Evaluate(s, loaded_ref).load_utilization;
  CHECK(allocations.load() - warm == 0);
  CHECK(utilization > 0);
  // The counter does count (checked at the end too).
  const long mark = allocations.load();
  std::vector<int>* v = new std::vector<int>(3);
  delete v;
  CHECK(allocations.load() - mark == 2);
}

TEST_CASE("a controller cycle (pose update, evaluation, command map) does not allocate once warm", "[fast]") {
  for (JointType base : {JointType::kSpherical, JointType::kUniversal})
  for (bool physical : {false, true}) {  // with a stroke, limits, a load and rates the verdict judges them too
    HexapodSpec spec = MakeCubicHexapod(100, 0.1, base, JointType::kSpherical);
    if (physical) test::LimitStruts(spec, 5);
    Mechanism m = BuildHexapod(spec, spec.home, "cubic");
    m.task_required = {0, 1};
    if (physical) test::AddLoadAndRates(m);
    for (const char* faults : {"", "strut4-top", "strut2-actuator:torque"}) {
      INFO(faults << (physical ? " with a load" : ""));
      Controller controller(m, ParseFaultList(m, faults));
      auto pose_at = [&](int i) {
        Pose p = spec.home;
        p.p_BP_B += Vector3d(0.01 * (i % 7), -0.02 * (i % 5), 0.015 * (i % 3));
        p.rpy = Vector3d(1e-4 * (i % 11), -2e-4 * (i % 13), 1e-4 * (i % 3));
        return p;
      };
      for (int i = 0; i < 3; ++i) {  // warm: variants built, maps sized
        controller.SetPose(pose_at(i));
        controller.Evaluate();
      }
      const long before = allocations.load();
      double sum = 0;
      for (int i = 0; i < 200; ++i) {
        controller.SetPose(pose_at(i));
        const CycleMaps& c = controller.Evaluate();
        sum += c.command_map(0, 0);
      }
      CHECK(allocations.load() - before == 0);
      CHECK(std::isfinite(sum));
    }
  }
}
