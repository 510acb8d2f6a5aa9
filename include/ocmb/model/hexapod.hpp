#pragma once
/// Gough-Stewart platforms: strut geometry + pose → Mechanism, the inverse
/// Jacobian M (paper eq. 28–29) and strut lengths.
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ocmb/model/mechanism.hpp"

namespace ocmb {

/// Payload frame {P} in base frame {B}. rpy = fixed-axis roll, pitch, yaw in
/// radians: R_BP = Rz(yaw) Ry(pitch) Rx(roll).
struct Pose {
  Vector3d p_BP_B = Vector3d::Zero();
  Vector3d rpy = Vector3d::Zero();
};
Eigen::Matrix3d RotationFromRpy(const Vector3d& rpy);
/// Inverse of RotationFromRpy: R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [−π/2, π/2].
Vector3d RpyFromRotation(const Eigen::Matrix3d& R);

struct StrutSpec {
  std::string name;
  Vector3d p_BB_B = Vector3d::Zero();  ///< base attachment point, base frame
  Vector3d p_PT_P = Vector3d::Zero();  ///< payload attachment point, payload frame
  JointType base_joint = JointType::kSpherical;  ///< spherical or universal
  JointType top_joint = JointType::kSpherical;   ///< spherical or universal
  std::optional<Vector3d> base_axis_B;  ///< universal joints: first axis (default below)
  std::optional<std::array<double, 2>> stroke;  ///< [min, max] displacement from home
  std::optional<Range> force_limit, velocity_limit;  ///< the actuator's (force unit; length unit/s)
};

struct HexapodSpec {
  std::vector<StrutSpec> struts;  ///< six or more
  Pose home;
};

/// Builds the S-P-S (or U-P-S, U-P-U …) mechanism at `pose`: per strut a chain
/// named after it with joints `base`, `actuator` (active prismatic along the
/// strut) and `top`. Spherical axes: base frame x, y, z at the base, payload
/// frame x, y, z at the top. Universal first axis: `base_axis_B` or, by default,
/// horizontal and perpendicular to the strut at home; second = first × strut.
/// Throws InputError for a zero-length strut.
Mechanism BuildHexapod(const HexapodSpec& spec, const Pose& pose, const std::string& name = "hexapod");

/// Moves `mechanism` (built by BuildHexapod from `spec`) to `pose` in place: the
/// payload frame, every joint's axes and points, the struts' top points. No
/// allocation: the per-cycle pose update of a controller (model apart from
/// data). Throws InputError for a zero-length strut or a universal axis along it.
void SetHexapodPose(const HexapodSpec& spec, const Pose& pose, Mechanism& mechanism);

/// A hexapod's geometry recovered from its Mechanism (what BuildHexapod was
/// given, but with `home` = the mechanism's pose and explicit universal axes),
/// so that it can be moved to another pose. Throws InputError when the
/// mechanism is not a hexapod.
HexapodSpec HexapodSpecOf(const Mechanism& mechanism);

/// Inverse Jacobian M (n×6), rows [((R p_i) × u_i)ᵀ, u_iᵀ] with R p_i from the
/// payload origin to top point i and u_i the unit strut vector (paper eq. 29).
/// Only the struts listed in `chains` (all when empty) appear, in that order.
Eigen::MatrixXd InverseJacobian(const HexapodGeometry& geometry, const Vector3d& p_BO_B,
                                const std::vector<std::string>& chains = {});
Eigen::VectorXd StrutLengths(const HexapodGeometry& geometry);

/// `base` rebuilt at `pose` from `spec`, keeping its name, units, task,
/// threshold, rates, load and characteristic length (so that rank decisions compare).
Mechanism RebuildHexapod(const Mechanism& base, const HexapodSpec& spec, const Pose& pose);

/// The largest displacement from home any strut's stroke allows (0: no stroke), length unit.
double LargestStroke(const HexapodSpec& spec);
/// The largest distance of a payload attachment point from the payload origin, length unit.
double PayloadRadius(const HexapodSpec& spec);

/// The one stroke rule: a strut `displacement` from its home length (length
/// unit) is within `stroke` = [min, max] up to kStrokeSlack × `home_length`,
/// the rounding of a length computed at a stroke's end.
inline constexpr double kStrokeSlack = 1e-9;
bool WithinStroke(double displacement, const std::array<double, 2>& stroke, double home_length);
/// Every strut with a stroke within it at `pose`: length minus its length at
/// `spec.home` within [min, max] (WithinStroke).
bool WithinStrokes(const HexapodSpec& spec, const Pose& pose);
/// The same at the mechanism's own pose; nullopt when it has no strut with a stroke.
std::optional<bool> WithinStrokes(const Mechanism& mechanism);

/// `count` poses near home, each within every strut's stroke: translations
/// within ± the largest stroke, rotations within ± that over the payload
/// radius, drawn from a generator seeded with `seed` and kept when in stroke.
/// Throws InputError when no strut has a stroke or too few poses are found.
std::vector<Pose> SampleWorkspace(const HexapodSpec& spec, int count, unsigned seed = 1);

/// A cubic (mutually orthogonal) hexapod: the struts lie on the six cube edges
/// that join the three vertices next to the bottom vertex to the three next to
/// the top one, the body diagonal vertical, each strut inset by `inset`×edge at
/// both ends; the home pose puts the payload origin at the cube centre.
HexapodSpec MakeCubicHexapod(double edge, double inset, JointType base_joint, JointType top_joint);

}  // namespace ocmb
