// Numerical edge cases (docs/conventions.md): singular poses are reported as singular,
// near-singular rank decisions are flagged, no NaN or inf reaches a report,
// the length unit does not change a verdict, and a 1000-strut platform is
// analysed by the default fast method.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ocmb/io/report/report.hpp"
#include "test_util.hpp"

using namespace ocmb;
using ocmb::test::CubicHexapod;
using ocmb::test::RandomPlatform;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Six S-P-S struts, base points on a circle of radius 1 at z = 0, top points
/// on a circle of radius `top_radius` (payload frame) at angles offset by
/// -twist, +twist alternately, payload origin at height `height`.
HexapodSpec Ring(double height, double top_radius, double twist) {
  HexapodSpec spec;
  spec.home.p_BP_B = Vector3d(0, 0, height);
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * kPi * i / 6 + (i % 2 ? 0.25 : -0.25);
    StrutSpec s;
    s.name = "strut" + std::to_string(i + 1);
    s.p_BB_B = Vector3d(std::cos(a), std::sin(a), 0);
    const double b = a + (i % 2 ? twist : -twist);
    s.p_PT_P = top_radius * Vector3d(std::cos(b), std::sin(b), 0);
    spec.struts.push_back(s);
  }
  return spec;
}

Mechanism Build(const HexapodSpec& spec) { return BuildHexapod(spec, spec.home, "edge"); }

/// Every number in the report tree is finite (null stands for unbounded).
void RequireFinite(const nlohmann::ordered_json& j, const std::string& path, int* numbers) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) RequireFinite(it.value(), path + "." + it.key(), numbers);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) RequireFinite(j[i], path + "[" + std::to_string(i) + "]", numbers);
  } else if (j.is_number_float()) {
    INFO(path << " = " << j.get<double>());
    REQUIRE(std::isfinite(j.get<double>()));
    ++*numbers;
  }
}

void RequireFiniteReport(const Analysis& a) {
  int numbers = 0;
  RequireFinite(io::ReportTree(a), "report", &numbers);
  CHECK(numbers > 0);
}

/// The spec with every length multiplied by `s`.
HexapodSpec Scaled(HexapodSpec spec, double s) {
  spec.home.p_BP_B *= s;
  for (StrutSpec& strut : spec.struts) {
    strut.p_BB_B *= s;
    strut.p_PT_P *= s;
    if (strut.stroke) strut.stroke = std::array<double, 2>{(*strut.stroke)[0] * s, (*strut.stroke)[1] * s};
  }
  return spec;
}

/// Single and some double fault sets of every kind on the struts.
std::vector<std::string> FaultTexts(const Mechanism& m) {
  std::vector<std::string> faults = {""};
  for (const Chain& c : m.chains) {
    faults.push_back(c.name + "-top");
    faults.push_back(c.name + "-base.2");
    faults.push_back(c.name + "-actuator");
    faults.push_back(c.name + "-actuator:torque");
    faults.push_back(c.name + ":lost");
  }
  faults.push_back(m.chains[0].name + "-top," + m.chains[3].name + "-top");
  faults.push_back(m.chains[1].name + ":lost," + m.chains[4].name + "-actuator:torque");
  return faults;
}

}  // namespace

TEST_CASE("a platform coplanar with its base is unstable, never tolerated", "[edge][singular]") {
  // Every strut lies in the plane z = 0: nothing resists z, rx, ry with the actuators locked.
  const Mechanism m = Build(Ring(0, 0.6, 0.8));
  const Analysis a = Analyze(m, {});
  CHECK_FALSE(a.stable());
  CHECK_FALSE(a.verdict.tolerated());
  CHECK(a.dimensionless.rank_unactuated.rank == 3);
  RequireFiniteReport(a);
}

TEST_CASE("parallel struts are unstable, never tolerated", "[edge][singular]") {
  // All six struts vertical: x, y and rz are free with the actuators locked.
  const Mechanism m = Build(Ring(0.8, 1.0, 0));
  const Analysis a = Analyze(m, {});
  CHECK_FALSE(a.stable());
  CHECK_FALSE(a.verdict.tolerated());
  CHECK(a.dimensionless.rank_unactuated.rank == 3);
  RequireFiniteReport(a);
}

TEST_CASE("a nearly singular pose is unstable or flagged, never a clean tolerated", "[edge][singular]") {
  // The coplanar platform lifted by h: the z stiffness grows like h. Below the
  // rank tolerance it is unstable; near it, ill_conditioned; never tolerated from noise.
  for (double h : {1e-15, 1e-13, 1e-11, 1e-10, 1e-9, 1e-8}) {
    INFO("height " << h);
    const Analysis a = Analyze(Build(Ring(h, 0.6, 0.8)), {});
    CHECK((!a.stable() || a.ill_conditioned));
    if (a.verdict.tolerated()) CHECK(a.ill_conditioned);
    RequireFiniteReport(a);
  }
  const Analysis clear = Analyze(Build(Ring(0.8, 0.6, 0.8)), {});
  CHECK(clear.stable());
  CHECK(clear.verdict.tolerated());
  CHECK_FALSE(clear.ill_conditioned);
}

TEST_CASE("a nearly repeated strut line is flagged ill_conditioned", "[edge][ill_conditioned]") {
  // Strut 6 moved onto strut 5's line, then its top point moved by eps·L off it:
  // the six lines span 5 directions plus one of size ~eps, within 1e3 × rank_tol.
  const Analysis nominal = Analyze(CubicHexapod(), {});
  REQUIRE_FALSE(nominal.ill_conditioned);
  HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  const double L = 100;
  for (double eps : {1e-8, 3e-8}) {
    INFO("eps " << eps);
    HexapodSpec near = spec;
    near.struts[5].p_BB_B = spec.struts[4].p_BB_B;
    near.struts[5].p_PT_P = spec.struts[4].p_PT_P + eps * L * Vector3d(1, -2, 0.5).normalized();
    const Analysis a = Analyze(Build(near), {});
    CHECK(a.ill_conditioned);
    bool flagged_in_margins = false;
    for (const RankDecision& d : a.rank_margins) flagged_in_margins = flagged_in_margins || d.ill_conditioned;
    CHECK(flagged_in_margins);
    RequireFiniteReport(a);
    // The dense paper form must flag it too.
    Options dense;
    dense.method = Method::kDense;
    CHECK(Analyze(Build(near), {}, dense).ill_conditioned);
  }
  // Exactly repeated: 5 independent lines, unstable, and not a fragile decision.
  HexapodSpec same = spec;
  same.struts[5].p_BB_B = spec.struts[4].p_BB_B;
  same.struts[5].p_PT_P = spec.struts[4].p_PT_P;
  const Analysis a = Analyze(Build(same), {});
  CHECK_FALSE(a.stable());
  CHECK_FALSE(a.verdict.tolerated());
}

TEST_CASE("no NaN or inf reaches the report, whatever the faults", "[edge][report]") {
  const Mechanism m = CubicHexapod();
  for (const char* text :
       {"", "strut4-top", "strut4-top,strut5-top", "strut1:lost,strut2:lost,strut3:lost",
        "strut1-actuator:torque,strut2-actuator:torque,strut3-actuator:torque,strut4-actuator:torque,"
        "strut5-actuator:torque,strut6-actuator:torque",
        "strut1-actuator,strut2-actuator,strut3-actuator,strut4-actuator,strut5-actuator,strut6-actuator"}) {
    INFO("faults '" << text << "'");
    RequireFiniteReport(Analyze(m, ParseFaultList(m, text)));
  }
  // Every chain but one lost: no constraint left at all.
  RequireFiniteReport(Analyze(m, ParseFaultList(m, "strut1:lost,strut2:lost,strut3:lost,strut4:lost,strut5:lost")));
}

TEST_CASE("lengths times 1e6 and times 1e-6 give the same verdicts", "[edge][units]") {
  std::mt19937 rng(8);
  std::vector<HexapodSpec> specs = {MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical),
                                    MakeCubicHexapod(1, 0.1, JointType::kUniversal, JointType::kSpherical),
                                    RandomPlatform(6, rng), RandomPlatform(8, rng, JointType::kUniversal)};
  for (size_t i = 0; i < specs.size(); ++i) {
    const Mechanism m = Build(specs[i]);
    for (double scale : {1e6, 1e-6}) {
      const Mechanism s = Build(Scaled(specs[i], scale));
      for (const std::string& text : FaultTexts(m)) {
        INFO("mechanism " << i << ", scale " << scale << ", faults '" << text << "'");
        const Analysis a = Analyze(m, ParseFaultList(m, text));
        const Analysis b = Analyze(s, ParseFaultList(s, text));
        CHECK(a.verdict.tolerated() == b.verdict.tolerated());
        CHECK(a.stable() == b.stable());
        CHECK(a.dof() == b.dof());
        CHECK(a.redundant_constraints() == b.redundant_constraints());
        CHECK(a.ill_conditioned == b.ill_conditioned);
        CHECK(a.task.rank.rank == b.task.rank.rank);
        REQUIRE(a.velocity.semi_axes.size() == b.velocity.semi_axes.size());
        CHECK((a.velocity.semi_axes - b.velocity.semi_axes).norm() <= 1e-6 * (1 + a.velocity.semi_axes.norm()));
        RequireFiniteReport(b);
      }
    }
  }
}

TEST_CASE("a 1000-strut platform is analysed by the default fast method", "[edge][large]") {
  std::mt19937 rng(1000);
  const Mechanism m = Build(RandomPlatform(1000, rng));
  REQUIRE(m.chains.size() == 1000);
  const Analysis a = Analyze(m, {});
  CHECK(a.method == "fast");
  CHECK(a.stable());
  CHECK(a.dof() == 6);
  CHECK(a.redundant_constraints() == 994);
  CHECK(a.verdict.tolerated());
  const Analysis lost = Analyze(m, ParseFaultList(m, "strut17:lost"));
  CHECK(lost.dof() == 6);
  CHECK(lost.redundant_constraints() == 993);
  // A stuck top joint makes that strut rigid with the payload: 4 DOF remain (as for the UW hexapod).
  const Analysis stuck = Analyze(m, ParseFaultList(m, "strut500-top"));
  CHECK(stuck.dof() == 4);
  CHECK(stuck.redundant_constraints() == 996);
}
