// The golden reports (tests/golden/, checked by ctest through `ocmb diff`, one
// test `golden.NAME` per line of tests/golden/goldens.txt, see tests/golden/check)
// are only worth keeping if what they approve is right. This file
//   1. checks that every mechanism in mechanisms/*.yaml and every scenario of
//      it has a golden with the right command, and nothing else is there;
//   2. asserts each golden's key figures (DOF, redundant constraints, stability,
//      task rank, verdict) from a table reasoned from the geometry below;
//   3. checks the subspaces behind them against closed forms computed here from
//      the geometry (strut lines, joint axes), not by the analysis: the range of
//      J̄, the unactuated task motion, and the Stewart relation M J̄ = T with M
//      built here (paper eq. 29, 32).
//
// Other tests that assert the same figures independently, on the shipped file
// or on the same geometry built in code:
//   uw_hexapod.nominal, .top4-stuck
//       cli_test "uw_hexapod: nominal 6 DOF; strut4-top gives the paper's figures";
//       hexapod_test "cubic hexapod nominal: 6 DOF, T = I, J̄ = M⁻¹ (eq. 30)" and
//       "cubic S-P-S hexapod with strut 4's top joint stuck (paper §4, Fig. 2)"
//   uw_hexapod.actuator4-stuck
//       hexapod_test "stuck top axes: the strut's idle spin absorbs one, then DOF drop"
//   uw_hexapod.strut4-lost
//       cli_test "require-tolerated exits 1 on a failing set, 0 on a tolerated one"
//   redundant_octopod.s3-lost, .three-lost; three_finger_grasp.nominal;
//   planar_five_bar.nominal, .c-stuck; general_6_6_hexapod.leg2-top-stuck
//       cli_test "the shipped mechanisms analyse, with their scenarios"
//   redundant_octopod.nominal, .s3-torque, .s3-lost
//       hexapod_test "torque failure and lost strut: unstable on 6 struts, tolerated on 8"
//       (a random 8-strut platform)
//   three_finger_grasp.nominal, .finger2-flex1-stuck
//       grasp_test "a 3-finger point-contact grasp has 3 redundant internal force
//       directions" and "a stuck finger joint limits the object to that finger's
//       remaining mobility" (its own geometry)
// The rest (uw_hexapod's two-actuator and torque cases; every general_6_6_hexapod
// and planar_five_bar scenario; the other octopod and grasp scenarios) are
// asserted here only.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ocmb/io/load/load.hpp"
#include "ocmb/io/report/diff.hpp"
#include "test_paths.hpp"

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kSource = ocmb::test::kSourceDir;
const std::string kGoldenDir = kSource + "/tests/golden";

// NAME → command, from tests/golden/goldens.txt.
std::map<std::string, std::string> Manifest() {
  std::ifstream in(kGoldenDir + "/goldens.txt");
  REQUIRE(in);
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, word, command;
    words >> name;
    while (words >> word) command += (command.empty() ? "" : " ") + word;
    CHECK(out.count(name) == 0);
    out[name] = command;
  }
  return out;
}

json Golden(const std::string& name) {
  std::ifstream in(kGoldenDir + "/" + name + ".json");
  REQUIRE(in);
  return json::parse(in);
}

MatrixXd Matrix(const json& rows) {
  const auto r = static_cast<Eigen::Index>(rows.size());
  const auto c = r ? static_cast<Eigen::Index>(rows[0].size()) : 0;
  MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j)
      M(i, j) = rows[static_cast<size_t>(i)][static_cast<size_t>(j)].get<double>();
  return M;
}

// A list of directions as matrix columns.
MatrixXd Columns(const json& directions) { return Matrix(directions).transpose(); }

// Projector onto the span of the first `rank` left singular vectors.
MatrixXd Projector(const MatrixXd& A, Eigen::Index rank) {
  Eigen::JacobiSVD<MatrixXd> svd(A, Eigen::ComputeFullU);
  const MatrixXd U = svd.matrixU().leftCols(rank);
  return U * U.transpose();
}

Eigen::Index Rank(const MatrixXd& A, double tol = 1e-9) {
  Eigen::JacobiSVD<MatrixXd> svd(A);
  const VectorXd s = svd.singularValues();
  Eigen::Index r = 0;
  while (r < s.size() && s[r] > tol * s[0]) ++r;
  return r;
}

// Distance between the spans of A and B (each of the given dimension).
double Gap(const MatrixXd& A, const MatrixXd& B, Eigen::Index rank) {
  return (Projector(A, rank) - Projector(B, rank)).norm();
}

// Orthonormal basis of N(A).
MatrixXd NullSpace(const MatrixXd& A) {
  Eigen::JacobiSVD<MatrixXd> svd(A, Eigen::ComputeFullV);
  return svd.matrixV().rightCols(A.cols() - Rank(A));
}

// Twists V = [ω; v] of the payload origin O, in file units.
VectorXd Turn(const Vector3d& u, const Vector3d& q, const Vector3d& O) {
  VectorXd V(6);
  V << u, u.cross(O - q);
  return V;
}
VectorXd Slide(const Vector3d& u) {
  VectorXd V(6);
  V << Vector3d::Zero(), u;
  return V;
}

// Reports give unactuated_task_motion on the dimensionless problem, [ω; v/L].
MatrixXd Dimensionless(MatrixXd V, double L) {
  V.bottomRows(3) /= L;
  return V;
}

MatrixXd Stack(const std::vector<VectorXd>& columns) {
  MatrixXd M(6, static_cast<Eigen::Index>(columns.size()));
  for (size_t c = 0; c < columns.size(); ++c) M.col(static_cast<Eigen::Index>(c)) = columns[c];
  return M;
}

ocmb::Mechanism Load(const std::string& stem) {
  return ocmb::io::LoadMechanismFile(kSource + "/mechanisms/" + stem + ".yaml").mechanism;
}

// The Stewart platform's strut geometry, in file units, computed here.
struct Struts {
  std::map<std::string, int> index;  // strut name → row
  std::vector<Vector3d> base, top, u;
  Vector3d O;
  double L = 1;

  explicit Struts(const ocmb::Mechanism& m) : O(m.p_BO_B), L(m.characteristic_length) {
    REQUIRE(m.hexapod);
    for (const ocmb::StrutGeometry& s : m.hexapod->struts) {
      index[s.chain] = static_cast<int>(base.size());
      base.push_back(s.p_BB_B);
      top.push_back(s.p_BT_B);
      u.push_back((s.p_BT_B - s.p_BB_B).normalized());
    }
  }
  // Row of M (eq. 29): the strut's length rate per payload twist, [(r × u)ᵀ, uᵀ].
  Eigen::RowVectorXd Row(const std::string& strut) const {
    const int i = index.at(strut);
    Eigen::RowVectorXd row(6);
    row << (top[i] - O).cross(u[i]).transpose(), u[i].transpose();
    return row;
  }
  MatrixXd Rows(const std::vector<std::string>& struts) const {
    MatrixXd M(static_cast<Eigen::Index>(struts.size()), 6);
    for (size_t k = 0; k < struts.size(); ++k) M.row(static_cast<Eigen::Index>(k)) = Row(struts[k]);
    return M;
  }
  // Struts of the actuator rows of T, from the report's active_joints.
  MatrixXd RowsOf(const json& active_joints) const {
    std::vector<std::string> struts;
    for (const auto& j : active_joints) {
      const std::string name = j.get<std::string>();
      struts.push_back(name.substr(0, name.find('-')));
    }
    return Rows(struts);
  }
};

std::vector<std::string> Except(const std::vector<std::string>& all, const std::set<std::string>& gone) {
  std::vector<std::string> out;
  for (const std::string& s : all)
    if (!gone.count(s)) out.push_back(s);
  return out;
}

// Checks range(J̄) of a golden against expected twists (file units).
void CheckMobility(const json& g, const MatrixXd& expected) {
  const Eigen::Index dof = g["dof"].get<Eigen::Index>();
  REQUIRE(Rank(expected) == dof);
  CHECK(Gap(Matrix(g["Jbar"]), expected, dof) < 1e-8);
}

// Checks a golden's unactuated task motion against expected twists (file units).
void CheckUnactuated(const json& g, const MatrixXd& expected) {
  const MatrixXd reported = Columns(g["unactuated_task_motion"]);
  REQUIRE(reported.cols() == expected.cols());
  CHECK(Gap(reported, Dimensionless(expected, g["characteristic_length"].get<double>()), expected.cols()) <
        1e-8);
}

// Eq. (32): M J̄ = T with M built here for the rows of T.
void CheckStewart(const json& g, const Struts& s) {
  const MatrixXd M = s.RowsOf(g["active_joints"]);
  const MatrixXd T = Matrix(g["T"]), Jbar = Matrix(g["Jbar"]);
  if (T.cols() == 0) return;
  CHECK((M * Jbar - T).norm() < 1e-9 * (1 + M.norm()));
}

struct Figures {
  const char* golden;
  int dof, redundant;
  bool stable;
  int task_rank;
  bool tolerated;
};

// Reasoned from the geometry, not copied from the program (the tests below
// check the subspaces behind each row). Hexapods: a strut whose actuator is
// locked keeps its length, one constraint m_i·V = 0 per strut (row i of M);
// a free actuator (torque failure) or a lost strut constrains nothing.
// redundant = active joints (stuck ones included) − columns of T.
const Figures kFigures[] = {
    // uw_hexapod: 6 S-P-S struts, task rx, ry.
    {"uw_hexapod.nominal", 6, 0, true, 2, true},
    // Strut 4 rigid with the payload: turns about its base point, slides along itself.
    {"uw_hexapod.top4-stuck", 4, 2, true, 2, true},
    // One length fixed: V ⟂ m4, a hyperplane that still reaches rx, ry.
    {"uw_hexapod.actuator4-stuck", 5, 1, true, 2, true},
    // Two lengths fixed (struts 1 and 4 not parallel): 4 DOF, rx, ry still reached.
    {"uw_hexapod.two-actuators-stuck", 4, 2, true, 2, true},
    // Five locked struts leave one twist free: unstable; 5 actuators move 5 DOF.
    {"uw_hexapod.actuator4-torque", 5, 0, false, 2, false},
    {"uw_hexapod.strut4-lost", 5, 0, false, 2, false},
    // redundant_octopod: 8 U-P-S struts, no task (all six nominal DOF required).
    {"redundant_octopod.nominal", 6, 2, true, 6, true},
    {"redundant_octopod.s3-torque", 6, 1, true, 6, true},
    {"redundant_octopod.s3-lost", 6, 1, true, 6, true},
    // The six struts left (s1 s2 s4 s5 s6 s8) come in centrally symmetric
    // pairs and are a singular configuration: their lines span only 5
    // dimensions (checked below), so one twist stays free, and the six
    // actuator rates obey one relation.
    {"redundant_octopod.s3-s7-lost", 5, 1, false, 5, false},
    {"redundant_octopod.three-lost", 5, 0, false, 5, false},
    // s2's length fixed (5 DOF), s5 free; 7 active joints for 5 columns of T.
    {"redundant_octopod.s2-stuck-s5-torque", 5, 2, true, 5, false},
    // general_6_6_hexapod: U-P-S, task all six, within its ±60 mm stroke at the pose.
    {"general_6_6_hexapod.nominal", 6, 0, true, 6, true},
    // Leg 2 rigid with the payload: its universal joint's 2 turns + slide.
    {"general_6_6_hexapod.leg2-top-stuck", 3, 3, true, 3, false},
    {"general_6_6_hexapod.leg5-actuator-stuck", 5, 1, true, 5, false},
    {"general_6_6_hexapod.leg3-lost", 5, 0, false, 5, false},
    // planar_five_bar: task x, y of the payload origin O (the right chain's joint e).
    // Nominal: the right chain's c, d place O anywhere in the plane (2 DOF).
    {"planar_five_bar.nominal", 2, 0, true, 2, true},
    // c stuck: O turns about d only (a four-bar, 1 DOF); a, c both active.
    {"planar_five_bar.c-stuck", 1, 1, true, 1, false},
    // a free: with c locked the four-bar a-b-e-d still moves: unstable.
    {"planar_five_bar.a-torque", 1, 0, false, 1, false},
    // d stuck: the right links are one, O turns about c (1 DOF).
    {"planar_five_bar.elbow-stuck", 1, 1, true, 1, false},
    // three_finger_grasp: 3 fingers of 3 active revolutes, point contacts
    // (spherical); 9 actuators for 6 DOF: 3 squeezing internal forces.
    {"three_finger_grasp.nominal", 6, 3, true, 6, true},
    // Finger 2 keeps 5 axes, so the object keeps 5 DOF.
    {"three_finger_grasp.finger2-flex1-stuck", 5, 4, true, 5, false},
    // Tips 1, 2 fixed and tip 3 on its abduction circle hold the object (checked below).
    {"three_finger_grasp.finger3-abduct-torque", 6, 2, true, 6, true},
    // Two fixed tips leave the turn about the line through them: unstable;
    // the tips' rates obey one rigid-body relation (6 actuators, 5 columns of T).
    {"three_finger_grasp.finger1-lost", 5, 1, false, 5, false},
    // mirror_octopod: 8 U-P-S struts in four crossing pairs, task rx, ry; the
    // verdicts also need the load held and the rates reached, asserted from
    // the strut lines and the limits below ("mirror_octopod goldens").
    {"mirror_octopod.nominal", 6, 2, true, 2, true},
    // random_octopod: 8 struts in general position (scripts/random-platform 8 1), no task.
    {"random_octopod.nominal", 6, 2, true, 6, true},
    {"mirror_octopod.strut3-lost", 6, 1, true, 2, true},
    {"mirror_octopod.strut3-torque", 6, 1, true, 2, true},
    // Opposite struts gone: the six left come in centrally symmetric pairs, singular (as in the octopod).
    {"mirror_octopod.strut3-strut7-lost", 5, 1, false, 2, false},
    // A whole pair gone: six struts in three pairs, a regular Gough-Stewart platform.
    {"mirror_octopod.strut3-strut4-lost", 6, 0, true, 2, true},
    // strut2's length fixed: 5 DOF, 8 active joints for 5 columns of T.
    {"mirror_octopod.strut2-stuck", 5, 3, true, 2, true},
};

}  // namespace

TEST_CASE("every mechanism and scenario has a golden report with its command", "[golden]") {
  const auto manifest = Manifest();
  std::set<std::string> expected;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kSource + "/mechanisms"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  REQUIRE(files.size() >= 5);
  for (const fs::path& file : files) {
    const std::string stem = file.stem().string();
    const ocmb::io::LoadedMechanism loaded = ocmb::io::LoadMechanismFile(file.string());
    std::vector<std::pair<std::string, std::string>> wanted = {
        {stem + ".nominal", "ocmb analyze mechanisms/" + stem + ".yaml --format json"}};
    for (const auto& [scenario, faults] : loaded.scenarios)
      wanted.push_back({stem + "." + scenario, "ocmb analyze mechanisms/" + stem + ".yaml --scenario " +
                                                   scenario + " --format json"});
    wanted.push_back({stem + ".scan", "ocmb scan mechanisms/" + stem + ".yaml --max-faults 1 --format json"});
    for (const auto& [name, command] : wanted) {
      INFO("add to tests/golden/goldens.txt: " << name << "  " << command
                                               << "\n  then run scripts/update-goldens " << name);
      expected.insert(name);
      REQUIRE(manifest.count(name) == 1);
      CHECK(manifest.at(name) == command);
      CHECK(fs::exists(kGoldenDir + "/" + name + ".json"));
    }
  }
  expected.insert("uw_hexapod.actuator-scan");  // the paper's actuator-only question, beside the rest
  for (const auto& [name, command] : manifest) {
    INFO(name << ": a golden for a mechanism or scenario that no longer exists");
    CHECK(expected.count(name) == 1);
  }
  for (const auto& entry : fs::directory_iterator(kGoldenDir)) {
    const std::string file = entry.path().filename().string();
    if (entry.path().extension() != ".json" || file.find(".received.json") != std::string::npos) continue;
    INFO(file << " is not in tests/golden/goldens.txt");
    CHECK(manifest.count(file.substr(0, file.size() - 5)) == 1);
  }
}

bool IsScanGolden(const std::string& name) {
  return (name.size() > 5 && name.compare(name.size() - 5, 5, ".scan") == 0) ||
         name.find("-scan") != std::string::npos;
}

TEST_CASE("every golden is a valid report and a copy of itself", "[golden]") {
  for (const auto& [name, command] : Manifest()) {
    INFO(name);
    const auto report = ocmb::io::ReadReportFile(kGoldenDir + "/" + name + ".json");
    CHECK(ocmb::io::DiffReports(report, report).empty());
    // Deterministic: no paths, no times (docs/diff-merge.md "Golden reports").
    const std::string text = report.dump();
    CHECK(text.find(kSource) == std::string::npos);
    CHECK(text.find("/tmp") == std::string::npos);
  }
}

TEST_CASE("golden figures: DOF, redundant constraints, stability, task rank, verdict", "[golden]") {
  std::set<std::string> covered;
  for (const Figures& f : kFigures) {
    INFO(f.golden);
    covered.insert(f.golden);
    const json g = Golden(f.golden);
    CHECK(g["dof"] == f.dof);
    CHECK(g["redundant_constraints"] == f.redundant);
    CHECK(g["internal_force"]["redundant_dimension"] == f.redundant);
    CHECK(g["stable"] == f.stable);
    CHECK(g["unactuated_task_motion"].size() == (f.stable ? 0u : 1u));
    CHECK(g["task"]["rank"] == f.task_rank);
    CHECK(g["verdict"]["tolerated"] == f.tolerated);
    CHECK(g["T"][0].size() == static_cast<size_t>(g["counts"]["active"].get<int>() - f.redundant));
  }
  for (const auto& [name, command] : Manifest()) {
    if (IsScanGolden(name)) continue;  // see "scan goldens" below
    INFO(name << ": add its figures to kFigures");
    CHECK(covered.count(name) == 1);
  }
}

// Single faults, reasoned per mechanism (joint granularity, K = 1):
// - uw_hexapod (task rx, ry): per strut a stuck base, actuator or top joint
//   keeps rx, ry (the payload still turns about a point); a torque failure or
//   a lost strut leaves 5 struts: unstable. 18 tolerated, 12 failing.
// - redundant_octopod (no task: all 6 DOF required): torque or loss of one of
//   8 struts is covered by the 2 redundant constraints (16); any stuck joint
//   costs DOF (24 failing).
// - three_finger_grasp (task: all six): one torque failure is covered by the 3
//   redundant constraints (9); a stuck joint limits the object to that finger's
//   5 (or, contact stuck, 3) DOF; a lost finger leaves two point contacts,
//   which cannot resist a turn about the line through them (unstable).
// - planar_five_bar (task x, y, 2 DOF): every stuck joint costs the DOF, every
//   torque failure or lost chain frees the linkage: 0 of 9.
// - general_6_6_hexapod (task: all six): any stuck joint costs DOF, any torque
//   failure or lost leg leaves 5: 0 of 30.
// - mirror_octopod (task rx, ry with load and rates): a stuck base, a stuck
//   actuator, a torque failure or a lost strut keep rx, ry within the limits
//   (the golden figures below); a stuck top joint leaves the payload turning
//   about that strut's base joint, far from the mirror, which needs too much
//   strut speed for the rates (asserted in "mirror_octopod goldens"): 32 of 40.
// - random_octopod (no task): as the redundant octopod, 16 of 40; and its
//   mean r² is Cauchy–Binet's: the 8 torque failures and 8 lost struts each
//   average C(7,6)/C(8,6) = 1/4, the 24 stuck joints (a DOF lost) count 0.
TEST_CASE("scan goldens: single-fault counts and the actuator-only scan", "[golden]") {
  const std::vector<std::tuple<std::string, int, int, int>> counts = {
      {"uw_hexapod.scan", 30, 18, 0},      {"redundant_octopod.scan", 40, 16, 0},
      {"three_finger_grasp.scan", 24, 9, 0}, {"planar_five_bar.scan", 9, 0, 0},
      {"general_6_6_hexapod.scan", 30, 0, 0},  {"mirror_octopod.scan", 40, 32, 0},
      {"random_octopod.scan", 40, 16, 0}};
  for (const auto& [name, sets, tolerated, order] : counts) {
    INFO(name);
    const json g = Golden(name);
    CHECK(g["format"] == "ocmb-scan");
    CHECK(g["by_size"][0]["sets"] == sets);
    CHECK(g["by_size"][0]["tolerated"] == tolerated);
    CHECK(g["fault_tolerance_order"] == order);
  }
  CHECK(Golden("random_octopod.scan")["by_size"][0]["r2"]["mean"].get<double>() ==
        Approx((8 * 0.25 + 8 * 0.25) / 40).epsilon(1e-11));
  const json grasp = Golden("three_finger_grasp.scan");  // kept: the loop must not outlive it
  for (const auto& f : grasp["minimal_failing_sets"]) {
    const std::string fault = f[0].get<std::string>();
    CHECK(fault.find(":torque") == std::string::npos);  // torque failures are all tolerated
  }
  // Order 3, failing sets = two parallel strut pairs (tests/unit/faults/scan_test.cpp derives it from the strut lines).
  const json a = Golden("uw_hexapod.actuator-scan");
  CHECK(a["fault_tolerance_order"] == 3);
  CHECK(a["minimal_failing_sets"].size() == 3);
  CHECK(a["by_size"][3]["failing"] == 3);
  CHECK(a["by_size"][4]["failing"] == 6);
}

TEST_CASE("uw_hexapod goldens: mobility and unactuated motion from the strut lines", "[golden]") {
  const ocmb::Mechanism m = Load("uw_hexapod");
  const Struts s(m);
  const std::vector<std::string> all = {"strut1", "strut2", "strut3", "strut4", "strut5", "strut6"};
  REQUIRE(Rank(s.Rows(all)) == 6);
  const int i4 = s.index.at("strut4");

  CheckMobility(Golden("uw_hexapod.nominal"), MatrixXd::Identity(6, 6));
  // Strut 4 rigid with the payload: turns about its base point, slides along it.
  CheckMobility(Golden("uw_hexapod.top4-stuck"),
                Stack({Turn(Vector3d::UnitX(), s.base[i4], s.O), Turn(Vector3d::UnitY(), s.base[i4], s.O),
                       Turn(Vector3d::UnitZ(), s.base[i4], s.O), Slide(s.u[i4])}));
  CheckMobility(Golden("uw_hexapod.actuator4-stuck"), NullSpace(s.Rows({"strut4"})));
  CheckMobility(Golden("uw_hexapod.two-actuators-stuck"), NullSpace(s.Rows({"strut1", "strut4"})));
  // Task rows rx, ry of those mobilities: still rank 2.
  CHECK(Rank(NullSpace(s.Rows({"strut1", "strut4"})).topRows(2)) == 2);
  for (const char* name : {"uw_hexapod.actuator4-torque", "uw_hexapod.strut4-lost"}) {
    INFO(name);
    CheckUnactuated(Golden(name), NullSpace(s.Rows(Except(all, {"strut4"}))));
  }
  for (const char* name :
       {"uw_hexapod.nominal", "uw_hexapod.top4-stuck", "uw_hexapod.actuator4-stuck",
        "uw_hexapod.two-actuators-stuck", "uw_hexapod.actuator4-torque", "uw_hexapod.strut4-lost"}) {
    INFO(name);
    CheckStewart(Golden(name), s);
  }
}

TEST_CASE("redundant_octopod goldens: which struts hold the payload", "[golden]") {
  const ocmb::Mechanism m = Load("redundant_octopod");
  const Struts s(m);
  const std::vector<std::string> all = {"s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8"};
  CHECK(Rank(s.Rows(all)) == 6);
  CHECK(Rank(s.Rows(Except(all, {"s3"}))) == 6);  // s3-torque, s3-lost: stable, 6 DOF
  // s3-s7-lost: the six struts left are singular (their lines span 5 dimensions).
  const MatrixXd six = s.Rows(Except(all, {"s3", "s7"}));
  CHECK(Rank(six) == 5);
  CheckUnactuated(Golden("redundant_octopod.s3-s7-lost"), NullSpace(six));
  CheckUnactuated(Golden("redundant_octopod.three-lost"), NullSpace(s.Rows(Except(all, {"s1", "s4", "s6"}))));
  // s2 stuck and s5 free: the seven locked struts hold the payload; s2's length is fixed.
  CHECK(Rank(s.Rows(Except(all, {"s5"}))) == 6);
  CheckMobility(Golden("redundant_octopod.s2-stuck-s5-torque"), NullSpace(s.Rows({"s2"})));
  for (const char* name :
       {"redundant_octopod.nominal", "redundant_octopod.s3-torque", "redundant_octopod.s3-lost"}) {
    INFO(name);
    CheckMobility(Golden(name), MatrixXd::Identity(6, 6));
  }
  for (const auto& [name, command] : Manifest()) {
    if (name.rfind("redundant_octopod.", 0) != 0 || IsScanGolden(name)) continue;
    INFO(name);
    CheckStewart(Golden(name), s);
    CHECK(Golden(name)["hexapod"]["within_stroke"] == true);  // analysed at its home pose
  }
}

TEST_CASE("general_6_6_hexapod goldens: stroke at the pose, stuck leg, lost leg", "[golden]") {
  const ocmb::Mechanism m = Load("general_6_6_hexapod");
  const Struts s(m);
  const std::vector<std::string> all = {"leg1", "leg2", "leg3", "leg4", "leg5", "leg6"};
  REQUIRE(Rank(s.Rows(all)) == 6);

  // Nominal: tolerated because every leg is within ±60 mm of its home length.
  const json nominal = Golden("general_6_6_hexapod.nominal");
  double farthest = 0;
  for (const ocmb::StrutGeometry& strut : m.hexapod->struts) {
    INFO(strut.chain);
    const double d = (strut.p_BT_B - strut.p_BB_B).norm() - strut.home_length;
    CHECK(std::abs(d) < 60);
    farthest = std::max(farthest, std::abs(d));
  }
  CHECK(farthest > 1);  // the pose is away from home, so the check means something
  CHECK(nominal["hexapod"]["within_stroke"] == true);
  CheckMobility(nominal, MatrixXd::Identity(6, 6));

  // Leg 2's top stuck: leg 2 and the payload are one body on leg 2's universal
  // joint (first axis horizontal ⟂ the leg at home, second = first × leg at the
  // pose, docs/file-format.md) and its prismatic actuator.
  const int i2 = s.index.at("leg2");
  const Vector3d home_top = Vector3d(0, 0, 400) + Vector3d(32.2, 201.2, 0);  // home pose: no rotation
  const Vector3d first = Vector3d::UnitZ().cross((home_top - s.base[i2]).normalized()).normalized();
  const Vector3d second = first.cross(s.u[i2]).normalized();
  CheckMobility(Golden("general_6_6_hexapod.leg2-top-stuck"),
                Stack({Turn(first, s.base[i2], s.O), Turn(second, s.base[i2], s.O), Slide(s.u[i2])}));
  CheckMobility(Golden("general_6_6_hexapod.leg5-actuator-stuck"), NullSpace(s.Rows({"leg5"})));
  CheckUnactuated(Golden("general_6_6_hexapod.leg3-lost"), NullSpace(s.Rows(Except(all, {"leg3"}))));
  for (const auto& [name, command] : Manifest()) {
    if (name.rfind("general_6_6_hexapod.", 0) != 0 || IsScanGolden(name)) continue;
    INFO(name);
    CheckStewart(Golden(name), s);
  }
}

TEST_CASE("planar_five_bar goldens: the payload's planar twists in closed form", "[golden]") {
  // a, c on the ground; b on the left link; d on the right; O = e on the payload.
  const Vector3d a(0, 0, 0), b(0.1, 0.6, 0), c(0.9, 0, 0), d(1.0, 0.55, 0), O(0.5, 0.8, 0),
      z = Vector3d::UnitZ();
  REQUIRE(Load("planar_five_bar").p_BO_B.isApprox(O));
  // The payload is the left distal link: for a velocity v of O, solve the left
  // chain's rates (a, b) from v = ȧ z×(O−a) + ḃ z×(O−b); then ω = ȧ + ḃ.
  auto twist = [&](const Vector3d& v) {
    Eigen::Matrix2d A;
    A << z.cross(O - a).head<2>(), z.cross(O - b).head<2>();
    const Eigen::Vector2d rates = A.fullPivLu().solve(v.head<2>());
    VectorXd V(6);
    V << 0, 0, rates.sum(), v;
    return V;
  };
  // Nominal: the right chain's c and d move O anywhere in the plane.
  CheckMobility(Golden("planar_five_bar.nominal"),
                Stack({twist(Vector3d::UnitX()), twist(Vector3d::UnitY())}));
  // c stuck: O turns about d; d stuck: about c; a free (c locked): about d, unactuated.
  CheckMobility(Golden("planar_five_bar.c-stuck"), Stack({twist(z.cross(O - d))}));
  CheckMobility(Golden("planar_five_bar.elbow-stuck"), Stack({twist(z.cross(O - c))}));
  CheckUnactuated(Golden("planar_five_bar.a-torque"), Stack({twist(z.cross(O - d))}));
  // Planar: the 3 out-of-plane constraint rows are dependent in every case.
  for (const char* name : {"planar_five_bar.nominal", "planar_five_bar.c-stuck", "planar_five_bar.a-torque",
                           "planar_five_bar.elbow-stuck"}) {
    INFO(name);
    const json g = Golden(name);
    CHECK(g["internal_force"]["dependent_dimension"] == 3);
    CHECK(g["internal_force"]["resolvable"] == false);
  }
}

// min x_last subject to A x ≤ b, by enumerating the vertices of the feasible set
// (every choice of p = cols rows met with equality, kept when feasible): an
// exact linear programme for the few variables of the capacity checks below.
// +inf when no vertex is feasible.
double MinimumByVertices(const MatrixXd& A, const VectorXd& b) {
  const int m = static_cast<int>(A.rows()), p = static_cast<int>(A.cols());
  std::vector<int> rows(static_cast<size_t>(p));
  for (int i = 0; i < p; ++i) rows[static_cast<size_t>(i)] = i;
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    MatrixXd S(p, p);
    VectorXd r(p);
    for (int i = 0; i < p; ++i) {
      S.row(i) = A.row(rows[static_cast<size_t>(i)]);
      r[i] = b[rows[static_cast<size_t>(i)]];
    }
    const Eigen::FullPivLU<MatrixXd> lu(S);
    if (lu.isInvertible()) {
      const VectorXd x = lu.solve(r);
      if (((A * x - b).array() <= 1e-9 * (1 + b.cwiseAbs().maxCoeff())).all()) best = std::min(best, x[p - 1]);
    }
    int i = p - 1;  // next combination of rows
    while (i >= 0 && rows[static_cast<size_t>(i)] == m - p + i) --i;
    if (i < 0) break;
    ++rows[static_cast<size_t>(i)];
    for (int j = i + 1; j < p; ++j) rows[static_cast<size_t>(j)] = rows[static_cast<size_t>(j - 1)] + 1;
  }
  return best;
}

// min t with x = x0 + N z (z free) and t·lo_i ≤ x_i ≤ t·hi_i: the utilization of
// the affine set x0 + range(N) against the limits [lo, hi].
double Utilization(const VectorXd& x0, const MatrixXd& N, const VectorXd& lo, const VectorXd& hi) {
  const Eigen::Index n = x0.size(), q = N.cols();
  MatrixXd A(2 * n, q + 1);
  VectorXd b(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.row(2 * i) << N.row(i), -hi[i];  //  x_i ≤ t·hi_i
    b[2 * i] = -x0[i];
    A.row(2 * i + 1) << -N.row(i), lo[i];  // −x_i ≤ −t·lo_i
    b[2 * i + 1] = x0[i];
  }
  return MinimumByVertices(A, b);
}

TEST_CASE("mirror_octopod goldens: load and rate utilization from the strut lines and limits", "[golden]") {
  // The file's data, restated: 2 kN and 10 mm/s (strut3: −1.5 kN to +2.5 kN),
  // 50 kg at 0.12 m above the payload origin, a ±[60 60 20 N·m, 500 500 250 N]
  // box, ± 0.02 rad/s about x and y.
  const ocmb::Mechanism m = Load("mirror_octopod");
  const Struts s(m);
  const std::vector<std::string> all = {"strut1", "strut2", "strut3", "strut4",
                                        "strut5", "strut6", "strut7", "strut8"};
  const double g = 9.80665, mass = 50, rate = 1.146 * 3.14159265358979323846 / 180;
  VectorXd w0(6);  // the weight as [torque; force] at the payload origin (com straight above it)
  w0 << 0, 0, 0, 0, 0, -mass * g;
  const double half[6] = {60, 60, 20, 500, 500, 250};
  struct Case {
    const char* golden;
    std::set<std::string> gone, stuck;  // lost or free struts; stuck actuators
  };
  const Case cases[] = {{"mirror_octopod.nominal", {}, {}},
                        {"mirror_octopod.strut3-lost", {"strut3"}, {}},
                        {"mirror_octopod.strut3-torque", {"strut3"}, {}},
                        {"mirror_octopod.strut3-strut4-lost", {"strut3", "strut4"}, {}},
                        {"mirror_octopod.strut2-stuck", {}, {"strut2"}}};
  for (const Case& c : cases) {
    INFO(c.golden);
    const json report = Golden(c.golden);
    const std::vector<std::string> present = Except(all, c.gone);
    std::vector<std::string> moving;  // the struts whose force and rate are limited
    for (const std::string& strut : present)
      if (!c.stuck.count(strut)) moving.push_back(strut);
    const MatrixXd M = s.Rows(present), M_moving = s.Rows(moving);
    REQUIRE(Rank(M) == 6);
    VectorXd lo(static_cast<Eigen::Index>(moving.size())), hi(lo.size());
    for (size_t i = 0; i < moving.size(); ++i) {
      const bool weak = moving[i] == "strut3";
      lo[static_cast<Eigen::Index>(i)] = weak ? -1500 : -2000;
      hi[static_cast<Eigen::Index>(i)] = weak ? 2500 : 2000;
    }
    // Load: Σ_present M_iᵀ τ_i = f = −w at every vertex (a stuck strut's τ is its jam's reaction,
    // unlimited), so the moving struts' τ = τ0 + N z with N spanning the rest.
    double worst = 0;
    for (int vertex = 0; vertex < 64; ++vertex) {
      VectorXd w = w0;
      for (int k = 0; k < 6; ++k) w[k] += (vertex >> k & 1 ? 1 : -1) * half[k];
      const MatrixXd Mt = M.transpose();
      const Eigen::FullPivLU<MatrixXd> lu(Mt);
      const VectorXd tau0 = Mt.completeOrthogonalDecomposition().solve(-w);
      MatrixXd N = lu.kernel();
      if (lu.rank() == Mt.cols()) N = MatrixXd::Zero(Mt.cols(), 0);
      std::vector<Eigen::Index> rows;  // the moving struts' rows in τ over `present`
      for (size_t i = 0; i < present.size(); ++i)
        if (!c.stuck.count(present[i])) rows.push_back(static_cast<Eigen::Index>(i));
      VectorXd x0(static_cast<Eigen::Index>(rows.size()));
      MatrixXd Nm(x0.size(), N.cols());
      for (size_t i = 0; i < rows.size(); ++i) {
        x0[static_cast<Eigen::Index>(i)] = tau0[rows[i]];
        Nm.row(static_cast<Eigen::Index>(i)) = N.row(rows[i]);
      }
      worst = std::max(worst, Utilization(x0, Nm, lo, hi));
    }
    const json& cap = report["capacity"];
    CHECK(cap["load_utilization"].get<double>() == Approx(worst).epsilon(1e-9));
    CHECK(cap["load_holds"] == (worst <= 1));
    // Rates: θ̇_i = M_i V for the moving struts, 0 for a stuck one; S V = ẋ at every vertex.
    double worst_rate = 0;
    for (int vertex = 0; vertex < 4; ++vertex) {
      MatrixXd E = MatrixXd::Zero(2 + static_cast<Eigen::Index>(c.stuck.size()), 6);
      VectorXd e = VectorXd::Zero(E.rows());
      E(0, 0) = E(1, 1) = 1;
      e[0] = (vertex & 1 ? 1 : -1) * rate;
      e[1] = (vertex & 2 ? 1 : -1) * rate;
      int row = 2;
      for (const std::string& strut : c.stuck) E.row(row++) = s.Row(strut);
      const VectorXd V0 = E.completeOrthogonalDecomposition().solve(e);
      const MatrixXd Z = NullSpace(E);
      worst_rate = std::max(worst_rate, Utilization(M_moving * V0, M_moving * Z, -0.01 * VectorXd::Ones(lo.size()),
                                                    0.01 * VectorXd::Ones(lo.size())));
    }
    CHECK(cap["rate_utilization"].get<double>() == Approx(worst_rate).epsilon(1e-9));
    CHECK(cap["rates_reached"] == (worst_rate <= 1));
    CHECK(report["verdict"]["tolerated"] == (worst <= 1 && worst_rate <= 1));
    if (c.stuck.empty()) {  // the minimum-norm forces: the least-norm τ with Mᵀ τ = f
      const VectorXd tau = M.transpose().completeOrthogonalDecomposition().solve(-w0);
      std::vector<double> reported;
      for (const auto& x : cap["actuator_forces"])
        if (!x.is_null()) reported.push_back(x.get<double>());
      REQUIRE(reported.size() == static_cast<size_t>(tau.size()));
      for (size_t i = 0; i < reported.size(); ++i) CHECK(reported[i] == Approx(tau[static_cast<Eigen::Index>(i)]).margin(1e-6));
    }
  }
  // strut1's top stuck: the payload turns about strut1's base universal joint (first axis horizontal
  // ⟂ the strut at home, the pose; second = first × strut) and slides along it. Every strut's
  // rate is M_i V; S V = ẋ leaves one free parameter. The scan's worst rate is this set's.
  {
    const int i1 = s.index.at("strut1");
    const Vector3d first = Vector3d::UnitZ().cross(s.u[i1]).normalized(), second = first.cross(s.u[i1]).normalized();
    const MatrixXd mobility = Stack({Turn(first, s.base[i1], s.O), Turn(second, s.base[i1], s.O), Slide(s.u[i1])});
    const MatrixXd M = s.Rows(all);
    double worst_rate = 0;
    for (int vertex = 0; vertex < 4; ++vertex) {
      VectorXd e(2);
      e << (vertex & 1 ? 1 : -1) * rate, (vertex & 2 ? 1 : -1) * rate;
      const MatrixXd S_mobility = mobility.topRows(2);
      const VectorXd q0 = S_mobility.completeOrthogonalDecomposition().solve(e);
      worst_rate = std::max(worst_rate, Utilization(M * mobility * q0, M * mobility * NullSpace(S_mobility),
                                                    -0.01 * VectorXd::Ones(8), 0.01 * VectorXd::Ones(8)));
    }
    const json scan = Golden("mirror_octopod.scan");
    CHECK(scan["by_size"][0]["worst_rate_set"] == json::array({"strut1-top"}));
    CHECK(scan["by_size"][0]["worst_rate_utilization"].get<double>() == Approx(worst_rate).epsilon(1e-9));
    CHECK(worst_rate > 1);
  }
  // Opposite struts 3 and 7 gone: the six left are singular, the weight pushes along the free twist.
  const MatrixXd six = s.Rows(Except(all, {"strut3", "strut7"}));
  CHECK(Rank(six) == 5);
  const json lost = Golden("mirror_octopod.strut3-strut7-lost");
  CheckUnactuated(lost, NullSpace(six));
  CHECK(lost["capacity"]["load_utilization"].is_null());
  CHECK(lost["capacity"]["load_along_unactuated_motion"] == true);
  CHECK(lost["verdict"]["status"] == "not_tolerated");
  for (const auto& [name, command] : Manifest()) {
    if (name.rfind("mirror_octopod.", 0) != 0 || IsScanGolden(name)) continue;
    INFO(name);
    CheckStewart(Golden(name), s);
  }
}

TEST_CASE("three_finger_grasp goldens: contacts, a stuck finger joint, a lost finger", "[golden]") {
  const ocmb::Mechanism m = Load("three_finger_grasp");
  const Vector3d O = m.p_BO_B;
  std::vector<Vector3d> tip;
  for (const ocmb::Chain& finger : m.chains) tip.push_back(*finger.joints.back().p_BJ_B);  // the contact
  REQUIRE(tip.size() == 3);

  // Nominal and finger 3's abduction free: fixed tips 1, 2 and tip 3 on its
  // abduction circle (about z through finger 3's root) admit no twist V of the
  // object: the 9 equations v_tip = v + ω × (tip − O) in the 7 unknowns (V, ȧ3).
  const ocmb::Joint& abduct3 = m.chains[2].joints[0];
  MatrixXd E = MatrixXd::Zero(9, 7);
  for (int f = 0; f < 3; ++f) {
    const Vector3d r = tip[static_cast<size_t>(f)] - O;
    Eigen::Matrix3d cross_r;  // ω × r = −[r]× ω
    cross_r << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
    E.block<3, 3>(3 * f, 0) = cross_r;
    E.block<3, 3>(3 * f, 3) = Eigen::Matrix3d::Identity();
  }
  E.block<3, 1>(6, 6) = -abduct3.axes[0].u_B.cross(tip[2] - abduct3.axes[0].p_BQ_B);
  CHECK(Rank(E) == 7);              // finger3-abduct-torque: stable
  CHECK(Rank(E.leftCols(6)) == 6);  // nominal: stable

  // Finger 2 with flex1 stuck: the object keeps finger 2's other 5 axes.
  std::vector<VectorXd> finger2;
  for (const ocmb::Joint& j : m.chains[1].joints) {
    if (j.name == "flex1") continue;
    for (const ocmb::Axis& axis : j.axes) {
      REQUIRE(axis.kind == ocmb::AxisKind::kRevolute);
      finger2.push_back(Turn(axis.u_B, axis.p_BQ_B, O));
    }
  }
  REQUIRE(finger2.size() == 5);
  CheckMobility(Golden("three_finger_grasp.finger2-flex1-stuck"), Stack(finger2));
  CheckMobility(Golden("three_finger_grasp.nominal"), MatrixXd::Identity(6, 6));
  CheckMobility(Golden("three_finger_grasp.finger3-abduct-torque"), MatrixXd::Identity(6, 6));

  // Finger 1 lost: the object turns freely about the line through tips 2 and 3.
  const Vector3d line = (tip[2] - tip[1]).normalized();
  CheckUnactuated(Golden("three_finger_grasp.finger1-lost"), Stack({Turn(line, tip[1], O)}));
  CHECK(Golden("three_finger_grasp.nominal")["internal_force"]["resolvable"] == true);
}
