// `ocmb plot`: the paper's Fig. 2, task ellipses nominal against faulted.
#include "ocmb/io/pictures/ellipse_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "io/pictures/svg_builder.hpp"
#include "ocmb/analysis/verdict.hpp"

namespace ocmb::io {

namespace {

using namespace svg;



// A line from `a` to `b` (px) with a filled head at `b`.
void Arrow(Svg& svg, const Vector2d& a, const Vector2d& b, const std::string& colour) {
  svg.Line(a.x(), a.y(), b.x(), b.y(), Stroke(colour, 1.6));
  const Vector2d d = (b - a).norm() > 0 ? Vector2d((b - a).normalized()) : Vector2d(1, 0);
  const Vector2d n(-d.y(), d.x());
  svg.Poly({b, b - 9 * d + 4 * n, b - 9 * d - 4 * n}, true, "fill=\"" + colour + "\" stroke=\"none\"");
}

// Words of `text` in lines of at most `width` characters.
std::vector<std::string> Wrap(const std::string& text, size_t width) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line = "  " + word;
    } else {
      line += (line.empty() ? "" : " ") + word;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// --- Fig. 2: ellipses -------------------------------------------------------------


std::string Direction(const Vector2d& u, const std::array<int, 2>& c) {
  return "[" + Fixed(u.x(), 2, true) + " " + kTaskCoordinateNames[c[0]] + ", " + Fixed(u.y(), 2, true) + " " +
         kTaskCoordinateNames[c[1]] + "]";
}

struct EllipseCase {
  std::string title, faults, summary;
  PlaneEllipse ellipse;
  const char* colour = kNominalColour;
};

std::vector<Vector2d> EllipsePoints(const Panel& p, const PlaneEllipse& e) {
  std::vector<Vector2d> points;
  for (int i = 0; i < 180; ++i) {
    const double t = 2 * kPi * i / 180;
    points.push_back(p.P(e.semi_axes[0] * std::cos(t) * e.axes.col(0) + e.semi_axes[1] * std::sin(t) * e.axes.col(1)));
  }
  return points;
}

// The labels of one panel so far (x0, y0, x1, y1, padded): a new one takes the
// first of its places that clears them all, else its first.
using LabelBoxes = std::vector<std::array<double, 4>>;
bool Clear(const LabelBoxes& placed, const std::array<double, 4>& box) {
  return std::none_of(placed.begin(), placed.end(), [&](const auto& b) {
    return box[0] < b[2] && b[0] < box[2] && box[1] < b[3] && b[1] < box[3];
  });
}
// `text` anchored at "middle" or "start" at (x, y), font `size`: its box, padded by 2 px.
std::array<double, 4> LabelBox(const std::string& text, double x, double y, double size, bool middle) {
  const double w = TextWidth(text, size), left = middle ? x - w / 2 : x;
  return {left - 2, y - 0.76 * size - 2, left + w + 2, y + 0.24 * size + 2};
}

// Draws one ellipse (or its degenerate/unbounded form); `outline_only` for the
// dashed nominal reference. Returns the note that explains a special case.
// Labels stay clear of `labels` (the panel's so far) where another place allows.
std::string DrawEllipse(Svg& svg, const Panel& p, const PlaneEllipse& e, const char* colour, bool outline_only,
                        const std::array<int, 2>& coordinates, LabelBoxes& labels) {
  const std::string dash = outline_only ? "7,5" : "";
  const double width = outline_only ? 1.6 : 2.2;
  const std::string fill_style = outline_only ? "none" : std::string(colour);
  const std::string fill_opacity = outline_only ? "" : " fill-opacity=\"0.12\"";
  const Vector2d u1 = e.axes.col(0), u2 = e.axes.col(1);
  const double far = 4 * p.range * p.factor;  // beyond the panel: clipped
  std::string note;
  if (e.kind == EllipseKind::kVelocity) {
    if (e.rank >= 2) {
      svg.Poly(EllipsePoints(p, e), true, Stroke(colour, width, dash, fill_style) + fill_opacity);
    } else if (e.rank == 1) {
      const Vector2d a = p.P(-e.semi_axes[0] * u1), b = p.P(e.semi_axes[0] * u1);
      svg.Line(a.x(), a.y(), b.x(), b.y(), Stroke(colour, outline_only ? 1.6 : 3.5, dash));
      note = "degenerate (rank 1): a segment, no rate along " + Direction(u2, coordinates);
    } else {
      const Vector2d o = p.P(Vector2d::Zero());
      svg.Circle(o.x(), o.y(), 4, Stroke(colour, 1.5, "", outline_only ? "none" : colour));
      note = "degenerate (rank 0): no rate at all in these coordinates";
    }
  } else {
    if (e.rank >= 2) {
      svg.Poly(EllipsePoints(p, e), true, Stroke(colour, width, dash, fill_style) + fill_opacity);
    } else if (e.rank == 1) {
      // A strip |u1ᵀ f| ≤ 1/σ1, unbounded along u2.
      const double b = e.semi_axes[0];
      const std::vector<Vector2d> strip = {p.P(b * u1 - far * u2), p.P(b * u1 + far * u2),
                                           p.P(-b * u1 + far * u2), p.P(-b * u1 - far * u2)};
      svg.Raw(ClipOpen(p));
      if (!outline_only) svg.Poly(strip, true, "fill=\"" + std::string(colour) + "\" fill-opacity=\"0.10\" stroke=\"none\"");
      svg.Line(strip[0].x(), strip[0].y(), strip[1].x(), strip[1].y(), Stroke(colour, width, dash));
      svg.Line(strip[2].x(), strip[2].y(), strip[3].x(), strip[3].y(), Stroke(colour, width, dash));
      svg.Raw("</g>");
      if (!outline_only) {
        const Vector2d o = p.P(Vector2d::Zero());
        const Vector2d d = (p.P(u2 * p.factor) - o).normalized();  // u2 on the page
        for (double sign : {1.0, -1.0}) Arrow(svg, o + sign * 0.12 * p.size * d, o + sign * 0.42 * p.size * d, colour);
        // Beside either arrow: the first clear of the other labels.
        Vector2d label = o + 0.3 * p.size * d + Vector2d(8, 0);
        for (double sign : {1.0, -1.0}) {
          const Vector2d at = o + sign * 0.3 * p.size * d + Vector2d(8, 0);
          if (Clear(labels, LabelBox("unbounded", at.x(), at.y(), 12, false))) {
            label = at;
            break;
          }
        }
        labels.push_back(LabelBox("unbounded", label.x(), label.y(), 12, false));
        svg.Text(label.x(), label.y(), "unbounded", 12, "start", "fill=\"" + std::string(colour) + "\"");
      }
      note = "unbounded along " + Direction(u2, coordinates) + ": held by the structure, no actuator force";
    } else if (!outline_only) {
      svg.Rect(p.x0, p.y0, p.size, p.size, "fill=\"" + std::string(colour) + "\" fill-opacity=\"0.10\" stroke=\"none\"");
      const Vector2d o = p.P(Vector2d::Zero());
      for (int k = 0; k < 4; ++k) {
        const Vector2d d(std::cos(k * kPi / 2 + kPi / 4), std::sin(k * kPi / 2 + kPi / 4));
        Arrow(svg, o + 0.1 * p.size * d, o + 0.4 * p.size * d, colour);
      }
      svg.Text(o.x(), o.y() - 10, "unbounded", 12, "middle", "fill=\"" + std::string(colour) + "\"");
      note = "unbounded in every direction: held by the structure, no actuator force";
    }
  }
  if (!outline_only) {
    // Principal semi-axes with their lengths.
    for (int i = 0; i < 2; ++i) {
      if (!e.Bounded(i) || e.semi_axes[i] <= 0) continue;
      // At the axis' end, or at its other end (the ellipse is symmetric) when only that is clear of the other labels.
      const std::string text = Short(e.semi_axes[i]);
      const Vector2d o = p.P(Vector2d::Zero());
      const auto end_of = [&](double sign) { return p.P(sign * e.semi_axes[i] * e.axes.col(i)); };
      const auto label_at = [&](const Vector2d& end) {
        const Vector2d away = (end - o).norm() > 1 ? Vector2d((end - o).normalized()) : Vector2d(1, 0);
        return Vector2d(end.x() + 22 * away.x(), end.y() + 16 * away.y() + 4);
      };
      const auto clear = [&](const Vector2d& at) { return Clear(labels, LabelBox(text, at.x(), at.y(), 11, true)); };
      const bool other_end = !clear(label_at(end_of(1))) && clear(label_at(end_of(-1)));
      const Vector2d tip = end_of(other_end ? -1 : 1), at = label_at(tip);
      svg.Line(o.x(), o.y(), tip.x(), tip.y(), Stroke(colour, 1.2));
      labels.push_back(LabelBox(text, at.x(), at.y(), 11, true));
      svg.Text(at.x(), at.y(), text, 11, "middle", "fill=\"" + std::string(colour) + "\"");
    }
  }
  return note;
}

std::string SemiAxesText(const PlaneEllipse& e, const std::string& unit) {
  const std::string suffix = unit == "1" ? "" : " " + unit;
  if (!e.Bounded(0)) return "semi-axes unbounded, unbounded";
  if (!e.Bounded(1)) return "semi-axes " + Short(e.semi_axes[0]) + suffix + ", unbounded";
  return "semi-axes " + Short(e.semi_axes[0]) + ", " + Short(e.semi_axes[1]) + suffix;
}

std::string FaultList(const Analysis& a) {
  std::string s;
  for (size_t i = 0; i < a.faults.size(); ++i) s += (i ? ", " : "") + a.faults[i];
  return s;
}


}  // namespace

namespace {

// The unit of the plotted quantity: a rate per unit actuator rate, or a force
// per unit actuator force, of the same kind (in per in, N per N) has none ("1").
std::string EllipseUnit(const TaskRows& rows, EllipseKind kind) {
  std::string unit = kind == EllipseKind::kVelocity ? rows.unit : ForceUnit(rows.unit);
  if (const size_t slash = unit.find('/');
      slash != std::string::npos && unit.compare(0, slash, unit, slash + 1, std::string::npos) == 0)
    unit = "1";
  return unit;
}

// "tolerated", "NOT tolerated" or "indeterminate": the verdict's status in a title.
std::string StatusWords(VerdictStatus status) {
  return status == VerdictStatus::kNotTolerated ? "NOT tolerated" : ToString(status);
}

// The nominal case, and the faulted one when there are faults (paper Fig. 2's two panels).
std::vector<EllipseCase> EllipseCases(const Analysis& nominal, const Analysis& faulted,
                                      const std::vector<int>& rows, EllipseKind kind, const std::string& unit) {
  std::vector<EllipseCase> cases;
  EllipseCase n;
  n.title = "Nominal: " + std::to_string(nominal.dof()) + " DOF" + (nominal.stable() ? "" : ", unstable");
  n.faults = "no faults";
  n.ellipse = TaskPlaneEllipse(SelectTaskRows(nominal, rows), kind);
  n.summary = SemiAxesText(n.ellipse, unit);
  cases.push_back(n);
  if (!faulted.faults.empty()) {
    EllipseCase f;
    f.title = "With faults: " + std::to_string(faulted.dof()) + " DOF, " + StatusWords(faulted.verdict.status) +
              (faulted.stable() ? "" : ", unstable");
    f.faults = Clip(FaultList(faulted), 56);
    f.ellipse = TaskPlaneEllipse(SelectTaskRows(faulted, rows), kind);
    f.summary = SemiAxesText(f.ellipse, unit);
    f.colour = kFaultedColour;
    cases.push_back(f);
  }
  return cases;
}

// The picture's title, the ellipse's definition and, for a dimensionless plot, the scale L.
void WriteEllipseHeading(Svg& svg, double width, const Analysis& nominal, const TaskRows& rows,
                         const std::array<int, 2>& coordinates, EllipseKind kind) {
  const std::string c0 = kTaskCoordinateNames[coordinates[0]], c1 = kTaskCoordinateNames[coordinates[1]];
  svg.Text(width / 2, 26, Clip(nominal.mechanism, 90), 17, "middle", "font-weight=\"bold\"");
  const std::string definition =
      kind == EllipseKind::kVelocity
          ? "Task velocity ellipse {S·J̄·q : |q| = 1}, S = rows " + c0 + ", " + c1 + ": task rates per unit actuator rate"
          : "Task force ellipse {f : (S·J̄)ᵀ f = τ̄, |τ̄| = 1}, S = rows " + c0 + ", " + c1 +
                ": task forces (other components zero) per unit actuator force";
  svg.Text(width / 2, 48, definition, 12, "middle");
  if (!rows.physical)
    svg.Text(width / 2, 66, "dimensionless: angles in rad, lengths divided by L = " +
                                Short(nominal.characteristic_length) + " " + nominal.length_unit,
             12, "middle");
}

// The legend and, wrapped to the picture's width, the notes on degenerate or unbounded ellipses.
void WriteEllipseLegend(Svg& svg, double width, double x, double legend_y, const Analysis& faulted, bool overlay,
                        const std::vector<std::string>& notes) {
  const double note_x = std::min(x, 30.0);
  LegendItem(svg, x, legend_y, kNominalColour, "", "nominal");
  if (!faulted.faults.empty()) {
    LegendItem(svg, x, legend_y, kFaultedColour, "", "with faults: " + Clip(FaultList(faulted), 40));
    if (!overlay) LegendItem(svg, x, legend_y, kNominalColour, "7,5", "nominal outline, for comparison");
  }
  double note_y = legend_y + 22;
  const size_t note_width = static_cast<size_t>((width - note_x - 20) / 6.6);
  for (const std::string& note : notes)
    for (const std::string& line : Wrap(note, note_width)) {
      svg.Text(note_x, note_y, line, 12, "start", "fill=\"#444444\"");
      note_y += 16;
    }
  svg.GrowTo(note_y + 4);
}

}  // namespace

void WriteEllipseSvg(const Analysis& nominal, const Analysis& faulted, const std::array<int, 2>& coordinates,
                     EllipseKind kind, EllipseLayout layout, std::ostream& out) {
  const std::vector<int> rows(coordinates.begin(), coordinates.end());
  const TaskRows nominal_rows = SelectTaskRows(nominal, rows);
  const std::string unit = EllipseUnit(nominal_rows, kind);
  const std::vector<EllipseCase> cases = EllipseCases(nominal, faulted, rows, kind, unit);

  // One scale for every panel: the largest bounded semi-axis.
  double extent = 0;
  for (const EllipseCase& c : cases)
    for (int i = 0; i < 2; ++i)
      if (c.ellipse.Bounded(i)) extent = std::max(extent, c.ellipse.semi_axes[i]);
  const Scale scale = ChooseScale(extent);

  const bool overlay = layout == EllipseLayout::kOverlay && cases.size() == 2;
  const int panels = overlay ? 1 : static_cast<int>(cases.size());
  const double left = 95, right = 45, plot = 340, top = 140;
  const double width = std::max(760.0, panels * (left + plot + right) + 20);
  Svg svg(width, top + plot + 100);
  WriteEllipseHeading(svg, width, nominal, nominal_rows, coordinates, kind);

  const std::string unit_label = unit == "1" ? "[" + scale.prefix + "dimensionless]"
                                             : "[" + scale.prefix + unit + "]";
  const std::string x_label =
      RateSymbol(coordinates[0], kind) + " (" + kTaskCoordinateNames[coordinates[0]] + ") " + unit_label;
  const std::string y_label =
      RateSymbol(coordinates[1], kind) + " (" + kTaskCoordinateNames[coordinates[1]] + ") " + unit_label;

  const double origin_x = (width - panels * (left + plot + right)) / 2;
  std::vector<std::string> notes;
  for (int k = 0; k < panels; ++k) {
    Panel p;
    p.x0 = origin_x + k * (left + plot + right) + left;
    p.y0 = top;
    p.size = plot;
    p.range = scale.range;
    p.factor = scale.factor;
    p.id = k;
    const double centre = p.x0 + plot / 2;
    if (overlay) {
      svg.Text(centre, 90, cases[0].title + "   vs   " + cases[1].title, 13, "middle", "font-weight=\"bold\"");
      svg.Text(centre, 107, "faults: " + cases[1].faults, 12, "middle");
      svg.Text(centre, 124, Clip("nominal " + cases[0].summary + ";  faulted " + cases[1].summary, 100), 12,
               "middle");
    } else {
      const EllipseCase& c = cases[k];
      svg.Text(centre, 90, c.title, 13, "middle", "font-weight=\"bold\" fill=\"" + std::string(c.colour) + "\"");
      svg.Text(centre, 107, c.faults, 12, "middle");
      svg.Text(centre, 124, c.summary, 12, "middle");
    }
    DrawAxes(svg, p, scale.step, x_label, y_label);
    // Overlay: both ellipses in one panel; side by side: the faulted panel also
    // outlines the nominal ellipse for comparison.
    LabelBoxes labels;
    if (!overlay && k == 1) DrawEllipse(svg, p, cases[0].ellipse, kNominalColour, true, coordinates, labels);
    const size_t first = overlay ? 0 : static_cast<size_t>(k), last = overlay ? cases.size() : first + 1;
    for (size_t i = first; i < last; ++i) {
      const std::string note = DrawEllipse(svg, p, cases[i].ellipse, cases[i].colour, false, coordinates, labels);
      if (!note.empty()) notes.push_back((i == 0 ? "nominal: " : "faulted: ") + note);
    }
  }
  WriteEllipseLegend(svg, width, origin_x + left, top + plot + 72, faulted, overlay, notes);
  svg.Write(out);
}

}  // namespace ocmb::io
