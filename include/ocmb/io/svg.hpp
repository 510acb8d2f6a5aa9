#pragma once
/// SVG pictures (docs/plot.md and docs/track.md: `ocmb plot`, `ocmb track`): the paper's Fig. 2 (task
/// ellipses, nominal vs faulted) and Fig. 3 (tracking a spiral with and
/// without the corrected Jacobian). Self-contained SVG 1.1, deterministic,
/// every number finite (degenerate and unbounded cases are drawn and labelled).
#include <array>
#include <string>
#include <ostream>

#include "ocmb/analysis.hpp"
#include "ocmb/faults/fault.hpp"
#include "ocmb/kinematics/mechanism.hpp"
#include "ocmb/control/track.hpp"

namespace ocmb::io {

enum class EllipseLayout { kSideBySide, kOverlay };

/// The ellipse of `kind` in the plane of `coordinates` (two task coordinate
/// indices) for `nominal` and, when it has faults, `faulted`: side by side on
/// one scale (the nominal outline dashed in the faulted panel) or overlaid.
/// Titles give the DOF and the verdict; axes are in physical units when the
/// rows and the actuators are homogeneous (see SelectTaskRows), else
/// dimensionless.
void WriteEllipseSvg(const Analysis& nominal, const Analysis& faulted, const std::array<int, 2>& coordinates,
                     EllipseKind kind, EllipseLayout layout, std::ostream& out);

/// Three panels (nominal, uncorrected, corrected): the traced path against
/// the desired spiral, on one scale, with each case's RMS error; each axis
/// labelled in its coordinate's unit (`mechanism`: name and length unit).
void WriteTrackSvg(const TrackResult& result, const Mechanism& mechanism, std::ostream& out);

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

/// One view of `ocmb draw`: a parallel projection of base-frame points onto
/// the unit vectors `right` and `up` of the page. Orthographic views name the
/// base axes they show (0 x, 1 y, 2 z); the isometric view has -1, -1.
struct DrawingView {
  std::string name, title;
  Eigen::Vector3d right, up;
  int horizontal, vertical;
};
/// The four views, in drawing order: iso, front, side, top.
const std::array<DrawingView, 4>& DrawingViews();

/// The mechanism at its pose (docs/draw.md): the four views on
/// one scale, base and payload outlines, chains with their names, joints by
/// type with their axes, the payload frame, and `faults` marked (stuck: red
/// cross, free actuator: dashed, lost chain: grey ghost), with a legend. Every
/// joint mark carries `class="joint TYPE …"`, `data-joint` and `data-view`.
void WriteMechanismSvg(const Mechanism& mechanism, const FaultSet& faults, std::ostream& out);

}  // namespace ocmb::io
