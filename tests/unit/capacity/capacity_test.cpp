// Capacity after faults against closed forms and invariances: the nominal
// 6-strut hexapod (τ = M⁻ᵀ f is unique, so t* is the largest τ_i over its
// limit at the worst of the box's vertices, enumerated one by one), units (m
// vs mm, N vs kN), a stuck actuator's limit that must not bind, a lost strut,
// and the verdict's three states. The LP agreement on random mechanisms is
// tests/checks/capacity_lp_test.py.
#include <catch2/catch.hpp>

#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/model/hexapod.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

// The cubic hexapod (mm) with limits, a 3 kg payload and a disturbance box.
Mechanism Loaded(double length_scale = 1, double force_per_newton = 1) {
  Mechanism m = test::CubicHexapod(JointType::kSpherical, 100 * length_scale);
  m.task_required = {0, 1};
  m.task_rates.setConstant(2, 0.01);
  const double limits[6][2] = {{-40, 50}, {-45, 60}, {-50, 40}, {-60, 55}, {-35, 45}, {-50, 50}};
  int i = 0;
  for (Chain& c : m.chains) {
    Axis& a = c.joints[1].axes[0];
    a.force_limit = Range{limits[i][0] * force_per_newton, limits[i][1] * force_per_newton};
    a.velocity_limit = Range{-2 * length_scale, 2.5 * length_scale};
    ++i;
  }
  PayloadLoad load;
  load.mass = 3;
  load.p_PC_P = Vector3d(5, -3, 20) * length_scale;
  load.force_per_newton = force_per_newton;
  load.wrench_B << 100 * length_scale * force_per_newton, 0, 0, 0, 2 * force_per_newton, 0;
  load.disturbance << 50 * length_scale * force_per_newton, 0, 80 * length_scale * force_per_newton,
      5 * force_per_newton, 5 * force_per_newton, 0;
  m.load = load;
  return m;
}

// t* of the nominal hexapod by brute force: every vertex, τ = M⁻ᵀ f, max τ_i over its limit.
double BruteForceNominal(const Mechanism& m) {
  const MatrixXd M = InverseJacobian(*m.hexapod, m.p_BO_B);
  const Vector6d w0 = LoadWrench(m);
  double worst = 0;
  for (int vertex = 0; vertex < 64; ++vertex) {
    Vector6d w = w0;
    for (int k = 0; k < 6; ++k) w[k] += (vertex >> k & 1 ? 1 : -1) * m.load->disturbance[k];
    const VectorXd tau = M.transpose().fullPivLu().solve(-w);
    int i = 0;
    for (const Chain& c : m.chains) {
      const Range& r = *c.joints[1].axes[0].force_limit;
      worst = std::max(worst, tau[i] > 0 ? tau[i] / r.max : tau[i] / r.min);
      ++i;
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("capacity: the nominal 6-strut hexapod's utilization is the brute-force vertex maximum", "[capacity]") {
  const Mechanism m = Loaded();
  const double expected = BruteForceNominal(m);
  for (Method method : {Method::kFast, Method::kDense}) {
    const Analysis a = Analyze(m, {}, Options{1e-9, method});
    REQUIRE(a.capacity);
    CHECK(a.capacity->load_utilization == Approx(expected).epsilon(1e-12));
    CHECK(a.capacity->nominal_load_utilization == Approx(expected).epsilon(1e-12));
    // The minimum-norm forces of the load itself: τ = M⁻ᵀ f with f = −w.
    const VectorXd tau = InverseJacobian(*m.hexapod, m.p_BO_B).transpose().fullPivLu().solve(-LoadWrench(m));
    CHECK((a.capacity->actuator_forces - tau).norm() < 1e-9 * tau.norm());
    CHECK(a.capacity->limiting.size() == 1);  // no redundancy: one actuator reaches its limit
  }
  SetEvaluator fast(m, {});
  CHECK(fast.Evaluate(ApplyFaults(m, {}), fast.Reference()).load_utilization == Approx(expected).epsilon(1e-12));
}

TEST_CASE("capacity: utilizations do not depend on the length or force unit", "[capacity]") {
  const Analysis mm = Analyze(Loaded(1, 1), ParseFaultList(Loaded(), "strut4-top"));
  const Analysis m = Analyze(Loaded(1e-3, 1e-3), ParseFaultList(Loaded(), "strut4-top"));  // m and kN
  REQUIRE(mm.capacity);
  REQUIRE(m.capacity);
  CHECK(m.capacity->load_utilization == Approx(mm.capacity->load_utilization).epsilon(1e-9));
  CHECK(m.capacity->rate_utilization == Approx(mm.capacity->rate_utilization).epsilon(1e-9));
  CHECK((m.capacity->actuator_forces * 1e3 - mm.capacity->actuator_forces).norm() <
        1e-9 * mm.capacity->actuator_forces.norm());
  CHECK(m.capacity->limiting == mm.capacity->limiting);
}

TEST_CASE("capacity: a stuck actuator holds through its jam, its limit does not bind", "[capacity]") {
  Mechanism m = Loaded();
  const FaultSet stuck = ParseFaultList(m, "strut2-actuator");
  const Analysis wide = Analyze(m, stuck);
  m.chains[1].joints[1].axes[0].force_limit = Range{-1e-6, 1e-6};
  const Analysis narrow = Analyze(m, stuck);
  REQUIRE(wide.capacity);
  CHECK(narrow.capacity->load_utilization == Approx(wide.capacity->load_utilization).epsilon(1e-12));
  CHECK(narrow.capacity->actuator_forces[1] == 0);
  // The nominal mechanism does need strut 2: a limit of 1e-6 N cannot hold the load.
  CHECK(narrow.capacity->nominal_load_utilization > 1e3);
}

TEST_CASE("capacity: a lost strut of six leaves a load along the free motion unheld", "[capacity]") {
  const Mechanism m = Loaded();
  const Analysis a = Analyze(m, ParseFaultList(m, "strut3:lost"));
  REQUIRE(a.capacity);
  CHECK_FALSE(a.stable());
  CHECK(a.capacity->load_along_unactuated_motion);
  CHECK_FALSE(a.capacity->load_holds);
  CHECK(std::isinf(a.capacity->load_utilization));
  CHECK(std::isnan(a.capacity->actuator_forces[2]));  // no force on a lost strut
  CHECK(a.verdict.status == VerdictStatus::kNotTolerated);
  CHECK(std::find(a.verdict.reasons.begin(), a.verdict.reasons.end(), Reason::kLoadAlongUnactuatedMotion) !=
        a.verdict.reasons.end());
}

TEST_CASE("verdict: three states, one rule", "[capacity]") {
  VerdictCriteria c;
  c.stable = c.task_available = true;
  CHECK(DecideVerdict(c) == VerdictStatus::kTolerated);
  c.ill_conditioned = true;
  CHECK(DecideVerdict(c) == VerdictStatus::kIndeterminate);
  c.rates_reached = false;  // a physical criterion rejects it whichever way the rank fell
  CHECK(DecideVerdict(c) == VerdictStatus::kNotTolerated);
  c.rates_reached = true;
  c.stable = false;  // a kinematic failure on a fragile decision stays indeterminate
  CHECK(DecideVerdict(c) == VerdictStatus::kIndeterminate);
  c.ill_conditioned = false;
  CHECK(DecideVerdict(c) == VerdictStatus::kNotTolerated);
}

TEST_CASE("verdict: the UW hexapod's strut1-base, strut3-top is indeterminate, and rates reject it", "[capacity]") {
  // The UW file's geometry: the 5 in cube written to six decimals, which hides its exact singularity.
  HexapodSpec spec = MakeCubicHexapod(5, 0.1, JointType::kSpherical, JointType::kSpherical);
  auto six_decimals = [](Vector3d p) { return Vector3d((p * 1e6).array().round() / 1e6); };
  for (StrutSpec& s : spec.struts) {
    s.p_BB_B = six_decimals(s.p_BB_B);
    s.p_PT_P = six_decimals(s.p_PT_P);
  }
  spec.home.p_BP_B = six_decimals(spec.home.p_BP_B);
  Mechanism m = BuildHexapod(spec, spec.home);
  m.task_required = {0, 1};
  const FaultSet faults = ParseFaultList(m, "strut1-base,strut3-top");
  const Analysis a = Analyze(m, faults);
  CHECK(a.ill_conditioned);
  CHECK(a.verdict.status == VerdictStatus::kIndeterminate);
  CHECK_FALSE(a.verdict.tolerated());
  // With required rates the near-singular rotation needs huge strut speeds: rejected.
  for (Chain& c : m.chains) c.joints[1].axes[0].velocity_limit = Range{-1, 1};
  m.task_rates.setConstant(2, 0.01);
  const Analysis b = Analyze(m, faults);
  CHECK(b.verdict.status == VerdictStatus::kNotTolerated);
  CHECK(b.capacity->rate_utilization > 1e3);
}
