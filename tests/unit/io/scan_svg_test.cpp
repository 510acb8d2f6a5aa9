// `ocmb scan --plot` (io::WriteScanSvg): the worst-ratio panel shows the
// tolerated sets only, when the report carries their worst ratio, and the
// title says what was scanned.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "ocmb/io/report/scan_report.hpp"
#include "test_paths.hpp"

using nlohmann::ordered_json;

namespace {

ordered_json Golden(const std::string& name) {
  std::ifstream in(std::string(ocmb::test::kSourceDir) + "/tests/golden/" + name + ".json");
  return ordered_json::parse(in);
}

std::string Svg(const ordered_json& report) {
  std::ostringstream out;
  ocmb::io::WriteScanSvg(report, out);
  return out.str();
}

bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The bar labels of the second (worst-ratio) panel, which starts at x = 520.
std::string SecondPanel(const std::string& svg) { return svg.substr(svg.find("worst task velocity ratio")); }

}  // namespace

TEST_CASE("scan chart: the title says the kinds, the globs and K", "[scan_svg]") {
  const std::string svg = Svg(Golden("uw_hexapod.actuator-scan"));
  CHECK(Has(svg, ">UW mutually orthogonal hexapod (representative dimensions)<"));
  CHECK(Has(svg, ">fault-tolerance order 3; fault kinds stuck (joint), only *-actuator; every set of 1 to K = 5 "
                 "faults<"));
  CHECK(Has(Svg(Golden("uw_hexapod.scan")), "fault kinds stuck, torque, lost (joint); every set of 1 to K = 1 "
                                             "faults"));
}

TEST_CASE("scan chart: the worst ratio of the tolerated sets, not a failing set's 0", "[scan_svg]") {
  ordered_json report = Golden("uw_hexapod.actuator-scan");
  // Without the key (reports of older ocmb): every set, and said so; k = 4 shows a failing set's 0.
  ordered_json older = report;
  for (auto& z : older["by_size"]) z.erase("worst_tolerated_manipulability_ratio");
  const std::string old = SecondPanel(Svg(older));
  CHECK(Has(old, "worst task velocity ratio (all sets)"));
  CHECK(Count(old, ">0.00<") == 3);  // the axis' 0 and the bars of k = 4 and 5
  // With it (checked against the scan's rows in scan_cli_test): k = 4 has 12
  // tolerated sets, the worst at 0.2887; k = 5 none.
  REQUIRE(report["by_size"][3]["worst_tolerated_manipulability_ratio"].get<double>() == Approx(0.288675).epsilon(1e-5));
  REQUIRE(report["by_size"][4]["worst_tolerated_manipulability_ratio"].is_null());
  const std::string now = SecondPanel(Svg(report));
  CHECK(Has(now, "worst task velocity ratio, tolerated sets (over 1: faster)"));
  CHECK(Has(now, ">0.29<"));
  CHECK(Has(now, ">n/a<"));
  CHECK(Count(now, ">0.00<") == 1);  // the axis' 0 only
}
