// `ocmb map`: the heat map of a workspace slice (docs/map.md): one square
// per pose, blank outside the stroke, the file's pose ringed, the figure's
// colours explained in the legend; offsets and values as the report gives them.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "io/pictures/svg_builder.hpp"
#include "ocmb/io/pictures/map_svg.hpp"
#include "ocmb/io/report/map_report.hpp"

namespace ocmb::io {

using namespace svg;

namespace {

struct Rgb {
  double r, g, b;
};
std::string Hex(const Rgb& c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(std::lround(c.r)),
                static_cast<int>(std::lround(c.g)), static_cast<int>(std::lround(c.b)));
  return buffer;
}
Rgb Mix(const Rgb& a, const Rgb& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

constexpr const char* kNominalFails = "#4d4d4d";
constexpr const char* kNotHeld = "#7f0f1e";

// Order 0 (no single fault tolerated) warm; 1 … K blues from light to dark.
std::string OrderColour(int order, int K) {
  if (K == 0 && order == 0) return Hex({8, 48, 107});  // the nominal set, tolerated
  if (order <= 0) return "#f4a582";
  const double t = K <= 1 ? 1.0 : (order - 1) / static_cast<double>(K - 1);
  return Hex(Mix({171, 208, 230}, {8, 48, 107}, t));
}

// Utilization 0 green, 0.5 yellow, 1 red; past 1 (not held) dark red.
std::string UtilizationColour(double t) {
  const Rgb green{26, 152, 80}, yellow{254, 224, 139}, red{215, 48, 39};
  t = std::clamp(t, 0.0, 1.0);
  return Hex(t < 0.5 ? Mix(green, yellow, 2 * t) : Mix(yellow, red, 2 * t - 1));
}

std::string FigureTitle(const std::string& figure, int K) {
  const std::string after = K == 0 ? "without faults" : K == 1 ? "after any single fault"
                                                               : "after any ≤ " + std::to_string(K) + " faults";
  if (figure == "worst_load_utilization") return "Worst load utilization " + after;
  if (figure == "worst_rate_utilization") return "Worst rate utilization " + after;
  return "Fault-tolerance order";
}

// A figure as the report writes it: rounded to the reported digits; NaN for null (unbounded).
double Reported(double x) { return std::isfinite(x) ? RoundedToReported(x) : std::nan(""); }

// A scanned cell's colour: its order, or its figure after the verdict.
std::string CellColour(const MapCell& c, const std::string& figure, int K, double value) {
  if (figure == "fault_tolerance_order") return c.fault_tolerance_order < 0 ? kNominalFails : OrderColour(c.fault_tolerance_order, K);
  if (!c.tolerated() || !(value <= 1)) return kNotHeld;  // the verdict first, whatever the figure
  return UtilizationColour(value);
}

// The legend: the colours, the stroke's blank cells, the pose's ring, what was scanned.
void DrawMapLegend(Svg& svg, double x, double y, const WorkspaceMap& map, const std::string& figure, int K,
                   const std::function<double(const MapCell&)>& value, const std::string& slice) {
  svg.Text(x, y, figure == "fault_tolerance_order" ? "order" : "utilization (1 = at a limit)", 13, "start",
           "font-weight=\"bold\"");
  SwatchLegend legend{svg, x, y + 22};
  if (figure == "fault_tolerance_order") {
    for (int k = 0; k <= K; ++k) {
      const std::string what = K == 0   ? "0: the nominal mechanism tolerated (no faults scanned)"
                               : k == 0 ? "0: some single fault fails"
                               : k == K ? std::to_string(k) + ": every set scanned (≤ K) tolerated"
                               : k == 1 ? std::string("1: every single fault tolerated")
                                        : std::to_string(k) + ": every set of ≤ " + std::to_string(k) + " faults tolerated";
      legend.Swatch(OrderColour(k, K), what);
    }
    legend.Swatch(kNominalFails, "not tolerated even without faults");
  } else {
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) legend.Swatch(UtilizationColour(t), Short(t));
    legend.Swatch(kNotHeld, "not tolerated: > 1, unbounded, or a set of ≤ K faults fails");
  }
  legend.Swatch("#ffffff", "outside a strut's stroke (not scanned)", "#bbbbbb");
  double ly = legend.y + 6;
  svg.Circle(x + 9, ly - 5, 6, Stroke("#000000", 2.2));
  svg.Text(x + 26, ly, "the file's pose", 12);
  ly += 30;
  int scanned = 0;
  for (const MapCell& c : map.cells) scanned += c.within_stroke;
  svg.Text(x, ly, std::to_string(scanned) + " of " + std::to_string(map.cells.size()) + " poses within the stroke", 12);
  if (figure != "fault_tolerance_order") {
    double lo = 1e300, hi = -1e300;
    for (const MapCell& c : map.cells)
      if (c.within_stroke && std::isfinite(value(c))) {
        lo = std::min(lo, value(c));
        hi = std::max(hi, value(c));
      }
    if (lo <= hi) {
      ly += 18;
      svg.Text(x, ly, "bounded values " + Short(lo, 3) + " to " + Short(hi, 3), 12);
    }
  }
  svg.Text(x, ly + 18, slice, 12);
}

}  // namespace

void WriteMapSvg(const WorkspaceMap& map, const std::string& mechanism, const ReportUnits& units,
                 const std::string& requested, std::ostream& out) {
  const MapOptions& o = map.options;
  const std::string figure = MapFigure(map, requested);
  const int n = o.grid, K = o.scan.max_faults;
  const std::string ax = kTaskCoordinateNames[static_cast<size_t>(o.axes[0])];
  const std::string ay = kTaskCoordinateNames[static_cast<size_t>(o.axes[1])];
  const double span_x = RoundedToReported(o.span[0] * ToFile(o.axes[0], units));
  const double span_y = RoundedToReported(o.span[1] * ToFile(o.axes[1], units));
  const double cx = PoseCoordinate(map.centre, o.axes[0], units), cy = PoseCoordinate(map.centre, o.axes[1], units);
  // The cell's figure, NaN when unbounded.
  const std::function<double(const MapCell&)> value = [&](const MapCell& c) {
    return Reported(figure == "worst_load_utilization" ? c.worst_load_utilization : c.worst_rate_utilization);
  };
  constexpr double kWidth = 900, kX0 = 96, kY0 = 96, kSize = 480;
  Svg svg(kWidth, kY0 + kSize + 70);
  svg.Text(kWidth / 2, 26, FigureTitle(figure, K) + " over an " + ax + "–" + ay + " slice", 16, "middle",
           "font-weight=\"bold\"");
  svg.Text(kWidth / 2, 47, mechanism + ": " + std::to_string(n) + "×" + std::to_string(n) +
                               " poses around the file's pose",
           12, "middle");
  svg.Text(kWidth / 2, 65, DescribeScan(o.scan), 12, "middle");

  // Cell (column, row) covers [offset ± half a step]; rows go up the page.
  const double step_x = 2 * span_x / (n - 1), step_y = 2 * span_y / (n - 1);
  const double lo_x = cx - span_x - step_x / 2, lo_y = cy - span_y - step_y / 2;
  const double w_x = 2 * span_x + step_x, w_y = 2 * span_y + step_y;
  const auto X = [&](double v) { return kX0 + (v - lo_x) / w_x * kSize; };
  const auto Y = [&](double v) { return kY0 + kSize - (v - lo_y) / w_y * kSize; };
  const double cell = kSize / n;
  svg.Rect(kX0, kY0, kSize, kSize, "fill=\"#ffffff\" stroke=\"none\"");
  for (const MapCell& c : map.cells) {
    const double offset_x = RoundedToReported(c.offset[0] * ToFile(o.axes[0], units));
    const double offset_y = RoundedToReported(c.offset[1] * ToFile(o.axes[1], units));
    const double x = X(cx + offset_x) - cell / 2, y = Y(cy + offset_y) - cell / 2;
    const std::string where = " data-row=\"" + std::to_string(c.row) + "\" data-column=\"" + std::to_string(c.column) + "\"";
    if (!c.within_stroke) {
      svg.Rect(x, y, cell, cell, "class=\"cell blank\"" + where + " fill=\"#ffffff\" stroke=\"#e4e4e4\" stroke-width=\"0.6\"");
      continue;
    }
    svg.Rect(x, y, cell, cell, "class=\"cell\"" + where + " fill=\"" + CellColour(c, figure, K, value(c)) +
                                   "\" stroke=\"#ffffff\" stroke-width=\"0.4\"");
  }
  svg.Rect(kX0, kY0, kSize, kSize, Stroke("#333333", 1));
  // The file's pose.
  svg.Circle(X(cx), Y(cy), std::max(5.0, cell * 0.45), "class=\"pose\" " + Stroke("#000000", 2.2));
  svg.Circle(X(cx), Y(cy), std::max(5.0, cell * 0.45) + 2, Stroke("#ffffff", 1.2));
  DrawSliceAxes(svg, kX0, kY0, kSize, {cx - span_x, cy - span_y}, {cx + span_x, cy + span_y}, {2 * span_x, 2 * span_y},
                X, Y, PoseAxisLabel(ax, units), PoseAxisLabel(ay, units));
  const std::string unit_x = o.axes[0] < 3 ? units.angle : units.length;
  const std::string unit_y = o.axes[1] < 3 ? units.angle : units.length;
  DrawMapLegend(svg, kX0 + kSize + 28, kY0 + 10, map, figure, K, value,
                "slice: " + ax + " ± " + Short(span_x) + " " + unit_x + ", " + ay + " ± " + Short(span_y) + " " + unit_y);
  svg.Write(out);
}

}  // namespace ocmb::io
