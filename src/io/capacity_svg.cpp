// `ocmb plot --capacity`: the slice of the available wrench set by the plane of
// two task rows, nominal and faulted, on one scale (README "Capacity after
// faults"), with the load the mechanism must apply marked.
#include <cmath>
#include <string>
#include <vector>

#include "ocmb/capacity.hpp"
#include "ocmb/io/svg.hpp"
#include "svg_builder.hpp"

namespace ocmb::io {

using namespace svg;

namespace {

constexpr int kDirections = 360;

struct Slice {
  std::vector<Vector2d> directions;
  std::vector<double> radius;  // file units; +inf: held by the structure
  double largest_finite() const {
    double r = 0;
    for (double x : radius)
      if (std::isfinite(x)) r = std::max(r, x);
    return r;
  }
  bool unbounded() const {
    for (double x : radius)
      if (!std::isfinite(x)) return true;
    return false;
  }
};

Slice MakeSlice(const Mechanism& m, const FaultSet& faults, const Analysis& a, const std::array<int, 2>& c) {
  Slice s;
  for (int i = 0; i < kDirections; ++i) {
    const double t = 2 * kPi * i / kDirections;
    s.directions.emplace_back(std::cos(t), std::sin(t));
  }
  s.radius = WrenchSliceRadii(m, faults, a.dimensionless, c, s.directions);
  return s;
}

std::string Unit(const Mechanism& m, int coordinate) {
  return coordinate < 3 ? m.force_unit + "·" + m.length_unit : m.force_unit;
}

// The slice as a polygon in the panel, radii past the panel cut at its edge.
std::vector<Vector2d> Boundary(const Panel& p, const Slice& s) {
  const double far = 3 * p.range * p.factor;
  std::vector<Vector2d> points;
  for (size_t i = 0; i < s.directions.size(); ++i)
    points.push_back(p.P(std::min(s.radius[i], far) * s.directions[i]));
  return points;
}

}  // namespace

void WriteCapacitySvg(const Mechanism& mechanism, const FaultSet& faults, const Analysis& nominal,
                      const Analysis& faulted, const std::array<int, 2>& c, std::ostream& out) {
  const Slice before = MakeSlice(mechanism, {}, nominal, c), after = MakeSlice(mechanism, faults, faulted, c);
  // What the mechanism must apply, f = −w (README "Capacity after faults").
  std::optional<Vector2d> load;
  double off_plane = 0;
  if (mechanism.load) {
    const Vector6d f = -LoadWrench(mechanism);
    load = Vector2d(f[c[0]], f[c[1]]);
    for (int i = 0; i < 6; ++i)
      if (i != c[0] && i != c[1]) off_plane = std::max(off_plane, std::abs(f[i]));
  }
  double extent = std::max(before.largest_finite(), after.largest_finite());
  if (load) extent = std::max(extent, load->norm());
  const Scale scale = ChooseScale(extent);
  constexpr double kWidth = 900, kSize = 330, kTop = 128;
  Svg svg(kWidth, kTop + kSize + 140);
  svg.Text(kWidth / 2, 26, "Available wrench set: " + mechanism.name, 16, "middle", "font-weight=\"bold\"");
  svg.Text(kWidth / 2, 46,
           "slice by the plane " + std::string(kTaskCoordinateNames[c[0]]) + ", " + kTaskCoordinateNames[c[1]] +
               " through the origin (other components 0): every f there that some actuator forces within their limits apply",
           12, "middle");
  const auto x_label = RateSymbol(c[0], EllipseKind::kForce) + " (" + kTaskCoordinateNames[c[0]] + ") [" +
                       scale.prefix + Unit(mechanism, c[0]) + "]";
  const auto y_label = RateSymbol(c[1], EllipseKind::kForce) + " (" + kTaskCoordinateNames[c[1]] + ") [" +
                       scale.prefix + Unit(mechanism, c[1]) + "]";
  const Analysis* cases[2] = {&nominal, &faulted};
  const Slice* slices[2] = {&before, &after};
  std::string faults_text;
  for (const std::string& f : faulted.faults) faults_text += (faults_text.empty() ? "" : ", ") + f;
  for (int i = 0; i < 2; ++i) {
    Panel p;
    p.x0 = 110 + i * (kSize + 110);
    p.y0 = kTop;
    p.size = kSize;
    p.range = scale.range;
    p.factor = scale.factor;
    p.id = i;
    const char* colour = i == 0 ? kNominalColour : kFaultedColour;
    svg.Text(p.x0 + kSize / 2, kTop - 40, i == 0 ? "Nominal" : "With faults", 14, "middle",
             std::string("font-weight=\"bold\" fill=\"") + colour + "\"");
    svg.Text(p.x0 + kSize / 2, kTop - 24, i == 0 ? "no faults" : faults_text, 12, "middle");
    const CapacityResult* cap = cases[i]->capacity ? &*cases[i]->capacity : nullptr;
    std::string summary = "DOF " + std::to_string(cases[i]->dof);
    if (cap) {
      const double t = i == 0 ? cap->nominal_load_utilization : cap->load_utilization;
      summary += std::isfinite(t) ? ", load utilization " + Short(t, 3) : ", the load is not held";
    }
    svg.Text(p.x0 + kSize / 2, kTop - 8, summary, 12, "middle");
    DrawAxes(svg, p, scale.step, x_label, y_label);
    svg.Raw(ClipOpen(p));
    if (i == 1)
      svg.Poly(Boundary(p, before), true, "class=\"nominal-outline\" " + Stroke(kNominalColour, 1.6, "7,5"));
    svg.Poly(Boundary(p, *slices[i]), true,
             std::string("class=\"wrench-set\" ") + Stroke(colour, 2.2, "", colour) + " fill-opacity=\"0.14\"");
    if (load) {
      const Vector2d at = p.P(*load);
      svg.Line(at.x() - 6, at.y() - 6, at.x() + 6, at.y() + 6, "class=\"load\" " + Stroke("#000000", 2.2));
      svg.Line(at.x() - 6, at.y() + 6, at.x() + 6, at.y() - 6, Stroke("#000000", 2.2));
      svg.Text(at.x() + 9, at.y() - 7, "load", 11);
    }
    svg.Raw("</g>");
    if (slices[i]->unbounded())
      svg.Text(p.x0 + kSize / 2, kTop + kSize + 58, "unbounded where the structure holds it (no actuator force)", 11,
               "middle", std::string("fill=\"") + colour + "\"");
  }
  double x = 110, y = kTop + kSize + 84;
  LegendItem(svg, x, y, kNominalColour, "", "nominal");
  LegendItem(svg, x, y, kFaultedColour, "", "with faults");
  LegendItem(svg, x, y, kNominalColour, "7,5", "nominal outline, for comparison");
  y += 22;
  if (load) {
    svg.Line(118, y - 10, 130, y + 2, Stroke("#000000", 2.2));
    svg.Line(118, y + 2, 130, y - 10, Stroke("#000000", 2.2));
    svg.Text(146, y, std::string("the load the mechanism must apply, f = −w, without its disturbance box") +
                         (off_plane > 0 ? " (projected: it has components outside this plane)" : ""), 12);
    y += 20;
  }
  svg.Text(110, y,
           "Force limits from the file; boundary at 1/t* (the gauge, eq. 17–19) in " + std::to_string(kDirections) +
               " directions; utilization: the load box's worst vertex",
           11);
  svg.Write(out);
}

}  // namespace ocmb::io
