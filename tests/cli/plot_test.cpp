// `ocmb plot`, `ocmb track` and `ocmb analyze --export-controller` run as a user
// would. Every SVG written here is parsed as XML and rendered to PNG by
// rsvg-convert (tests/checks/svg_check.py) before its content is checked.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include "svg_util.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::Slurp;
using ocmb::test::TempPath;
using ocmb::test::Svg;
using ocmb::test::Variant;

namespace {

bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("plot: the paper's Fig. 2, uw_hexapod with strut4-top, velocity and force", "[plot]") {
  const std::string v = Svg("plot mechanisms/uw_hexapod.yaml --fail strut4-top -o", "uw_velocity.svg");
  CHECK(Has(v, "Nominal: 6 DOF"));
  CHECK(Has(v, "With faults: 4 DOF, tolerated"));
  CHECK(Has(v, "strut4-top"));
  CHECK(Has(v, "ω_x (rx) [rad/in]"));
  CHECK(Has(v, "ω_y (ry) [rad/in]"));
  CHECK(Has(v, "semi-axes 0.2754, 0.1642 rad/in"));  // the analysis' task semi-axes
  CHECK(Has(v, "semi-axes 0.2828, 0.2828 rad/in"));
  CHECK(Has(v, "nominal outline, for comparison"));

  const std::string f = Svg("plot mechanisms/uw_hexapod.yaml --scenario top4-stuck --kind force -o", "uw_force.svg");
  CHECK(Has(f, "Task force ellipse"));
  CHECK(Has(f, "moment m_x (rx) [in]"));
  CHECK(Has(f, "semi-axes 3.631, 6.091 in"));  // 1 / 0.2754, 1 / 0.1642

  const std::string o = Svg("plot mechanisms/uw_hexapod.yaml --fail strut4-top --overlay -o", "uw_overlay.svg");
  CHECK(Has(o, "vs"));
  CHECK(!Has(o, "nominal outline"));

  const std::string n = Svg("plot mechanisms/uw_hexapod.yaml -o", "uw_nominal.svg");
  CHECK(Has(n, "Nominal: 6 DOF"));
  CHECK(!Has(n, "With faults"));
}

TEST_CASE("plot: degenerate and unbounded ellipses are drawn and said, never NaN", "[plot]") {
  // The planar five-bar has no rotation about x or y: a point, and a force ellipse unbounded everywhere.
  const std::string point = Svg("plot mechanisms/planar_five_bar.yaml --coords rx,ry -o", "five_bar_point.svg");
  CHECK(Has(point, "rank 0"));
  const std::string open =
      Svg("plot mechanisms/planar_five_bar.yaml --coords rx,ry --kind force -o", "five_bar_open.svg");
  CHECK(Has(open, "unbounded in every direction"));
  // x with rx: rank 1, and mixed rows: dimensionless.
  const std::string segment = Svg("plot mechanisms/planar_five_bar.yaml --coords x,rx -o", "five_bar_segment.svg");
  CHECK(Has(segment, "degenerate (rank 1)"));
  CHECK(Has(segment, "dimensionless"));
  const std::string strip =
      Svg("plot mechanisms/planar_five_bar.yaml --coords x,rx --kind force -o", "five_bar_strip.svg");
  CHECK(Has(strip, "unbounded along"));
  // A fault set that loses a task coordinate of the uw hexapod.
  const std::string lost = Svg("plot mechanisms/uw_hexapod.yaml --fail strut1-top,strut2-top,strut4-top --kind force -o",
                               "uw_lost.svg");
  CHECK(Has(lost, "NOT tolerated"));
  // An ill-conditioned set that no physical criterion rejects: its title says
  // what analyze's verdict says (docs/capacity.md).
  const std::string unsure = Svg("plot mechanisms/uw_hexapod.yaml --fail strut4-top,strut5-top -o", "uw_unsure.svg");
  CHECK(Has(unsure, "With faults: 2 DOF, indeterminate"));
  CHECK_FALSE(Has(unsure, "tolerated"));
}

TEST_CASE("plot: bad coordinates and options exit 2 with the reason", "[plot]") {
  auto r = Run("plot mechanisms/uw_hexapod.yaml --coords rx,rw -o " + TempPath("bad.svg"));
  CHECK(r.code == 2);
  CHECK(Has(r.err, "--coords rx,rw: 'rw' is not a task coordinate"));
  r = Run("plot mechanisms/uw_hexapod.yaml --coords rx -o " + TempPath("bad.svg"));
  CHECK(r.code == 2);
  CHECK(Has(r.err, "exactly two"));
  r = Run("plot mechanisms/uw_hexapod.yaml --kind torque");
  CHECK(r.code == 2);
  r = Run("plot mechanisms/uw_hexapod.yaml --fail strut9-top");
  CHECK(r.code == 2);
  CHECK(Has(r.err, "strut9"));
  r = Run("plot mechanisms/uw_hexapod.yaml");  // standard output
  CHECK(r.code == 0);
  CHECK(r.out.rfind("<?xml", 0) == 0);
}

TEST_CASE("track: uw_hexapod strut4-top, corrected matches nominal, uncorrected at least 10x worse", "[track]") {
  const std::string svg_path = TempPath("uw_track.svg");
  const auto r = Run("track mechanisms/uw_hexapod.yaml --fail strut4-top --spiral turns=2,samples=48 "
                     "--format json --svg " + svg_path);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json t = json::parse(r.out);
  CHECK(t["format"] == "ocmb-track");
  CHECK(t["coordinates"] == json::array({"rx", "ry"}));
  CHECK(t["task_unit"] == "rad");
  const double a = t["spiral"]["amplitude"].get<double>();
  const json& c = t["cases"];
  const double nominal = c["nominal"]["rms_error"], uncorrected = c["uncorrected"]["rms_error"],
               corrected = c["corrected"]["rms_error"];
  CHECK(nominal < 1e-5 * a);
  CHECK(corrected < 1e-5 * a);
  CHECK(std::abs(corrected - nominal) < 1e-5 * a);
  CHECK(uncorrected >= 10 * std::max(corrected, nominal));
  CHECK(c["uncorrected"]["max_error"].get<double>() >= 10 * c["corrected"]["max_error"].get<double>());
  CHECK(c["nominal"]["internal_fight"] == 0.0);
  CHECK(c["corrected"]["internal_fight"] == 0.0);
  CHECK(c["uncorrected"]["internal_fight"].get<double>() > 0);
  CHECK(c["corrected"]["within_stroke"] == true);
  CHECK(c["corrected"]["path"].size() == 49);
  CHECK(t["desired"].size() == 49);

  // The SVG written beside the report.
  const std::string check = "'" + std::string(ocmb::test::kPython) + "' '" + std::string(ocmb::test::kSourceDir) + "/tests/checks/svg_check.py' '" + svg_path +
                            "' --png-dir '" + ocmb::test::kTestTmp + "' > '" + svg_path + ".check' 2>&1";
  INFO(Slurp(svg_path + ".check"));
  REQUIRE(std::system(check.c_str()) == 0);
  const std::string svg = Slurp(svg_path);
  CHECK(Has(svg, "Faulted, uncorrected"));
  CHECK(Has(svg, "Faulted, corrected"));
  CHECK(Has(svg, "desired spiral"));
  CHECK(Has(svg, "rx [×10⁻³ rad]"));
}

TEST_CASE("track: CSV and text reports, and the errors", "[track]") {
  auto r = Run("track mechanisms/uw_hexapod.yaml --scenario top4-stuck --spiral samples=8,turns=1 --format csv");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.rfind("case,rms_error,max_error,", 0) == 0);
  CHECK(Has(r.out, "\nnominal,"));
  CHECK(Has(r.out, "\nuncorrected,"));
  CHECK(Has(r.out, "\ncorrected,"));
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 4);

  r = Run("track mechanisms/uw_hexapod.yaml --fail strut4-top --spiral samples=8,turns=1");
  REQUIRE(r.code == 0);
  CHECK(Has(r.out, "uncorrected / corrected RMS error"));

  r = Run("track mechanisms/planar_five_bar.yaml");
  CHECK(r.code == 2);
  CHECK(Has(r.err, "Gough-Stewart platforms only"));
  r = Run("track mechanisms/uw_hexapod.yaml --spiral turns=3,sample=10");
  CHECK(r.code == 2);
  CHECK(Has(r.err, "--spiral turns=3,sample=10"));
  CHECK(Has(r.err, "samples"));
  r = Run("track mechanisms/uw_hexapod.yaml --fail strut4-actuator:torque --spiral samples=8");
  CHECK(r.code == 2);
  CHECK(Has(r.err, "unstable"));
  r = Run("track mechanisms/uw_hexapod.yaml --coords rx,rx");
  CHECK(r.code == 2);
}

TEST_CASE("analyze --export-controller: T, J̄, S, T (S J̄)⁺ and T·N(S J̄)", "[controller]") {
  const std::string path = TempPath("uw_controller.json");
  std::remove(path.c_str());
  const auto r = Run("analyze mechanisms/uw_hexapod.yaml --fail strut4-top --format json --export-controller " + path);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(json::parse(r.out)["dof"] == 4);  // the report itself is unchanged
  const json c = json::parse(Slurp(path));
  CHECK(c["format"] == "ocmb-controller");
  CHECK(c["task_coordinates"] == json::array({"rx", "ry"}));
  CHECK(c["task_rank"] == 2);
  CHECK(c["T"].size() == 6);
  CHECK(c["T"][0].size() == 4);
  CHECK(c["Jbar"].size() == 6);
  CHECK(c["S"] == json::array({json::array({1.0, 0.0, 0.0, 0.0, 0.0, 0.0}), json::array({0.0, 1.0, 0.0, 0.0, 0.0, 0.0})}));
  CHECK(c["command_map"].size() == 6);
  CHECK(c["command_map"][0].size() == 2);
  REQUIRE(c["task_null_motions"].size() == 2);
  CHECK(c["task_null_motions"][0].size() == 6);
  CHECK(c["inverse_jacobian"].size() == 6);
  // S J̄ Tᵀ · command_map = I, from the exported numbers alone.
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      double s = 0;
      for (int a = 0; a < 6; ++a)
        for (int k = 0; k < 4; ++k)
          s += c["SJbar"][i][k].get<double>() * c["T"][a][k].get<double>() * c["command_map"][a][j].get<double>();
      CHECK(s == Approx(i == j ? 1.0 : 0.0).margin(1e-9));
    }

  const auto bad = Run("analyze mechanisms/uw_hexapod.yaml --export-controller /nonexistent/dir/c.json");
  CHECK(bad.code == 2);
  CHECK(Has(bad.err, "cannot write"));
}

TEST_CASE("plot: defaults to the file's first two task rows, and says when the rows are degenerate", "[plot]") {
  std::string err;
  const std::string xy = Svg("plot mechanisms/planar_five_bar.yaml -o", "five_bar_default.svg", &err);
  CHECK(err.empty());
  CHECK(Has(xy, "v_x (x) [m/rad]"));
  CHECK(Has(xy, "v_y (y) [m/rad]"));
  // A planar task of three rows, in the file's order: the first two, said.
  const std::string three = Variant("planar_five_bar.yaml", "task: {required: [x, y]}",
                                    "task: {required: [x, y, rz]}", "five_bar_xyrz.yaml");
  const std::string first_two = Svg("plot " + three + " -o", "five_bar_xyrz.svg", &err);
  CHECK(err == "plot: the task has 3 coordinates (x, y, rz); plotting the first two, x, y (choose others with "
               "--coords)\n");
  CHECK(Has(first_two, "v_x (x)"));
  CHECK(!Has(first_two, "(rx)"));
  Svg("plot mechanisms/general_6_6_hexapod.yaml -o", "general_default.svg", &err);
  CHECK(err == "plot: the task has 6 coordinates (rx, ry, rz, x, y, z); plotting the first two, rx, ry (choose "
               "others with --coords)\n");
  // Rows the mechanism cannot move in: drawn, and said on stderr (exit 0).
  Svg("plot mechanisms/planar_five_bar.yaml --coords rx,ry -o", "five_bar_rxry.svg", &err);
  CHECK(err == "plot: warning: the rows rx, ry have rank 0 in the nominal mechanism, so every ellipse is a "
               "point; choose coordinates the mechanism moves in with --coords\n");
  Svg("plot mechanisms/planar_five_bar.yaml --coords x,rx -o", "five_bar_xrx.svg", &err);
  CHECK(Has(err, "have rank 1 in the nominal mechanism, so every ellipse is a segment"));
}

TEST_CASE("pictures: units per axis, unstable sets titled so", "[plot]") {
  // Force per unit strut force along x, y: a ratio, not in/in.
  const std::string force = Svg("plot mechanisms/uw_hexapod.yaml --coords x,y --kind force -o", "uw_xy_force.svg");
  CHECK(Has(force, "force f_x (x) [dimensionless]"));
  CHECK(!Has(force, "in/in"));
  const std::string unstable = Svg("plot mechanisms/uw_hexapod.yaml --fail strut4:lost -o", "uw_lost4.svg");
  CHECK(Has(unstable, "With faults: 5 DOF, NOT tolerated, unstable"));
  CHECK(!Has(Svg("plot mechanisms/uw_hexapod.yaml --fail strut4-top -o", "uw_top4.svg"), "unstable"));
  // A rotation with a translation: each axis in its own unit.
  const std::string mixed =
      Svg("track mechanisms/uw_hexapod.yaml --coords rx,x --fail strut4-top --spiral samples=16 --svg",
          "uw_track_mixed.svg");
  CHECK(Has(mixed, ">rx [×10⁻³ rad]<"));
  CHECK(Has(mixed, ">x / L [×10⁻³, L = 4.062 in]<"));
}

TEST_CASE("pictures keep every label inside the picture, whatever the names", "[plot]") {
  // tests/checks/svg_check.py measures every <text> with the font's advance widths.
  std::string name = "A mechanism named at length";
  while (name.size() < 240) name += ", the platform, its joints, its purpose and its history";
  const std::string file =
      Variant("uw_hexapod.yaml", "name: UW mutually orthogonal hexapod (representative dimensions)", "name: " + name,
              "long_name.yaml");
  const std::string faults = " --fail strut1-top.1,strut2-top.2,strut3-base.3,strut5-top.1,strut6-base.2";
  for (const char* layout : {"", " --overlay"})
    for (const char* kind : {"velocity", "force"})
      CHECK(!Has(Svg("plot " + file + faults + " --kind " + kind + layout + " -o", "long_plot.svg"), name));
  CHECK(!Has(Svg("track " + file + faults + " --spiral samples=16 --svg", "long_track.svg"), name));
  CHECK(!Has(Svg("scan " + file + " --max-faults 1 --plot", "long_scan.svg"), name));
}

TEST_CASE("plot --capacity: the wrench-set slice, nominal and faulted, with the load marked", "[plot]") {
  const std::string svg =
      Svg("plot mechanisms/mirror_octopod.yaml --capacity --coords rx,z --fail strut3:lost -o", "capacity.svg");
  CHECK(Has(svg, "Available wrench set"));
  CHECK(Has(svg, "moment m_x (rx) [×10³ N·m]"));
  CHECK(Has(svg, "force f_z (z) [×10³ N]"));
  CHECK(Has(svg, "strut3:lost"));
  CHECK(Has(svg, "class=\"nominal-outline\""));
  CHECK(Has(svg, "class=\"load\""));
  size_t sets = 0;
  for (size_t at = svg.find("class=\"wrench-set\""); at != std::string::npos; at = svg.find("class=\"wrench-set\"", at + 1))
    ++sets;
  CHECK(sets == 2);
  CHECK(!Has(svg, "Reachable task rates"));  // z is not a task row: the wrench set alone, and a note says why
  const auto note = Run("plot mechanisms/mirror_octopod.yaml --capacity --coords rx,z -o /dev/null");
  CHECK(note.code == 0);
  CHECK(Has(note.err, "plot: note: --capacity draws the available wrench set only"));
  CHECK(Has(note.err, "z is not one; choose two task rows with --coords for both, or say --capacity wrench"));
  CHECK(Run("plot mechanisms/mirror_octopod.yaml --capacity wrench --coords rx,z -o /dev/null").err.empty());
  const auto no_limits = Run("plot mechanisms/uw_hexapod.yaml --capacity wrench -o /dev/null");
  CHECK(no_limits.code == 2);
  CHECK(Has(no_limits.err, "--capacity: the available wrench set needs a force limit on every active joint"));
  const auto nothing = Run("plot mechanisms/uw_hexapod.yaml --capacity -o /dev/null");
  CHECK(nothing.code == 2);
  CHECK(Has(nothing.err, "--capacity: no set to draw"));
}

namespace {

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("plot --capacity: the rate-set slice under the wrench set, nominal and faulted, required rates marked",
          "[plot]") {
  std::string err;
  const std::string both =
      Svg("plot mechanisms/mirror_octopod.yaml --capacity --fail strut3:lost -o", "capacity_both.svg", &err);
  CHECK(err.empty());
  CHECK(Has(both, "Available wrench set"));
  CHECK(Has(both, "Reachable task rates: 8-strut secondary-mirror platform"));
  CHECK(Has(both, "ω_x (rx) [deg/s]"));  // the file's angle unit
  CHECK(Has(both, "ω_y (ry) [deg/s]"));
  CHECK(Count(both, "class=\"wrench-set\"") == 2);
  CHECK(Count(both, "class=\"rate-set\"") == 2);
  CHECK(Count(both, "class=\"required-rates\"") == 2);
  CHECK(Count(both, "class=\"nominal-outline\"") == 2);
  CHECK(Count(both, "rate utilization 0.548") == 2);  // analyze: 54.8 %, nominal 54.8 %
  CHECK(Has(both, "the required rates ± task.rates"));
  CHECK(Has(both, "Velocity limits from the file"));

  const std::string rates = Svg("plot mechanisms/mirror_octopod.yaml --capacity rates -o", "capacity_rates.svg");
  CHECK(!Has(rates, "Available wrench set"));
  CHECK(Count(rates, "class=\"rate-set\"") == 1);  // no faults: no second panel
  CHECK(Has(rates, "No faults given: --fail F draws the set after them here"));
  CHECK(!Has(rates, "scales of their own"));  // rx, ry: one unit, one scale

  // Two struts of one hand lost: unstable, no rate reached.
  const std::string unstable = Svg("plot mechanisms/mirror_octopod.yaml --capacity rates --fail strut3:lost,strut5:lost -o",
                                   "capacity_unstable.svg");
  CHECK(Has(unstable, "With faults, unstable"));
  CHECK(!Has(unstable, "none is held here"));  // the rate set alone
  CHECK(Has(unstable, "no rate is reached: the task motion is not all actuated"));
  CHECK(Has(unstable, "the required rates are not reached"));

  const std::string unheld = Svg("plot mechanisms/mirror_octopod.yaml --capacity wrench --fail strut3:lost,strut5:lost -o",
                                 "capacity_unheld.svg");
  CHECK(Has(unheld, "none is held here: each pushes along the free motion<"));

  // Velocity limits and no force limits (no load): the rate set alone, rather than failing.
  const std::string file = Variant("mirror_octopod.yaml", "limits: {force: 2000, velocity: 0.01}", "limits: {velocity: 0.01}",
                                   "mirror_rates_only.yaml");
  std::string text = Slurp(file);
  const std::string weak = "limits: {force: [-1500, 2500]}";
  REQUIRE(text.find(weak) != std::string::npos);
  text.replace(text.find(weak), weak.size(), "limits: {velocity: 0.008}");
  REQUIRE(text.find("load:") != std::string::npos);
  text.erase(text.find("load:"), text.find("task:") - text.find("load:"));
  std::ofstream(file) << text;
  const std::string only = Svg("plot " + file + " --capacity -o", "capacity_rates_only.svg");
  CHECK(!Has(only, "Available wrench set"));
  CHECK(Count(only, "class=\"rate-set\"") == 1);

  // A task mixing a rotation and a translation: each axis its own scale, said under the legend.
  const std::string mixed_file = Variant("mirror_octopod.yaml", "task: {required: [rx, ry], rates: [1.146, 1.146]}",
                                         "task: {required: [rx, z], rates: [1.146, 0.004]}", "mirror_rx_z.yaml");
  const std::string mixed = Svg("plot " + mixed_file + " --capacity --fail strut2-actuator:torque -o", "capacity_mixed.svg");
  CHECK(Count(mixed, "The axes have scales of their own") == 2);
  CHECK(Has(mixed, "ω_x (rx) [deg/s]"));
  CHECK(Has(mixed, "v_z (z) [×10⁻³ m/s]"));
  CHECK(Has(mixed, "moment m_x (rx) [×10³ N·m]"));  // ±2.2 kN·m: kept to short tick labels
  CHECK(Has(mixed, "force f_z (z) [×10³ N]"));

  const auto outside = Run("plot mechanisms/mirror_octopod.yaml --capacity rates --coords rx,z -o /dev/null");
  CHECK(outside.code == 2);
  CHECK(Has(outside.err, "--capacity: the reachable task rates are defined on the task's rows, and z is not one "
                         "(task.required: rx, ry); choose two of them with --coords"));
  const auto no_velocity = Run("plot mechanisms/uw_hexapod.yaml --capacity rates -o /dev/null");
  CHECK(no_velocity.code == 2);
  CHECK(Has(no_velocity.err, "--capacity: the reachable task rates need a velocity limit on every active joint"));
  const auto bad = Run("plot mechanisms/mirror_octopod.yaml --capacity speeds -o /dev/null");
  CHECK(bad.code != 0);
}

TEST_CASE("labels stay apart: an overlay whose faulted semi-axis equals the nominal's labels it at its other end",
          "[plot]") {
  // svg_check.py (run by Svg) fails when two labels overlap: before, '0.09957' stood on '0.09957'.
  for (const char* kind : {"velocity", "force"})
    for (const char* fault : {"s3:lost", "s3-actuator:torque"}) {
      INFO(kind << " " << fault);
      const std::string svg = Svg(std::string("plot mechanisms/redundant_octopod.yaml --overlay --kind ") + kind +
                                      " --fail " + fault + " -o",
                                  "overlay_labels.svg");
      CHECK(Has(svg, "With faults"));
    }
}

TEST_CASE("a faulted set far larger than the nominal gets a scale of its own, so neither is a dot", "[plot]") {
  // The simulator's leg1-top, leg2-top: z is held by the structure, and the one remaining DOF has
  // a small rz part, so the faulted set reaches thousands of times further in rz.
  const std::string own = Svg("plot tests/data/flight_simulator.yaml --capacity wrench --coords rz,z --fail "
                              "leg1-top,leg2-top -o",
                              "own_scales.svg");
  CHECK(Has(own, "The panels have scales of their own: with faults the set reaches "));
  CHECK(Has(own, "moment m_z (rz) [×10³ N·m]"));  // the nominal panel
  CHECK(Has(own, "moment m_z (rz) [×10⁶ N·m]"));  // the faulted one
  const std::string shared = Svg("plot mechanisms/mirror_octopod.yaml --capacity wrench --coords rx,z --fail strut3:lost -o",
                                 "shared_scale.svg");
  CHECK(!Has(shared, "scales of their own: with faults"));
}
