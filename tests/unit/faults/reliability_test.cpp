// Reliability (docs/reliability-model.md) against a brute-force sum over every state
// of small seeded random mechanisms: each state's fault set decided by Analyze,
// not by the enumeration under test; lower ≤ exact ≤ upper for every K, equal at
// K = all; the tail and the importance from the same brute force.
#include "ocmb/faults/reliability.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "ocmb/error.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

constexpr double kSumTol = 1e-12;  // relative: sums of the same terms in another order

struct BruteComponent {
  std::vector<Fault> modes;
  std::vector<double> rates;
};

// The components as the brute force sees them: the joint-granularity universe
// grouped by joint or chain, the modes with a rate > 0.
std::vector<BruteComponent> Components(const Mechanism& m, const FailureRates& rates, const ScanOptions& o) {
  std::map<std::pair<int, int>, BruteComponent> by;  // (chain, joint or -1)
  std::vector<std::pair<int, int>> order;
  for (const Fault& f : FaultUniverse(m, o)) {
    const double rate = FailureRate(m, rates, f);
    if (rate <= 0) continue;
    const auto key = std::make_pair(f.chain, f.joint);
    if (!by.count(key)) order.push_back(key);
    by[key].modes.push_back(f);
    by[key].rates.push_back(rate);
  }
  std::vector<BruteComponent> out;
  for (const auto& key : order) out.push_back(by[key]);
  return out;
}

struct Brute {
  std::vector<double> lost_by_failed;  // [number of failed components] = P(lost and that many failed)
  std::vector<double> all_by_failed;   // [number failed] = P(that many failed)
  double lost = 0;
  std::map<std::string, double> lost_with, lost_without;  // per "component:mode" / component (indices)
};

Brute BruteForce(const Mechanism& m, const std::vector<BruteComponent>& components, double t) {
  Brute b;
  const size_t n = components.size();
  b.lost_by_failed.assign(n + 1, 0);
  b.all_by_failed.assign(n + 1, 0);
  std::map<std::string, bool> verdicts;  // the brute force's own cache, keyed by the fault names
  std::vector<int> choice(n, -1);     // -1 works, else the mode
  while (true) {
    double p = 1;
    int failed = 0;
    FaultSet faults;
    for (size_t c = 0; c < n; ++c) {
      double total = 0;
      for (double r : components[c].rates) total += r;
      if (choice[c] < 0) {
        p *= std::exp(-total * t);
        continue;
      }
      ++failed;
      p *= components[c].rates[choice[c]] / total * (1 - std::exp(-total * t));
    }
    for (size_t c = 0; c < n; ++c) {
      if (choice[c] < 0) continue;
      const Fault& f = components[c].modes[choice[c]];
      bool chain_lost = false;
      for (size_t d = 0; d < n; ++d)
        if (choice[d] >= 0 && components[d].modes[choice[d]].kind == FaultKind::kLost &&
            components[d].modes[choice[d]].chain == f.chain)
          chain_lost = true;
      if (f.kind == FaultKind::kLost || !chain_lost) faults.push_back(f);
    }
    std::string key;
    for (const Fault& f : faults) key += FaultName(m, f) + ",";
    auto it = verdicts.find(key);
    if (it == verdicts.end()) it = verdicts.emplace(key, !Analyze(m, faults).verdict.tolerated()).first;
    b.all_by_failed[failed] += p;
    if (it->second) {
      b.lost += p;
      b.lost_by_failed[failed] += p;
      for (size_t c = 0; c < n; ++c) {
        if (choice[c] < 0) b.lost_without[std::to_string(c)] += p;
        else b.lost_with[std::to_string(c) + ":" + std::to_string(choice[c])] += p;
      }
    }
    size_t c = 0;
    for (; c < n; ++c) {
      if (++choice[c] < static_cast<int>(components[c].modes.size())) break;
      choice[c] = -1;
    }
    if (c == n) break;
  }
  return b;
}

FailureRates Rates(std::mt19937& rng) {
  std::uniform_real_distribution<double> factor(0.5, 2);
  FailureRates r;
  r.mission_time = 40000;
  r.passive.stuck = 2e-6 * factor(rng);
  r.actuator.stuck = 3e-6 * factor(rng);
  r.actuator.torque = 5e-6 * factor(rng);
  r.chain.lost = 1e-6 * factor(rng);
  return r;
}

}  // namespace

TEST_CASE("reliability bounds bracket a brute-force sum over every state, equal at K = all", "[reliability]") {
  std::mt19937 rng(23);
  int mechanisms = 0;
  std::uint64_t states = 0;
  for (int trial = 0; trial < 8; ++trial) {
    Mechanism m;
    ScanOptions scan;
    if (trial % 2 == 0) {
      const HexapodSpec spec = test::RandomPlatform(6 + trial / 2 % 3, rng,
                                                    trial % 4 == 0 ? JointType::kUniversal : JointType::kSpherical);
      m = BuildHexapod(spec, spec.home, "random platform");
      scan.only = {"strut1*", "strut" + std::to_string(2 + trial / 2) + "*"};  // two struts' 8 components
    } else {
      m = test::RandomMechanism(rng);
      scan.only = {"c1*"};  // one chain's joints and the chain
    }
    FailureRates rates = Rates(rng);
    rates.per.push_back(RateOverride{"*1-*", ModeRates{4e-6, std::nullopt, std::nullopt}});
    const std::vector<BruteComponent> components = Components(m, rates, scan);
    const int n = static_cast<int>(components.size());
    INFO("trial " << trial << ", " << n << " components");
    REQUIRE(n >= 3);
    const Brute b = BruteForce(m, components, rates.mission_time);
    ++mechanisms;
    for (int K = 0; K <= n; ++K) {
      ReliabilityOptions o;
      o.scan = scan;
      o.scan.threads = 1 + trial % 2;
      o.max_faults = K == n ? kAllFaults : K;
      const Reliability r = AnalyzeReliability(m, rates, o);
      double truncated = 0, tail = 0;
      for (int k = 0; k <= n; ++k) (k <= K ? truncated : tail) += k <= K ? b.lost_by_failed[k] : b.all_by_failed[k];
      INFO("K = " << K);
      CHECK(r.p_lower == Approx(truncated).epsilon(kSumTol).margin(1e-300));
      CHECK(r.p_lower <= b.lost * (1 + kSumTol));
      CHECK(b.lost <= r.p_upper * (1 + kSumTol));
      CHECK(r.p_upper == Approx(std::min(1.0, truncated + tail)).epsilon(kSumTol));
      for (int k = 0; k <= K; ++k) CHECK(r.per_k[k] == Approx(b.lost_by_failed[k]).epsilon(kSumTol).margin(1e-300));
      if (K == n) {
        states += r.states;
        CHECK(r.exact());
        CHECK(r.p_lower == Approx(b.lost).epsilon(kSumTol));
        // Importance from the brute force's conditional sums.
        for (const ComponentMode& cm : r.modes) {
          const BruteComponent& c = components[cm.component_index];
          int mode = 0;
          while (!(c.modes[mode] == cm.fault)) ++mode;
          double total = 0;
          for (double x : c.rates) total += x;
          const double works = std::exp(-total * rates.mission_time);
          const double p_mode = c.rates[mode] / total * (1 - works);
          const double with = b.lost_with.count(std::to_string(cm.component_index) + ":" + std::to_string(mode))
                                  ? b.lost_with.at(std::to_string(cm.component_index) + ":" + std::to_string(mode))
                                  : 0.0;
          const double without = b.lost_without.count(std::to_string(cm.component_index))
                                     ? b.lost_without.at(std::to_string(cm.component_index))
                                     : 0.0;
          CHECK(cm.probability == Approx(p_mode).epsilon(kSumTol));
          CHECK(cm.birnbaum == Approx(with / p_mode - without / works).epsilon(1e-9).margin(1e-12));
          CHECK(cm.fussell_vesely == Approx(with / b.lost).epsilon(1e-9).margin(1e-12));
          CHECK(cm.raw == Approx(with / p_mode / b.lost).epsilon(1e-9));
        }
      }
    }
  }
  CHECK(mechanisms == 8);
  CHECK(states > 1000);
  WARN(mechanisms << " mechanisms, " << states << " states at K = all");
}

TEST_CASE("the curve re-weights the same verdicts: its last point is p at the mission time", "[reliability]") {
  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  const Mechanism m = BuildHexapod(spec, spec.home, "cubic");
  std::mt19937 rng(5);
  const FailureRates rates = Rates(rng);
  ReliabilityOptions o;
  o.max_faults = 2;
  o.time_steps = 10;
  o.scan.threads = 1;
  const Reliability one = AnalyzeReliability(m, rates, o);
  o.scan.threads = 3;
  o.time_steps = 0;
  const Reliability three = AnalyzeReliability(m, rates, o);
  REQUIRE(one.curve.size() == 10);
  CHECK(one.curve.back().lower == one.p_lower);
  CHECK(one.curve.back().upper == one.p_upper);
  // Each point equals a run with that mission time (the lower bound need not
  // grow: with K = 2 the states of three or more failures leave it).
  for (size_t i = 0; i + 1 < one.curve.size(); i += 3) {
    ReliabilityOptions at = o;
    at.mission_time = one.curve[i].time;
    const Reliability r = AnalyzeReliability(m, rates, at);
    CHECK(one.curve[i].lower == Approx(r.p_lower).epsilon(kSumTol));
    CHECK(one.curve[i].upper == Approx(r.p_upper).epsilon(kSumTol));
  }
  CHECK(three.p_lower == one.p_lower);  // threads do not change a bit
  CHECK(three.verdicts == one.verdicts);
  CHECK(one.verdicts < one.states);     // lost chains supersede their joints' faults
}

TEST_CASE("reliability options out of range are bad input", "[reliability]") {
  const Mechanism m = test::CubicHexapod();
  FailureRates rates;
  rates.mission_time = 100;
  ReliabilityOptions o;
  CHECK_THROWS_AS(AnalyzeReliability(m, rates, o), InputError);  // no rate: nothing can fail
  rates.chain.lost = 1e-6;
  o.max_faults = -1;
  CHECK_THROWS_AS(AnalyzeReliability(m, rates, o), InputError);
  o.max_faults = 1;
  o.time_steps = -2;
  CHECK_THROWS_AS(AnalyzeReliability(m, rates, o), InputError);
}
