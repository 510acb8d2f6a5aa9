#pragma once
/// `ocmb track --svg` (docs/plot.md and docs/track.md): the paper's Fig. 3,
/// a spiral tracked with and without the corrected Jacobian.
#include <array>
#include <ostream>
#include <string>

#include "ocmb/control/track.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::io {

/// Three panels (nominal, uncorrected, corrected): the traced path against
/// the desired spiral, on one scale, with each case's RMS error; each axis
/// labelled in its coordinate's unit (`mechanism`: name and length unit).
void WriteTrackSvg(const Tracking& result, const Mechanism& mechanism, std::ostream& out);

}  // namespace ocmb::io
