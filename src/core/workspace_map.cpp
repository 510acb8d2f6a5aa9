#include "ocmb/workspace_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ocmb/analysis.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

namespace {

// The pose moved by `offset` along `axis` (a translation, or a change of roll, pitch or yaw).
void Move(Pose& pose, int axis, double offset) {
  if (axis >= 3) pose.p_BP_B[axis - 3] += offset;
  else pose.rpy[axis] += offset;
}

}  // namespace

double DefaultMapSpan(const HexapodSpec& spec, const Pose& pose, int axis) {
  const double stroke = LargestStroke(spec);
  if (!(stroke > 0))
    throw InputError("map needs --span or a strut stroke to choose it: add 'stroke' to the hexapod or give --span");
  // The smallest offset along `axis` alone, either way, that takes a strut out of its stroke.
  const auto inside = [&](double s) {
    Pose plus = pose, minus = pose;
    Move(plus, axis, s);
    Move(minus, axis, -s);
    return WithinStrokes(spec, plus) && WithinStrokes(spec, minus);
  };
  const double guess = axis >= 3 ? stroke : stroke / std::max(PayloadRadius(spec), 1e-12);
  double lo = 0, hi = guess;
  for (int i = 0; i < 40 && inside(hi); ++i) {
    lo = hi;
    hi *= 2;
  }
  if (inside(hi)) return 1.5 * guess;  // no strut length changes along this axis
  for (int i = 0; i < 50; ++i) (inside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return 1.25 * hi;
}

namespace {

void Check(const MapOptions& o) {
  for (int a : o.axes)
    if (a < 0 || a > 5) throw InputError("--axes: a slice axis must be one of rx, ry, rz, x, y, z");
  if (o.axes[0] == o.axes[1])
    throw InputError(std::string("--axes: the two axes must differ, not ") + kTaskCoordinateNames[o.axes[0]] + " twice");
  if (o.grid < 2 || o.grid > 401)
    throw InputError("--grid " + std::to_string(o.grid) + ": give 2 to 401 poses per axis, e.g. --grid 21");
  for (double d : o.span)
    if (!(d > 0) || !std::isfinite(d))
      throw InputError("--span must be positive (a half-width around the file's pose), e.g. --span 0.03");
}

double Largest(double now, double value) { return std::isnan(value) ? now : std::max(now, value); }

}  // namespace

WorkspaceMap MapWorkspace(const Mechanism& mechanism, const HexapodSpec& spec, const Pose& pose,
                          const MapOptions& options, const std::function<void(int, int)>& progress) {
  Check(options);
  WorkspaceMap map;
  map.options = options;
  map.centre = pose;
  const int n = options.grid, cells = n * n;
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      MapCell cell;
      cell.row = row;
      cell.column = column;
      const int index[2] = {column, row};
      cell.pose = pose;
      for (int k = 0; k < 2; ++k) {
        cell.offset[k] = options.span[k] * (2.0 * index[k] / (n - 1) - 1);
        Move(cell.pose, options.axes[k], cell.offset[k]);
      }
      const Mechanism at = RebuildHexapod(mechanism, spec, cell.pose);
      const Analysis nominal = Analyze(at, {}, options.scan.analysis);
      cell.within_stroke = !nominal.hexapod || nominal.hexapod->within_stroke;
      if (cell.within_stroke) {
        const ScanSummary s = Scan(at, options.scan);
        map.load = s.load;
        map.rates = s.rates;
        cell.fault_tolerance_order = s.fault_tolerance_order;
        cell.worst_load_utilization = s.nominal_load_utilization;
        cell.worst_rate_utilization = s.nominal_rate_utilization;
        for (const SizeSummary& z : s.by_size) {
          cell.worst_manipulability_ratio = std::min(cell.worst_manipulability_ratio, z.worst_manipulability_ratio);
          if (z.worst_load.found()) cell.worst_load_utilization = Largest(cell.worst_load_utilization, z.worst_load.value);
          if (z.worst_rate.found()) cell.worst_rate_utilization = Largest(cell.worst_rate_utilization, z.worst_rate.value);
        }
      }
      map.cells.push_back(cell);
      if (progress) progress(static_cast<int>(map.cells.size()), cells);
    }
  }
  if (!map.load && !map.rates) {  // no cell scanned: the file still says what it asks for
    map.load = mechanism.load.has_value();
    map.rates = mechanism.task_rates.size() > 0;
  }
  return map;
}

}  // namespace ocmb
