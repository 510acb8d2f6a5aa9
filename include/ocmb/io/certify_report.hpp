#pragma once
/// Certified-workspace reports (schema `ocmb-certify`, version 1;
/// docs/certify.md): the box, every sub-box with its status, the
/// witnesses, the volume fractions; the text summary and the 2-D slice
/// picture are drawn from that tree.
#include <array>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocmb/io/scan_report.hpp"
#include "ocmb/workspace/certify.hpp"

namespace ocmb::io {

/// The key tree: offsets in the file's units (angles in its angle unit), the
/// named axes only; poses absolute, as `PoseTree` writes them.
nlohmann::ordered_json CertifyReportTree(const Certification& certification, const std::string& mechanism,
                                         const ReportUnits& units);

/// The summary: fractions, witnesses (the first few), undecided causes, time.
void WriteCertifyText(const nlohmann::ordered_json& report, std::ostream& out);

/// A 2-D slice through the box along `axes` (two of its named axes, or any
/// two when the box names fewer) at the file's pose on the other axes: every
/// box that meets the slice, coloured by status, the file's pose marked, the
/// axes in file units. Throws InputError when an axis is not one of the box's.
void WriteCertifySvg(const nlohmann::ordered_json& report, const std::array<std::string, 2>& axes,
                     std::ostream& out);

}  // namespace ocmb::io
