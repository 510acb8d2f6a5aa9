// ocmb diff compares reports by what the mathematics fixes (docs/diff-merge.md "Golden reports"): the
// same report with T and J̄ in another orthonormal basis and its directions
// sign-flipped is "same"; a semi-axis 1e-6 off, a changed DOF or verdict, a
// turned axis or range is "different". Reports come from the real executable.
#include "ocmb/io/report/diff.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "ocmb/error.hpp"

using nlohmann::ordered_json;
using ocmb::io::DiffOptions;
using ocmb::io::DiffReports;
using ocmb::test::Run;
using ocmb::test::TempPath;

namespace {

ordered_json Report(const std::string& args) {
  const auto r = Run("analyze " + args + " --format json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  return ordered_json::parse(r.out);
}

std::string Lines(const ordered_json& a, const ordered_json& b, const DiffOptions& o = {}) {
  std::string out;
  for (const auto& d : DiffReports(a, b, o)) out += d.ToString() + "\n";
  return out;
}

std::vector<std::string> Paths(const ordered_json& a, const ordered_json& b, const DiffOptions& o = {}) {
  std::vector<std::string> out;
  for (const auto& d : DiffReports(a, b, o)) out.push_back(d.path);
  return out;
}

bool AnyStartsWith(const std::vector<std::string>& paths, const std::string& prefix) {
  for (const std::string& p : paths)
    if (p.rfind(prefix, 0) == 0) return true;
  return false;
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TempPath("diff_test." + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string Write(const std::string& name, const ordered_json& report) {
  return WriteText(name, report.dump(2));
}

Eigen::MatrixXd Matrix(const ordered_json& rows) {
  const auto r = static_cast<Eigen::Index>(rows.size());
  const auto c = r ? static_cast<Eigen::Index>(rows[0].size()) : 0;
  Eigen::MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j)
      M(i, j) = rows[static_cast<size_t>(i)][static_cast<size_t>(j)].get<double>();
  return M;
}

ordered_json Rows(const Eigen::MatrixXd& M) {
  ordered_json rows = ordered_json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    ordered_json row = ordered_json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

Eigen::MatrixXd RandomOrthogonal(Eigen::Index n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = g(rng);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
}

const char* const kDirectionSets[][2] = {{"velocity_ellipsoid", "axes"},
                                         {"force_ellipsoid", "axes"},
                                         {"force_ellipsoid", "unbounded_axes"},
                                         {"internal_force", "actuator_null_directions"},
                                         {"task", "axes"}};

// T → T·Q and J̄ → J̄·Q for a random orthogonal Q; the first and then randomly
// chosen directions of every set flipped (ellipsoid axes, unbounded axes, τ_η
// directions, task axes, unactuated task motion).
ordered_json ChangeBasisAndSigns(ordered_json r, std::mt19937& rng) {
  const Eigen::MatrixXd T = Matrix(r["T"]);
  const Eigen::MatrixXd Q = RandomOrthogonal(T.cols(), rng);
  r["T"] = Rows(T * Q);
  r["Jbar"] = Rows(Matrix(r["Jbar"]) * Q);
  std::bernoulli_distribution coin(0.5);
  auto flip = [&](ordered_json& directions) {
    for (size_t k = 0; k < directions.size(); ++k)
      if (k == 0 || coin(rng))
        for (auto& x : directions[k]) x = -x.get<double>();
  };
  for (const auto& set : kDirectionSets) flip(r[set[0]][set[1]]);
  flip(r["unactuated_task_motion"]);
  return r;
}

// Turns directions i and j of a set by `angle` in their plane.
void Turn(ordered_json& directions, size_t i, size_t j, double angle) {
  for (size_t e = 0; e < directions[i].size(); ++e) {
    const double a = directions[i][e].get<double>(), b = directions[j][e].get<double>();
    directions[i][e] = std::cos(angle) * a - std::sin(angle) * b;
    directions[j][e] = std::sin(angle) * a + std::cos(angle) * b;
  }
}

}  // namespace

TEST_CASE("diff: T and Jbar in another orthonormal basis, directions sign-flipped: same", "[diff]") {
  std::mt19937 rng(6);
  for (const char* args :
       {"mechanisms/uw_hexapod.yaml --fail strut4-top", "mechanisms/uw_hexapod.yaml --scenario strut4-lost",
        "mechanisms/redundant_octopod.yaml", "mechanisms/three_finger_grasp.yaml",
        "mechanisms/general_6_6_hexapod.yaml --scenario leg2-top-stuck", "mechanisms/planar_five_bar.yaml"}) {
    INFO(args);
    const ordered_json r = Report(args);
    CHECK(Lines(r, r).empty());
    const ordered_json changed = ChangeBasisAndSigns(r, rng);
    // Not vacuous: the raw entries did change.
    CHECK((Matrix(changed["Jbar"]) - Matrix(r["Jbar"])).cwiseAbs().maxCoeff() > 1e-3);
    CHECK((Matrix(changed["velocity_ellipsoid"]["axes"]) - Matrix(r["velocity_ellipsoid"]["axes"]))
              .cwiseAbs()
              .maxCoeff() > 1e-3);
    CHECK(Lines(r, changed) == "");
    CHECK(Lines(changed, r) == "");
  }
  // The unstable case's unactuated task motion was flipped too.
  const ordered_json lost = Report("mechanisms/uw_hexapod.yaml --scenario strut4-lost");
  REQUIRE(lost["unactuated_task_motion"].size() == 1);

  // The same through the command line: exit 0, "same".
  const ordered_json r = Report("mechanisms/uw_hexapod.yaml --scenario top4-stuck");
  const std::string a = Write("diff_a.json", r), b = Write("diff_b.json", ChangeBasisAndSigns(r, rng));
  const auto run = Run("diff " + a + " " + b);
  INFO(run.err);
  CHECK(run.code == 0);
  CHECK_THAT(run.out, Catch::StartsWith("same (rtol 1e-08, atol 1e-10)"));
}

TEST_CASE("diff: a semi-axis changed by 1e-6 relative is different", "[diff]") {
  const ordered_json r = Report("mechanisms/uw_hexapod.yaml --scenario top4-stuck");
  for (const char* ellipsoid : {"velocity_ellipsoid", "force_ellipsoid", "task"}) {
    INFO(ellipsoid);
    ordered_json changed = r;
    changed[ellipsoid]["semi_axes"][1] = r[ellipsoid]["semi_axes"][1].get<double>() * (1 + 1e-6);
    CHECK(Paths(r, changed) == std::vector<std::string>{std::string(ellipsoid) + ".semi_axes[1]"});
  }
  ordered_json changed = r;
  changed["velocity_ellipsoid"]["semi_axes"][1] = 0.878441396219 * (1 + 1e-6);
  REQUIRE(r["velocity_ellipsoid"]["semi_axes"][1] == 0.878441396219);
  const std::string a = Write("semi_a.json", r), b = Write("semi_b.json", changed);
  const auto run = Run("diff " + a + " " + b);
  CHECK(run.code == 1);
  CHECK(run.out ==
        "velocity_ellipsoid.semi_axes[1]: 0.878441396219 vs 0.87844227466\n"
        "different: 1 difference(s) (rtol 1e-08, atol 1e-10)\n");
  // Looser tolerances accept it; the defaults are tighter than 1e-6 relative.
  CHECK(Run("diff --rtol 1e-5 " + a + " " + b).code == 0);
  CHECK(DiffOptions{}.rtol < 1e-6);
  CHECK(DiffOptions{}.atol < 1e-6);
}

TEST_CASE("diff: a changed DOF, verdict or reason is different", "[diff]") {
  const ordered_json r = Report("mechanisms/uw_hexapod.yaml --scenario top4-stuck");
  ordered_json dof = r;
  dof["dof"] = 5;
  CHECK(Lines(r, dof) == "dof: 4 vs 5\n");
  ordered_json verdict = r;
  verdict["verdict"]["tolerated"] = false;
  CHECK(Lines(r, verdict) == "verdict.tolerated: true vs false\n");
  ordered_json reason = r;  // the codes decide; the sentences are their words
  reason["verdict"]["codes"][1] = "task_unavailable";
  reason["verdict"]["reasons"][1] = "required task coordinates rx, ry are not all available";
  CHECK(Paths(r, reason) == std::vector<std::string>{"verdict.codes[1]"});
  ordered_json counts = r;
  counts["counts"]["active"] = 5;
  counts["case"] = 1;
  CHECK(Paths(r, counts) == std::vector<std::string>{"counts.active", "case"});

  const std::string a = Write("dof_a.json", r), b = Write("dof_b.json", dof),
                    c = Write("verdict_b.json", verdict);
  const auto run = Run("diff " + a + " " + b);
  CHECK(run.code == 1);
  CHECK_THAT(run.out, Catch::StartsWith("dof: 4 vs 5\n"));
  CHECK_THAT(Run("diff " + a + " " + c).out, Catch::StartsWith("verdict.tolerated: true vs false\n"));
}

TEST_CASE("diff: the capacity figures and the verdict's status are compared", "[diff]") {
  const ordered_json r = Report("mechanisms/mirror_octopod.yaml --scenario strut3-lost");
  ordered_json load = r;
  load["capacity"]["load_utilization"] = r["capacity"]["load_utilization"].get<double>() * (1 + 1e-6);
  CHECK(Paths(r, load) == std::vector<std::string>{"capacity.load_utilization"});
  ordered_json tiny = r;  // within the tolerance
  tiny["capacity"]["load_utilization"] = r["capacity"]["load_utilization"].get<double>() * (1 + 1e-10);
  CHECK(Paths(r, tiny).empty());
  ordered_json limiting = r;  // another actuator at its limit at the worst vertex: a tie unless the utilization moved
  limiting["capacity"]["limiting"][0] = "strut1-actuator (max)";
  CHECK(Paths(r, limiting).empty());
  limiting["capacity"]["load_utilization"] = r["capacity"]["load_utilization"].get<double>() * 1.01;
  CHECK(Paths(r, limiting) == std::vector<std::string>{"capacity.load_utilization", "capacity.limiting[0]"});
  ordered_json status = r;
  status["verdict"]["status"] = "indeterminate";
  CHECK(Lines(r, status) == "verdict.status: \"tolerated\" vs \"indeterminate\"\n");
  ordered_json gone = r;
  gone["capacity"]["actuator_forces"][1] = nullptr;
  CHECK(Paths(r, gone) == std::vector<std::string>{"capacity.actuator_forces[1]"});
}

TEST_CASE("diff: a turned axis, another range of T, J̄ in another basis than T are different", "[diff]") {
  const ordered_json r = Report("mechanisms/uw_hexapod.yaml --scenario top4-stuck");
  // Well separated semi-axes fix their axes: a turn of 1e-6 rad shows.
  ordered_json turned = r;
  Turn(turned["velocity_ellipsoid"]["axes"], 0, 1, 1e-6);
  const auto paths = Paths(r, turned);
  CHECK(AnyStartsWith(paths, "velocity_ellipsoid.axes[0].projector"));
  CHECK(AnyStartsWith(paths, "velocity_ellipsoid.axes[1].projector"));
  CHECK(paths.size() == 2);

  // J̄·Q without T·Q: same range of J̄, but another map from actuator rates.
  std::mt19937 rng(7);
  const Eigen::MatrixXd Q = RandomOrthogonal(4, rng);
  ordered_json jbar_only = r;
  jbar_only["Jbar"] = Rows(Matrix(r["Jbar"]) * Q);
  const auto jbar_paths = Paths(r, jbar_only);
  REQUIRE(jbar_paths.size() == 1);
  CHECK_THAT(jbar_paths[0], Catch::StartsWith("Jbar*T^T["));

  // R·T with R orthogonal in the actuator space: another range of T.
  ordered_json other_range = r;
  other_range["T"] = Rows(RandomOrthogonal(6, rng) * Matrix(r["T"]));
  const auto t_paths = Paths(r, other_range);
  CHECK(AnyStartsWith(t_paths, "T*T^T["));
  CHECK(AnyStartsWith(t_paths, "Jbar*T^T["));

  // Another range of J̄ (a column turned out of it).
  ordered_json other_jbar = r;
  Eigen::MatrixXd J = Matrix(r["Jbar"]);
  J(0, 0) += 1e-3;
  other_jbar["Jbar"] = Rows(J);
  CHECK(AnyStartsWith(Paths(r, other_jbar), "Jbar.range_projector["));

  // Another set of unactuated directions.
  const ordered_json lost = Report("mechanisms/uw_hexapod.yaml --scenario strut4-lost");
  ordered_json moved = lost;
  moved["unactuated_task_motion"][0][0] = lost["unactuated_task_motion"][0][0].get<double>() + 1e-4;
  CHECK(AnyStartsWith(Paths(lost, moved), "unactuated_task_motion.projector["));
}

TEST_CASE("diff: equal semi-axes leave their axes free within the group", "[diff]") {
  ordered_json r = Report("mechanisms/uw_hexapod.yaml --scenario top4-stuck");
  // Make semi-axes 1 and 2 equal in both reports: any basis of their plane is the same.
  r["velocity_ellipsoid"]["semi_axes"][1] = r["velocity_ellipsoid"]["semi_axes"][2];
  ordered_json turned = r;
  Turn(turned["velocity_ellipsoid"]["axes"], 1, 2, 0.7);
  CHECK(Lines(r, turned) == "");
  // The plane itself is fixed: turning out of it shows.
  Turn(turned["velocity_ellipsoid"]["axes"], 0, 1, 1e-5);
  CHECK(AnyStartsWith(Paths(r, turned), "velocity_ellipsoid.axes[0].projector"));

  // Nearly equal semi-axes (uw_hexapod nominal: rx, ry isotropic up to the
  // file's 7 digits, 1.3e-7 apart) fix their axes only as well as the gap
  // allows: a 1e-4 rad turn is within what rtol explains, a 0.3 rad turn is not.
  const ordered_json nominal = Report("mechanisms/uw_hexapod.yaml");
  const double s0 = nominal["velocity_ellipsoid"]["semi_axes"][0],
               s1 = nominal["velocity_ellipsoid"]["semi_axes"][1];
  REQUIRE(std::abs(s0 - s1) < 1e-6 * s0);
  REQUIRE(std::abs(s0 - s1) > 1e-8 * s0);
  ordered_json slightly = nominal, much = nominal;
  Turn(slightly["velocity_ellipsoid"]["axes"], 0, 1, 1e-4);
  Turn(much["velocity_ellipsoid"]["axes"], 0, 1, 0.3);
  CHECK(Lines(nominal, slightly) == "");
  CHECK(AnyStartsWith(Paths(nominal, much), "velocity_ellipsoid.axes[0].projector"));
}

TEST_CASE("diff: residual bound, fault sets, rank-margin noise and unknown keys", "[diff]") {
  const ordered_json r = Report("mechanisms/uw_hexapod.yaml --scenario two-actuators-stuck");
  ordered_json b = r;
  b["hexapod"]["residual_M_Jbar_minus_T"] = 4e-10;  // both below 1e-9: M J̄ = T holds in both
  std::swap(b["faults"][0], b["faults"][1]);        // a fault set has no order
  bool noise = false;  // a dropped singular value that is zero, as rounding noise
  for (auto item : b["rank_margins"].items()) {
    ordered_json& dropped = item.value()["largest_dropped"];
    if (noise || !dropped.is_number() || dropped.get<double>() > 1e-13) continue;
    dropped = dropped.get<double>() + 5e-16;
    noise = true;
  }
  REQUIRE(noise);
  CHECK(Lines(r, b) == "");
  b["hexapod"]["residual_M_Jbar_minus_T"] = 1e-6;
  CHECK(Paths(r, b) == std::vector<std::string>{"hexapod.residual_M_Jbar_minus_T"});

  // Keys diff does not know (e.g. of future scan reports): plain JSON with tolerance.
  ordered_json x = r, y = r;
  x["scan"] = {
      {"order", 2},
      {"worst_ratio", 0.5},
      {"sets", ordered_json::array({ordered_json::array({"s1", 0.25}), ordered_json::array({"s2", 1})})},
      {"note", "ok"}};
  y["scan"] = x["scan"];
  y["scan"]["worst_ratio"] = 0.5 * (1 + 1e-11);
  CHECK(Lines(x, y) == "");
  y["scan"]["worst_ratio"] = 0.5 * (1 + 1e-6);
  y["scan"]["order"] = 3;
  y["scan"]["sets"][0][1] = 0.26;
  y["scan"]["note"] = "changed";
  y["scan"]["extra"] = true;
  CHECK(Lines(x, y) ==
        "scan.order: 2 vs 3\n"
        "scan.worst_ratio: 0.5 vs 0.5000005\n"
        "scan.sets[0][1]: 0.25 vs 0.26\n"
        "scan.note: \"ok\" vs \"changed\"\n"
        "scan.extra: (absent) vs true\n");
  x.erase("task");
  CHECK(Paths(x, r) == std::vector<std::string>{"scan", "task"});
}

TEST_CASE("diff: unreadable input exits 2 with file:line:column", "[diff]") {
  const ordered_json r = Report("mechanisms/uw_hexapod.yaml");
  const std::string good = Write("good.json", r);

  const std::string syntax =
      WriteText("syntax.json", "{\n  \"format\": \"ocmb-report\",\n  \"version\": 1,\n  \"dof\": 4,,\n}\n");
  auto run = Run("diff " + good + " " + syntax);
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::StartsWith(syntax + ":4:12: error: invalid JSON: syntax error"));

  const std::string format =
      WriteText("format.json", "{\n  \"format\": \"ocmb-plot\",\n  \"version\": 1\n}\n");
  run = Run("diff " + format + " " + good);
  CHECK(run.code == 2);
  CHECK_THAT(run.err,
             Catch::StartsWith(format + ":2:13: error: not an ocmb report: \"format\" is \"ocmb-plot\"; "
                                        "expected \"ocmb-report\" or \"ocmb-scan\""));

  const std::string version =
      WriteText("version.json", "{\n  \"format\": \"ocmb-report\",\n  \"version\": 2\n}\n");
  run = Run("diff " + good + " " + version);
  CHECK(run.code == 2);
  CHECK_THAT(run.err,
             Catch::StartsWith(version + ":3:14: error: ocmb-report version 2; this ocmb reads version 1"));

  const std::string overflow =
      WriteText("overflow.json", "{\n  \"format\": \"ocmb-report\",\n  \"version\": 1,\n  \"dof\": 1e999\n}\n");
  run = Run("diff " + good + " " + overflow);
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::StartsWith(overflow + ":4:10: error: invalid JSON: number 1e999 is out of range"));

  const std::string array = WriteText("array.json", "\n  [1, 2]\n");
  CHECK_THAT(Run("diff " + array + " " + good).err,
             Catch::StartsWith(array + ":2:3: error: not an ocmb report: the top level is an array"));
  const std::string none = WriteText("none.json", "{\"dof\": 4}");
  CHECK_THAT(Run("diff " + none + " " + good).err,
             Catch::StartsWith(none + ":1:1: error: not an ocmb report: no \"format\" key"));

  // A mechanism file is not a report.
  const auto yaml = Run("diff mechanisms/uw_hexapod.yaml " + good);
  CHECK(yaml.code == 2);
  CHECK_THAT(yaml.err, Catch::StartsWith("mechanisms/uw_hexapod.yaml:1:1: error: invalid JSON"));

  run = Run("diff " + good + " nonexistent.json");
  CHECK(run.code == 2);
  CHECK(run.err == "nonexistent.json: error: cannot open 'nonexistent.json': no such file or not readable\n");

  // Standard input is one of the two; not both.
  CHECK(Run("diff - " + good + " < " + good).code == 0);
  CHECK(Run("diff - - < " + good).code == 2);
  CHECK(Run("diff " + good).code == 2);
  CHECK(Run("diff --rtol -1 " + good + " " + good).code == 2);
  CHECK(Run("diff --help").code == 0);

  // The library throws the same InputError.
  try {
    ocmb::io::ReadReportText("{\n \"format\": 1}", "x.json");
    FAIL("no InputError");
  } catch (const ocmb::InputError& e) {
    CHECK(e.line() == 2);
    CHECK(e.column() == 12);
  }
}

TEST_CASE("diff: the fast and the dense method agree on everything but method and rank margins", "[diff]") {
  // Two independent computations of the same analysis (docs/performance.md: the fast path
  // must agree with the paper's dense form): with --strict-margins diff finds
  // only what names them and their matrices' margins.
  DiffOptions strict;
  strict.strict_margins = true;
  for (const char* args : {"mechanisms/uw_hexapod.yaml --scenario top4-stuck",
                           "mechanisms/uw_hexapod.yaml --scenario strut4-lost",
                           "mechanisms/redundant_octopod.yaml --scenario s2-stuck-s5-torque",
                           "mechanisms/three_finger_grasp.yaml --scenario finger1-lost",
                           "mechanisms/planar_five_bar.yaml --scenario a-torque"}) {
    INFO(args);
    const ordered_json fast = Report(args), dense = Report(std::string(args) + " --method dense");
    const std::vector<std::string> paths = Paths(fast, dense, strict);
    CHECK(std::find(paths.begin(), paths.end(), "method") != paths.end());
    for (const std::string& path : paths) {
      INFO(path);
      CHECK((path == "method" || path.rfind("rank_margins.", 0) == 0));
    }
    CHECK(Paths(fast, dense).empty());
  }
}

TEST_CASE("diff: a dense report of every golden case is the same as its approved (fast) one", "[diff]") {
  // Switching method must not fail a golden check: across methods only the
  // rank of a decision made on a matrix of the same name is compared.
  std::ifstream manifest(std::string(ocmb::test::kSourceDir) + "/tests/golden/goldens.txt");
  std::string line;
  int cases = 0;
  while (std::getline(manifest, line)) {
    std::istringstream words(line);
    std::string name, program, command;
    if (!(words >> name >> program >> command) || program != "ocmb" || command != "analyze") continue;
    std::string args;
    std::getline(words, args);
    INFO(name << ":" << args);
    const std::string dense = TempPath("diff_test.dense." + name + ".json");
    REQUIRE(Run("analyze" + args + " --method dense -o " + dense).code == 0);
    const auto r = Run("diff tests/golden/" + name + ".json " + dense);
    INFO(r.out << r.err);
    CHECK(r.code == 0);
    CHECK(Run("diff --strict-margins tests/golden/" + name + ".json " + dense).code == 1);
    ++cases;
  }
  CHECK(cases >= 24);
  // Within one method the margins are compared in full.
  ordered_json a = Report("mechanisms/uw_hexapod.yaml --method dense"), b = a;
  b["rank_margins"]["passive_mobility"]["smallest_kept"] = 0.5;
  CHECK(Paths(a, b) == std::vector<std::string>{"rank_margins.passive_mobility.smallest_kept"});
  // Across methods a changed rank of a decision on the same matrix still counts.
  ordered_json fast = Report("mechanisms/uw_hexapod.yaml");
  REQUIRE(fast["rank_margins"]["dof"]["matrix"] == a["rank_margins"]["dof"]["matrix"]);
  fast["rank_margins"]["dof"]["rank"] = 5;
  CHECK(Paths(fast, a) == std::vector<std::string>{"rank_margins.dof.rank"});
}

TEST_CASE("diff: reports of different kinds are refused, not compared key by key", "[diff]") {
  const auto r = Run("diff tests/golden/uw_hexapod.nominal.json tests/golden/uw_hexapod.scan.json");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "command line: error: different report kinds: A is ocmb-report, B is ocmb-scan; diff compares "
                 "two reports of one kind (two of 'ocmb analyze --format json', or two of 'ocmb scan --format "
                 "json')\n");
  CHECK(Run("diff tests/golden/uw_hexapod.scan.json tests/golden/uw_hexapod.scan.json").code == 0);
}
