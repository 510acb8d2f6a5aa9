// The whole-ellipsoid indices (docs/optimize.md) against
// independent computations: the ellipsoids' semi-axes, Ukidve, McInroy &
// Jafari's determinant r = sqrt(det(M_fᵀM_f)/det(MᵀM)) from the inverse
// Jacobian (paper eq. 29), and Cauchy–Binet's mean r² over all k-sets.
#include "ocmb/kinematics/manipulability.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/faults/scan.hpp"
#include "ocmb/numerics/exact_sum.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

// det(MᵀM) of the rows of the struts not in `gone`, physical units (the ratio is unit-free).
double GramDeterminant(const Mechanism& m, const std::vector<int>& gone) {
  std::vector<std::string> kept;
  for (size_t i = 0; i < m.chains.size(); ++i)
    if (std::find(gone.begin(), gone.end(), static_cast<int>(i)) == gone.end()) kept.push_back(m.chains[i].name);
  if (kept.size() < 6) return 0;
  const Eigen::MatrixXd M = InverseJacobian(*m.hexapod, m.p_BO_B, kept);
  return (M.transpose() * M).determinant();
}

double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

TEST_CASE("force_ratio of lost and free struts is sqrt(det(M_f^T M_f)/det(M^T M)), velocity_ratio its inverse",
          "[manipulability]") {
  std::mt19937 rng(15);
  int compared = 0;
  for (int n : {6, 7, 8, 12}) {
    for (int trial = 0; trial < 4; ++trial) {
      const HexapodSpec spec = test::RandomPlatform(n, rng);
      const Mechanism m = BuildHexapod(spec, spec.home, "random");
      const Analysis nominal = Analyze(m, {});
      REQUIRE(nominal.dof() == 6);
      const double det0 = GramDeterminant(m, {});
      for (int k = 1; k <= 3; ++k) {
        std::vector<int> gone(static_cast<size_t>(n));
        std::iota(gone.begin(), gone.end(), 0);
        std::shuffle(gone.begin(), gone.end(), rng);
        gone.resize(static_cast<size_t>(k));
        const double r = std::sqrt(GramDeterminant(m, gone) / det0);
        for (FaultKind kind : {FaultKind::kLost, FaultKind::kTorque}) {
          FaultSet faults;
          for (int c : gone) faults.push_back(kind == FaultKind::kLost ? Fault{kind, c, -1, -1} : Fault{kind, c, 1, -1});
          for (Method method : {Method::kFast, Method::kDense}) {
            Options o;
            o.method = method;
            const Analysis a = Analyze(m, faults, o);
            INFO("n " << n << " k " << k << " kind " << static_cast<int>(kind) << " " << ToString(method));
            if (n - k < 6) {
              CHECK_FALSE(a.stable());
              CHECK(a.manipulability.force_ratio == 0);
              CHECK(a.manipulability.velocity_ratio == 0);
              continue;
            }
            REQUIRE(a.dof() == 6);
            CHECK(a.manipulability.force_ratio == Approx(r).epsilon(1e-9));
            CHECK(a.manipulability.velocity_ratio == Approx(1 / r).epsilon(1e-9));
            // The products of the reported semi-axes over the nominal ones.
            CHECK(a.manipulability.velocity_ratio ==
                  Approx(a.velocity.semi_axes.prod() / nominal.velocity.semi_axes.prod()).epsilon(1e-9));
            CHECK(a.manipulability.force_ratio ==
                  Approx(a.force.semi_axes.prod() / nominal.force.semi_axes.prod()).epsilon(1e-9));
            ++compared;
          }
        }
      }
    }
  }
  CHECK(compared > 80);
}

TEST_CASE("mean r2 over every k-set of lost (or free) struts is C(n-k,6)/C(n,6) on random 7-, 8- and 12-strut platforms",
          "[manipulability]") {
  std::mt19937 rng(7);
  for (int n : {7, 8, 12}) {
    const HexapodSpec spec = test::RandomPlatform(n, rng);
    const Mechanism m = BuildHexapod(spec, spec.home, "random");
    const double det0 = GramDeterminant(m, {});
    for (const char* kind : {"lost", "torque"}) {
      ScanOptions o;
      o.max_faults = n == 12 ? 3 : n - 5;
      SelectKinds(o, {kind}, "--kinds", "");
      double worst_row = 0;
      const FaultScan s = Scan(m, o, [&](const SetResult& row) {
        std::vector<int> gone;
        for (int i : row.faults) gone.push_back(i);  // the universe is one fault per strut, in order
        const double r2 = GramDeterminant(m, gone) / det0;
        worst_row = std::max(worst_row, std::abs(row.force_ratio * row.force_ratio - r2));
      });
      INFO("n " << n << " kind " << kind);
      CHECK(worst_row < 1e-9);
      REQUIRE(s.cauchy_binet_struts == n);
      for (const SizeResult& z : s.by_size) {
        INFO("k " << z.k);
        const double expected = Binomial(n - z.k, 6) / Binomial(n, 6);
        CHECK(ExpectedMeanR2(n, z.k) == Approx(expected).epsilon(1e-14));
        CHECK(z.r2.count == z.sets);
        CHECK(std::abs(z.r2.Mean() - expected) < 1e-9);
        // Not trivially so: the single sets differ (a generic platform is not optimally fault tolerant).
        if (n - z.k >= 6) CHECK(z.r2.max / z.r2.min > 1.01);
      }
    }
  }
}

TEST_CASE("no Cauchy-Binet expectation for a universe that is not one fault per strut", "[manipulability]") {
  std::mt19937 rng(3);
  const HexapodSpec spec = test::RandomPlatform(8, rng);
  const Mechanism m = BuildHexapod(spec, spec.home, "random");
  ScanOptions o;
  SelectKinds(o, {"lost", "torque"}, "--kinds", "");
  CHECK(CauchyBinetStruts(m, FaultUniverse(m, o)) == 0);  // two faults per strut
  SelectKinds(o, {"lost"}, "--kinds", "");
  o.only = {"strut1*", "strut2*"};
  CHECK(CauchyBinetStruts(m, FaultUniverse(m, o)) == 0);  // not every strut
  o.only.clear();
  CHECK(CauchyBinetStruts(m, FaultUniverse(m, o)) == 8);
  SelectKinds(o, {"stuck"}, "--kinds", "");
  CHECK(CauchyBinetStruts(m, FaultUniverse(m, o)) == 0);
  CHECK(CauchyBinetStruts(test::RandomMechanism(rng), {}) == 0);  // not a hexapod
}

TEST_CASE("exact sums do not depend on the order of the additions", "[manipulability]") {
  std::mt19937 rng(11);
  std::lognormal_distribution<double> value(0, 8);
  std::vector<double> x(2000);
  for (double& v : x) v = value(rng);
  x[0] = 0;
  x[1] = 1e-300;  // below the grid: dropped
  ExactSum forward, halves[2];
  long double naive = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    forward.Add(x[i]);
    halves[i % 2].Add(x[i]);
    naive += x[i];
  }
  std::shuffle(x.begin(), x.end(), rng);
  ExactSum shuffled;
  for (double v : x) shuffled.Add(v);
  halves[1].Add(halves[0]);
  CHECK(shuffled == forward);
  CHECK(halves[1] == forward);
  CHECK(forward.Value() == Approx(static_cast<double>(naive)).epsilon(1e-15));
  ExactSum back;
  REQUIRE(ExactSum::FromHex(forward.ToHex(), &back));
  CHECK(back == forward);
  CHECK_FALSE(ExactSum::FromHex("12g", &back));
  ExactSum big;
  big.Add(0x1p101);
  CHECK(std::isinf(big.Value()));
  CHECK(big.ToHex() == "inf");
  ExactSum one;
  one.Add(1.0);
  CHECK(one.ToHex() == "1" + std::string(32, '0'));  // 2^128 units of 2^-128
}
