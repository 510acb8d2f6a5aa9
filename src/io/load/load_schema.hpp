#pragma once
// Internal to the mechanism loader (load.cpp, load_hexapod.cpp, load_chains.cpp):
// the pieces of the schema that more than one part reads (units, actuator
// limits, poses, axes) and the two mechanism sections, a hexapod or general
// chains. Each throws InputError located at the offending node.
#include <optional>
#include <string>
#include <vector>

#include "io/load/yaml_node.hpp"
#include "ocmb/io/load/load.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::io::loader {

/// The file's units (`units:`): names as written, and the factors to rad and from newtons.
struct Units {
  std::string length = "m", angle = "rad", force = "N";
  double to_rad = 1;
  double force_per_newton = 1;
};

/// Actuator limits (docs/capacity.md), as written: a ± value or [min, max].
struct Limits {
  std::optional<Range> force, velocity;
};

/// A `limits:` mapping: force and velocity, each a ± value or [min, max].
Limits ReadLimits(const Node& n);

/// `own` over `defaults`, per kind of limit.
Limits Merge(const Limits& own, const Limits& defaults);

/// `warnings` (when given) gets one for each angle of a `rad` file beyond 2π in
/// magnitude: a pose written in degrees without `units.angle: deg`.
Pose ReadPose(const Node& n, const Units& units, std::vector<std::string>* warnings);

/// A unit axis: zero or far from unit is an error; close to unit is normalised with a warning.
Vector3d ReadAxis(const Node& n, std::vector<std::string>& warnings);

/// The `hexapod:` section and the pose (load_hexapod.cpp): the struts, their
/// joints, strokes and limits, built at the pose into out.mechanism.
void ReadHexapod(const Node& root, const Units& units, const Limits& defaults, LoadedMechanism& out);

/// The `chains:` section and `payload:` (load_chains.cpp): each chain's joints
/// from ground to payload, at the analysed configuration, into out.mechanism.
void ReadChains(const Node& root, const Units& units, const Limits& defaults, LoadedMechanism& out);

/// The `reliability:` key (load_reliability.cpp), after the mechanism: overrides
/// must name its joints or chains.
void ReadReliability(const Node& root, LoadedMechanism& out);

}  // namespace ocmb::io::loader
