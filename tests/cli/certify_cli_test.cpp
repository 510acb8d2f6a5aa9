// `ocmb certify` run as a user would (docs/certify.md): the JSON
// report's schema and fractions, every witness re-checked by `ocmb analyze`
// on a copy of the file moved to the witness's pose (another path through the
// loader), the picture, the exit codes, and every bad command line.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "svg_util.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::Slurp;
using ocmb::test::TempPath;

namespace {

const char* const kUw = "mechanisms/uw_hexapod.yaml";
const char* const kActuators = " --kinds stuck --only '*-actuator'";

// Every digit: the witness pose exactly as the report gives it.
std::string Exact(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

json Certify(const std::string& args) {
  const auto r = Run("certify " + args + " --format json");
  INFO(args << "\n" << r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

}  // namespace

TEST_CASE("certify JSON: schema, offsets in file units, fractions of the whole box", "[certify_cli]") {
  const json r = Certify(std::string(kUw) + " --box x=-0.01:0.01,rz=-0.1:0.1 --max-faults 2 --threads 2" + kActuators);
  CHECK(r["format"] == "ocmb-certify");
  CHECK(r["version"] == 1);
  CHECK(r["max_faults"] == 2);
  CHECK(r["units"]["angle"] == "deg");
  CHECK(r["box"]["x"] == json::array({-0.01, 0.01}));
  CHECK(r["box"]["rz"] == json::array({-0.1, 0.1}));  // degrees, as the file writes angles
  CHECK(r["box"].size() == 2);
  CHECK(r["universe"].size() == 6);
  CHECK(r["fault_sets"] == 22);
  const double sum = r["fractions"]["certified"].get<double>() + r["fractions"]["failing"].get<double>() +
                     r["fractions"]["undecided"].get<double>();
  CHECK(sum == Approx(1).epsilon(1e-9));
  // The boxes tile the box: their areas, relative to it, sum to 1; each status one of three.
  double area = 0;
  for (const auto& b : r["boxes"]) {
    const std::string s = b["status"];
    CHECK((s == "certified" || s == "failing" || s == "undecided"));
    area += (b["bounds"]["x"][1].get<double>() - b["bounds"]["x"][0].get<double>()) / 0.02 *
            (b["bounds"]["rz"][1].get<double>() - b["bounds"]["rz"][0].get<double>()) / 0.2;
    CHECK(b["bounds"]["x"][0].get<double>() >= -0.01);
    CHECK(b["bounds"]["rz"][1].get<double>() <= 0.1);
  }
  CHECK(area == Approx(1).epsilon(1e-9));
  CHECK(r["seconds"].get<double>() >= 0);
  CHECK(r.contains("undecided_causes"));
  CHECK(r.contains("witnesses"));
}

TEST_CASE("certify witnesses fail when `ocmb analyze` checks them at their poses", "[certify_cli]") {
  // Four stuck actuators fail at home (the order is 3 there); the strokes end inside the second box.
  json witnesses = json::array();
  for (const char* box : {" --box x=-0.01:0.01,z=-0.01:0.01 --max-faults 4", " --box x=-0.05:0.05,y=-0.05:0.05"}) {
    const json r = Certify(std::string(kUw) + box + " --resolution 0.25" + kActuators);
    REQUIRE(r["witnesses"].size() > 0);
    for (const auto& w : r["witnesses"]) witnesses.push_back(w);
  }
  int checked = 0;
  for (const auto& w : witnesses) {
    const auto& p = w["pose"];
    const std::string pose = "pose: {position: [" + Exact(p["position"][0].get<double>()) + ", " +
                             Exact(p["position"][1].get<double>()) + ", " +
                             Exact(p["position"][2].get<double>()) + "], rpy: [" +
                             Exact(p["rpy"][0].get<double>()) + ", " +
                             Exact(p["rpy"][1].get<double>()) + ", " +
                             Exact(p["rpy"][2].get<double>()) + "]}";
    // The file's pose moved to the witness's; home kept where the strokes are measured from.
    std::string text = Slurp(std::string(ocmb::test::kSourceDir) + "/" + kUw);
    const std::string stroke = "  stroke: 0.025\n", at = "pose: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}";
    REQUIRE(text.find(stroke) != std::string::npos);
    text.replace(text.find(stroke), stroke.size(), stroke + "  home: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}\n");
    REQUIRE(text.find(at) != std::string::npos);
    text.replace(text.find(at), at.size(), pose);
    const std::string file = TempPath("certify_witness.yaml");
    std::ofstream(file) << text;
    std::string faults;
    for (const auto& f : w["faults"]) faults += (faults.empty() ? "" : ",") + f.get<std::string>();
    const auto a = Run("analyze '" + file + "' --method dense --format json" +
                       (faults.empty() ? std::string() : " --fail " + faults));
    INFO(pose << " " << faults << "\n" << a.err);
    REQUIRE(a.code == 0);
    CHECK(json::parse(a.out)["verdict"]["status"] != "tolerated");
    ++checked;
  }
  CHECK(checked >= 5);
}

TEST_CASE("certify --plot: the slice by status, the pose marked, axes in file units", "[certify_cli]") {
  const std::string svg = ocmb::test::Svg(std::string("certify ") + kUw + " --box x=-0.04:0.04,y=-0.04:0.04" +
                                              kActuators + " --max-faults 2 --resolution 0.05 -o /dev/null --plot",
                                          "certify.svg");
  CHECK(svg.find("class=\"box certified\"") != std::string::npos);
  CHECK(svg.find("class=\"box failing\"") != std::string::npos);  // past the strokes
  CHECK(svg.find("class=\"pose\"") != std::string::npos);
  CHECK(svg.find("x [in]") != std::string::npos);
  CHECK(svg.find("y [in]") != std::string::npos);
}

TEST_CASE("certify exit codes: --require-certified, text report", "[certify_cli]") {
  const auto inside = Run(std::string("certify ") + kUw + " --box x=-0.005:0.005" + kActuators +
                          " --max-faults 2 --require-certified");
  CHECK(inside.code == 0);
  CHECK(inside.out.find("certified") != std::string::npos);
  const auto past = Run(std::string("certify ") + kUw + " --box x=-0.05:0.05" + kActuators +
                        " --max-faults 2 --require-certified");
  CHECK(past.code == 1);
  CHECK(past.out.find("Witnesses") != std::string::npos);
}

TEST_CASE("certify bad command lines: exit 2 with what, why and how to fix", "[certify_cli]") {
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {std::string(kUw) + " --box x=0.01", "write AXIS=LO:HI"},
      {std::string(kUw) + " --box w=-1:1", "unknown axis 'w'"},
      {std::string(kUw) + " --box x=1:-1", "LO < HI"},
      {std::string(kUw) + " --box x=a:1", "must be numbers"},
      {std::string(kUw) + " --box x=-1:1,x=-2:2", "given twice"},
      {std::string(kUw) + " --box x=-1:1 --resolution 0", "--resolution"},
      {std::string(kUw) + " --box x=-1:1 --time-limit -1", "--time-limit"},
      {std::string(kUw) + " --box x=-1:1 --only nothing", "universe is empty"},
      {std::string(kUw) + " --box x=-1:1 --plot /tmp/x.svg", "two axes"},
      {std::string(kUw) + " --box x=-1:1,y=-1:1 --plot /tmp/x.svg --axes x,z", "not an axis of the box"},
      {"mechanisms/planar_five_bar.yaml --box x=-1:1", "needs a hexapod file"},
  };
  for (const Case& c : cases) {
    const auto r = Run("certify " + c.args);
    INFO(c.args << "\n" << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(r.err.find("error:") != std::string::npos);
  }
}

TEST_CASE("report --certify-box shows the certified slice and the text report", "[certify_cli]") {
  const std::string html = TempPath("certify_report.html");
  const auto r = Run(std::string("report ") + kUw + kActuators +
                     " --max-faults 2 --map-grid 3 --certify-box x=-0.04:0.04,y=-0.04:0.04 -o '" + html + "'");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const std::string page = Slurp(html);
  CHECK(page.find("<h2>Certified workspace</h2>") != std::string::npos);
  CHECK(page.find("box certified") != std::string::npos);
  CHECK(page.find("box failing") != std::string::npos);
  CHECK(page.find("Certified workspace of UW") != std::string::npos);  // the text report
  const auto none = Run(std::string("report ") + kUw + " -o '" + html + "'");
  REQUIRE(none.code == 0);
  CHECK(Slurp(html).find("<h2>Certified workspace</h2>") == std::string::npos);  // only when asked
  const auto bad = Run("report mechanisms/planar_five_bar.yaml --certify-box x=-1:1 -o '" + html + "'");
  CHECK(bad.code == 2);
  CHECK(bad.err.find("needs a hexapod file") != std::string::npos);
}
