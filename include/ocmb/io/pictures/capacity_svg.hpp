#pragma once
/// `ocmb plot --capacity` (docs/capacity.md): slices of the
/// available wrench set and of the reachable task rates, nominal and faulted.
#include <array>
#include <ostream>
#include <string>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::io {

/// What `ocmb plot --capacity` draws: the available wrench set (the file's
/// force limits), the reachable task rates (its velocity limits, in the plane
/// of two task rows), or both, one above the other.
struct CapacityPlot {
  bool wrench = true, rates = false;
  std::string angle_unit = "rad";  ///< the file's: rotation rates are shown per second in it ("rad" or "deg")
};

/// The sets plain `ocmb plot --capacity` draws and `ocmb report` shows: the
/// wrench set when every active joint has a force limit, the rates when every
/// one has a velocity limit and the task names both `coordinates`. When the
/// limits and a task would give the rates but a coordinate is not a task row,
/// `left_out` (if given) gets the sentence why; else it is cleared.
CapacityPlot CapacitySetsFor(const Mechanism& mechanism, const std::array<int, 2>& coordinates,
                             const std::string& angle_unit, std::string* left_out = nullptr);

/// `ocmb plot --capacity`: slices by the plane of the task rows `coordinates`,
/// nominal and with `faults` side by side, each set on one scale. The wrench
/// set {f : Tᵀτ = J̄ᵀf for some τ within the force limits} through the origin
/// (WrenchSliceRadii), the load f = −w marked (its projection when it leaves
/// the plane); the rate set {S J̄ q̄ : T q̄ within the velocity limits}, the
/// task's other rows 0 (RateSliceRadii), the ± required rates marked. Throws
/// InputError when an actuator has no limit of a set drawn, or (rates) a row
/// is not a task row.
void WriteCapacitySvg(const Mechanism& mechanism, const FaultSet& faults, const Analysis& nominal,
                      const Analysis& faulted, const std::array<int, 2>& coordinates, const CapacityPlot& what,
                      std::ostream& out);

}  // namespace ocmb::io
