// Runs the ocmb executable on the shipped files, as a user would, and checks the
// paper's figures, formats, options and exit codes (docs/command-line.md).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "cli_util.hpp"

using nlohmann::json;
using ocmb::test::Run;

namespace {
json AnalyzeJson(const std::string& args) {
  const auto r = Run("analyze " + args + " --format json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

json Projector(const json& T) {
  // T Tᵀ from a report's T rows; basis-independent.
  const size_t n = T.size();
  json P = json::array();
  for (size_t i = 0; i < n; ++i) {
    json row = json::array();
    for (size_t j = 0; j < n; ++j) {
      double s = 0;
      for (size_t c = 0; c < T[i].size(); ++c) s += T[i][c].get<double>() * T[j][c].get<double>();
      row.push_back(s);
    }
    P.push_back(row);
  }
  return P;
}

double MaxDifference(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>());
  REQUIRE(a.is_array());
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, MaxDifference(a[i], b[i]));
  return m;
}
}  // namespace

TEST_CASE("uw_hexapod: nominal 6 DOF, strut4-top gives the paper's figures", "[cli]") {
  const json nominal = AnalyzeJson("mechanisms/uw_hexapod.yaml");
  CHECK(nominal["dof"] == 6);
  CHECK(nominal["verdict"]["tolerated"] == true);
  const json r = AnalyzeJson("mechanisms/uw_hexapod.yaml --fail strut4-top");
  CHECK(r["format"] == "ocmb-report");
  CHECK(r["faults"] == json::array({"strut4-top"}));
  CHECK(r["dof"] == 4);
  CHECK(r["redundant_constraints"] == 2);
  CHECK(r["stable"] == true);
  CHECK(r["task"]["available"] == true);
  CHECK(r["verdict"]["tolerated"] == true);
  CHECK(r["hexapod"]["residual_M_Jbar_minus_T"].get<double>() < 1e-9);
  CHECK(r["T"].size() == 6);
  CHECK(r["T"][0].size() == 4);
  // Fig. 2: smaller on both axes than the isotropic nominal ellipse.
  const json s = r["task"]["semi_axes"], s0 = r["task"]["nominal_semi_axes"];
  CHECK(s0[0].get<double>() == Approx(s0[1].get<double>()));
  CHECK(s[0].get<double>() < s0[1].get<double>());
  CHECK(s[1].get<double>() < s[0].get<double>());
}

TEST_CASE("the hexapod shorthand and general chains give the same invariants", "[cli]") {
  for (const char* fault : {"", " --fail strut4-top", " --fail strut2-actuator", " --fail strut1-top.2,strut3-base"}) {
    INFO(fault);
    const json a = AnalyzeJson(std::string("mechanisms/uw_hexapod.yaml") + fault);
    const json b = AnalyzeJson(std::string("tests/data/uw_hexapod_chains.yaml") + fault);
    for (const char* key : {"dof", "redundant_constraints", "stable", "case", "counts"}) CHECK(a[key] == b[key]);
    CHECK(a["verdict"] == b["verdict"]);
    CHECK(MaxDifference(a["task"]["semi_axes"], b["task"]["semi_axes"]) < 1e-6);
    CHECK(MaxDifference(a["velocity_ellipsoid"]["semi_axes"], b["velocity_ellipsoid"]["semi_axes"]) < 1e-6);
    CHECK(MaxDifference(Projector(a["T"]), Projector(b["T"])) < 1e-6);
  }
}

TEST_CASE("YAML and JSON files give the same report", "[cli]") {
  const auto y = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --format json");
  const auto j = Run("analyze tests/data/uw_hexapod.json --fail strut4-top --format json");
  CHECK(y.code == 0);
  CHECK(y.out == j.out);
  const auto t1 = Run("analyze mechanisms/uw_hexapod.yaml --scenario top4-stuck");
  const auto t2 = Run("analyze tests/data/uw_hexapod.json --scenario top4-stuck");
  CHECK(t1.out == t2.out);
}

TEST_CASE("standard input, scenarios, output files and YAML reports", "[cli]") {
  const auto file = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --format json");
  const auto in = Run("analyze - --fail strut4-top --format json < mechanisms/uw_hexapod.yaml");
  CHECK(in.code == 0);
  CHECK(json::parse(in.out)["dof"] == 4);
  const auto json_in = Run("analyze - --fail strut4-top --format json < tests/data/uw_hexapod.json");
  CHECK(json_in.out == in.out);
  const auto scenario = Run("analyze mechanisms/uw_hexapod.yaml --scenario top4-stuck --format json");
  CHECK(scenario.out == file.out);
  const std::string out = ocmb::test::TempPath("report.json");
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --format json -o " + out).code == 0);
  std::ifstream f(out);
  std::stringstream s;
  s << f.rdbuf();
  CHECK(s.str() == file.out);
  const auto yaml = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --format yaml");
  CHECK(yaml.code == 0);
  CHECK_THAT(yaml.out, Catch::Contains("\ndof: 4\n"));
  CHECK_THAT(yaml.out, Catch::Contains("\nredundant_constraints: 2\n"));
}

TEST_CASE("require-tolerated exits 1 on a failing set, 0 on a tolerated one", "[cli]") {
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --require-tolerated").code == 0);
  const auto lost = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4:lost --require-tolerated");
  CHECK(lost.code == 1);
  CHECK_THAT(lost.out, Catch::Contains("NOT TOLERATED"));
  CHECK_THAT(lost.out, Catch::Contains("unstable"));
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --fail strut4:lost").code == 0);  // ran
}

TEST_CASE("a near-singular fault set is INDETERMINATE, and --require-tolerated exits 1", "[cli]") {
  // The file's six decimals hide the exact geometry's singularity: a task semi-axis of 7e-8 rad/in.
  const auto r = Run("analyze mechanisms/uw_hexapod.yaml --fail strut1-base,strut3-top --require-tolerated");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("Verdict: INDETERMINATE (ill-conditioned)"));
  const json j = AnalyzeJson("mechanisms/uw_hexapod.yaml --fail strut1-base,strut3-top");
  CHECK(j["verdict"]["status"] == "indeterminate");
  CHECK(j["verdict"]["tolerated"] == false);
  CHECK(j["task"]["semi_axes_physical"][1].get<double>() < 1e-7);
}

TEST_CASE("capacity in the reports: the mirror platform with strut 3 lost", "[cli]") {
  const auto text = Run("analyze mechanisms/mirror_octopod.yaml --scenario strut3-lost");
  CHECK(text.code == 0);
  CHECK_THAT(text.out, Catch::Contains("Verdict: TOLERATED\n"));
  CHECK_THAT(text.out, Catch::Contains("holds the load with 35.8 % of the force limits (strut5-actuator at its max); "
                                       "nominal 20 %"));
  CHECK_THAT(text.out, Catch::Contains("Capacity after faults"));
  const json j = AnalyzeJson("mechanisms/mirror_octopod.yaml --scenario strut3-lost");
  const json& c = j["capacity"];
  CHECK(j["units"]["force"] == "N");
  CHECK(c["actuators"].size() == 8);
  CHECK(c["actuator_forces"][2].is_null());  // strut 3 is gone
  CHECK(c["load_holds"] == true);
  CHECK(c["rates_reached"] == true);
  CHECK(c["limiting"] == json::array({"strut5-actuator (max)"}));
  for (const char* key : {"nominal_actuator_forces", "load_utilization", "nominal_load_utilization",
                          "worst_load_vertex", "rate_utilization", "nominal_rate_utilization", "worst_rate_vertex"})
    CHECK(c.contains(key));
  const auto yaml = Run("analyze mechanisms/mirror_octopod.yaml --scenario strut3-lost --format yaml");
  CHECK_THAT(yaml.out, Catch::Contains("load_holds: true"));
  // A double failure whose remaining six struts are singular: the weight pushes along the free motion.
  const auto lost = Run("analyze mechanisms/mirror_octopod.yaml --scenario strut3-strut7-lost --require-tolerated");
  CHECK(lost.code == 1);
  CHECK_THAT(lost.out, Catch::Contains("the load is not held: it pushes along the unactuated motion"));
}

TEST_CASE("the shipped mechanisms analyse, with their scenarios", "[cli]") {
  const json octo = AnalyzeJson("mechanisms/redundant_octopod.yaml --scenario s3-lost");
  CHECK(octo["dof"] == 6);
  CHECK(octo["verdict"]["tolerated"] == true);
  CHECK(AnalyzeJson("mechanisms/redundant_octopod.yaml --scenario three-lost")["stable"] == false);
  const json grasp = AnalyzeJson("mechanisms/three_finger_grasp.yaml");
  CHECK(grasp["internal_force"]["redundant_dimension"] == 3);
  const json five = AnalyzeJson("mechanisms/planar_five_bar.yaml");
  CHECK(five["dof"] == 2);
  CHECK(five["internal_force"]["dependent_dimension"] == 3);  // out-of-plane constraints
  CHECK(AnalyzeJson("mechanisms/planar_five_bar.yaml --scenario c-stuck")["verdict"]["tolerated"] == false);
  const json general = AnalyzeJson("mechanisms/general_6_6_hexapod.yaml --scenario leg2-top-stuck");
  CHECK(general["hexapod"]["residual_M_Jbar_minus_T"].get<double>() < 1e-9);
}

TEST_CASE("the rank tolerance option reaches the analysis", "[cli]") {
  CHECK(AnalyzeJson("mechanisms/uw_hexapod.yaml --rank-tol 1e-6")["rank_tol"] == 1e-6);
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --rank-tol 2").code == 2);
}

TEST_CASE("dense and fast methods give the same verdicts and figures", "[cli]") {
  for (const char* f : {"", " --fail strut4-top", " --fail strut4:lost", " --scenario two-actuators-stuck"}) {
    INFO(f);
    const json a = AnalyzeJson(std::string("mechanisms/uw_hexapod.yaml --method dense") + f);
    const json b = AnalyzeJson(std::string("mechanisms/uw_hexapod.yaml --method fast") + f);
    CHECK(a["method"] == "dense");
    CHECK(b["method"] == "fast");
    for (const char* key : {"dof", "redundant_constraints", "stable", "verdict", "counts", "internal_force"})
      if (std::string(key) != "internal_force") CHECK(a[key] == b[key]);
    CHECK(a["internal_force"]["redundant_dimension"] == b["internal_force"]["redundant_dimension"]);
    CHECK(MaxDifference(a["T_projector"], b["T_projector"]) < 1e-9);
    CHECK(MaxDifference(a["task"]["semi_axes"], b["task"]["semi_axes"]) < 1e-9);
  }
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --method sparse").code == 2);
}

TEST_CASE("help, version and usage errors", "[cli]") {
  CHECK(Run("--help").code == 0);
  const auto help = Run("analyze --help");
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("--require-tolerated"));
  const auto version = Run("--version");
  CHECK(version.code == 0);
  CHECK_THAT(version.out, Catch::Contains("ocmb 0."));
  CHECK(Run("").code == 2);
  CHECK(Run("frobnicate").code == 2);
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --format pdf").code == 2);
  CHECK(Run("validate mechanisms/uw_hexapod.yaml mechanisms/planar_five_bar.yaml").code == 0);
  // validate knows the capacity keys (docs/capacity.md).
  const auto mirror = Run("validate mechanisms/mirror_octopod.yaml");
  CHECK(mirror.code == 0);
  CHECK_THAT(mirror.out, Catch::Contains("; limits on 8 of 8 actuators; load 50 kg; rates for rx ry"));
}

TEST_CASE("bad faults on the command line list the valid names", "[cli]") {
  const auto r = Run("analyze mechanisms/uw_hexapod.yaml --fail strut9-top");
  CHECK(r.code == 2);
  CHECK(r.err == "command line: error: --fail strut9-top: fault 'strut9-top': no chain 'strut9'; valid chains: "
                 "strut1, strut2, strut3, strut4, strut5, strut6\n");
  const auto joint = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-tap");
  CHECK_THAT(joint.err, Catch::Contains("valid joints: strut4-top,"));
  const auto s = Run("analyze mechanisms/uw_hexapod.yaml --scenario top4");
  CHECK(s.code == 2);
  CHECK_THAT(s.err, Catch::Contains("no scenario 'top4'; valid scenarios: top4-stuck"));
  const auto c = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4:lost --fail strut4-top");
  CHECK(c.code == 2);
  CHECK_THAT(c.err, Catch::Contains("contradict each other"));
  CHECK(Run("analyze mechanisms/nonexistent.yaml").code == 2);
}

TEST_CASE("an unknown option names the nearest option of its command", "[cli]") {
  const auto r = Run("analyze mechanisms/uw_hexapod.yaml --faults strut4-top");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err ==
        "command line: error: 'ocmb analyze' has no option '--faults'; did you mean '--fail'? valid options: "
        "--fail, --format, --payload, --task, --output, --rank-tol, --method, --model, --ground, --actuated, -o, "
        "--scenario, …\n"
        "       run 'ocmb --help' or 'ocmb COMMAND --help'\n");
  const auto scan = Run("scan mechanisms/uw_hexapod.yaml --max-fault=2");
  CHECK(scan.code == 2);
  CHECK_THAT(scan.err, Catch::StartsWith("command line: error: 'ocmb scan' has no option '--max-fault'; did you "
                                         "mean '--max-faults'?"));
  // Nothing close: the valid options, nearest first, without a guess.
  const auto far = Run("diff a.json b.json --zzzzzzzzzz");
  CHECK(far.code == 2);
  CHECK_THAT(far.err, Catch::StartsWith("command line: error: 'ocmb diff' has no option '--zzzzzzzzzz'; valid "
                                        "options: "));
  // An extra word that is not an option keeps CLI11's message.
  CHECK_THAT(Run("analyze mechanisms/uw_hexapod.yaml extra").err,
             Catch::StartsWith("command line: error: The following argument was not expected: extra"));
}

TEST_CASE("a directory given as a file is refused with exit 2", "[cli]") {
  const std::string message = "mechanisms: error: 'mechanisms' is a directory; give a file\n";
  for (const char* command : {"analyze mechanisms", "validate mechanisms", "plot mechanisms", "track mechanisms",
                              "scan mechanisms", "scan mechanisms/uw_hexapod.yaml --poses mechanisms",
                              "diff mechanisms tests/golden/uw_hexapod.nominal.json",
                              "diff tests/golden/uw_hexapod.nominal.json mechanisms", "merge mechanisms"}) {
    INFO(command);
    const auto r = Run(command);
    CHECK(r.code == 2);
    CHECK(r.err == message);
  }
}

TEST_CASE("plausibility warnings go to stderr and leave the exit code", "[cli]") {
  // A pose in degrees in a file that says (or defaults to) radians.
  std::string text = ocmb::test::Slurp(std::string(ocmb::test::kSourceDir) + "/mechanisms/uw_hexapod.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("angle: deg", "angle: rad");
  replace("pose: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}", "pose: {position: [0, 0, 1.443376], rpy: [0, 10, -3]}");
  const std::string path = ocmb::test::TempPath("degrees_in_rad.yaml");
  std::ofstream(path) << text;
  const size_t line_start = text.rfind('\n', text.find("rpy: [0, 10, -3]")) + 1;
  const size_t column = text.find("10, -3]") - line_start + 1;
  int line = 1;
  for (size_t i = 0; i < line_start; ++i) line += text[i] == '\n';
  const auto r = Run("analyze " + path + " --format json");
  CHECK(r.code == 0);
  CHECK(r.err == path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": warning: pose.rpy[1] is 10 rad, more than a full turn; probably degrees: set "
                     "units.angle: deg\n");
  CHECK(Run("validate mechanisms/uw_hexapod.yaml").err.empty());  // 0 deg is no warning

  // A spiral too large for the strokes: every case beyond 100 % is named.
  const auto track = Run("track mechanisms/uw_hexapod.yaml --fail strut4-top --spiral amplitude=0.01");
  CHECK(track.code == 0);
  CHECK(track.err ==
        "track: warning: the corrected case uses 143 % of a strut's stroke, beyond its limit\n"
        "  a smaller spiral stays within it, e.g. --spiral amplitude=0.007 (this one: 0.01; the default keeps "
        "every strut within half its stroke)\n");
  CHECK(Run("track mechanisms/uw_hexapod.yaml --fail strut4-top").err.empty());

  // A controller exported for an unstable fault set.
  const std::string controller = ocmb::test::TempPath("unstable_controller.json");
  const auto unstable = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4:lost --export-controller " + controller);
  CHECK(unstable.code == 0);
  CHECK(unstable.err ==
        "analyze: warning: the fault set is unstable (the payload moves with every actuator locked): the exported "
        "maps command the actuated motion only and cannot hold or steer the unactuated one (see "
        "unactuated_task_motion in the report)\n");
  CHECK(Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --export-controller " + controller).err.empty());
}
