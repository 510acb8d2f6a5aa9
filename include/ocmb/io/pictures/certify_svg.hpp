#pragma once
/// `ocmb certify --plot` (docs/certify.md): a 2-D slice of the certified boxes.
#include <array>
#include <ostream>
#include <string>

#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/workspace/certify.hpp"

namespace ocmb::io {

/// A 2-D slice through the box along `axes` (two of its named axes, or any
/// two when the box names fewer) at the file's pose on the other axes: every
/// box that meets the slice, coloured by status, the file's pose marked, the
/// axes in file units. Throws InputError when an axis is not one of the box's.
void WriteCertifySvg(const Certification& certification, const std::string& mechanism, const ReportUnits& units,
                     const std::array<std::string, 2>& axes, std::ostream& out);

}  // namespace ocmb::io
