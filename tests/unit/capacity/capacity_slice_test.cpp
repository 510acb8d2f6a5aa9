// The slice of the available wrench set (ocmb plot --capacity) against the
// load utilization the analysis reports for a load inside the plane: the
// boundary along the load's direction lies at |f| / t*.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/capacity/capacity.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/load.hpp"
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

namespace {

// mirror_octopod.yaml with its task (rx, ry at ±1.146 deg/s) replaced by `task` (YAML).
io::LoadedMechanism MirrorTask(const std::string& task) {
  std::string text = test::Slurp(std::string(test::kSourceDir) + "/mechanisms/mirror_octopod.yaml");
  const size_t from = text.find("task:"), to = text.find("scenarios:");
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  text.replace(from, to - from, task);
  return io::LoadMechanismText(text, "mirror variant", false);
}

// Every vertex of the in-plane rate box ±r (file units: rad/s, length unit/s).
std::vector<Eigen::Vector2d> Vertices(const Eigen::Vector2d& r) {
  return {Eigen::Vector2d(r.x(), r.y()), Eigen::Vector2d(-r.x(), r.y()), Eigen::Vector2d(-r.x(), -r.y()),
          Eigen::Vector2d(r.x(), -r.y())};
}

}  // namespace

TEST_CASE("rate slice: at the worst vertex of the rate box the boundary is at |x'| / t*, every other vertex inside",
          "[capacity]") {
  // The shipped task (rx, ry), one along a single direction (ry's rate 0) and a mixed one (rx, z: / L).
  const char* tasks[] = {"task: {required: [rx, ry], rates: [1.146, 1.146]}\n",
                         "task: {required: [rx, ry], rates: [1.146, 0]}\n",
                         "task: {required: [z, rx], rates: [0.004, 0.8]}\n"};
  for (const char* task : tasks) {
    const io::LoadedMechanism loaded = MirrorTask(task);
    const Mechanism& m = loaded.mechanism;
    const std::array<int, 2> rows{m.task_required[0], m.task_required[1]};
    for (const FaultSet& faults :
         {FaultSet{}, ParseFaultList(m, "strut3:lost"), ParseFaultList(m, "strut2-actuator:torque"),
          ParseFaultList(m, "strut3:lost,strut4:lost")}) {
      const Analysis a = Analyze(m, faults, Options{});
      REQUIRE(a.capacity);
      REQUIRE(a.stable());
      const double t = a.capacity->rate_utilization;
      REQUIRE(std::isfinite(t));
      const Eigen::Vector2d worst(a.capacity->worst_rate_vertex[0], a.capacity->worst_rate_vertex[1]);
      INFO(task << "faults " << faults.size() << ": t* " << t << ", worst vertex " << worst.transpose());
      const std::vector<double> r = RateSliceRadii(m, faults, a.dimensionless, a.task.available, rows, {worst.normalized()});
      CHECK(r[0] == Approx(worst.norm() / t).epsilon(1e-9));
      // Not unit directions: the boundary point is radius · d, so the gauge of a vertex v is 1 / radius(v).
      const Eigen::Vector2d half(m.task_rates[0], m.task_rates[1]);
      for (const Eigen::Vector2d& v : Vertices(half)) {
        const double radius = RateSliceRadii(m, faults, a.dimensionless, a.task.available, rows, {v})[0];
        CHECK(1 / radius <= t * (1 + 1e-9));
      }
    }
  }
}

// A lost strut takes its rate limit with it (its length no longer has to follow the
// platform): the rate set can only grow, while the wrench set shrinks.
TEST_CASE("rate slice: centred for symmetric limits, larger after a lost strut, the origin alone for an unstable set",
          "[capacity]") {
  const io::LoadedMechanism loaded = MirrorTask("task: {required: [rx, ry], rates: [1.146, 1.146]}\n");
  const Mechanism& m = loaded.mechanism;
  std::vector<Eigen::Vector2d> d;
  for (int i = 0; i < 24; ++i) d.emplace_back(std::cos(i * M_PI / 12), std::sin(i * M_PI / 12));
  const Analysis nominal = Analyze(m, {}, Options{});
  const FaultSet lost = ParseFaultList(m, "strut3:lost");
  const Analysis after = Analyze(m, lost, Options{});
  const std::vector<double> before = RateSliceRadii(m, {}, nominal.dimensionless, true, {0, 1}, d);
  const std::vector<double> faulted = RateSliceRadii(m, lost, after.dimensionless, after.task.available, {0, 1}, d);
  for (int i = 0; i < 24; ++i) {
    CHECK(before[i] == Approx(before[(i + 12) % 24]).epsilon(1e-9));
    CHECK(faulted[i] >= before[i] * (1 - 1e-9));
  }
  // Two struts of one hand lost: six in a singular arrangement, unstable (docs/capacity.md).
  const FaultSet same_hand = ParseFaultList(m, "strut3:lost,strut5:lost");
  const Analysis unstable = Analyze(m, same_hand, Options{});
  REQUIRE(!unstable.stable());
  for (double r : RateSliceRadii(m, same_hand, unstable.dimensionless, unstable.task.available, {0, 1}, d))
    CHECK(r == 0);
}

TEST_CASE("rate slice: rows outside the task, no task or no velocity limit are input errors", "[capacity]") {
  const io::LoadedMechanism loaded = MirrorTask("task: {required: [rx, ry], rates: [1.146, 1.146]}\n");
  const Analysis a = Analyze(loaded.mechanism, {}, Options{});
  try {
    RateSliceRadii(loaded.mechanism, {}, a.dimensionless, true, {0, 5}, {Eigen::Vector2d(1, 0)});
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.message(), Catch::Contains("z is not one (task.required: rx, ry); choose two of them with --coords"));
  }
  const io::LoadedMechanism no_task = MirrorTask("");
  CHECK_THROWS_AS(RateSliceRadii(no_task.mechanism, {}, a.dimensionless, true, {0, 1}, {Eigen::Vector2d(1, 0)}),
                  InputError);
  const io::LoadedMechanism uw = io::LoadMechanismFile(std::string(test::kSourceDir) + "/mechanisms/uw_hexapod.yaml");
  const Analysis b = Analyze(uw.mechanism, {}, Options{});
  CHECK_THROWS_AS(RateSliceRadii(uw.mechanism, {}, b.dimensionless, true, {0, 1}, {Eigen::Vector2d(1, 0)}), InputError);
}
