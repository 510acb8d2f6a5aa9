#pragma once
/// `ocmb map` (docs/map.md): the heat map of a workspace slice.
#include <ostream>
#include <string>

#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/workspace/workspace_map.hpp"

namespace ocmb::io {

/// The heat map of MapFigure(map, `figure`) over the slice, blank cells outside
/// the stroke, the file's pose marked, with title, axis units (the file's) and
/// legend (SVG). InputError for a figure the file cannot give (MapFigure).
void WriteMapSvg(const WorkspaceMap& map, const std::string& mechanism, const ReportUnits& units,
                 const std::string& figure, std::ostream& out);

}  // namespace ocmb::io
