// `ocmb certify --plot`: a 2-D slice of the certified boxes (
// docs/certify.md): every box that meets the slice by status, the file's pose
// ringed, the axes in the file's units (the report's conversions).
#include <algorithm>
#include <cmath>

#include "io/pictures/svg_builder.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/certify_svg.hpp"
#include "ocmb/io/report/certify_report.hpp"

namespace ocmb::io {

using namespace svg;
using nlohmann::ordered_json;

namespace {

constexpr const char* kCertified = "#1a9850";
constexpr const char* kFailing = "#d73027";
constexpr const char* kUndecided = "#bdbdbd";

const char* Colour(BoxStatus status) {
  return status == BoxStatus::kCertified ? kCertified : status == BoxStatus::kFailing ? kFailing : kUndecided;
}

}  // namespace

void WriteCertifySvg(const Certification& c, const std::string& mechanism, const ReportUnits& units,
                     const std::array<std::string, 2>& axes, std::ostream& out) {
  const PoseBox& box = c.options.box;
  const ordered_json whole = CertifyBoundsTree(box, box, units);
  for (const std::string& a : axes)
    if (!whole.contains(a))
      throw InputError("--axes " + a + ": not an axis of the box; the box names " + whole.dump() +
                       ", so give two of those, e.g. --axes " + whole.items().begin().key() + ",…");
  const std::string ax = axes[0], ay = axes[1];
  const double cx = PoseCoordinate(c.centre, TaskCoordinateIndex(ax), units);
  const double cy = PoseCoordinate(c.centre, TaskCoordinateIndex(ay), units);
  const double x0 = whole[ax][0], x1 = whole[ax][1], y0 = whole[ay][0], y1 = whole[ay][1];
  constexpr double kWidth = 900, kX0 = 96, kY0 = 96, kSize = 480;
  Svg svg(kWidth, kY0 + kSize + 70);
  const int K = c.options.scan.max_faults;
  svg.Text(kWidth / 2, 26, "Certified workspace, ≤ " + std::to_string(K) + " faults: an " + ax + "–" + ay + " slice",
           16, "middle", "font-weight=\"bold\"");
  std::string others;
  for (const auto& [axis, range] : whole.items())
    if (axis != ax && axis != ay) others += (others.empty() ? "" : ", ") + axis;
  svg.Text(kWidth / 2, 47,
           mechanism + (others.empty() ? std::string("")
                                                                : ": boxes that meet " + others + " at the file's pose"),
           12, "middle");
  svg.Text(kWidth / 2, 65, "kinds " + KindsTree(c.options.scan).dump() + ", universe of " +
                               std::to_string(c.universe.size()) + " faults",
           12, "middle");
  const auto X = [&](double offset) { return kX0 + (offset - x0) / (x1 - x0) * kSize; };
  const auto Y = [&](double offset) { return kY0 + kSize - (offset - y0) / (y1 - y0) * kSize; };
  svg.Rect(kX0, kY0, kSize, kSize, "fill=\"#ffffff\" stroke=\"none\"");
  int shown = 0;
  for (const CertifiedBox& b : c.boxes) {
    const ordered_json bounds = CertifyBoundsTree(b.bounds, box, units);
    bool meets = true;  // the slice: every other named axis at offset 0
    for (const auto& [axis, range] : bounds.items())
      if (axis != ax && axis != ay) meets = meets && range[0].get<double>() <= 0 && range[1].get<double>() >= 0;
    if (!meets) continue;
    ++shown;
    const double bx0 = X(bounds[ax][0].get<double>()), bx1 = X(bounds[ax][1].get<double>());
    const double by0 = Y(bounds[ay][1].get<double>()), by1 = Y(bounds[ay][0].get<double>());
    svg.Rect(bx0, by0, bx1 - bx0, by1 - by0,
             "class=\"box " + ToString(b.status) + "\" fill=\"" + Colour(b.status) +
                 "\" stroke=\"#ffffff\" stroke-width=\"0.5\"");
  }
  svg.Rect(kX0, kY0, kSize, kSize, Stroke("#333333", 1));
  if (x0 <= 0 && 0 <= x1 && y0 <= 0 && 0 <= y1) {
    svg.Circle(X(0), Y(0), 6, "class=\"pose\" " + Stroke("#000000", 2.2));
    svg.Circle(X(0), Y(0), 8, Stroke("#ffffff", 1.2));
  }
  DrawSliceAxes(svg, kX0, kY0, kSize, {cx + x0, cy + y0}, {cx + x1, cy + y1}, {x1 - x0, y1 - y0},
                [&](double v) { return X(v - cx); }, [&](double v) { return Y(v - cy); }, PoseAxisLabel(ax, units),
                PoseAxisLabel(ay, units));
  // Legend.
  const double lx = kX0 + kSize + 28;
  double ly = kY0 + 10;
  svg.Text(lx, ly, "status of each box", 13, "start", "font-weight=\"bold\"");
  ly += 22;
  SwatchLegend legend{svg, lx, ly};
  legend.Swatch(kCertified, "certified, proven (" + Short(100 * RoundedToReported(c.certified), 4) + " %)");
  legend.Swatch(kFailing, "failing, a witness (" + Short(100 * RoundedToReported(c.failing), 4) + " %)");
  legend.Swatch(kUndecided, "undecided (" + Short(100 * RoundedToReported(c.undecided), 4) + " %)");
  ly = legend.y;
  ly += 6;
  svg.Circle(lx + 9, ly - 5, 6, Stroke("#000000", 2.2));
  svg.Text(lx + 26, ly, "the file's pose", 12);
  ly += 30;
  svg.Text(lx, ly, std::to_string(shown) + " of " + std::to_string(c.boxes.size()) + " boxes meet the slice", 12);
  ly += 18;
  svg.Text(lx, ly, "fractions are of the whole " + std::to_string(whole.size()) + "-D box", 12);
  svg.Write(out);
}

}  // namespace ocmb::io
