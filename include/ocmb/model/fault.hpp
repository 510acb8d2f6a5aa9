#pragma once
/// Faults (docs/faults.md): stuck joints or axes (position failures), torque failures
/// (active → passive) and lost chains (hard failures, paper §3).
#include <string>
#include <vector>

#include "ocmb/model/mechanism.hpp"

namespace ocmb {

enum class FaultKind { kStuck, kTorque, kLost };
std::string ToString(FaultKind kind);
bool StringToFaultKind(const std::string& text, FaultKind* kind);

struct Fault {
  FaultKind kind = FaultKind::kStuck;
  int chain = 0;
  int joint = -1;  ///< -1 for a lost chain
  int axis = -1;   ///< -1: every axis of the joint; else 0-based axis within the joint
  bool operator==(const Fault& o) const {
    return kind == o.kind && chain == o.chain && joint == o.joint && axis == o.axis;
  }
};
using FaultSet = std::vector<Fault>;

/// Canonical spelling: `strut4-top`, `strut4-top.2`, `strut4-actuator:torque`, `strut4:lost`.
std::string FaultName(const Mechanism& mechanism, const Fault& fault);

/// Parses one fault of the grammar in docs/faults.md. Throws InputError (without a
/// location: the caller knows it) naming the valid chains or joints, nearest first.
Fault ParseFault(const Mechanism& mechanism, const std::string& text);

/// The items of a comma-separated list, blanks around each trimmed and empty
/// items dropped: the list syntax of --fail, --kinds, --only and --coords.
std::vector<std::string> SplitList(const std::string& text);

/// Shell-style glob: `*` any run, `?` one character (--only, reliability overrides).
bool GlobMatch(const std::string& pattern, const std::string& text);

/// Parses a comma-separated list (SplitList) of faults.
FaultSet ParseFaultList(const Mechanism& mechanism, const std::string& text);

/// Why a fault set contradicts itself ("" when it does not): torque and stuck on
/// one joint, a lost chain with another fault on it. Duplicates are not contradictions.
std::string Contradiction(const Mechanism& mechanism, const FaultSet& faults);

/// The per-axis state after faults: what the analysis assembles.
struct FaultedState {
  std::vector<bool> chain_lost;
  std::vector<std::vector<bool>> stuck;   ///< [chain][axis in chain order]
  std::vector<std::vector<bool>> active;  ///< after torque failures
};
/// Throws InputError when the set contradicts itself.
FaultedState ApplyFaults(const Mechanism& mechanism, const FaultSet& faults);
/// The same into `state`, reusing its storage.
void ApplyFaults(const Mechanism& mechanism, const FaultSet& faults, FaultedState& state);
/// Applies one fault to `state`, without the contradiction check (a scan's inner loop).
void ApplyFault(const Mechanism& mechanism, const Fault& fault, FaultedState& state);

}  // namespace ocmb
