// `ocmb plot --capacity`: the slices of the available wrench set and of the
// reachable task rates by the plane of two task rows, nominal and faulted, each
// set on one scale (README "Capacity after faults"), with the load the
// mechanism must apply and the required rates marked.
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ocmb/capacity.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/svg.hpp"
#include "svg_builder.hpp"

namespace ocmb::io {

using namespace svg;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kDirections = 360;
constexpr double kWidth = 900, kSize = 330;
constexpr double kPanelTop = 128;      // from the section's top to its panels
constexpr double kSectionHeight = 598;  // one set: titles, two panels, legend

struct Slice {
  std::vector<Vector2d> directions;  // unit, displayed units
  std::vector<double> radius;        // displayed units; +inf: held by the structure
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
  bool empty() const { return largest_finite() == 0 && !unbounded(); }
};

std::vector<Vector2d> Directions() {
  std::vector<Vector2d> d;
  for (int i = 0; i < kDirections; ++i) {
    const double t = 2 * kPi * i / kDirections;
    d.emplace_back(std::cos(t), std::sin(t));
  }
  return d;
}

Slice WrenchSlice(const Mechanism& m, const FaultSet& faults, const Analysis& a, const std::array<int, 2>& c) {
  Slice s;
  s.directions = Directions();
  s.radius = WrenchSliceRadii(m, faults, a.dimensionless, c, s.directions);
  return s;
}

// Rotation rates per second in the file's angle unit: the directions are unit
// there, so a radius along d (rad/s, length unit/s) is the displayed radius.
Slice RateSlice(const Mechanism& m, const FaultSet& faults, const Analysis& a, const std::array<int, 2>& c,
                double rad_per_angle_unit) {
  Slice s;
  s.directions = Directions();
  std::vector<Vector2d> in_rad;
  for (const Vector2d& d : s.directions)
    in_rad.emplace_back(c[0] < 3 ? d.x() * rad_per_angle_unit : d.x(), c[1] < 3 ? d.y() * rad_per_angle_unit : d.y());
  s.radius = RateSliceRadii(m, faults, a.dimensionless, a.task.available, c, in_rad);
  return s;
}

// The slice as a polygon in the panel, radii past the panel cut at its edge.
std::vector<Vector2d> Boundary(const Panel& p, const Slice& s) {
  const double far = 3 * p.range * p.factor;
  std::vector<Vector2d> points;
  for (size_t i = 0; i < s.directions.size(); ++i)
    points.push_back(p.P(std::min(s.radius[i], far) * s.directions[i]));
  return points;
}

// One set's two panels (nominal, with faults) on one scale.
struct Section {
  double top = 0;
  int first_id = 0;  // clip ids first_id, first_id + 1
  std::string title, subtitle, set_class, x_label, y_label;
  const Slice* slices[2] = {nullptr, nullptr};
  std::string summaries[2];
  std::string empty_note[2];  // said in a panel whose slice is the origin alone
  Scale scale;
  std::function<void(const Panel&)> marks;  // drawn in each panel, inside its clip
};

void DrawSection(Svg& svg, const Section& s, const Analysis& nominal, const Analysis& faulted) {
  svg.Text(kWidth / 2, s.top + 26, s.title, 16, "middle", "font-weight=\"bold\"");
  svg.Text(kWidth / 2, s.top + 46, s.subtitle, 12, "middle");
  std::string faults_text;
  for (const std::string& f : faulted.faults) faults_text += (faults_text.empty() ? "" : ", ") + f;
  const double y0 = s.top + kPanelTop;
  for (int i = 0; i < 2; ++i) {
    Panel p;
    p.x0 = 110 + i * (kSize + 110);
    p.y0 = y0;
    p.size = kSize;
    p.range = s.scale.range;
    p.factor = s.scale.factor;
    p.id = s.first_id + i;
    const char* colour = i == 0 ? kNominalColour : kFaultedColour;
    const bool stable = i == 0 ? nominal.stable : faulted.stable;
    svg.Text(p.x0 + kSize / 2, y0 - 40, std::string(i == 0 ? "Nominal" : "With faults") + (stable ? "" : ", unstable"),
             14, "middle", std::string("font-weight=\"bold\" fill=\"") + colour + "\"");
    svg.Text(p.x0 + kSize / 2, y0 - 24, i == 0 ? "no faults" : faults_text, 12, "middle");
    svg.Text(p.x0 + kSize / 2, y0 - 8, s.summaries[i], 12, "middle");
    DrawAxes(svg, p, s.scale.step, s.x_label, s.y_label);
    svg.Raw(ClipOpen(p));
    if (i == 1)
      svg.Poly(Boundary(p, *s.slices[0]), true, "class=\"nominal-outline\" " + Stroke(kNominalColour, 1.6, "7,5"));
    svg.Poly(Boundary(p, *s.slices[i]), true,
             "class=\"" + s.set_class + "\" " + Stroke(colour, 2.2, "", colour) + " fill-opacity=\"0.14\"");
    if (s.marks) s.marks(p);
    svg.Raw("</g>");
    if (s.slices[i]->empty() && !s.empty_note[i].empty())
      svg.Text(p.x0 + kSize / 2, y0 + 22, s.empty_note[i], 12, "middle", std::string("fill=\"") + colour + "\"");
    if (s.slices[i]->unbounded())
      svg.Text(p.x0 + kSize / 2, y0 + kSize + 58, "unbounded where the structure holds it (no actuator force)", 11,
               "middle", std::string("fill=\"") + colour + "\"");
  }
}

// The nominal / with faults / outline legend line of a section; returns the next line's y.
double Legend(Svg& svg, const Section& s) {
  double x = 110, y = s.top + kPanelTop + kSize + 84;
  LegendItem(svg, x, y, kNominalColour, "", "nominal");
  LegendItem(svg, x, y, kFaultedColour, "", "with faults");
  LegendItem(svg, x, y, kNominalColour, "7,5", "nominal outline, for comparison");
  return y + 22;
}

std::string Utilization(const CapacityResult* cap, bool nominal, bool load) {
  if (!cap || !(load ? cap->load : cap->rates)) return "";
  const double t = load ? (nominal ? cap->nominal_load_utilization : cap->load_utilization)
                        : (nominal ? cap->nominal_rate_utilization : cap->rate_utilization);
  if (load) return std::isfinite(t) ? ", load utilization " + Short(t, 3) : ", the load is not held";
  return std::isfinite(t) ? ", rate utilization " + Short(t, 3) : ", the required rates are not reached";
}

std::string RowName(int c) { return kTaskCoordinateNames[c]; }

void WrenchSection(Svg& svg, const Mechanism& m, const FaultSet& faults, const Analysis& nominal,
                   const Analysis& faulted, const std::array<int, 2>& c, double top) {
  const Slice before = WrenchSlice(m, {}, nominal, c), after = WrenchSlice(m, faults, faulted, c);
  // What the mechanism must apply, f = −w (README "Capacity after faults").
  std::optional<Vector2d> load;
  double off_plane = 0;
  if (m.load) {
    const Vector6d f = -LoadWrench(m);
    load = Vector2d(f[c[0]], f[c[1]]);
    for (int i = 0; i < 6; ++i)
      if (i != c[0] && i != c[1]) off_plane = std::max(off_plane, std::abs(f[i]));
  }
  double extent = std::max(before.largest_finite(), after.largest_finite());
  if (load) extent = std::max(extent, load->norm());
  Section s;
  s.top = top;
  s.first_id = 0;
  s.scale = ChooseScale(extent);
  s.title = "Available wrench set: " + m.name;
  s.subtitle = "slice by the plane " + RowName(c[0]) + ", " + RowName(c[1]) +
               " through the origin (other components 0): every f there that some actuator forces within their "
               "limits apply";
  s.set_class = "wrench-set";
  const auto unit = [&](int coordinate) {
    return coordinate < 3 ? m.force_unit + "·" + m.length_unit : m.force_unit;
  };
  s.x_label = RateSymbol(c[0], EllipseKind::kForce) + " (" + RowName(c[0]) + ") [" + s.scale.prefix + unit(c[0]) + "]";
  s.y_label = RateSymbol(c[1], EllipseKind::kForce) + " (" + RowName(c[1]) + ") [" + s.scale.prefix + unit(c[1]) + "]";
  s.slices[0] = &before;
  s.slices[1] = &after;
  const Analysis* cases[2] = {&nominal, &faulted};
  for (int i = 0; i < 2; ++i) {
    const CapacityResult* cap = cases[i]->capacity ? &*cases[i]->capacity : nullptr;
    s.summaries[i] = "DOF " + std::to_string(cases[i]->dof) + Utilization(cap, i == 0, true);
  }
  s.marks = [&](const Panel& p) {
    if (!load) return;
    const Vector2d at = p.P(*load);
    svg.Line(at.x() - 6, at.y() - 6, at.x() + 6, at.y() + 6, "class=\"load\" " + Stroke("#000000", 2.2));
    svg.Line(at.x() - 6, at.y() + 6, at.x() + 6, at.y() - 6, Stroke("#000000", 2.2));
    svg.Text(at.x() + 9, at.y() - 7, "load", 11);
  };
  DrawSection(svg, s, nominal, faulted);
  double y = Legend(svg, s);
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
}

void RateSection(Svg& svg, const Mechanism& m, const FaultSet& faults, const Analysis& nominal,
                 const Analysis& faulted, const std::array<int, 2>& c, const std::string& angle_unit, double top) {
  const double rad_per_unit = angle_unit == "deg" ? kPi / 180 : 1.0;
  const Slice before = RateSlice(m, {}, nominal, c, rad_per_unit), after = RateSlice(m, faults, faulted, c, rad_per_unit);
  // The required ± rates of the two rows (displayed units); the task's other rows at 0 in this slice.
  std::optional<Vector2d> required;
  bool other_rows = false;
  if (m.task_rates.size() > 0) {
    Vector2d r = Vector2d::Zero();
    for (size_t k = 0; k < m.task_required.size(); ++k) {
      const int row = m.task_required[k];
      const double rate = m.task_rates[static_cast<Eigen::Index>(k)] / (row < 3 ? rad_per_unit : 1.0);
      if (row == c[0]) r.x() = rate;
      else if (row == c[1]) r.y() = rate;
      else if (rate > 0) other_rows = true;
    }
    required = r;
  }
  double extent = std::max(before.largest_finite(), after.largest_finite());
  if (required) extent = std::max(extent, required->norm());
  Section s;
  s.top = top;
  s.first_id = 2;
  s.scale = ChooseScale(extent);
  s.title = "Reachable task rates: " + m.name;
  s.subtitle = "slice by the plane " + RowName(c[0]) + ", " + RowName(c[1]) +
               " (the task's other rows 0, coordinates outside the task free): every rate there that actuator rates "
               "within their limits reach";
  s.set_class = "rate-set";
  const auto unit = [&](int coordinate) { return (coordinate < 3 ? angle_unit : m.length_unit) + "/s"; };
  s.x_label = RateSymbol(c[0], EllipseKind::kVelocity) + " (" + RowName(c[0]) + ") [" + s.scale.prefix + unit(c[0]) + "]";
  s.y_label = RateSymbol(c[1], EllipseKind::kVelocity) + " (" + RowName(c[1]) + ") [" + s.scale.prefix + unit(c[1]) + "]";
  s.slices[0] = &before;
  s.slices[1] = &after;
  const Analysis* cases[2] = {&nominal, &faulted};
  for (int i = 0; i < 2; ++i) {
    const CapacityResult* cap = cases[i]->capacity ? &*cases[i]->capacity : nullptr;
    s.summaries[i] = "DOF " + std::to_string(cases[i]->dof) + Utilization(cap, i == 0, false);
    if (!cases[i]->stable) s.empty_note[i] = "no rate is reached: the task motion is not all actuated";
    else if (!cases[i]->task.available) s.empty_note[i] = "no rate is reached: the task is not available";
  }
  s.marks = [&](const Panel& p) {
    if (!required) return;
    const Vector2d r = *required;
    svg.Poly({p.P(Vector2d(r.x(), r.y())), p.P(Vector2d(-r.x(), r.y())), p.P(Vector2d(-r.x(), -r.y())),
              p.P(Vector2d(r.x(), -r.y()))},
             true, "class=\"required-rates\" " + Stroke("#000000", 1.8, "4,3"));
    const Vector2d corner = p.P(r);
    svg.Text(corner.x() + 5, corner.y() - 6, "required", 11);
  };
  DrawSection(svg, s, nominal, faulted);
  double y = Legend(svg, s);
  if (required) {
    svg.Line(110, y - 4, 140, y - 4, Stroke("#000000", 1.8, "4,3"));
    svg.Text(146, y, std::string("the required rates ± task.rates") +
                         (other_rows ? " (the task's other rows at 0 here; the utilization takes them too)" : ""),
             12);
    y += 20;
  }
  svg.Text(110, y,
           "Velocity limits from the file; boundary at 1/t* (the gauge of [ẋ; 0]) in " + std::to_string(kDirections) +
               " directions; utilization: the rate box's worst vertex",
           11);
}

}  // namespace

void WriteCapacitySvg(const Mechanism& mechanism, const FaultSet& faults, const Analysis& nominal,
                      const Analysis& faulted, const std::array<int, 2>& c, const CapacityPlot& what,
                      std::ostream& out) {
  OCMB_DEMAND(what.wrench || what.rates);
  const int sections = (what.wrench ? 1 : 0) + (what.rates ? 1 : 0);
  Svg svg(kWidth, sections * kSectionHeight);
  double top = 0;
  if (what.wrench) {
    WrenchSection(svg, mechanism, faults, nominal, faulted, c, top);
    top += kSectionHeight;
  }
  if (what.rates) RateSection(svg, mechanism, faults, nominal, faulted, c, what.angle_unit, top);
  svg.Write(out);
}

}  // namespace ocmb::io
