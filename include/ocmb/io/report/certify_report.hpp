#pragma once
/// Certified-workspace reports (schema `ocmb-certify`, version 1;
/// docs/certify.md): the box, every sub-box with its status, the
/// witnesses, the volume fractions; the text summary is written from that tree.
#include <array>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/workspace/certify.hpp"

namespace ocmb::io {

/// The key tree: offsets in the file's units (angles in its angle unit), the
/// named axes only; poses absolute, as `PoseTree` writes them.
/// A box's bounds as offsets in the file's units, keyed by the named axes of `whole`
/// (those of nonzero width): {"x": [lo, hi], …}.
nlohmann::ordered_json CertifyBoundsTree(const PoseBox& box, const PoseBox& whole, const ReportUnits& units);

nlohmann::ordered_json CertifyReportTree(const Certification& certification, const std::string& mechanism,
                                         const ReportUnits& units);

/// The summary: fractions, witnesses (the first few), undecided causes, time.
void WriteCertifyText(const nlohmann::ordered_json& report, std::ostream& out);

}  // namespace ocmb::io
