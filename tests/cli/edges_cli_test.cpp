// At the edges a safety tool must not mislead (docs/conventions.md):
// a load the structure holds, a rounded slide, an unstable set, a design that
// fails with no fault, a map cell that fails, diffs of words, and the messages
// for input that is wrong. Each case on a user's kind of mechanism:
// tests/data/flight_simulator.yaml (a 6-6 platform with a 2 t cabin, its
// coordinates to six decimals) and a 3-RRR typed to six and to fifteen decimals.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <string>

#include "cli_util.hpp"
#include "svg_util.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::Slurp;
using ocmb::test::TempPath;
using ocmb::test::Variant;

namespace {

const std::string kSimulator = "tests/data/flight_simulator.yaml";

json Json(const std::string& args) {
  const auto r = Run(args);
  INFO(args << "\n" << r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

Eigen::MatrixXd Matrix(const json& rows) {
  Eigen::MatrixXd M(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) M(i, j) = rows[i][j].get<double>();
  return M;
}

}  // namespace

TEST_CASE("a load the structure holds costs no actuator force, limits nothing and is unbounded in the wrench slice",
          "[edges]") {
  const json r = Json("analyze " + kSimulator + " --fail leg1-top,leg2-top --format json");
  // Independently of the capacity code: the weight's part that reaches the
  // actuators, Jbaŕᵀ w, is rounding of the six-digit coordinates (file units,
  // a pure force: only Jbar's translation rows meet it).
  const Eigen::MatrixXd Jbar = Matrix(r["Jbar"]);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  w[5] = 2000 * 9.80665;
  REQUIRE(Jbar.rows() == 6);
  const double reached = (Jbar.bottomRows(3).transpose() * w.tail(3)).norm();
  CHECK(reached < 1e-6 * Jbar.bottomRows(3).norm() * w.norm());
  CHECK(reached > 0);  // not exactly zero: the coordinates are rounded
  const json& c = r["capacity"];
  CHECK(c["load_utilization"] == 0.0);
  CHECK(c["limiting"].empty());
  for (const json& tau : c["actuator_forces"]) CHECK((tau.is_null() || tau == 0.0));
  const auto text = Run("analyze " + kSimulator + " --fail leg1-top,leg2-top");
  CHECK_THAT(text.out, Catch::Contains("load utilization: 0 %"));
  CHECK_THAT(text.out, !Catch::Contains("at their limit there:"));
  // The wrench slice through rz and z: z is held, drawn unbounded, not on a ×10¹⁸ axis.
  const std::string svg = TempPath("held_slice.svg");
  const auto plot = Run("plot " + kSimulator + " --capacity wrench --coords rz,z --fail leg1-top,leg2-top -o '" + svg + "'");
  INFO(plot.err);
  REQUIRE(plot.code == 0);
  const std::string picture = Slurp(svg);
  CHECK_THAT(picture, Catch::Contains("unbounded where the structure holds it"));
  CHECK_THAT(picture, !Catch::Contains("10¹⁸"));
  CHECK_THAT(picture, !Catch::Contains("10¹⁷"));
}

TEST_CASE("a turn that input rounding cannot tell from a slide reads as the slide", "[edges]") {
  for (const char* fault : {"leg2-elbow", "leg3-elbow"}) {
    INFO(fault);
    const auto six = Run(std::string("analyze tests/data/three_rrr_six_decimals.yaml --fail ") + fault);
    const auto fifteen = Run(std::string("analyze tests/data/three_rrr_fifteen_decimals.yaml --fail ") + fault);
    REQUIRE(six.code == 0);
    REQUIRE(fifteen.code == 0);
    const auto lost = [](const std::string& out) { return out.substr(out.find("  lost: "), out.find('\n', out.find("  lost: ")) - out.find("  lost: ")); };
    CHECK_THAT(fifteen.out, Catch::Contains("lost: slide along [0.866, "));
    CHECK(lost(six.out) == lost(fifteen.out));
    CHECK_THAT(six.out, !Catch::Contains("turn about"));
  }
}

TEST_CASE("an unstable set has no task manipulability, and the words say why", "[edges]") {
  const std::string file = Variant(kSimulator, "required: [rx, ry, rz, x, y, z], rates: [10, 10, 10, 0.2, 0.2, 0.2]",
                                   "required: [rx, ry, z]", "simulator_three_rows.yaml");
  const json r = Json("analyze '" + file + "' --fail leg1:lost --format json");
  REQUIRE(r["stable"] == false);
  CHECK(r["task"]["manipulability_ratio"] == 0.0);
  CHECK(r["verdict"]["status"] == "not_tolerated");
  const auto text = Run("analyze '" + file + "' --fail leg1:lost");
  CHECK_THAT(text.out, Catch::Contains("manipulability: 0 x nominal (unstable: the payload moves with the actuators locked"));
  // The scan's row of that set says the same.
  const auto rows = Run("scan '" + file + "' --kinds lost --max-faults 1 --rows");
  REQUIRE(rows.code == 0);
  const size_t line = rows.out.find(",leg1:lost,");
  REQUIRE(line != std::string::npos);
  const std::string row = rows.out.substr(line, rows.out.find('\n', line) - line);
  // index,k,faults,skipped,stable,dof,redundant_constraints,task_rank,manipulability_ratio,…
  CHECK_THAT(row, Catch::StartsWith(",leg1:lost,0,0,5,0,3,0,"));  // not skipped, unstable, DOF 5, rank 3, ratio 0
}

TEST_CASE("a design that fails with no fault has the empty set as its one minimal failing set", "[edges]") {
  // The simulator's rates need 108 % of the velocity limits without any fault.
  const json nominal = Json("analyze " + kSimulator + " --format json");
  REQUIRE(nominal["verdict"]["status"] == "not_tolerated");
  const json s = Json("scan " + kSimulator + " --kinds lost --max-faults 2 --format json");
  CHECK(s["fault_tolerance_order"].is_null());
  CHECK(s["minimal_failing_sets"] == json::parse("[[]]"));
  const auto text = Run("scan " + kSimulator + " --kinds lost --max-faults 2");
  CHECK_THAT(text.out, Catch::Contains("Minimal failing sets (not tolerated or indeterminate): 1\n  {} (no fault: the nominal"));
}

TEST_CASE("a map cell that is not tolerated is drawn failing whatever the figure, and K = 0 maps the nominal",
          "[edges]") {
  const std::string args = "map " + kSimulator + " --axes x,z --grid 3 --kinds stuck --only '*-actuator' --max-faults 1";
  // One stuck actuator of six loses a task row: auto maps the order.
  CHECK(Json(args + " --format json")["figure"] == "fault_tolerance_order");
  const json m = Json(args + " --figure load --format json");
  CHECK(m["figure"] == "worst_load_utilization");
  int failing = 0;
  for (const json& c : m["cells"]) {
    if (!c["within_stroke"].get<bool>()) continue;
    // Tolerated means the order reached K (the nominal included).
    CHECK(c["tolerated"] == (!c["fault_tolerance_order"].is_null() && c["fault_tolerance_order"] == 1));
    failing += !c["tolerated"].get<bool>();
  }
  REQUIRE(failing > 0);  // the rates fail at home
  const std::string svg = TempPath("failing_cells.svg");
  REQUIRE(Run(args + " --figure load -o '" + svg + "'").code == 0);
  const std::string picture = Slurp(svg);
  for (const json& c : m["cells"]) {
    if (!c["within_stroke"].get<bool>() || c["tolerated"].get<bool>()) continue;
    const std::string where = "data-row=\"" + std::to_string(c["row"].get<int>()) + "\" data-column=\"" +
                              std::to_string(c["column"].get<int>()) + "\" fill=\"#7f0f1e\"";
    CHECK_THAT(picture, Catch::Contains(where));
  }
  const json nominal = Json("map " + kSimulator + " --axes x,z --grid 3 --max-faults 0 --format json");
  for (const json& c : nominal["cells"])
    if (c["within_stroke"].get<bool>()) CHECK(c["tolerated"] == false);  // the rates fail with no fault
  const auto refused = Run("map mechanisms/uw_hexapod.yaml --figure load");
  CHECK(refused.code == 2);
  CHECK_THAT(refused.err, Catch::Contains("--figure load needs limits and a load"));
}

TEST_CASE("diff compares the verdict's codes and numbers, not its sentences, and limiting actuators tied",
          "[edges]") {
  json a = Json("analyze mechanisms/mirror_octopod.yaml --scenario strut3-lost --format json");
  REQUIRE(a["verdict"]["codes"].is_array());
  REQUIRE(!a["verdict"]["codes"].empty());
  json b = a;
  // Rounding that moves a printed percentage and a tie broken the other way.
  for (json& reason : b["verdict"]["reasons"]) reason = reason.get<std::string>() + " (reworded)";
  b["capacity"]["load_utilization"] = a["capacity"]["load_utilization"].get<double>() * (1 + 1e-4);
  b["capacity"]["limiting"] = json::array({"strut9-actuator (max)"});
  const std::string pa = TempPath("diff_a.json"), pb = TempPath("diff_b.json");
  std::ofstream(pa) << a.dump(2);
  std::ofstream(pb) << b.dump(2);
  const auto same = Run("diff '" + pa + "' '" + pb + "' --rtol 1e-3");
  INFO(same.out << same.err);
  CHECK(same.code == 0);
  // A utilization past the tolerance does show, and so does its limiting actuator.
  b["capacity"]["load_utilization"] = a["capacity"]["load_utilization"].get<double>() * 1.1;
  std::ofstream(pb) << b.dump(2);
  const auto moved = Run("diff '" + pa + "' '" + pb + "' --rtol 1e-3");
  CHECK(moved.code == 1);
  CHECK_THAT(moved.out, Catch::Contains("capacity.limiting"));
  // A different code is a difference whatever the words.
  b = a;
  b["verdict"]["codes"][0] = "unstable";
  std::ofstream(pb) << b.dump(2);
  const auto code = Run("diff '" + pa + "' '" + pb + "' --rtol 1e-3");
  CHECK(code.code == 1);
  CHECK_THAT(code.out, Catch::Contains("verdict.codes"));
}

TEST_CASE("messages: a misspelt command is named with the nearest one, an empty --fail is refused", "[edges]") {
  const auto analyse = Run("analyse mechanisms/uw_hexapod.yaml");
  CHECK(analyse.code == 2);
  CHECK_THAT(analyse.err, Catch::Contains("'ocmb' has no command 'analyse'; did you mean 'analyze'?"));
  const auto empty = Run("analyze mechanisms/uw_hexapod.yaml --fail ''");
  CHECK(empty.code == 2);
  CHECK_THAT(empty.err, Catch::Contains("--fail '': names no fault"));
}

TEST_CASE("physically absurd input loads with a warning that gives the number and why", "[edges]") {
  const std::string file = Variant("uw_hexapod.yaml", "stroke: 0.025", "stroke: 35", "long_stroke.yaml");
  const auto r = Run("validate '" + file + "'");
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("warning: strut 'strut1' has a stroke of 35 in on a strut"));
  const std::string far = Variant(kSimulator, "position: [0, 0, 1.5]", "position: [0, 0, 1500]", "far_pose.yaml");
  const auto p = Run("validate '" + far + "'");
  CHECK_THAT(p.err, Catch::Contains("warning: the pose is 1500 m from the base's centre, over 100 × the base's size (1.2 m)"));
}

TEST_CASE("reliability of a design that fails with no fault: p = 1, the empty set, nothing to improve first",
          "[edges]") {
  const std::string file = TempPath("simulator_reliability.yaml");
  std::ofstream(file) << Slurp(std::string(ocmb::test::kSourceDir) + "/" + kSimulator)
                      << "reliability:\n  mission_time: 1000\n  rates:\n    actuator: {torque: 1.0e-6}\n"
                         "    chain: {lost: 1.0e-7}\n";
  const json r = Json("reliability '" + file + "' --max-faults all --format json");
  CHECK(r["exact"] == true);
  CHECK(r["p_mission_lost"]["lower"].get<double>() == Approx(1).epsilon(1e-12));
  REQUIRE(r["minimal_failing_sets"].size() == 1);
  CHECK(r["minimal_failing_sets"][0]["faults"].empty());
  for (const json& i : r["importance"]) CHECK(std::abs(i["birnbaum"].get<double>()) < 1e-12);
  const auto text = Run("reliability '" + file + "' --max-faults all");
  CHECK_THAT(text.out, Catch::Contains("The nominal mechanism is not tolerated: the mission is lost with no fault"));
  CHECK_THAT(text.out, Catch::Contains("{} (no fault: the nominal mechanism already fails)"));
  CHECK_THAT(text.out, !Catch::Contains("Improve first"));
  CHECK_THAT(text.out, !Catch::Contains("e-16"));  // Birnbaum's rounding reads as 0
  CHECK_THAT(Run("reliability '" + file + "' --max-faults 1").out,
             Catch::Contains("from the states enumerated, so approximate: exact with --max-faults all"));
}
