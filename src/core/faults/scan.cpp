#include "ocmb/faults/scan.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <unordered_set>

#include "common/number_text.hpp"
#include "core/faults/scan_figures.hpp"
#include "ocmb/analysis/analysis.hpp"
#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/error.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/manipulability.hpp"

namespace ocmb {

double RoundToReported(double x) { return RoundedToReported(x); }

std::string ToString(Granularity g) { return g == Granularity::kAxis ? "axis" : "joint"; }

bool StringToGranularity(const std::string& text, Granularity* g) {
  if (text != "joint" && text != "axis") return false;
  *g = text == "axis" ? Granularity::kAxis : Granularity::kJoint;
  return true;
}

bool ScanOptions::IsValid(std::string* error) const {
  if (max_faults < 0 || max_faults > kMaxScanFaults) {
    *error = "max_faults " + std::to_string(max_faults) + " is outside 0.." + std::to_string(kMaxScanFaults) +
             " (0: the nominal mechanism only)";
    return false;
  }
  if (threads < 0 || threads > kMaxThreads) {
    *error = "threads " + std::to_string(threads) + " is outside 0.." + std::to_string(kMaxThreads) + " (0: every core)";
    return false;
  }
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count) {
    *error = "shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) +
             ": write I/N with 0 ≤ I < N, e.g. 0/4";
    return false;
  }
  return analysis.IsValid(error);
}

int ThreadCount(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void SelectKinds(ScanOptions& o, const std::vector<std::string>& kinds, const std::string& what,
                 const std::string& where) {
  o.stuck = o.torque = o.lost = false;
  for (const std::string& k : kinds) {
    if (k == "stuck") o.stuck = true;
    else if (k == "torque") o.torque = true;
    else if (k == "lost") o.lost = true;
    else throw InputError(what + ": unknown kind '" + k + "'; valid kinds: stuck, torque, lost", where);
  }
}

std::vector<Fault> FaultUniverse(const Mechanism& m, const ScanOptions& o) {
  std::vector<Fault> universe;
  auto add = [&](const Fault& f) {
    if (!o.only.empty()) {
      const std::string name = FaultName(m, f);
      if (std::none_of(o.only.begin(), o.only.end(), [&](const std::string& g) { return GlobMatch(g, name); }))
        return;
    }
    universe.push_back(f);
  };
  for (size_t c = 0; c < m.chains.size(); ++c) {
    const Chain& chain = m.chains[c];
    for (size_t j = 0; j < chain.joints.size(); ++j) {
      const Joint& joint = chain.joints[j];
      const int chain_index = static_cast<int>(c), joint_index = static_cast<int>(j);
      if (o.stuck) {
        if (o.granularity == Granularity::kJoint || joint.axes.size() == 1) {
          add(Fault{FaultKind::kStuck, chain_index, joint_index, -1});
        } else {
          for (size_t a = 0; a < joint.axes.size(); ++a)
            add(Fault{FaultKind::kStuck, chain_index, joint_index, static_cast<int>(a)});
        }
      }
      if (o.torque && joint.IsActive()) add(Fault{FaultKind::kTorque, chain_index, joint_index, -1});
    }
    if (o.lost) add(Fault{FaultKind::kLost, static_cast<int>(c), -1, -1});
  }
  return universe;
}

TaskReference ScanReference(const Mechanism& m, const Options& o) {
  return ScanReference(m, Solve(m, ApplyFaults(m, {}), o), o);
}
TaskReference ScanReference(const Mechanism& m, const Kinematics& nominal, const Options& o) {
  return MakeTaskReference(m, nominal, o.rank_tol);
}

SetFigures ScanFigures(SetEvaluator& analyzer, const Mechanism& m, const FaultedState& state,
                                  const TaskReference& reference, const Options& o) {
  return o.method == Method::kDense ? FiguresOf(m, state, SolveDense(m, state, o), reference, o.rank_tol)
                                    : analyzer.Evaluate(state, reference);
}

namespace {

std::uint64_t Binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  std::uint64_t r = 1;
  for (int i = 1; i <= k; ++i) r = r * static_cast<std::uint64_t>(n - k + i) / static_cast<std::uint64_t>(i);
  return r;
}

// The `rank`-th k-combination of {0..n−1} in lexicographic order.
std::vector<int> Unrank(std::uint64_t rank, int n, int k) {
  std::vector<int> c;
  int next = 0;
  for (int slot = 0; slot < k; ++slot) {
    for (int v = next;; ++v) {
      const std::uint64_t with_v = Binomial(n - v - 1, k - slot - 1);
      if (rank < with_v) {
        c.push_back(v);
        next = v + 1;
        break;
      }
      rank -= with_v;
    }
  }
  return c;
}

bool NextCombination(std::vector<int>& c, int n) {
  const int k = static_cast<int>(c.size());
  for (int i = k - 1; i >= 0; --i) {
    if (c[i] < n - k + i) {
      ++c[i];
      for (int j = i + 1; j < k; ++j) c[j] = c[j - 1] + 1;
      return true;
    }
  }
  return false;
}

struct SetKey {
  std::size_t operator()(const std::vector<int>& v) const {
    std::size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};
using SetOfSets = std::unordered_set<std::vector<int>, SetKey>;

// True when some proper non-empty subset of `set` is a known minimal failing set
// (`subset` is scratch).
bool ContainsKnownFailure(const std::vector<int>& set, const SetOfSets& minimal, std::vector<int>& subset) {
  const int k = static_cast<int>(set.size());
  for (unsigned mask = 1; mask + 1 < (1u << k); ++mask) {
    subset.clear();
    for (int i = 0; i < k; ++i)
      if (mask & (1u << i)) subset.push_back(set[i]);
    if (minimal.count(subset)) return true;
  }
  return false;
}

// Evaluates one set with a thread's own analyzer. `state` is the nominal
// state between sets: a set's faults are applied in place and undone after.
struct Worker {
  const Mechanism& m;
  const std::vector<Fault>& universe;
  const TaskReference& reference;
  const ScanOptions& options;
  double nominal_volume;  // VelocityVolume of the nominal mechanism
  int nominal_dof;
  SetEvaluator analyzer;
  FaultedState nominal = {}, state = {};
  FaultSet faults = {};

  /// The figures of the set `set` (universe indices) into r (r.faults is not touched).
  void Evaluate(const std::vector<int>& set, SetResult& r) {
    faults.clear();
    for (int i : set) faults.push_back(universe[i]);
    if (!Contradiction(m, faults).empty()) {
      r.skipped = true;
      return;
    }
    for (const Fault& f : faults) ApplyFault(m, f, state);
    Figures(r);
    for (const Fault& f : faults) {
      state.chain_lost[f.chain] = nominal.chain_lost[f.chain];
      state.stuck[f.chain] = nominal.stuck[f.chain];
      state.active[f.chain] = nominal.active[f.chain];
    }
  }

  void Figures(SetResult& r) {
    const SetFigures f = ScanFigures(analyzer, m, state, reference, options.analysis);
    r.stable = f.stable;
    r.dof = f.dof;
    r.redundant_constraints = f.redundant_constraints;
    r.task_rank = f.task_rank;
    r.manipulability_ratio = f.manipulability_ratio;
    r.load_utilization = f.load_utilization;
    r.rate_utilization = f.rate_utilization;
    r.status = f.status;
    r.ill_conditioned = f.ill_conditioned;
    Ratios(f.velocity_volume, f.stable, f.dof, r);
  }

  void Ratios(double volume, bool stable, int dof, SetResult& r) const {
    const ManipulabilityRatios ratios = RatiosOverNominal(volume, stable, dof, nominal_volume, nominal_dof);
    r.velocity_ratio = ratios.velocity_ratio;
    r.force_ratio = ratios.force_ratio;
  }
};

// A set's result with what the merge needs, computed in the worker's thread.
// Its faults are kept in the chunk's `faults` (k per set): no allocation per set.
struct Evaluated {
  SetResult result;            ///< without `faults`
  bool owned = false;
  bool newly_minimal = false;  ///< failing, and no known minimal failing set is inside it
};
struct Chunk {
  std::vector<Evaluated> sets;
  std::vector<int> faults;
};

}  // namespace

void FigureStats::Add(double x) {
  min = count == 0 ? x : std::min(min, x);
  max = count == 0 ? x : std::max(max, x);
  ++count;
  sum.Add(x);
}

void FigureStats::Add(const FigureStats& o) {
  if (o.count == 0) return;
  min = count == 0 ? o.min : std::min(min, o.min);
  max = count == 0 ? o.max : std::max(max, o.max);
  count += o.count;
  sum.Add(o.sum);
}

double FigureStats::Mean() const {
  return count == 0 ? std::nan("") : RoundToReported(sum.Value() / static_cast<double>(count));
}

int FaultToleranceOrder(const std::vector<SizeResult>& by_size, bool nominal_tolerated) {
  if (!nominal_tolerated) return -1;
  int order = 0;
  for (const SizeResult& s : by_size) {
    if (!s.complete || s.failing + s.indeterminate > 0) break;
    order = s.k;
  }
  return order;
}

VerdictStatus ScanStatus(const FaultScan& summary) {
  if (!summary.nominal_tolerated) return VerdictStatus::kNotTolerated;
  bool indeterminate = false;
  for (const SizeResult& z : summary.by_size) {
    if (z.failing > 0) return VerdictStatus::kNotTolerated;
    indeterminate = indeterminate || z.indeterminate > 0 || !z.complete;
  }
  return indeterminate ? VerdictStatus::kIndeterminate : VerdictStatus::kTolerated;
}

// Ranked on the reported (rounded) value. Rounding is monotone and moves a
// value by under 1e-11 of it: only a value that close to the extreme can win.
void Extreme::Offer(double x, bool largest, const std::vector<int>& s, std::uint64_t i) {
  const bool first = !found();
  const double margin = std::abs(value) * 1e-11;
  if (!first && (largest ? x < value - margin : x > value + margin)) return;
  const double rounded = RoundToReported(x);
  if (first || (largest ? rounded > value : rounded < value)) {
    value = rounded;
    set = s;
    index = i;
  }
}

void Extreme::Merge(const Extreme& o, bool largest) {
  if (!o.found()) return;
  const bool better = !found() || (largest ? o.value > value : o.value < value) || (o.value == value && o.index < index);
  if (better) *this = o;
}

namespace {

// The summary's header and what every set is judged against: the nominal
// mechanism's task reference and verdict (docs/scan.md).
struct Setup {
  std::vector<Fault> universe;
  TaskReference reference;
  double nominal_volume = 1;
  int nominal_dof = 0;
};
Setup Prepare(const Mechanism& m, const ScanOptions& o, FaultScan& summary) {
  Setup s;
  s.universe = FaultUniverse(m, o);
  if (s.universe.empty()) throw InputError("the fault universe is empty: no fault matches --kinds and --only");
  summary.mechanism = m.name;
  summary.shard_index = o.shard_index;
  summary.shard_count = o.shard_count;
  for (const Fault& f : s.universe) summary.universe.push_back(FaultName(m, f));
  summary.cauchy_binet_struts = CauchyBinetStruts(m, s.universe);
  if (o.analysis.method == Method::kFast) {
    // The nominal figures by the route every set takes (SetEvaluator::Evaluate):
    // O(n) for large mechanisms, where a full nominal Analyze is cubic.
    SetEvaluator analyzer(m, o.analysis);
    s.reference = analyzer.Reference();
    const SetFigures f = analyzer.Evaluate(ApplyFaults(m, {}), s.reference);
    s.nominal_dof = f.dof;
    s.nominal_volume = f.stable ? f.velocity_volume : 0;
    summary.nominal_tolerated = f.tolerated();
    if (s.reference.capacity.load || s.reference.capacity.rates) {
      summary.nominal_load_utilization = f.load_utilization;
      summary.nominal_rate_utilization = f.rate_utilization;
    }
  } else {
    const Analysis nominal_analysis = Analyze(m, {}, o.analysis);  // one nominal solve for all below
    const Kinematics& nominal = nominal_analysis.dimensionless;
    s.reference = ScanReference(m, nominal, o.analysis);
    s.nominal_dof = nominal.dof;
    s.nominal_volume = nominal.stable ? VelocityVolume(nominal.Jbar, nominal.dof) : 0;
    summary.nominal_tolerated = nominal_analysis.verdict.tolerated();
    if (nominal_analysis.capacity) {
      summary.nominal_load_utilization = nominal_analysis.capacity->nominal_load_utilization;
      summary.nominal_rate_utilization = nominal_analysis.capacity->nominal_rate_utilization;
    }
  }
  summary.load = s.reference.capacity.load;
  summary.rates = s.reference.capacity.rates;
  return s;
}

// One round: the sets [start, end) of size k (enumeration indices from
// `index_base`), in chunks that the threads take in turn (load balance).
struct Round {
  int n = 0, k = 0;
  std::uint64_t start = 0, end = 0, index_base = 0;
  bool evaluate_all = false;  // evaluate sets other shards own too: minimality needs them
  bool nominal_fails = false; // the empty set is the one minimal failing set
};
constexpr std::uint64_t kChunk = 256, kRound = 16384;

bool Interrupted(const ScanOptions& o) { return o.interrupt && o.interrupt->load(); }

// How many of the enumeration indices [base, base + count) this shard owns.
std::uint64_t SetsOwned(std::uint64_t count, std::uint64_t base, const ScanOptions& o) {
  const auto n = static_cast<std::uint64_t>(o.shard_count), i = static_cast<std::uint64_t>(o.shard_index);
  auto below = [&](std::uint64_t end) { return end / n + (end % n > i ? 1 : 0); };  // owned in [0, end)
  return below(base + count) - below(base);
}

std::vector<Chunk> EvaluateRound(std::vector<Worker>& workers, const Round& round, const ScanOptions& o,
                                 const SetOfSets& minimal) {
  const std::uint64_t chunks = (round.end - round.start + kChunk - 1) / kChunk;
  std::vector<Chunk> results(chunks);
  std::atomic<std::uint64_t> next_chunk{0};
  auto run = [&](size_t t) {  // once interrupted, no new chunk: the finished ones are a prefix
    for (std::uint64_t chunk; !Interrupted(o) && (chunk = next_chunk++) < chunks;) {
      const std::uint64_t begin = round.start + chunk * kChunk, end = std::min(round.end, begin + kChunk);
      std::vector<int> c = Unrank(begin, round.n, round.k), subset;
      for (std::uint64_t i = begin; i < end; ++i, NextCombination(c, round.n)) {
        const std::uint64_t index = round.index_base + i;
        const bool owned =
            index % static_cast<std::uint64_t>(o.shard_count) == static_cast<std::uint64_t>(o.shard_index);
        if (!owned && !round.evaluate_all) continue;
        Evaluated e;
        e.owned = owned;
        e.result.index = index;
        workers[t].Evaluate(c, e.result);
        const bool failing = !e.result.skipped && !e.result.tolerated();  // indeterminate too
        // `minimal` holds sizes < k only: read-only while size k runs.
        e.newly_minimal = failing && !round.nominal_fails && !ContainsKnownFailure(c, minimal, subset);
        if (owned || e.newly_minimal) {
          results[chunk].sets.push_back(e);
          results[chunk].faults.insert(results[chunk].faults.end(), c.begin(), c.end());
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < workers.size(); ++t) pool.emplace_back(run, t);
  run(0);
  for (std::thread& th : pool) th.join();
  return results;
}

// One analysed set into its size's counts and extremes.
void Count(const SetResult& r, const FaultScan& summary, SizeResult& size) {
  ++size.sets;
  if (r.skipped) {
    ++size.skipped;
    return;
  }
  ++(r.status == VerdictStatus::kTolerated       ? size.tolerated
     : r.status == VerdictStatus::kIndeterminate ? size.indeterminate
                                                 : size.failing);
  size.ill_conditioned += r.ill_conditioned ? 1 : 0;
  size.worst.Offer(r.manipulability_ratio, false, r.faults, r.index);
  size.velocity_ratio.Add(r.velocity_ratio);
  size.force_ratio.Add(r.force_ratio);
  size.r2.Add(r.force_ratio * r.force_ratio);
  // What a tolerable fault costs: a failing set's ratio (often 0) says nothing about it.
  if (r.status == VerdictStatus::kTolerated)
    size.worst_tolerated.Offer(r.manipulability_ratio, false, r.faults, r.index);
  if (summary.load) size.worst_load.Offer(r.load_utilization, true, r.faults, r.index);
  if (summary.rates) size.worst_rate.Offer(r.rate_utilization, true, r.faults, r.index);
}

// A round's sets in enumeration order: rows streamed, minimal failing sets kept.
void MergeRound(const std::vector<Chunk>& results, int k, const RowSink& rows, FaultScan& summary,
                SizeResult& size, std::vector<std::vector<int>>& found) {
  SetResult r;  // one row at a time, its faults copied back from the chunk
  for (const Chunk& chunk : results) {
    for (size_t j = 0; j < chunk.sets.size(); ++j) {
      const Evaluated& e = chunk.sets[j];
      r = e.result;  // keeps r.faults' storage
      r.faults.assign(chunk.faults.begin() + j * k, chunk.faults.begin() + (j + 1) * k);
      if (e.newly_minimal) {
        found.push_back(r.faults);
        if (e.owned) summary.minimal_failing_sets.push_back(r.faults);
      }
      if (!e.owned) continue;
      Count(r, summary, size);
      if (rows) rows(r);
    }
  }
}

}  // namespace

FaultScan Scan(const Mechanism& m, const ScanOptions& o, const RowSink& rows, const ProgressSink& progress) {
  RequireValid(o);
  FaultScan summary;
  const Setup setup = Prepare(m, o, summary);
  const int n = static_cast<int>(setup.universe.size());
  const int K = std::min(o.max_faults, n);

  std::vector<Worker> workers;
  for (int t = 0; t < ThreadCount(o.threads); ++t)
    workers.push_back(Worker{m, setup.universe, setup.reference, o, setup.nominal_volume,
                             setup.nominal_dof, SetEvaluator(m, o.analysis)});
  for (Worker& w : workers) w.state = w.nominal = ApplyFaults(m, {});

  std::uint64_t total = 0, done = 0, index_base = 0;
  for (int k = 1; k <= K; ++k) total += Binomial(n, k);
  SetOfSets minimal;  // minimal failing sets of sizes < k (all shards compute them)
  // A design that fails with no fault: its one minimal failing set is the empty
  // set (docs/scan.md), listed once, by shard 0.
  if (!summary.nominal_tolerated && o.shard_index == 0) summary.minimal_failing_sets.push_back({});
  for (int k = 1; k <= K; ++k) {
    SizeResult size;
    size.k = k;
    std::vector<std::vector<int>> found;  // this size's minimal failing sets, in order
    const std::uint64_t count = Binomial(n, k);
    // Rounds of kRound sets, merged in enumeration order: memory stays flat.
    for (std::uint64_t start = 0; start < count; start += kRound) {
      const Round round{n, k, start, std::min(count, start + kRound), index_base,
                        k < K && o.shard_count > 1 && summary.nominal_tolerated, !summary.nominal_tolerated};
      MergeRound(EvaluateRound(workers, round, o, minimal), k, rows, summary, size, found);
      done += round.end - round.start;
      if (progress) progress(done, total);
      if (Interrupted(o)) break;
    }
    // Interrupted: the sets of this size analysed so far (a prefix of each round), owned by this shard.
    size.complete = !Interrupted(o) || size.sets == SetsOwned(count, index_base, o);
    for (auto& f : found) minimal.insert(std::move(f));
    summary.by_size.push_back(size);
    index_base += count;
    if (Interrupted(o) && (k < K || !size.complete)) {
      summary.partial = true;
      break;
    }
  }
  summary.fault_tolerance_order = FaultToleranceOrder(summary.by_size, summary.nominal_tolerated);
  return summary;
}

}  // namespace ocmb
