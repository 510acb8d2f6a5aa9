// Reliability (docs/reliability-model.md): states of independent components with
// competing failure modes, each state's fault set judged once by the scan's
// verdict, probabilities summed exactly (ExactSum) in enumeration order.
#include "ocmb/faults/reliability.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <thread>
#include <unordered_map>

#include "common/number_text.hpp"
#include "core/faults/scan_figures.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

namespace {

// The component a fault belongs to: its joint (`strut4-top`) or its chain (`strut4`).
std::string ComponentName(const Mechanism& m, const Fault& f) {
  if (f.kind == FaultKind::kLost) return m.chains[f.chain].name;
  return FaultName(m, Fault{FaultKind::kStuck, f.chain, f.joint, -1});
}

// More states than this would not fit a run (memory: one verdict id per state).
constexpr double kMaxStates = 2e7;

}  // namespace

double FailureRate(const Mechanism& m, const FailureRates& r, const Fault& f) {
  const ModeRates& role = f.kind == FaultKind::kLost                 ? r.chain
                          : m.chains[f.chain].joints[f.joint].IsActive() ? r.actuator
                                                                         : r.passive;
  std::optional<double> rate = role.Of(f.kind);
  const std::string name = ComponentName(m, f);
  for (const RateOverride& o : r.per)
    if (o.rates.Of(f.kind) && GlobMatch(o.pattern, name)) rate = o.rates.Of(f.kind);
  return rate.value_or(0);
}

bool ReliabilityOptions::IsValid(std::string* error) const {
  if (max_faults < 0) {
    *error = "max_faults " + std::to_string(max_faults) + " is negative; give K ≥ 0 or 'all'";
    return false;
  }
  if (!(mission_time >= 0) || !std::isfinite(mission_time)) {
    *error = "mission time " + Significant(mission_time, 6) + " h must be a positive number of hours";
    return false;
  }
  if (time_steps < 0 || time_steps > 100000) {
    *error = "time_steps " + std::to_string(time_steps) + " is outside 0..100000";
    return false;
  }
  ScanOptions s = scan;  // what a scan checks of the rest: threads, rank_tol, the shard
  s.max_faults = 1;
  s.shard_index = shard_index;
  s.shard_count = shard_count;
  return s.IsValid(error);
}

namespace {

struct Component {
  std::vector<int> modes;  // indices into the mode list, ascending
  double total_rate = 0;   // Λ, per hour
};

// The failure model at one time: log P(every component works) and, per mode,
// log(P(mode by t) / P(component works at t)), so that a state's probability is
// exp(log_all_work + Σ its modes' log_odds) without underflow.
struct Weights {
  double log_all_work = 0;
  std::vector<double> log_odds;
  std::vector<double> fail;  // per component, P(it failed by t)
};

Weights WeightsAt(const std::vector<Component>& components, const std::vector<ComponentMode>& modes, double t) {
  Weights w;
  w.log_odds.resize(modes.size());
  for (const Component& c : components) {
    const double lt = c.total_rate * t;
    const double failed = -std::expm1(-lt);
    w.log_all_work -= lt;
    w.fail.push_back(failed);
    for (int i : c.modes) w.log_odds[i] = std::log(modes[i].rate / c.total_rate * failed) + lt;
  }
  return w;
}

// P(more than K components failed), a Poisson-binomial tail without cancellation:
// the buckets 0..K then "more", each update adding non-negative terms.
double TailAbove(const std::vector<double>& fail, int K) {
  std::vector<double> exactly(static_cast<size_t>(K) + 1, 0.0);
  exactly[0] = 1;
  double more = 0;
  for (double f : fail) {
    more += exactly[K] * f;
    for (int k = K; k >= 1; --k) exactly[k] = exactly[k] * (1 - f) + exactly[k - 1] * f;
    exactly[0] *= 1 - f;
  }
  return more;
}

// Every state with at most K failed components, in a fixed order: by size,
// components in lexicographic order, modes in mixed radix. `visit(modes)`
// gets the failed modes, ascending.
template <typename Visit>
void ForEachState(const std::vector<Component>& components, int K, Visit&& visit) {
  const int n = static_cast<int>(components.size());
  std::vector<int> chosen, digit, modes;
  for (int k = 0; k <= K; ++k) {
    chosen.resize(static_cast<size_t>(k));
    std::iota(chosen.begin(), chosen.end(), 0);
    while (true) {
      digit.assign(static_cast<size_t>(k), 0);
      while (true) {
        modes.clear();
        for (int i = 0; i < k; ++i) modes.push_back(components[chosen[i]].modes[digit[i]]);
        visit(modes);
        int i = k - 1;
        for (; i >= 0; --i) {
          if (++digit[i] < static_cast<int>(components[chosen[i]].modes.size())) break;
          digit[i] = 0;
        }
        if (i < 0) break;
      }
      int i = k - 1;
      while (i >= 0 && chosen[i] == n - k + i) --i;
      if (i < 0) break;
      ++chosen[i];
      for (int j = i + 1; j < k; ++j) chosen[j] = chosen[j - 1] + 1;
    }
  }
}

// The number of states with at most K failed components: Σ_k e_k(mode counts).
double StateCount(const std::vector<Component>& components, int K) {
  std::vector<double> e(static_cast<size_t>(K) + 1, 0.0);
  e[0] = 1;
  for (const Component& c : components)
    for (int k = K; k >= 1; --k) e[k] += e[k - 1] * static_cast<double>(c.modes.size());
  return std::accumulate(e.begin(), e.end(), 0.0);
}

struct SetKey {
  std::size_t operator()(const std::vector<int>& v) const {
    std::size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};

// The state's fault set: its lost chains, and its joint faults on the chains not lost.
void FaultSetOf(const std::vector<int>& state, const std::vector<ComponentMode>& modes, std::vector<int>& set) {
  set.clear();
  for (int i : state) {
    const Fault& f = modes[i].fault;
    if (f.kind != FaultKind::kLost &&
        std::any_of(state.begin(), state.end(), [&](int j) {
          return modes[j].fault.kind == FaultKind::kLost && modes[j].fault.chain == f.chain;
        }))
      continue;
    set.push_back(i);
  }
}

// The verdict of each fault set in `sets` whose `needed` is set, decided once,
// by `threads` workers (the others stay tolerated and unused).
std::vector<VerdictStatus> Decide(const Mechanism& m, const std::vector<std::vector<int>>& sets,
                                  const std::vector<char>& needed, const std::vector<ComponentMode>& modes,
                                  const ReliabilityOptions& o) {
  const TaskReference reference = ScanReference(m, o.scan.analysis);
  std::vector<VerdictStatus> status(sets.size(), VerdictStatus::kTolerated);
  std::vector<size_t> todo;
  for (size_t i = 0; i < sets.size(); ++i)
    if (needed[i]) todo.push_back(i);
  std::atomic<size_t> next{0};
  auto run = [&] {
    SetEvaluator analyzer(m, o.scan.analysis);
    FaultedState state;
    FaultSet faults;
    for (size_t j; (j = next++) < todo.size();) {
      const size_t i = todo[j];
      faults.clear();
      for (int mode : sets[i]) faults.push_back(modes[mode].fault);
      ApplyFaults(m, faults, state);
      status[i] = ScanFigures(analyzer, m, state, reference, o.scan.analysis).status;
    }
  };
  std::vector<std::thread> pool;
  const int threads = std::min<int>(ThreadCount(o.scan.threads), static_cast<int>(std::max<size_t>(1, todo.size() / 64)));
  for (int t = 1; t < threads; ++t) pool.emplace_back(run);
  run();
  for (std::thread& th : pool) th.join();
  return status;
}

bool Failing(VerdictStatus s) { return s != VerdictStatus::kTolerated; }

// The model: the modes that can fail (in the scan's universe, with a rate > 0)
// grouped into components.
std::vector<ComponentMode> BuildModes(const Mechanism& m, const FailureRates& rates, const ReliabilityOptions& o) {
  ScanOptions scan = o.scan;
  scan.granularity = Granularity::kJoint;
  std::unordered_map<std::string, int> index;
  std::vector<ComponentMode> modes;
  for (const Fault& f : FaultUniverse(m, scan)) {
    const double rate = FailureRate(m, rates, f);
    if (!(rate > 0)) continue;
    ComponentMode cm;
    cm.name = FaultName(m, f);
    cm.component = ComponentName(m, f);
    cm.mode = f.kind;
    cm.fault = f;
    cm.rate = rate;
    cm.component_index = index.emplace(cm.component, static_cast<int>(index.size())).first->second;
    modes.push_back(cm);
  }
  if (modes.empty())
    throw InputError("no component can fail: every fault of the universe (--kinds, --only) has a rate of 0 or none "
                     "in 'reliability'");
  return modes;
}

// The components of `modes`, their total rates summed in mode order (the same
// doubles in a run and in a merge).
std::vector<Component> ComponentsOf(const std::vector<ComponentMode>& modes) {
  std::vector<Component> components;
  for (size_t i = 0; i < modes.size(); ++i) {
    const ComponentMode& cm = modes[i];
    if (cm.component_index >= static_cast<int>(components.size()))
      components.resize(static_cast<size_t>(cm.component_index) + 1);
    Component& c = components[cm.component_index];
    c.modes.push_back(static_cast<int>(i));
    c.total_rate += cm.rate;
  }
  return components;
}

// Minimal failing sets ordered for the report: the reported (rounded)
// probability, largest first, then size, then the modes' order; so a merge of
// shards, which sees the rounded values, orders them alike.
bool ReportOrder(const MinimalFailingSet& a, const MinimalFailingSet& b) {
  const double pa = RoundedToReported(a.probability), pb = RoundedToReported(b.probability);
  if (pa != pb) return pa > pb;
  if (a.modes.size() != b.modes.size()) return a.modes.size() < b.modes.size();
  return a.modes < b.modes;
}

}  // namespace

void ReliabilitySums::Add(const ReliabilitySums& o) {
  lost.Add(o.lost);
  auto add = [](std::vector<ExactSum>& to, const std::vector<ExactSum>& from) {
    if (to.size() < from.size()) to.resize(from.size());
    for (size_t i = 0; i < from.size(); ++i) to[i].Add(from[i]);
  };
  add(per_k, o.per_k);
  add(with_mode, o.with_mode);
  add(without, o.without);
  add(curve, o.curve);
  states += o.states;
  non_coherent_states += o.non_coherent_states;
  minimal.insert(minimal.end(), o.minimal.begin(), o.minimal.end());
}

std::vector<int> ImportanceRanking(const Reliability& r) {
  std::vector<int> order(r.modes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const ComponentMode &x = r.modes[a], &y = r.modes[b];
    return x.fussell_vesely != y.fussell_vesely ? x.fussell_vesely > y.fussell_vesely : x.birnbaum > y.birnbaum;
  });
  return order;
}

void FinishReliability(Reliability& r) {
  const std::vector<Component> components = ComponentsOf(r.modes);
  const int n = static_cast<int>(components.size());
  const int K = r.max_faults;
  const double T = r.mission_time;
  ReliabilitySums& sums = r.sums;
  sums.per_k.resize(static_cast<size_t>(K) + 1);
  sums.with_mode.resize(r.modes.size());
  sums.without.resize(components.size());
  sums.curve.resize(static_cast<size_t>(r.time_steps));
  const Weights w = WeightsAt(components, r.modes, T);
  for (ComponentMode& cm : r.modes) {
    const double total = components[cm.component_index].total_rate;
    cm.probability = cm.rate / total * -std::expm1(-total * T);  // competing risks
  }
  r.states = sums.states;
  r.non_coherent_states = sums.non_coherent_states;
  r.p_lower = sums.lost.Value();
  r.p_upper = K >= n ? r.p_lower : std::min(1.0, r.p_lower + TailAbove(w.fail, K));
  r.per_k.clear();
  for (const ExactSum& e : sums.per_k) r.per_k.push_back(e.Value());

  // Importance per component-mode (docs/reliability-model.md).
  const double p = r.p_lower;
  for (size_t i = 0; i < r.modes.size(); ++i) {
    ComponentMode& cm = r.modes[i];
    const double works = std::exp(-components[cm.component_index].total_rate * T);
    const double if_occurred = sums.with_mode[i].Value() / cm.probability;
    const double if_works = sums.without[cm.component_index].Value() / works;
    cm.birnbaum = if_occurred - if_works;
    cm.fussell_vesely = p > 0 ? sums.with_mode[i].Value() / p : 0;
    cm.raw = p > 0 ? if_occurred / p : 0;
    cm.rrw.reset();
    if (if_works > 0) cm.rrw = p / if_works;
  }

  // The minimal failing sets, each once, with the probability that exactly its faults occur.
  std::vector<MinimalFailingSet> sets = sums.minimal;
  std::sort(sets.begin(), sets.end(), [](const MinimalFailingSet& a, const MinimalFailingSet& b) { return a.modes < b.modes; });
  sets.erase(std::unique(sets.begin(), sets.end(),
                         [](const MinimalFailingSet& a, const MinimalFailingSet& b) { return a.modes == b.modes; }),
             sets.end());
  for (MinimalFailingSet& mfs : sets) {
    double log_p = w.log_all_work;
    for (int i : mfs.modes) log_p += w.log_odds[i];
    mfs.probability = std::exp(log_p);
    mfs.share = p > 0 ? mfs.probability / p : 0;
  }
  std::sort(sets.begin(), sets.end(), ReportOrder);
  r.minimal_failing_sets = sets;

  r.curve.clear();
  for (int step = 1; step <= r.time_steps; ++step) {
    const double t = T * step / r.time_steps;
    const double lower = sums.curve[static_cast<size_t>(step - 1)].Value();
    r.curve.push_back(CurvePoint{t, lower, K >= n ? lower : std::min(1.0, lower + TailAbove(WeightsAt(components, r.modes, t).fail, K))});
  }
}

namespace {

// Every state's fault set, the distinct ones numbered, and which of them this
// shard decides: the sets of its own states and every set smaller than K,
// which every minimality and coherence test looks inside (docs/reliability-model.md, shards).
struct StateSets {
  std::vector<std::vector<int>> sets;    // distinct fault sets (mode indices)
  std::vector<std::uint32_t> state_set;  // per state, in enumeration order: its set
  std::vector<char> needed;              // per set: decided by this shard
};
StateSets NumberFaultSets(const std::vector<Component>& components, int K, const std::vector<ComponentMode>& modes,
                          std::uint64_t N, std::uint64_t I) {
  StateSets out;
  std::unordered_map<std::vector<int>, std::uint32_t, SetKey> ids;
  std::vector<int> set;
  ForEachState(components, K, [&](const std::vector<int>& state) {
    FaultSetOf(state, modes, set);
    auto [it, added] = ids.emplace(set, static_cast<std::uint32_t>(out.sets.size()));
    if (added) {
      out.sets.push_back(set);
      out.needed.push_back(0);
    }
    if (out.state_set.size() % N == I || static_cast<int>(set.size()) < K) out.needed[it->second] = 1;
    out.state_set.push_back(it->second);
  });
  return out;
}

// The minimal failing sets (sizes ascending: a set is minimal when no smaller
// failing set is inside it) into `sums`; returns, per set, whether it is a
// tolerated set that contains one (non-coherent).
std::vector<char> MinimalFailingSets(const StateSets& s, const std::vector<VerdictStatus>& status,
                                     ReliabilitySums& sums) {
  std::vector<std::uint32_t> order;
  for (std::uint32_t id = 0; id < s.sets.size(); ++id)
    if (s.needed[id]) order.push_back(id);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return s.sets[a].size() != s.sets[b].size() ? s.sets[a].size() < s.sets[b].size() : s.sets[a] < s.sets[b];
  });
  std::vector<std::uint32_t> minimal;
  std::vector<char> non_coherent(s.sets.size(), 0);
  for (std::uint32_t id : order) {
    const std::vector<int>& x = s.sets[id];
    const bool inside = std::any_of(minimal.begin(), minimal.end(), [&](std::uint32_t mid) {
      return s.sets[mid].size() < x.size() && std::includes(x.begin(), x.end(), s.sets[mid].begin(), s.sets[mid].end());
    });
    if (Failing(status[id]) && !inside) minimal.push_back(id);
    if (!Failing(status[id]) && inside) non_coherent[id] = 1;
  }
  for (std::uint32_t id : minimal) sums.minimal.push_back(MinimalFailingSet{s.sets[id], 0, 0, status[id]});
  return non_coherent;
}

// The failing states of this shard, for the curve: their modes, flat, and their sizes.
struct FailingStates {
  std::vector<int> modes;
  std::vector<int> sizes;
};

// Pass 2: the sums over this shard's states at the mission time T.
FailingStates SumAtMissionTime(const std::vector<Component>& components, int K, const Reliability& r, double T,
                               const StateSets& s, const std::vector<VerdictStatus>& status,
                               const std::vector<char>& non_coherent, bool keep_failing, std::uint64_t N,
                               std::uint64_t I, ReliabilitySums& sums) {
  const int n = static_cast<int>(components.size());
  const Weights w = WeightsAt(components, r.modes, T);
  sums.per_k.resize(static_cast<size_t>(K) + 1);
  sums.with_mode.resize(r.modes.size());
  sums.without.resize(components.size());
  FailingStates failing;
  std::uint64_t index = 0;
  ForEachState(components, K, [&](const std::vector<int>& state) {
    if (index++ % N != I) return;
    const std::uint32_t id = s.state_set[index - 1];
    ++sums.states;
    if (non_coherent[id]) ++sums.non_coherent_states;
    if (!Failing(status[id])) return;
    double log_p = w.log_all_work;
    for (int i : state) log_p += w.log_odds[i];
    const double p = std::exp(log_p);
    sums.lost.Add(p);
    sums.per_k[state.size()].Add(p);
    for (int i : state) sums.with_mode[i].Add(p);
    size_t next = 0;
    for (int c = 0; c < n; ++c) {
      if (next < state.size() && r.modes[state[next]].component_index == c) {
        ++next;
        continue;
      }
      sums.without[c].Add(p);
    }
    if (keep_failing) {
      failing.modes.insert(failing.modes.end(), state.begin(), state.end());
      failing.sizes.push_back(static_cast<int>(state.size()));
    }
  });
  return failing;
}

// The curve: the same failing states re-weighted at each of `steps` times up to T.
void SumCurve(const std::vector<Component>& components, const Reliability& r, double T, int steps,
              const FailingStates& failing, ReliabilitySums& sums) {
  for (int step = 1; step <= steps; ++step) {
    const Weights wt = WeightsAt(components, r.modes, T * step / steps);
    ExactSum at;
    size_t offset = 0;
    for (int size : failing.sizes) {
      double log_p = wt.log_all_work;
      for (int i = 0; i < size; ++i) log_p += wt.log_odds[failing.modes[offset + static_cast<size_t>(i)]];
      offset += static_cast<size_t>(size);
      at.Add(std::exp(log_p));
    }
    sums.curve.push_back(at);
  }
}

}  // namespace

Reliability AnalyzeReliability(const Mechanism& m, const FailureRates& rates, const ReliabilityOptions& o) {
  RequireValid(o);
  Reliability r;
  r.mechanism = m.name;
  r.mission_time = o.mission_time > 0 ? o.mission_time : rates.mission_time;
  if (!(r.mission_time > 0)) throw InputError("the mission time must be positive: give --mission-time H (hours)");
  r.modes = BuildModes(m, rates, o);
  const std::vector<Component> components = ComponentsOf(r.modes);
  for (const ComponentMode& cm : r.modes)
    if (r.components.empty() || r.components.back() != cm.component) r.components.push_back(cm.component);
  const int K = std::min(o.max_faults, static_cast<int>(components.size()));
  r.max_faults = K;
  r.time_steps = o.time_steps;
  r.shard_index = o.shard_index;
  r.shard_count = o.shard_count;
  if (const double count = StateCount(components, K); count > kMaxStates)
    throw InputError("K = " + std::to_string(K) + " failed components enumerate " + Significant(count, 3) +
                     " states, more than " + Significant(kMaxStates, 3) +
                     "; lower --max-faults (the upper bound covers the states left out)");
  const auto N = static_cast<std::uint64_t>(o.shard_count), I = static_cast<std::uint64_t>(o.shard_index);

  // Pass 1: the distinct fault sets, and the verdicts this shard needs.
  const StateSets s = NumberFaultSets(components, K, r.modes, N, I);
  r.fault_sets = s.sets.size();
  r.verdicts = static_cast<std::uint64_t>(std::count(s.needed.begin(), s.needed.end(), 1));
  const std::vector<VerdictStatus> status = Decide(m, s.sets, s.needed, r.modes, o);
  const std::vector<char> non_coherent = MinimalFailingSets(s, status, r.sums);
  // Pass 2: the sums at the mission time, then the curve.
  const FailingStates failing =
      SumAtMissionTime(components, K, r, r.mission_time, s, status, non_coherent, o.time_steps > 0, N, I, r.sums);
  SumCurve(components, r, r.mission_time, o.time_steps, failing, r.sums);
  FinishReliability(r);
  return r;
}

}  // namespace ocmb
