#pragma once
/// `ocmb reliability --plot` (docs/reliability.md): R(t) = 1 − p(mission lost by t)
/// with both bounds over the mission.
#include <ostream>

#include "ocmb/faults/reliability.hpp"

namespace ocmb::io {

/// R(t) with both bounds from the reliability's `curve` (SVG; 1 − R on a log axis).
void WriteReliabilitySvg(const Reliability& reliability, std::ostream& out);

}  // namespace ocmb::io
