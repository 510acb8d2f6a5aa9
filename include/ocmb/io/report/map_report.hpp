#pragma once
/// Workspace map reports (schema `ocmb-map`, version 1;
/// docs/map.md): every cell's pose in the file's units and its figures.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/workspace/workspace_map.hpp"

namespace ocmb::io {

/// What the heat map shows (`ocmb map --figure`): "order" (fault_tolerance_order),
/// "load" (worst_load_utilization), "rate" (worst_rate_utilization), or "auto":
/// the order when some cell loses its task (a worst manipulability ratio of 0),
/// else the load's, else the rates' utilization when the file gives them, else
/// the order. Returns the key; InputError for a figure the file cannot give.
std::string MapFigure(const WorkspaceMap& map, const std::string& requested);

/// The map as a key tree: `figure` (MapFigure of `figure`) names what the heat
/// map shows. Each scanned cell has `tolerated` (the nominal set and every set of
/// ≤ K faults tolerated: a picture shows a cell that is not as failing, whatever
/// its figure). Cells outside the stroke carry `within_stroke: false` and no
/// figures; an order of a cell whose nominal set fails is null.
nlohmann::ordered_json MapReportTree(const WorkspaceMap& map, const std::string& mechanism, const ReportUnits& units,
                                     const std::string& figure = "auto");

}  // namespace ocmb::io
