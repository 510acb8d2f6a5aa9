#pragma once
/// `ocmb plot` (docs/plot.md and docs/track.md): the paper's Fig. 2, task
/// ellipses nominal against faulted. Self-contained SVG 1.1, deterministic,
/// every number finite (degenerate and unbounded cases are drawn and labelled).
#include <array>
#include <ostream>
#include <string>

#include "ocmb/analysis/analysis.hpp"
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

}  // namespace ocmb::io
