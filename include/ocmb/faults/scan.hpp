#pragma once
/// Fault-tolerance scans: every combination of up to K single faults, at one
/// pose or over a workspace, with the fault-tolerance order, the minimal
/// failing sets and the worst-case manipulability (Roberts & Maciejewski).
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ocmb/analysis/verdict.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/numerics/exact_sum.hpp"

namespace ocmb {

enum class Granularity { kJoint, kAxis };
std::string ToString(Granularity granularity);
bool StringToGranularity(const std::string& text, Granularity* granularity);

/// The largest fault set size a scan combines, and the most threads.
inline constexpr int kMaxScanFaults = 8, kMaxThreads = 256;

struct ScanOptions {
  int max_faults = 2;             ///< K, 0..kMaxScanFaults (0: the nominal set alone)
  bool stuck = true, torque = true, lost = true;  ///< kinds in the universe
  Granularity granularity = Granularity::kJoint;
  std::vector<std::string> only;  ///< glob patterns on fault names; empty: all
  int threads = 1;                ///< worker threads, 0: every core (ThreadCount)
  int shard_index = 0, shard_count = 1;  ///< this shard owns set i iff i mod count = index
  /// When it becomes true (Ctrl-C), the scan finishes the sets in progress and
  /// returns what it has, marked partial (docs/scan.md).
  const std::atomic<bool>* interrupt = nullptr;
  Options analysis;
  /// False, with the reason and the fix in `error`, when an option is out of range.
  bool IsValid(std::string* error) const;
};

/// The threads a scan runs: `threads`, or every core when it is 0.
int ThreadCount(int threads);

/// Selects the fault kinds a scan combines by name (stuck, torque, lost; the
/// others off). Throws InputError "WHAT: unknown kind 'x'; valid kinds: …" at `where`.
void SelectKinds(ScanOptions& options, const std::vector<std::string>& kinds, const std::string& what,
                 const std::string& where);

/// The single faults a scan combines, in a fixed order (chain by chain: each
/// joint's stuck fault(s) and torque failure, then the chain's loss).
std::vector<Fault> FaultUniverse(const Mechanism& mechanism, const ScanOptions& options);

/// One fault set's figures (a CSV row).
struct SetResult {
  std::uint64_t index = 0;            ///< position in the enumeration (size, then lexicographic)
  std::vector<int> faults;            ///< indices into the universe
  bool skipped = false;               ///< contradictory or subsumed: not analysed
  bool stable = false;
  int dof = 0, redundant_constraints = 0, task_rank = 0;
  double manipulability_ratio = 0;
  /// Whole-ellipsoid ratios (manipulability.hpp); 0 when unstable or the DOF drops.
  double velocity_ratio = 0, force_ratio = 0;
  double load_utilization = 0, rate_utilization = 0;  ///< when the file asks (+inf: unbounded)
  VerdictStatus status = VerdictStatus::kNotTolerated;
  bool tolerated() const { return status == VerdictStatus::kTolerated; }
  bool ill_conditioned = false;
};

/// The largest (or smallest) figure over a size's sets and the first set, in
/// enumeration order, that attains it.
struct Extreme {
  double value = 0;         ///< rounded to the reported digits (RoundToReported)
  std::vector<int> set;
  std::uint64_t index = 0;  ///< the set's position in the enumeration
  bool found() const { return !set.empty(); }
  /// The one rule for a worst case: ranked on the reported (rounded) value, ties
  /// to the earlier set, so that merged shards and an unsharded scan pick the same.
  void Offer(double value, bool largest, const std::vector<int>& set, std::uint64_t index);
  /// Another part's extreme (a shard's), by the same rule.
  void Merge(const Extreme& other, bool largest);
};

/// One figure over a size's analysed (not skipped) sets: least, greatest and
/// the exact sum, from which merged shards give the unsharded mean.
struct FigureStats {
  std::uint64_t count = 0;
  double min = 0, max = 0;
  ExactSum sum;
  void Add(double x);
  /// Another part of the same size (a shard): counts and sums add, extremes combine.
  void Add(const FigureStats& other);
  /// sum / count, rounded to the reported digits; NaN when count is 0.
  double Mean() const;
};

struct SizeResult {
  int k = 0;
  bool complete = true;  ///< false: interrupted before every set of size k was analysed
  /// sets = tolerated + indeterminate + failing (not tolerated) + skipped.
  std::uint64_t sets = 0, tolerated = 0, indeterminate = 0, failing = 0, skipped = 0, ill_conditioned = 0;
  Extreme worst;                           ///< the smallest manipulability ratio over the analysed sets
  /// worst's value, 1 when no set was analysed.
  double worst_manipulability_ratio() const { return worst.found() ? worst.value : 1; }
  Extreme worst_tolerated;                 ///< the smallest ratio over the tolerated sets only
  Extreme worst_load, worst_rate;          ///< the largest load and rate utilization (capacity only)
  /// docs/optimize.md: r2 = force_ratio², unstable sets counting 0.
  FigureStats velocity_ratio, force_ratio, r2;
};

struct FaultScan {
  std::string mechanism;
  std::vector<std::string> universe;       ///< fault names
  std::vector<SizeResult> by_size;        ///< k = 1..K
  int fault_tolerance_order = 0;           ///< largest k with every set of size ≤ k tolerated
  std::vector<std::vector<int>> minimal_failing_sets;  ///< not tolerated (or indeterminate), owned by this shard
  int shard_index = 0, shard_count = 1;
  bool nominal_tolerated = true;           ///< the empty set (stroke at the pose, threshold, capacity)
  /// Interrupted (ScanOptions::interrupt): by_size stops at the size in progress,
  /// whose counts and minimal failing sets cover the sets analysed so far.
  bool partial = false;
  bool load = false, rates = false;        ///< the capacity criteria the file asks for
  double nominal_load_utilization = 0, nominal_rate_utilization = 0;
  /// n for a lost- or free-strut universe of an n-strut platform (CauchyBinetStruts),
  /// whose mean r² per k is ExpectedMeanR2(n, k); 0 otherwise.
  int cauchy_binet_struts = 0;
};

/// Called with every owned set, in enumeration order, from the calling thread.
using RowSink = std::function<void(const SetResult&)>;
/// Called now and then with (sets done, sets in all) for a progress bar.
using ProgressSink = std::function<void(std::uint64_t, std::uint64_t)>;

/// Scans `mechanism` at its pose. Results do not depend on `threads`. Memory is
/// flat in the number of sets: rows are streamed, only the minimal failing sets
/// are kept. Throws InputError when the universe is empty.
FaultScan Scan(const Mechanism& mechanism, const ScanOptions& options, const RowSink& rows = nullptr,
                 const ProgressSink& progress = nullptr);

/// The order from the per-size counts (used by merge): the largest k such that
/// every size ≤ k is complete and no set of it fails or is indeterminate; −1 when
/// the nominal set is not tolerated.
int FaultToleranceOrder(const std::vector<SizeResult>& by_size, bool nominal_tolerated);

/// The verdict over the nominal set and every set scanned: not tolerated when one
/// fails, else indeterminate when one is (or a size is incomplete), else tolerated.
/// Tolerated exactly when the order reaches the largest size scanned.
VerdictStatus ScanStatus(const FaultScan& summary);

/// `x` rounded to the 12 significant digits that reports carry. The scan ranks
/// worst cases on this value (ties: first in enumeration order), so that merged
/// shards and an unsharded run pick the same set.
double RoundToReported(double x);

}  // namespace ocmb
