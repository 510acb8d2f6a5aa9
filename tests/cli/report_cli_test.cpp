// What the reports say to a person and a machine (issue 13's formats, units and
// wording): scan YAML and JSON Lines, units in the scan JSON, poses in the
// file's units, plurals, the no-task line, and screw axes checked against the
// strut lines (an independent computation: every remaining strut's length rate
// M_i V must vanish along an unactuated screw).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>
#include <fstream>
#include <sstream>

#include "cli_util.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::TempPath;

namespace {

Eigen::Vector3d Vec(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

}  // namespace

TEST_CASE("scan: YAML, JSON Lines rows, and units", "[report-cli]") {
  const std::string scan = "scan mechanisms/uw_hexapod.yaml --kinds lost --max-faults 1 ";
  const auto yaml = Run(scan + "--format yaml");
  CHECK(yaml.code == 0);
  CHECK_THAT(yaml.out, Catch::Contains("format: ocmb-scan"));
  CHECK_THAT(yaml.out, Catch::Contains("fault_tolerance_order: 0"));
  const json j = json::parse(Run(scan + "--format json").out);
  CHECK(j["units"] == json({{"length", "in"}, {"angle", "deg"}, {"force", "N"}}));
  const auto lines = Run(scan + "--rows --format json");
  CHECK(lines.code == 0);
  std::istringstream in(lines.out);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    const json row = json::parse(line);  // every line one JSON object
    CHECK(row["k"] == 1);
    CHECK(row["status"] == "not_tolerated");
    ++rows;
  }
  CHECK(rows == 6);
  const auto refused = Run(scan + "--rows --format yaml");
  CHECK(refused.code == 2);
  CHECK_THAT(refused.err, Catch::Contains("--rows writes CSV"));
}

TEST_CASE("scan: poses come back in the file's units, degrees in, degrees out", "[report-cli]") {
  const std::string poses = TempPath("poses_deg.yaml");
  std::ofstream(poses) << "- {position: [0, 0, 1.443376], rpy: [0.5, 0, 0]}\n";
  const auto r = Run("scan mechanisms/uw_hexapod.yaml --kinds lost --max-faults 1 --poses " + poses + " --format json");
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["workspace"]["poses"][0]["rpy"][0].get<double>() == Approx(0.5).epsilon(1e-12));
  const auto text = Run("scan mechanisms/uw_hexapod.yaml --kinds lost --max-faults 1 --poses " + poses);
  CHECK_THAT(text.out, Catch::Contains("Workspace: 1 pose;"));
}

TEST_CASE("analyze: no task means every nominal DOF, and case 1 says what T is", "[report-cli]") {
  const auto r = Run("analyze mechanisms/redundant_octopod.yaml --scenario three-lost");
  CHECK_THAT(r.out, Catch::Contains("Task (none given: every nominal DOF is required): DOF 5 of 6, NOT available"));
  CHECK_THAT(r.out, Catch::Contains("(case 1: the actuators move freely; T spans every actuator rate"));
}

TEST_CASE("analyze: unactuated and lost motions as screw axes, checked on the strut lines", "[report-cli]") {
  // UW hexapod, strut 4 lost: the five struts left leave one twist free.
  const auto text = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4:lost");
  CHECK_THAT(text.out, Catch::Contains("  unactuated: turn about ["));
  const json a = json::parse(Run("analyze mechanisms/uw_hexapod.yaml --fail strut4:lost --format json").out);
  REQUIRE(a["unactuated_screws"].size() == 1);
  const json& s = a["unactuated_screws"][0];
  const Eigen::Vector3d u = Vec(s["direction"]), p = Vec(s["point"]);
  const double h = s["pitch"].get<double>();
  // The twist of that screw at the payload origin O, in file units.
  const Eigen::Vector3d O(0, 0, 1.443376);
  Eigen::Matrix<double, 6, 1> V;
  V << u, u.cross(O - p) + h * u;
  const json& Mrows = a["hexapod"]["inverse_jacobian"];  // rows of the still-actuated struts
  REQUIRE(Mrows.size() == 5);
  for (const json& row : Mrows) {
    Eigen::Matrix<double, 6, 1> m;
    for (int k = 0; k < 6; ++k) m[k] = row[static_cast<size_t>(k)].get<double>();
    CHECK(std::abs(m.dot(V)) < 1e-8 * m.norm());
  }
  // The lost motion of strut 4 lost is that same twist: what the nominal platform could do and this one
  // can with its actuators locked, but no longer drives.
  REQUIRE(a["lost_screws"].size() == 1);
  CHECK((Vec(a["lost_screws"][0]["direction"]) - u).norm() < 1e-9);
  // Strut 4's top stuck: two lost twists, the basis named as such.
  const auto stuck = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top");
  CHECK_THAT(stuck.out, Catch::Contains("a basis: every combination is lost too"));
}
