#pragma once
/// Workspace map reports (schema `ocmb-map`, version 1; README "Workspace
/// maps"): every cell's pose in the file's units and its figures, and the
/// heat map drawn from that tree.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocmb/io/scan_report.hpp"
#include "ocmb/workspace/workspace_map.hpp"

namespace ocmb::io {

/// The map as a key tree: `figure` names what the heat map shows —
/// `fault_tolerance_order`, or `worst_load_utilization` (`worst_rate_utilization`)
/// when the file gives limits and a load (rates). Cells outside the stroke carry
/// `within_stroke: false` and no figures; an order of a cell whose nominal set
/// fails is null.
nlohmann::ordered_json MapReportTree(const WorkspaceMap& map, const std::string& mechanism, const ReportUnits& units);

/// The heat map of the tree's `figure` over the slice, blank cells outside the
/// stroke, the file's pose marked, with title, axis units and legend (SVG).
void WriteMapSvg(const nlohmann::ordered_json& report, std::ostream& out);

}  // namespace ocmb::io
