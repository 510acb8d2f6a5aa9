// `ocmb plot --capacity`: the slices of the available wrench set and of the
// reachable task rates by the plane of two task rows, nominal and faulted, each
// set on one scale (one per axis when the rows' units differ;
// docs/capacity.md), with the load the
// mechanism must apply and the required rates marked.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/pictures/svg_builder.hpp"
#include "ocmb/capacity/capacity.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/capacity_svg.hpp"

namespace ocmb::io {

using namespace svg;

namespace {

constexpr int kDirections = 360;
constexpr double kWidth = 900, kSize = 330;
constexpr double kPanelTop = 128;      // from the section's top to its panels
constexpr double kSectionGap = 14;      // below a section's last line

// The radii of one state's slice along directions in data units (WrenchSliceRadii, RateSliceRadii).
using RadiiOf = std::function<std::vector<double>(const std::vector<Vector2d>&)>;

struct Slice {
  std::vector<Vector2d> directions;  // data units; not unit when the axes are scaled apart
  std::vector<double> radius;        // the boundary at radius · direction; +inf: held by the structure
  double largest_finite() const {
    double r = 0;
    for (size_t i = 0; i < radius.size(); ++i)
      if (std::isfinite(radius[i])) r = std::max(r, radius[i] * directions[i].norm());
    return r;
  }
  Vector2d extent() const {  // the largest |x| and |y| of the finite boundary
    Vector2d e = Vector2d::Zero();
    for (size_t i = 0; i < radius.size(); ++i)
      if (std::isfinite(radius[i])) e = e.cwiseMax((radius[i] * directions[i]).cwiseAbs());
    return e;
  }
  bool unbounded() const {
    for (double x : radius)
      if (!std::isfinite(x)) return true;
    return false;
  }
  bool empty() const { return largest_finite() == 0 && !unbounded(); }
};

// kDirections directions evenly spaced on a page whose axes span x_span and y_span data units.
std::vector<Vector2d> Directions(double x_span = 1, double y_span = 1) {
  std::vector<Vector2d> d;
  for (int i = 0; i < kDirections; ++i) {
    const double t = 2 * kPi * i / kDirections;
    d.push_back(Vector2d(std::cos(t) * x_span, std::sin(t) * y_span).normalized());
  }
  return d;
}

Slice Sample(const RadiiOf& radii, const std::vector<Vector2d>& directions) {
  Slice s;
  s.directions = directions;
  s.radius = radii(directions);
  return s;
}

// The slice as a polygon in the panel, radii past the panel cut at its edge.
std::vector<Vector2d> Boundary(const Panel& p, const Slice& s) {
  const double far_x = 3 * p.range * p.factor, far_y = 3 * p.YRange() * p.YFactor();
  std::vector<Vector2d> points;
  for (size_t i = 0; i < s.directions.size(); ++i) {
    const Vector2d& d = s.directions[i];
    double r = s.radius[i];
    if (std::abs(d.x()) > 0) r = std::min(r, far_x / std::abs(d.x()));
    if (std::abs(d.y()) > 0) r = std::min(r, far_y / std::abs(d.y()));
    points.push_back(p.P(r * d));
  }
  return points;
}

// One set's two panels (nominal, with faults) on one scale (per axis when the rows' units differ).
struct Section {
  double top = 0;
  int first_id = 0;  // clip ids first_id, first_id + 1
  std::string title, subtitle, set_class;
  std::string x_name, y_name, x_unit, y_unit;  // an axis label: name [scale prefix + unit]
  Slice slices[2];  // nominal, with faults
  std::string summaries[2];
  std::string empty_note[2];  // said in a panel whose slice is the origin alone
  Scale x_scale[2], y_scale[2];  // per panel: equal unless own_scales
  bool shared_scale = true;  // one scale for both axes
  bool own_scales = false;   // each panel its own scale: one set is far larger than the other
  double extent_ratio = 1;   // faulted over nominal extent, when own_scales
  std::function<void(const Panel&)> marks;  // drawn in each panel, inside its clip
};

// ChooseScale for one axis of its own, its tick labels kept to four characters
// (×10³ from 1000 on) so that they do not run into each other.
Scale AxisScale(double extent) {
  Scale s = ChooseScale(extent);
  if (s.factor == 1 && extent >= 1000) {
    s = ChooseScale(extent / 1000);
    s.factor = 1000;
    s.prefix = "×10³ ";
  }
  return s;
}

// The slices of a section and their scales: one for both axes when the rows
// share a unit (the set's true shape), else one per axis, the directions then
// resampled evenly on the page. `marks`: points the panels must show too.
// Past this ratio of the two sets' finite extents the smaller would be a dot on a
// shared scale: each panel then gets its own, and the legend says so.
constexpr double kOwnScales = 20;

void Fit(Section& s, bool same_unit, const RadiiOf& nominal, const RadiiOf& faulted,
         const std::vector<Vector2d>& marks) {
  const RadiiOf* radii[2] = {&nominal, &faulted};
  for (int i = 0; i < 2; ++i) s.slices[i] = Sample(*radii[i], Directions());
  s.shared_scale = same_unit;
  const double e0 = s.slices[0].largest_finite(), e1 = s.slices[1].largest_finite();
  s.own_scales = e0 > 0 && e1 > 0 && std::max(e0 / e1, e1 / e0) > kOwnScales;
  s.extent_ratio = e0 > 0 ? e1 / e0 : 1;
  for (int i = 0; i < 2; ++i) {
    // The slices this panel's scale must show: its own, or both.
    const int from = s.own_scales ? i : 0, to = s.own_scales ? i : 1;
    if (same_unit) {
      double extent = 0;
      for (int j = from; j <= to; ++j) extent = std::max(extent, s.slices[j].largest_finite());
      for (const Vector2d& m : marks) extent = std::max(extent, m.norm());
      s.x_scale[i] = s.y_scale[i] = ChooseScale(extent);
      continue;
    }
    Vector2d extent = Vector2d::Zero();
    for (int j = from; j <= to; ++j) extent = extent.cwiseMax(s.slices[j].extent());
    for (const Vector2d& m : marks) extent = extent.cwiseMax(m.cwiseAbs());
    s.x_scale[i] = AxisScale(extent.x());
    s.y_scale[i] = AxisScale(extent.y());
  }
  if (same_unit) return;
  // Directions resampled evenly on each panel's page (both panels' when they share one).
  for (int i = 0; i < 2; ++i)
    s.slices[i] = Sample(*radii[i], Directions(s.x_scale[i].range * s.x_scale[i].factor,
                                               s.y_scale[i].range * s.y_scale[i].factor));
}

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
    p.range = s.x_scale[i].range;
    p.factor = s.x_scale[i].factor;
    if (!s.shared_scale) {
      p.y_range = s.y_scale[i].range;
      p.y_factor = s.y_scale[i].factor;
    }
    p.id = s.first_id + i;
    if (i == 1 && faulted.faults.empty()) {  // the same set twice would say nothing
      svg.Text(p.x0 + kSize / 2, y0 + kSize / 2, "No faults given: --fail F draws the set after them here", 13,
               "middle", std::string("fill=\"") + kFaultedColour + "\"");
      continue;
    }
    const char* colour = i == 0 ? kNominalColour : kFaultedColour;
    const bool stable = i == 0 ? nominal.stable() : faulted.stable();
    svg.Text(p.x0 + kSize / 2, y0 - 40, std::string(i == 0 ? "Nominal" : "With faults") + (stable ? "" : ", unstable"),
             14, "middle", std::string("font-weight=\"bold\" fill=\"") + colour + "\"");
    svg.Text(p.x0 + kSize / 2, y0 - 24, i == 0 ? "no faults" : faults_text, 12, "middle");
    svg.Text(p.x0 + kSize / 2, y0 - 8, s.summaries[i], 12, "middle");
    DrawAxes(svg, p, s.x_scale[i].step, s.x_name + " [" + s.x_scale[i].prefix + s.x_unit + "]",
             s.y_name + " [" + s.y_scale[i].prefix + s.y_unit + "]", s.shared_scale ? 0 : s.y_scale[i].step);
    svg.Raw(ClipOpen(p));
    if (i == 1)
      svg.Poly(Boundary(p, s.slices[0]), true, "class=\"nominal-outline\" " + Stroke(kNominalColour, 1.6, "7,5"));
    svg.Poly(Boundary(p, s.slices[i]), true,
             "class=\"" + s.set_class + "\" " + Stroke(colour, 2.2, "", colour) + " fill-opacity=\"0.14\"");
    if (s.marks) s.marks(p);
    svg.Raw("</g>");
    if (s.slices[i].empty() && !s.empty_note[i].empty())
      svg.Text(p.x0 + kSize / 2, y0 + 22, s.empty_note[i], 12, "middle", std::string("fill=\"") + colour + "\"");
    if (s.slices[i].unbounded())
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
  y += 22;
  if (!s.shared_scale) {
    svg.Text(110, y, "The axes have scales of their own: the two rows' units differ.", 12);
    y += 20;
  }
  if (s.own_scales) {
    svg.Text(110, y, "The panels have scales of their own: with faults the set reaches " +
                         (s.extent_ratio >= 100 ? Fixed(std::round(s.extent_ratio), 0) : Significant(s.extent_ratio, 3)) +
                         " × as far as without.", 12);
    y += 20;
  }
  return y;
}

std::string Utilization(const CapacityResult* cap, bool nominal, bool load) {
  if (!cap || !(load ? cap->load : cap->rates)) return "";
  const double t = load ? (nominal ? cap->nominal_load_utilization : cap->load_utilization)
                        : (nominal ? cap->nominal_rate_utilization : cap->rate_utilization);
  if (load) return std::isfinite(t) ? ", load utilization " + Short(t, 3) : ", the load is not held";
  return std::isfinite(t) ? ", rate utilization " + Short(t, 3) : ", the required rates are not reached";
}

std::string RowName(int c) { return kTaskCoordinateNames[c]; }

// Each section returns the y of its last line.
double WrenchSection(Svg& svg, const Mechanism& m, const FaultSet& faults, const Analysis& nominal,
                   const Analysis& faulted, const std::array<int, 2>& c, double top) {
  // What the mechanism must apply, f = −w (docs/capacity.md).
  std::optional<Vector2d> load;
  double off_plane = 0;
  if (m.load) {
    const Vector6d f = -LoadWrench(m);
    load = Vector2d(f[c[0]], f[c[1]]);
    for (int i = 0; i < 6; ++i)
      if (i != c[0] && i != c[1]) off_plane = std::max(off_plane, std::abs(f[i]));
  }
  Section s;
  s.top = top;
  s.first_id = 0;
  const auto radii = [&](const FaultSet& set, const Analysis& a) -> RadiiOf {
    return [m = &m, set = &set, k = &a.dimensionless, c](const std::vector<Vector2d>& d) {
      return WrenchSliceRadii(*m, *set, *k, c, d);
    };
  };
  const FaultSet none;
  Fit(s, (c[0] < 3) == (c[1] < 3), radii(none, nominal), radii(faults, faulted),
      load ? std::vector<Vector2d>{*load} : std::vector<Vector2d>{});
  s.title = "Available wrench set: " + m.name;
  s.subtitle = "slice by the plane " + RowName(c[0]) + ", " + RowName(c[1]) +
               " through the origin (other components 0): every f there that some actuator forces within their "
               "limits apply";
  s.set_class = "wrench-set";
  const auto unit = [&](int coordinate) {
    return coordinate < 3 ? m.force_unit + "·" + m.length_unit : m.force_unit;
  };
  s.x_name = RateSymbol(c[0], EllipseKind::kForce) + " (" + RowName(c[0]) + ")";
  s.y_name = RateSymbol(c[1], EllipseKind::kForce) + " (" + RowName(c[1]) + ")";
  s.x_unit = unit(c[0]);
  s.y_unit = unit(c[1]);
  const Analysis* cases[2] = {&nominal, &faulted};
  for (int i = 0; i < 2; ++i) {
    const CapacityResult* cap = cases[i]->capacity ? &*cases[i]->capacity : nullptr;
    s.summaries[i] = "DOF " + std::to_string(cases[i]->dof()) + Utilization(cap, i == 0, true);
    if (!cases[i]->stable()) s.empty_note[i] = "none is held here: each pushes along the free motion";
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
               " directions" + (load ? "; utilization: the load box's worst vertex" : ""),
           11);
  return y;
}

double RateSection(Svg& svg, const Mechanism& m, const FaultSet& faults, const Analysis& nominal,
                 const Analysis& faulted, const std::array<int, 2>& c, const std::string& angle_unit, double top) {
  const double rad_per_unit = RadiansPer(angle_unit);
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
  Section s;
  s.top = top;
  s.first_id = 2;
  // Directions in displayed units (rotation per second in the file's angle unit) to rad/s: the
  // boundary point radius · d is the same point in both.
  const auto radii = [&](const FaultSet& set, const Analysis& a) -> RadiiOf {
    return [m = &m, set = &set, a = &a, c, rad_per_unit](const std::vector<Vector2d>& shown) {
      std::vector<Vector2d> d;
      for (const Vector2d& v : shown)
        d.emplace_back(c[0] < 3 ? v.x() * rad_per_unit : v.x(), c[1] < 3 ? v.y() * rad_per_unit : v.y());
      return RateSliceRadii(*m, *set, a->dimensionless, a->task.available, c, d);
    };
  };
  const FaultSet none;
  Fit(s, (c[0] < 3) == (c[1] < 3), radii(none, nominal), radii(faults, faulted),
      required ? std::vector<Vector2d>{*required} : std::vector<Vector2d>{});
  s.title = "Reachable task rates: " + m.name;
  s.subtitle = "slice by the plane " + RowName(c[0]) + ", " + RowName(c[1]) +
               " (the task's other rows 0, coordinates outside the task free): every rate there that actuator rates "
               "within their limits reach";
  s.set_class = "rate-set";
  const auto unit = [&](int coordinate) { return (coordinate < 3 ? angle_unit : m.length_unit) + "/s"; };
  s.x_name = RateSymbol(c[0], EllipseKind::kVelocity) + " (" + RowName(c[0]) + ")";
  s.y_name = RateSymbol(c[1], EllipseKind::kVelocity) + " (" + RowName(c[1]) + ")";
  s.x_unit = unit(c[0]);
  s.y_unit = unit(c[1]);
  const Analysis* cases[2] = {&nominal, &faulted};
  for (int i = 0; i < 2; ++i) {
    const CapacityResult* cap = cases[i]->capacity ? &*cases[i]->capacity : nullptr;
    s.summaries[i] = "DOF " + std::to_string(cases[i]->dof()) + Utilization(cap, i == 0, false);
    if (!cases[i]->stable()) s.empty_note[i] = "no rate is reached: the task motion is not all actuated";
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
  return y;
}

bool EveryActiveJointHas(const Mechanism& m, bool force) {
  for (const Chain& c : m.chains)
    for (const Joint& j : c.joints)
      for (const Axis& a : j.axes)
        if (a.active && !(force ? a.force_limit : a.velocity_limit)) return false;
  return true;
}

}  // namespace

CapacityPlot CapacitySetsFor(const Mechanism& m, const std::array<int, 2>& c, const std::string& angle_unit,
                             std::string* left_out) {
  CapacityPlot what;
  what.angle_unit = angle_unit;
  what.wrench = EveryActiveJointHas(m, true);
  what.rates = EveryActiveJointHas(m, false) && !m.task_required.empty();
  if (left_out) left_out->clear();
  const auto in_task = [&](int row) {
    return std::find(m.task_required.begin(), m.task_required.end(), row) != m.task_required.end();
  };
  if (what.rates && !(in_task(c[0]) && in_task(c[1]))) {
    what.rates = false;
    if (left_out)
      *left_out = std::string("the reachable task rates are defined on the task's rows, and ") +
                  kTaskCoordinateNames[in_task(c[0]) ? c[1] : c[0]] + " is not one";
  }
  return what;
}

void WriteCapacitySvg(const Mechanism& mechanism, const FaultSet& faults, const Analysis& nominal,
                      const Analysis& faulted, const std::array<int, 2>& c, const CapacityPlot& what,
                      std::ostream& out) {
  OCMB_DEMAND(what.wrench || what.rates);
  Svg svg(kWidth, 0);
  double top = 0;
  if (what.wrench) top = WrenchSection(svg, mechanism, faults, nominal, faulted, c, top) + kSectionGap;
  if (what.rates) top = RateSection(svg, mechanism, faults, nominal, faulted, c, what.angle_unit, top) + kSectionGap;
  svg.GrowTo(top);
  svg.Write(out);
}

}  // namespace ocmb::io
