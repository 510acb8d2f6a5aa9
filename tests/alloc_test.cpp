// Issue 5: no heap allocation in the inner loop. Every operator new of this
// binary is counted; once the per-chain variants are cached, Evaluate (both
// routes) must not allocate.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <catch2/catch.hpp>

#include "ocmb/fast.hpp"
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
  FastAnalyzer analyzer(m, {});
  const TaskReference ref = analyzer.Reference();
  std::vector<FaultedState> states;
  for (const char* f : {"strut4-top", "", "strut2:lost", "strut1-actuator,strut2-actuator,strut3-actuator",
                        "strut5-actuator:torque", "strut4-top.2,strut6-base"})
    states.push_back(ApplyFaults(m, ParseFaultList(m, f)));
  for (const FaultedState& s : states) {  // warm: variants built, scratch sized
    analyzer.Evaluate(s, ref);
    analyzer.Evaluate(s, ref, FastAnalyzer::Route::kSvd);
  }
  const long before = allocations.load();
  int dof = 0;
  for (int i = 0; i < 100; ++i)
    for (const FaultedState& s : states) dof += analyzer.Evaluate(s, ref).dof;
  CHECK(allocations.load() - before == 0);
  CHECK(dof > 0);
  // With limits, a load box and rates (README "Capacity after faults") it allocates nothing either.
  Mechanism loaded = m;
  for (Chain& c : loaded.chains) {
    c.joints[1].axes[0].force_limit = Range{-50, 60};
    c.joints[1].axes[0].velocity_limit = Range{-1, 1};
  }
  PayloadLoad load;
  load.mass = 2;
  load.disturbance << 10, 10, 5, 1, 1, 1;
  loaded.load = load;
  loaded.task_rates.setConstant(2, 0.01);
  FastAnalyzer capacity(loaded, {});
  const TaskReference loaded_ref = capacity.Reference();
  for (const FaultedState& s : states) capacity.Evaluate(s, loaded_ref);
  const long warm = allocations.load();
  double utilization = 0;
  for (int i = 0; i < 100; ++i)
    for (const FaultedState& s : states) utilization += capacity.Evaluate(s, loaded_ref).load_utilization;
  CHECK(allocations.load() - warm == 0);
  CHECK(utilization > 0);
  // The counter does count.
  const long mark = allocations.load();
  std::vector<int>* v = new std::vector<int>(3);
  delete v;
  CHECK(allocations.load() - mark == 2);
}
