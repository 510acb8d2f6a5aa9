// `ocmb scan --plot` (io::WriteScanSvg): the worst-ratio panel shows the
// tolerated sets only, and the title says what was scanned.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "ocmb/faults/scan.hpp"
#include "ocmb/io/load/load.hpp"
#include "ocmb/io/pictures/scan_svg.hpp"
#include "test_paths.hpp"

using namespace ocmb;

namespace {

const Mechanism& UwHexapod() {
  static const io::LoadedMechanism loaded =
      io::LoadMechanismFile(std::string(test::kSourceDir) + "/mechanisms/uw_hexapod.yaml");
  return loaded.mechanism;
}

// The scans of the goldens uw_hexapod.actuator-scan (stuck actuators, K = 5) and uw_hexapod.scan (every kind, K = 1).
ScanOptions ActuatorScan() {
  ScanOptions o;
  o.stuck = true;
  o.torque = o.lost = false;
  o.only = {"*-actuator"};
  o.max_faults = 5;
  return o;
}
ScanOptions SingleFaults() {
  ScanOptions o;
  o.max_faults = 1;
  return o;
}

std::string Svg(const ScanOptions& o) {
  std::ostringstream out;
  io::WriteScanSvg(Scan(UwHexapod(), o), o, out);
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
  const std::string svg = Svg(ActuatorScan());
  CHECK(Has(svg, ">UW mutually orthogonal hexapod (representative dimensions)<"));
  CHECK(Has(svg, ">fault-tolerance order 3; fault kinds stuck (joint), only *-actuator; every set of 1 to K = 5 "
                 "faults<"));
  CHECK(Has(Svg(SingleFaults()), "fault kinds stuck, torque, lost (joint); every set of 1 to K = 1 faults"));
}

TEST_CASE("scan chart: the worst ratio of the tolerated sets, not a failing set's 0", "[scan_svg]") {
  // Checked against the scan's rows in scan_cli_test: k = 4 has 12 tolerated
  // sets, the worst at 0.2887; k = 5 none, and failing sets (ratio 0) at k = 4 and 5.
  const FaultScan s = Scan(UwHexapod(), ActuatorScan());
  REQUIRE(s.by_size[3].worst_tolerated.value == Approx(0.288675).epsilon(1e-5));
  REQUIRE(s.by_size[3].worst.value == 0);
  REQUIRE_FALSE(s.by_size[4].worst_tolerated.found());
  const std::string now = SecondPanel(Svg(ActuatorScan()));
  CHECK(Has(now, "worst task velocity ratio, tolerated sets (over 1: faster)"));
  CHECK(Has(now, ">0.29<"));
  CHECK(Has(now, ">n/a<"));
  CHECK(Count(now, ">0.00<") == 1);  // the axis' 0 only: no failing set's 0
}
