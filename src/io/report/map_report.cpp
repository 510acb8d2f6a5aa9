#include "ocmb/io/report/map_report.hpp"

#include <cmath>

#include "ocmb/error.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

ordered_json Figure(double x) { return std::isfinite(x) ? ordered_json(RoundToReported(x)) : ordered_json(nullptr); }

}  // namespace

std::string MapFigure(const WorkspaceMap& map, const std::string& requested) {
  if (requested == "order") return "fault_tolerance_order";
  if (requested == "load") {
    if (!map.load) throw InputError("--figure load needs limits and a load in the file (see the manual, docs/capacity.md)");
    return "worst_load_utilization";
  }
  if (requested == "rate") {
    if (!map.rates) throw InputError("--figure rate needs limits and task rates in the file (see the manual, docs/capacity.md)");
    return "worst_rate_utilization";
  }
  OCMB_DEMAND(requested == "auto");
  for (const MapCell& c : map.cells)
    if (c.within_stroke && c.worst_manipulability_ratio == 0) return "fault_tolerance_order";  // a task lost
  return map.load ? "worst_load_utilization" : map.rates ? "worst_rate_utilization" : "fault_tolerance_order";
}

ordered_json MapReportTree(const WorkspaceMap& map, const std::string& mechanism, const ReportUnits& units,
                           const std::string& figure) {
  const MapOptions& o = map.options;
  const auto to_file = [&](int axis) { return axis < 3 ? ToFileAngle(units) : 1.0; };
  ordered_json r;
  r["format"] = "ocmb-map";
  r["version"] = 1;
  r["mechanism"] = mechanism;
  r["units"] = {{"length", units.length}, {"angle", units.angle}, {"force", units.force}};
  r["axes"] = {kTaskCoordinateNames[o.axes[0]], kTaskCoordinateNames[o.axes[1]]};
  r["span"] = {RoundToReported(o.span[0] * to_file(o.axes[0])), RoundToReported(o.span[1] * to_file(o.axes[1]))};
  r["grid"] = o.grid;
  r["pose"] = PoseTree(map.centre, units);
  r["options"] = ScanOptionsTree(o.scan);
  r["figure"] = MapFigure(map, figure);
  ordered_json cells = ordered_json::array();
  for (const MapCell& c : map.cells) {
    ordered_json cell = {{"row", c.row},
                         {"column", c.column},
                         {"offset", {RoundToReported(c.offset[0] * to_file(o.axes[0])),
                                     RoundToReported(c.offset[1] * to_file(o.axes[1]))}},
                         {"pose", PoseTree(c.pose, units)},
                         {"within_stroke", c.within_stroke}};
    if (c.within_stroke) {
      cell["tolerated"] = c.tolerated();
      cell["fault_tolerance_order"] = c.fault_tolerance_order < 0 ? ordered_json(nullptr) : ordered_json(c.fault_tolerance_order);
      cell["worst_manipulability_ratio"] = Figure(c.worst_manipulability_ratio);
      if (map.load) cell["worst_load_utilization"] = Figure(c.worst_load_utilization);
      if (map.rates) cell["worst_rate_utilization"] = Figure(c.worst_rate_utilization);
    }
    cells.push_back(cell);
  }
  r["cells"] = cells;
  return r;
}

}  // namespace ocmb::io
