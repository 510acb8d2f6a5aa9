// The slice of the available wrench set (ocmb plot --capacity) against the
// load utilization the analysis reports for a load inside the plane: the
// boundary along the load's direction lies at |f| / t*.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "ocmb/analysis.hpp"
#include "ocmb/capacity.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load.hpp"
#include "test_paths.hpp"
#include "cli_util.hpp"

using namespace ocmb;

namespace {

// mirror_octopod.yaml with its load replaced by `load` (YAML) and, when
// `symmetric`, strut 3's limits [−1500, 2500] N by the others' ±2000 N.
io::LoadedMechanism Mirror(const std::string& load, bool symmetric = false) {
  std::string text = test::Slurp(std::string(test::kSourceDir) + "/mechanisms/mirror_octopod.yaml");
  if (symmetric) {
    const std::string asymmetric = "limits: {force: [-1500, 2500]}";
    const size_t at = text.find(asymmetric);
    REQUIRE(at != std::string::npos);
    text.replace(at, asymmetric.size(), "limits: {force: 2000}");
  }
  const size_t from = text.find("load:\n"), to = text.find("task:");
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  text.replace(from, to - from, load);
  return io::LoadMechanismText(text, "mirror variant", false);
}

}  // namespace

TEST_CASE("wrench slice: along an in-plane load the boundary is at |f| / t*, nominal and after faults",
          "[capacity]") {
  // The environment pushes w = [30 N·m about x, …, −400 N along z]: f = −w = (−30, 400) in the rx, z plane.
  const io::LoadedMechanism loaded = Mirror("load: {wrench: [30, 0, 0, 0, 0, -400]}\n");
  const Mechanism& m = loaded.mechanism;
  for (const FaultSet& faults : {FaultSet{}, ParseFaultList(m, "strut3:lost"), ParseFaultList(m, "strut2-actuator:torque")}) {
    const Analysis a = Analyze(m, faults, Options{});
    REQUIRE(a.capacity);
    const double t = a.capacity->load_utilization;
    REQUIRE(std::isfinite(t));
    const Eigen::Vector2d f(-30, 400);
    const std::vector<double> r = WrenchSliceRadii(m, faults, a.dimensionless, {0, 5}, {f.normalized()});
    INFO("faults " << faults.size() << ": t* " << t);
    CHECK(r[0] == Approx(f.norm() / t).epsilon(1e-9));
  }
}

TEST_CASE("wrench slice: with symmetric limits the set is centred, and after a loss it lies inside the nominal one",
          "[capacity]") {
  const io::LoadedMechanism loaded = Mirror("", true);
  const Mechanism& m = loaded.mechanism;
  const FaultSet lost = ParseFaultList(m, "strut3:lost");
  std::vector<Eigen::Vector2d> d;
  for (int i = 0; i < 24; ++i) d.emplace_back(std::cos(i * M_PI / 12), std::sin(i * M_PI / 12));
  const std::vector<double> before = WrenchSliceRadii(m, {}, Analyze(m, {}, Options{}).dimensionless, {3, 4}, d);
  const std::vector<double> after = WrenchSliceRadii(m, lost, Analyze(m, lost, Options{}).dimensionless, {3, 4}, d);
  for (int i = 0; i < 24; ++i) {
    CHECK(before[i] == Approx(before[(i + 12) % 24]).epsilon(1e-9));  // the zonotope is centred
    CHECK(after[i] <= before[i] * (1 + 1e-9));                         // fewer actuators hold less
    CHECK(after[i] > 0);
  }
}

TEST_CASE("wrench slice: an actuator without a force limit is an input error", "[capacity]") {
  const io::LoadedMechanism loaded = io::LoadMechanismFile(std::string(test::kSourceDir) + "/mechanisms/uw_hexapod.yaml");
  const Analysis a = Analyze(loaded.mechanism, {}, Options{});
  CHECK_THROWS_AS(WrenchSliceRadii(loaded.mechanism, {}, a.dimensionless, {0, 1}, {Eigen::Vector2d(1, 0)}), InputError);
}
