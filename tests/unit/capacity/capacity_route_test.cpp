// The capacity gauges by their two routes (docs/capacity.md):
// the zonotope's facets and the linear programme (COIN-OR CLP) agree, on
// seeded random platforms of 6–24 struts with random limits, loads, rates and
// fault sets, to 1e-6 relative in both utilizations; where the worst vertex
// and the limiting actuators are unique (no tie, as on random platforms) they
// are the same too. And the one rule that picks the route (ChooseGaugeRoute).
#include <catch2/catch.hpp>

#include <random>

#include "ocmb/kinematics/reciprocal_wrench.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

bool Same(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)) + 1e-12;
}


}  // namespace

TEST_CASE("the facets and the linear programme give the same capacity on 6–24 struts", "[capacity]") {
  std::mt19937 rng(20261219);
  int cases = 0, loads = 0, rates = 0, by_vertex = 0, limiting = 0, unbounded = 0;
  for (int trial = 0; trial < 400 && cases < 240; ++trial) {
    const int struts = std::uniform_int_distribution<int>(6, 24)(rng);
    const HexapodSpec spec = test::RandomPlatform(struts, rng);
    Mechanism m = BuildHexapod(spec, spec.home, "platform");
    test::RandomRequirements(m, rng);
    FaultSet faults;
    // 0–3 faults among lost struts and stuck or free actuators.
    const int count = std::uniform_int_distribution<int>(0, std::min(3, struts - 5))(rng);
    for (int f = 0; f < count; ++f) {
      Fault fault;
      fault.chain = std::uniform_int_distribution<int>(0, struts - 1)(rng);
      const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
      fault.kind = kind == 0 ? FaultKind::kLost : kind == 1 ? FaultKind::kStuck : FaultKind::kTorque;
      fault.joint = kind == 0 ? -1 : 1;  // the prismatic joint of a U-P-S strut
      FaultSet candidate = faults;
      candidate.push_back(fault);
      if (Contradiction(m, candidate).empty()) faults = candidate;
    }
    const Analysis a = Analyze(m, faults);
    if (a.ill_conditioned) continue;
    const Kinematics& k = a.dimensionless;
    std::vector<ActuatorSlot> slots;
    ActuatorSlots(m, ApplyFaults(m, faults), slots);
    const CapacityProblem p = MakeCapacityProblem(m);
    const bool available = a.task.available;
    const CapacityFigures facets = EvaluateCapacity(k.T, k.Jbar, k.unactuated_task_motion, slots.data(), p,
                                                    m.task_required, available, GaugeRoute::kFacets);
    const CapacityFigures lp = EvaluateCapacity(k.T, k.Jbar, k.unactuated_task_motion, slots.data(), p,
                                                m.task_required, available, GaugeRoute::kLinearProgramme);
    ++cases;
    INFO("trial " << trial << ", " << struts << " struts, " << faults.size() << " faults");
    CHECK(Same(facets.load_utilization, lp.load_utilization));
    CHECK(Same(facets.rate_utilization, lp.rate_utilization));
    CHECK(facets.load_along_unactuated_motion == lp.load_along_unactuated_motion);
    loads += std::isfinite(facets.load_utilization) && facets.load_utilization > 0;
    rates += std::isfinite(facets.rate_utilization) && facets.rate_utilization > 0;
    unbounded += std::isinf(facets.load_utilization) || std::isinf(facets.rate_utilization);
    if (std::isfinite(facets.load_utilization) && facets.load_utilization > 0) {
      for (int c = 0; c < 6; ++c)
        if (m.load->disturbance[c] > 0) CHECK(facets.worst_load_sign[c] == lp.worst_load_sign[c]);
      CHECK(facets.at_max == lp.at_max);
      CHECK(facets.at_min == lp.at_min);
      ++by_vertex;
      limiting += facets.at_max != 0 || facets.at_min != 0;
    }
    if (std::isfinite(facets.rate_utilization) && facets.rate_utilization > 0) {
      CHECK(facets.worst_rate_sign == lp.worst_rate_sign);
      CHECK(facets.rate_at_max == lp.rate_at_max);
      CHECK(facets.rate_at_min == lp.rate_at_min);
    }
  }
  INFO("cases " << cases << ", loads " << loads << ", rates " << rates << ", unbounded " << unbounded);
  CHECK(cases >= 200);
  CHECK(loads >= 150);
  CHECK(rates >= 100);
  CHECK(limiting >= 150);
  CHECK(unbounded >= 5);
  WARN("facets vs linear programme: " << cases << " cases, " << loads << " load and " << rates
                                      << " rate utilizations, " << by_vertex << " worst vertices, " << unbounded
                                      << " unbounded");
}

TEST_CASE("the route rule: facets while they cost less than a programme per box vertex", "[capacity]") {
  // Facets: C(n, d − 1) × 0.6 µs; programme: vertices × (50 + 8 n) µs.
  CHECK(ChooseGaugeRoute(6, 6, 64) == GaugeRoute::kFacets);            // 3.6 µs vs 6.3 ms
  CHECK(ChooseGaugeRoute(8, 6, 1) == GaugeRoute::kFacets);             // 34 µs vs 114 µs
  CHECK(ChooseGaugeRoute(10, 6, 1) == GaugeRoute::kLinearProgramme);   // 151 µs vs 130 µs
  CHECK(ChooseGaugeRoute(10, 6, 4) == GaugeRoute::kFacets);            // 151 µs vs 520 µs
  CHECK(ChooseGaugeRoute(12, 6, 1) == GaugeRoute::kLinearProgramme);   // 475 µs vs 146 µs
  CHECK(ChooseGaugeRoute(12, 6, 64) == GaugeRoute::kFacets);           // 475 µs vs 9.3 ms
  CHECK(ChooseGaugeRoute(24, 6, 64) == GaugeRoute::kLinearProgramme);  // 25.5 ms vs 15.5 ms
  CHECK(ChooseGaugeRoute(30, 2, 1) == GaugeRoute::kFacets);            // C(30, 1): 18 µs vs 290 µs
  CHECK(ChooseGaugeRoute(49, 6, 64) == GaugeRoute::kLinearProgramme);  // beyond the stack's 48
  CHECK(ChooseGaugeRoute(1, 1, 1) == GaugeRoute::kFacets);
}
