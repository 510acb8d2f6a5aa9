#pragma once
/// `ocmb draw` (docs/draw.md): the mechanism at its pose in four
/// parallel projections, its faults marked.
#include <array>
#include <ostream>
#include <string>

#include <Eigen/Dense>

#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::io {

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
