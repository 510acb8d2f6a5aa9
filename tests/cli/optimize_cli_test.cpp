// ocmb optimize through the executable (docs/optimize.md):
// the random 8-strut platform made optimally fault tolerant for one lost strut,
// checked by an independent computation on the design it writes; bad input exits 2.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::Slurp;
using ocmb::test::TempPath;

static std::string Source(const std::string& path) { return Slurp(std::string(ocmb::test::kSourceDir) + "/" + path); }

namespace {

// r² of each single lost strut, Ukidve, McInroy & Jafari's det(M_fᵀM_f)/det(MᵀM),
// from the nominal inverse Jacobian M (paper eq. 29) that `ocmb analyze` reports.
std::vector<double> SingleLostR2(const std::string& file) {
  const auto r = Run("analyze " + file + " --format json");
  REQUIRE(r.code == 0);
  const json M_rows = json::parse(r.out)["hexapod"]["inverse_jacobian"];
  const int n = static_cast<int>(M_rows.size());
  Eigen::MatrixXd M(n, 6);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 6; ++j) M(i, j) = M_rows[i][j].get<double>();
  const double det0 = (M.transpose() * M).determinant();
  std::vector<double> r2;
  for (int lost = 0; lost < n; ++lost) {
    Eigen::MatrixXd M_f(n - 1, 6);
    for (int i = 0, row = 0; i < n; ++i)
      if (i != lost) M_f.row(row++) = M.row(i);
    r2.push_back((M_f.transpose() * M_f).determinant() / det0);
  }
  return r2;
}

}  // namespace

TEST_CASE("optimize r2-spread: every single lost strut of the random octopod within 1 % of 0.25", "[optimize]") {
  const std::string out = TempPath("optimized_octopod.yaml");
  const auto r = Run("optimize mechanisms/random_octopod.yaml --vary points --objective r2-spread --kinds lost "
                     "--max-faults 1 --seed 1 -o " + out);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("objective r2-spread: ") != std::string::npos);
  CHECK(Run("validate " + out).code == 0);
  const std::vector<double> before = SingleLostR2("mechanisms/random_octopod.yaml"), after = SingleLostR2(out);
  REQUIRE(after.size() == 8);
  double spread_before = 0;
  for (double x : before) spread_before = std::max(spread_before, std::abs(x / 0.25 - 1));
  CHECK(spread_before > 0.5);  // the start is far from it
  for (double x : after) CHECK(std::abs(x / 0.25 - 1) < 0.01);
}

TEST_CASE("optimize writes JSON for JSON, within the bounds, and reports before and after", "[optimize]") {
  const std::string out = TempPath("optimized_uw.json"), again = TempPath("optimized_uw_again.json");
  const std::string command = "optimize tests/data/uw_hexapod.json --vary points:2 --objective worst-velocity-ratio "
                              "--kinds stuck --max-faults 1 --max-evaluations 150 --seed 3 --report -o ";
  const auto r = Run(command + out);
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(Run(command + again).code == 0);
  CHECK(Slurp(again) == Slurp(out));  // the same seed, the same design
  CHECK(r.out.find("objective worst-velocity-ratio (maximised): ") != std::string::npos);
  CHECK(r.out.find("  1  before ") != std::string::npos);
  CHECK(r.out.find("  1  after ") != std::string::npos);
  REQUIRE(Run("validate " + out).code == 0);
  const json start = json::parse(Source("tests/data/uw_hexapod.json")), design = json::parse(Slurp(out));
  const json &a = start["hexapod"]["struts"], &b = design["hexapod"]["struts"];
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (const char* end : {"base", "top"})
      for (int c = 0; c < 3; ++c)
        CHECK(std::abs(b[i][end][c].get<double>() - a[i][end][c].get<double>()) <= 2 + 1e-12);
  // Everything but the points is the file's.
  json a_rest = start, b_rest = design;
  for (json* j : {&a_rest, &b_rest})
    for (auto& s : (*j)["hexapod"]["struts"]) s.erase("base"), s.erase("top");
  CHECK(a_rest == b_rest);
}

TEST_CASE("optimize writes the format of OUT's extension: YAML to JSON and JSON to YAML", "[optimize]") {
  const std::string json_out = TempPath("mirror_design.json"), yaml_out = TempPath("uw_design.yaml");
  REQUIRE(Run("optimize mechanisms/mirror_octopod.yaml --vary points --objective worst-load-utilization "
              "--kinds torque --max-evaluations 20 -o " + json_out).code == 0);
  const auto v = Run("validate " + json_out);
  CHECK(v.code == 0);
  CHECK(v.out.find("scenario(s)") != std::string::npos);
  const json j = json::parse(Slurp(json_out));
  CHECK(j["load"]["mass"].is_number());
  CHECK(j["units"]["length"] == "m");
  CHECK(j["hexapod"]["struts"][2]["limits"]["force"][1] == 2500);
  CHECK(j["scenarios"]["strut3-torque"][0] == "strut3-actuator:torque");
  REQUIRE(Run("optimize tests/data/uw_hexapod.json --vary points:1 --objective worst-force-ratio "
              "--max-evaluations 20 -o " + yaml_out).code == 0);
  const auto w = Run("validate " + yaml_out);
  CHECK(w.code == 0);
  CHECK(w.out.find("5 scenario(s)") != std::string::npos);
  CHECK(Slurp(yaml_out).rfind("# ocmb optimize tests/data/uw_hexapod.json", 0) == 0);
}

TEST_CASE("optimize --vary symmetric keeps the platform symmetric: every strut of one length", "[optimize]") {
  const std::string out = TempPath("symmetric_octopod.yaml");
  const auto r = Run("optimize mechanisms/redundant_octopod.yaml --vary symmetric --objective worst-force-ratio "
                     "--kinds lost --max-faults 1 --max-evaluations 120 -o " + out);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("5 variables (symmetric") != std::string::npos);
  const auto a = Run("analyze " + out + " --format json");
  REQUIRE(a.code == 0);
  const json lengths = json::parse(a.out)["hexapod"]["strut_lengths"];
  REQUIRE(lengths.size() == 8);
  for (const auto& l : lengths) CHECK(l.get<double>() == Approx(lengths[0].get<double>()).epsilon(1e-9));
}

TEST_CASE("optimize: bad input is a located error and exit 2", "[optimize]") {
  const std::string out = " -o " + TempPath("bad.yaml");
  const std::string octopod = "optimize mechanisms/random_octopod.yaml ";
  struct Case {
    std::string args, message;
  };
  // A strut shorter than a tenth of L at the start.
  const std::string short_strut = TempPath("short_strut.yaml");
  {
    std::string text = Source("mechanisms/random_octopod.yaml");
    const std::string s1 = "{name: s1, base: [0.3672, 0.4132, -0.0098]";
    REQUIRE(text.find(s1) != std::string::npos);
    text.replace(text.find(s1), s1.size(), "{name: s1, base: [0.2526, -0.1608, 0.44]");
    std::ofstream(short_strut) << text;
  }
  const std::vector<Case> cases = {
      {octopod + "--vary points --objective r2-spreed" + out,
       "command line: error: --objective 'r2-spreed': unknown objective; valid objectives: r2-spread,"},
      {octopod + "--vary corners --objective r2-spread" + out,
       "command line: error: --vary 'corners': unknown variable set; valid: points, points:D, planar-points, planar-points:D, symmetric"},
      {octopod + "--vary points:0 --objective r2-spread" + out, "the bounds ±D exclude every point but the start"},
      {octopod + "--vary symmetric --objective r2-spread" + out,
       "mechanisms/random_octopod.yaml: error: --vary symmetric: the bounds exclude the start: beta = "},
      {octopod + "--vary points:-0.1 --objective r2-spread" + out, "the bounds ±D exclude every point but the start"},
      {octopod + "--vary points:x --objective r2-spread" + out, "D must be a number"},
      {octopod + "--vary points --objective worst-load-utilization" + out,
       "mechanisms/random_octopod.yaml: error: --objective worst-load-utilization needs a load and actuator force limits"},
      {octopod + "--vary points --objective tolerant-workspace" + out, "needs the poses: add --workspace N"},
      {octopod + "--vary points --objective r2-spread --kinds lots" + out, "--kinds: unknown kind 'lots'"},
      {"optimize mechanisms/planar_five_bar.yaml --vary points --objective r2-spread" + out,
       "mechanisms/planar_five_bar.yaml: error: optimize moves strut points: it needs a hexapod file"},
      {"optimize " + short_strut + " --vary points --objective r2-spread" + out,
       "error: the start violates the constraints (s1 shorter than L/10 at the pose)"},
      {"optimize mechanisms/no_such_file.yaml --vary points --objective r2-spread" + out, "no_such_file.yaml"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const auto r = Run(c.args);
    CHECK(r.code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(r.err.find("internal error") == std::string::npos);
    INFO(r.err);
  }
}
