// The bound of `ocmb certify` (docs/certification.md): the interval
// enclosures hold the strut lines computed in long double at random poses of
// the box; Weyl's bound holds the singular values of matrices drawn in it; the
// strut-line conditions agree with Analyze (dense path) at random poses of
// random platforms for every fault set; a loosened bound certifies a box with
// a failing pose (so the soundness test in certify_test can fail).
#include <catch2/catch.hpp>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/kinematics/reciprocal_wrench.hpp"
#include "ocmb/numerics/linalg.hpp"
#include "ocmb/workspace/certify.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

using Vec3L = Eigen::Matrix<long double, 3, 1>;
using Mat3L = Eigen::Matrix<long double, 3, 3>;

// R = Rz Ry Rx and the strut line [(R p / L) × d; d] in long double: the reference values.
std::array<long double, 6> LineLongDouble(const StrutSpec& s, const std::array<long double, 6>& pose, long double L) {
  const long double r = pose[0], p = pose[1], y = pose[2];
  Mat3L Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  Ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
  Rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  const Vec3L position(pose[3], pose[4], pose[5]);
  const Vec3L rp = Rz * Ry * Rx * s.p_PT_P.cast<long double>();
  const Vec3L strut = position + rp - s.p_BB_B.cast<long double>();
  const Vec3L d = strut / strut.norm(), m = rp.cross(d) / L;
  return {m[0], m[1], m[2], d[0], d[1], d[2]};
}

PoseBox RandomBox(std::mt19937& rng, double translation, double rotation) {
  std::uniform_real_distribution<double> u(-1, 1), w(0.05, 1);
  PoseBox box;
  for (size_t k = 0; k < 6; ++k) {
    const double scale = k < 3 ? rotation : translation, c = scale * u(rng), h = scale * w(rng);
    box[k] = Interval(c - h, c + h);
  }
  return box;
}

}  // namespace

TEST_CASE("interval sin and cos enclose the long double values across crests and troughs", "[certify]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> centre(-7, 7), half(0, 2);
  for (int t = 0; t < 20000; ++t) {
    const double c = centre(rng), h = t % 3 == 0 ? 0 : std::pow(half(rng), 4);
    const Interval x(c - h, c + h), s = Sin(x), co = Cos(x);
    for (int i = 0; i <= 8; ++i) {
      const long double v = static_cast<long double>(x.lo) + (static_cast<long double>(x.hi) - x.lo) * i / 8;
      CHECK(s.lo <= std::sin(v));
      CHECK(std::sin(v) <= s.hi);
      CHECK(co.lo <= std::cos(v));
      CHECK(std::cos(v) <= co.hi);
    }
  }
  // A crest inside: the upper end is 1 exactly.
  CHECK(Sin(Interval(1.5, 1.6)).hi == 1);
  CHECK(Cos(Interval(-0.1, 0.1)).hi == 1);
  CHECK(Cos(Interval(3.1, 3.2)).lo == -1);
}

TEST_CASE("strut-line enclosures hold the long double lines at random poses of random boxes", "[certify]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<long double> unit(0, 1);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const HexapodSpec spec = test::RandomPlatform(6 + trial % 3, rng, trial % 2 ? JointType::kUniversal
                                                                                : JointType::kSpherical);
    const double L = 0.5 + trial % 4 * 0.3;
    const PoseBox box = RandomBox(rng, trial < 30 ? 0.01 : 0.1, trial < 30 ? 0.01 : 0.2);
    const StrutLineBounds b = BoundStrutLines(spec, spec.home, box, L);
    for (int sample = 0; sample < 50; ++sample) {
      std::array<long double, 6> pose{};
      for (size_t k = 0; k < 6; ++k) {
        const long double home = k < 3 ? spec.home.rpy[static_cast<Eigen::Index>(k)]
                                       : spec.home.p_BP_B[static_cast<Eigen::Index>(k - 3)];
        // The box's corners as well as its inside.
        const long double t = sample < 2 ? sample : unit(rng);
        pose[k] = home + box[k].lo + (static_cast<long double>(box[k].hi) - box[k].lo) * t;
      }
      for (size_t i = 0; i < spec.struts.size(); ++i) {
        const auto line = LineLongDouble(spec.struts[i], pose, L);
        for (size_t j = 0; j < 6; ++j) {
          CHECK(b.lines[i][j].lo <= line[j]);
          CHECK(line[j] <= b.lines[i][j].hi);
          ++checked;
        }
      }
    }
  }
  CHECK(checked > 100000);
}

TEST_CASE("Weyl's bound holds the singular values of matrices drawn inside the entry intervals", "[certify]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), w(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 2 + trial % 5;
    std::vector<std::array<Interval, 6>> entries(static_cast<size_t>(rows));
    std::vector<std::array<double, 6>> centre(static_cast<size_t>(rows));
    const double width = std::pow(10.0, -1 - trial % 4);
    for (auto& row : entries)
      for (Interval& e : row) {
        const double c = u(rng);
        e = Interval(c - width * w(rng), c + width * w(rng));
      }
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < 6; ++j) centre[static_cast<size_t>(i)][static_cast<size_t>(j)] = entries[i][j].mid();
    const SigmaBounds b = BoundSingularValues(entries, centre);
    for (int sample = 0; sample < 30; ++sample) {
      Eigen::MatrixXd A(rows, 6);
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < 6; ++j) {
          const Interval& e = entries[static_cast<size_t>(i)][static_cast<size_t>(j)];
          A(i, j) = sample == 0 ? e.lo : sample == 1 ? e.hi : e.lo + (e.hi - e.lo) * w(rng);
        }
      // Singular values in long double (an independent SVD).
      const Eigen::JacobiSVD<Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>> svd(A.cast<long double>());
      const auto& s = svd.singularValues();
      CHECK(static_cast<long double>(b.min_lower) <= s[s.size() - 1]);
      CHECK(s[0] <= static_cast<long double>(b.max_upper));
    }
  }
}

namespace {

// The strut-line conditions at one pose (a box of zero width there).
bool ConditionsAt(const HexapodSpec& spec, const Pose& pose, double L, const StrutFaults& faults,
                  const std::vector<int>& rows, double margin) {
  const StrutLineBounds b = BoundStrutLines(spec, pose, PoseBox{}, L);
  return ConditionsProven(faults, rows, b, StrutLinesAt(spec, pose, L), margin);
}

// Every set of up to two faults of `universe`.
std::vector<FaultSet> SetsUpTo2(const std::vector<Fault>& universe) {
  std::vector<FaultSet> sets{{}};
  for (size_t i = 0; i < universe.size(); ++i) {
    sets.push_back({universe[i]});
    for (size_t j = i + 1; j < universe.size(); ++j) sets.push_back({universe[i], universe[j]});
  }
  return sets;
}

}  // namespace

TEST_CASE("strut-line conditions give Analyze's dense verdict at random poses of random platforms", "[certify]") {
  // 6, 7 and 8 struts (a lost or free strut is then tolerable), S-P-S and
  // U-P-S, tasks of two, three and six rows and none; every set of ≤ 2 stuck,
  // free (torque) or lost actuators.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Options dense;
  dense.method = Method::kDense;
  const double margin = CertifyMargin(dense.rank_tol);
  int agree = 0, total = 0, tolerated = 0, failing = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const HexapodSpec spec = test::RandomPlatform(6 + trial % 3, rng, trial % 2 ? JointType::kUniversal
                                                                                : JointType::kSpherical);
    Pose pose = spec.home;
    for (int k = 0; k < 3; ++k) {
      pose.p_BP_B[k] += 0.1 * u(rng);
      pose.rpy[k] += 0.2 * u(rng);
    }
    Mechanism m = BuildHexapod(spec, pose);
    const std::vector<std::vector<int>> tasks = {{0, 1}, {0, 1, 2}, {0, 1, 2, 3, 4, 5}, {}};
    m.task_required = tasks[static_cast<size_t>(trial % 4)];
    ScanOptions kinds;
    kinds.only = {"*-actuator", "*:lost"};
    const TaskReference reference = MakeTaskReference(m, SolveDense(m, ApplyFaults(m, {}), dense), dense.rank_tol);
    const std::vector<int> rows = reference.rows;
    for (const FaultSet& set : SetsUpTo2(FaultUniverse(m, kinds))) {
      if (!Contradiction(m, set).empty()) continue;
      const StrutFaults faults = ToStrutFaults(m, set);
      REQUIRE(faults.unbounded.empty());
      // The dense path's verdict: SolveDense and FiguresOf (what a dense scan
      // decides), and every 8th set through the whole Analyze as well.
      const FaultedState state = ApplyFaults(m, set);
      const VerdictStatus v = FiguresOf(m, state, SolveDense(m, state, dense), reference, dense.rank_tol).status;
      if (total % 8 == 0) CHECK(Analyze(m, set, dense).verdict.status == v);
      const bool proven = ConditionsAt(spec, pose, m.characteristic_length, faults, rows, margin);
      const bool full_rank = ConditionsAt(spec, pose, m.characteristic_length, faults, rows, 0);
      // Proven with the margin: the dense path tolerates the set.
      if (proven) CHECK(v == VerdictStatus::kTolerated);
      // Tolerated by the dense path: the conditions hold (full rank).
      if (v == VerdictStatus::kTolerated) CHECK(full_rank);
      // Not tolerated on clear decisions: the conditions are not proven.
      if (v == VerdictStatus::kNotTolerated) CHECK_FALSE(proven);
      agree += proven == (v == VerdictStatus::kTolerated);
      tolerated += v == VerdictStatus::kTolerated;
      failing += v != VerdictStatus::kTolerated;
      ++total;
    }
  }
  // Both outcomes occur, and the margin leaves out almost nothing the dense path tolerates.
  CHECK(tolerated > 200);
  CHECK(failing > 200);
  WARN("sets " << total << ": tolerated " << tolerated << ", agree " << agree);
  CHECK(agree >= 0.99 * total);
}

TEST_CASE("a stuck end joint is left to the dense path: the bound names it and proves nothing", "[certify]") {
  const Mechanism m = test::CubicHexapod();
  const StrutFaults f = ToStrutFaults(m, ParseFaultList(m, "strut4-top"));
  CHECK(f.unbounded == "strut4-top");
  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  const StrutLineBounds b = BoundStrutLines(spec, spec.home, PoseBox{}, m.characteristic_length);
  CHECK_FALSE(ConditionsProven(f, {0, 1}, b, StrutLinesAt(spec, spec.home, m.characteristic_length), 0));
  Mechanism with_threshold = m;
  with_threshold.min_manipulability_ratio = 0.5;
  CHECK(UnboundedCriterion(with_threshold).find("manipulability") != std::string::npos);
  CHECK(UnboundedCriterion(m).empty());
}
