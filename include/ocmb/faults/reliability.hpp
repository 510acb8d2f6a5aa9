#pragma once
/// Reliability (docs/reliability-model.md): the probability that the mission is lost
/// by its end, from constant failure rates of the components (chains and
/// joints), with competing modes per component and independent components.
/// The mission is lost in a state whose fault set the scan's verdict does not
/// tolerate (or finds indeterminate).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ocmb/faults/scan.hpp"
#include "ocmb/model/fault.hpp"

namespace ocmb {

/// Failure rates per hour of one role's (or one override's) modes; absent: never.
struct ModeRates {
  std::optional<double> stuck, torque, lost;
  const std::optional<double>& Of(FaultKind kind) const {
    return kind == FaultKind::kStuck ? stuck : kind == FaultKind::kTorque ? torque : lost;
  }
  std::optional<double>& Of(FaultKind kind) {
    return kind == FaultKind::kStuck ? stuck : kind == FaultKind::kTorque ? torque : lost;
  }
};

/// One `per:` entry: a glob on joint names (`strut2-actuator`) or chain names (`strut6`).
struct RateOverride {
  std::string pattern;
  ModeRates rates;
};

/// The file's `reliability:` key, as the loader checked it.
struct FailureRates {
  double mission_time = 0;           ///< hours, > 0
  ModeRates passive, actuator, chain;  ///< by role: passive joints (stuck), active (stuck, torque), chains (lost)
  std::vector<RateOverride> per;     ///< overrides, later entries over earlier ones
};

/// The rate per hour of `fault` (joint granularity: axis −1): the role's, then
/// the last override whose pattern matches the joint's or the chain's name; 0: never.
double FailureRate(const Mechanism& mechanism, const FailureRates& rates, const Fault& fault);

/// The largest K beyond which a run enumerates every state: --max-faults all.
inline constexpr int kAllFaults = 1 << 20;

struct ReliabilityOptions {
  ScanOptions scan;          ///< kinds, only, threads, analysis (granularity is joint; max_faults unused)
  int max_faults = 3;        ///< K: states with at most K failed components; kAllFaults: every state
  double mission_time = 0;   ///< hours; 0: the file's
  int time_steps = 0;        ///< the curve p(t) at N times up to the mission time; 0: none
  int shard_index = 0, shard_count = 1;  ///< this shard owns state i iff i mod count = index
  bool IsValid(std::string* error) const;
};

/// One component-mode (a basic event): a joint's stuck or torque fault, or a chain's loss.
struct ComponentMode {
  std::string name;       ///< the fault's name (FaultName): `strut4-top`, `strut4-actuator:torque`, `strut4:lost`
  std::string component;  ///< `strut4-top`, `strut4`
  FaultKind mode = FaultKind::kStuck;
  Fault fault;            ///< the fault it causes
  double rate = 0;        ///< per hour, > 0
  double probability = 0; ///< of this mode by the mission time (competing risks)
  int component_index = 0;
  /// From the enumeration (exact when K covers every component).
  double birnbaum = 0, fussell_vesely = 0, raw = 0;
  std::optional<double> rrw;  ///< absent when infinite
};

struct MinimalFailingSet {
  std::vector<int> modes;  ///< indices into Reliability::modes, ascending
  double probability = 0;  ///< that exactly these faults occur and no other component fails
  double share = 0;        ///< of p_lower
  VerdictStatus status = VerdictStatus::kNotTolerated;
};

struct CurvePoint {
  double time = 0, lower = 0, upper = 0;  ///< hours; p(mission lost by time) bounds
};

/// What shards add up (docs/reliability-model.md): exact sums over the failing states
/// a shard owns, and the minimal failing sets it found (any order, repeats allowed).
struct ReliabilitySums {
  ExactSum lost;
  std::vector<ExactSum> per_k;      ///< [k], k = 0..K
  std::vector<ExactSum> with_mode;  ///< [mode]: the failing states in which it occurred
  std::vector<ExactSum> without;    ///< [component]: the failing states in which it works
  std::vector<ExactSum> curve;      ///< [time step]: the failing states at that time
  std::uint64_t states = 0, non_coherent_states = 0;
  std::vector<MinimalFailingSet> minimal;  ///< modes and status only
  /// Another shard's: sums and counts add, minimal sets join.
  void Add(const ReliabilitySums& other);
};

struct Reliability {
  std::string mechanism;
  double mission_time = 0;
  int max_faults = 0;                  ///< K as run (≤ the number of components)
  std::vector<std::string> components; ///< every component that can fail, in universe order
  std::vector<ComponentMode> modes;    ///< in universe order (ImportanceRanking ranks them)
  double p_lower = 0, p_upper = 0;     ///< p(mission lost by mission_time)
  bool exact() const { return p_lower == p_upper; }
  std::vector<double> per_k;           ///< [k] = P(failing states with exactly k failed components), k = 0..K
  std::vector<MinimalFailingSet> minimal_failing_sets;  ///< largest probability first
  std::uint64_t states = 0;            ///< enumerated (by this shard)
  std::uint64_t fault_sets = 0;        ///< distinct fault sets of every state enumerated
  std::uint64_t verdicts = 0;          ///< fault sets this run decided (each once)
  std::uint64_t non_coherent_states = 0;  ///< tolerated states that contain a failing set
  std::vector<CurvePoint> curve;       ///< with time_steps
  int time_steps = 0;
  int shard_index = 0, shard_count = 1;
  ReliabilitySums sums;                ///< what the figures above come from
};

/// Indices into `modes`, Fussell–Vesely largest first, then Birnbaum, then universe order.
std::vector<int> ImportanceRanking(const Reliability& reliability);

/// The figures of `r` from r.sums and the model (r.modes' names, components,
/// rates; r.mission_time, max_faults, time_steps, components): what a run and
/// a merge of shards both finish with, so that merged equals unsharded.
void FinishReliability(Reliability& r);

/// Enumerates every state with at most K failed components and sums P over the
/// failing ones (docs/reliability-model.md). Throws InputError when no component can
/// fail or the options are out of range. Results do not depend on `threads`.
Reliability AnalyzeReliability(const Mechanism& mechanism, const FailureRates& rates,
                               const ReliabilityOptions& options);

}  // namespace ocmb
