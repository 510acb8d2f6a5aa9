#pragma once
// The SVG pieces every picture writer shares: a minimal builder whose every
// coordinate goes through Px (no NaN reaches a file), stroke styles, number
// formats and tick steps. Internal to ocmb_io.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/number_text.hpp"
#include "common/xml_escape.hpp"
#include "io/pictures/svg_text.hpp"
#include "ocmb/control/track.hpp"
#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/model/mechanism.hpp"
#include "ocmb/units.hpp"

namespace ocmb::io::svg {

using Eigen::Vector2d;

inline constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";

inline std::string Px(double value) { return Fixed(std::isfinite(value) ? value : 0.0, 2); }

inline std::string Short(double value, int digits = 4) {
  if (!std::isfinite(value)) return "unbounded";
  if (std::abs(value) < 1e-300) return "0";
  return Significant(value, digits);
}

inline std::string Superscript(int exponent) {
  static const char* const digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = exponent < 0 ? "⁻" : "";
  const std::string number = std::to_string(std::abs(exponent));
  for (char c : number) out += digits[c - '0'];
  return out;
}

// Minimal SVG builder: every coordinate goes through Px, so no NaN reaches the file.
class Svg {
 public:
  Svg(double width, double height) : width_(width), height_(height) {}

  void Raw(const std::string& s) { body_ << s << "\n"; }
  void GrowTo(double height) { height_ = std::max(height_, height); }
  // Horizontal text is shortened with "…" where it would run out of the picture.
  void Text(double x, double y, const std::string& text, double size, const std::string& anchor = "start",
            const std::string& extra = "") {
    std::string shown = text;
    if (extra.find("transform") == std::string::npos) {
      const double margin = 4;
      const double room = anchor == "middle" ? 2 * std::min(x, width_ - x) - 2 * margin
                          : anchor == "end"  ? x - margin
                                             : width_ - x - margin;
      shown = FitText(text, size, extra.find("bold") != std::string::npos, room);
    }
    body_ << "<text x=\"" << Px(x) << "\" y=\"" << Px(y) << "\" font-size=\"" << Px(size)
          << "\" text-anchor=\"" << anchor << "\"" << (extra.empty() ? "" : " " + extra) << ">" << XmlEscape(shown)
          << "</text>\n";
  }
  void Line(double x1, double y1, double x2, double y2, const std::string& style) {
    body_ << "<line x1=\"" << Px(x1) << "\" y1=\"" << Px(y1) << "\" x2=\"" << Px(x2) << "\" y2=\"" << Px(y2)
          << "\" " << style << "/>\n";
  }
  void Rect(double x, double y, double w, double h, const std::string& style) {
    body_ << "<rect x=\"" << Px(x) << "\" y=\"" << Px(y) << "\" width=\"" << Px(w) << "\" height=\"" << Px(h)
          << "\" " << style << "/>\n";
  }
  void Circle(double x, double y, double r, const std::string& style) {
    body_ << "<circle cx=\"" << Px(x) << "\" cy=\"" << Px(y) << "\" r=\"" << Px(r) << "\" " << style << "/>\n";
  }
  void Poly(const std::vector<Vector2d>& points, bool closed, const std::string& style) {
    body_ << "<" << (closed ? "polygon" : "polyline") << " points=\"";
    for (size_t i = 0; i < points.size(); ++i)
      body_ << (i ? " " : "") << Px(points[i].x()) << "," << Px(points[i].y());
    body_ << "\" " << style << "/>\n";
  }
  void Write(std::ostream& out) const {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << Px(width_) << "\" height=\""
        << Px(height_) << "\" viewBox=\"0 0 " << Px(width_) << " " << Px(height_) << "\" font-family=\"" << kFont
        << "\">\n"
        << "<rect x=\"0\" y=\"0\" width=\"" << Px(width_) << "\" height=\"" << Px(height_)
        << "\" fill=\"#ffffff\"/>\n"
        << body_.str() << "</svg>\n";
  }

 private:
  double width_, height_;
  std::ostringstream body_;
};

inline std::string Stroke(const std::string& colour, double width, const std::string& dash = "",
                   const std::string& fill = "none") {
  std::string s = "fill=\"" + fill + "\" stroke=\"" + colour + "\" stroke-width=\"" + Px(width) + "\"";
  if (!dash.empty()) s += " stroke-dasharray=\"" + dash + "\"";
  return s;
}

// A tick step of 1, 2 or 5 × 10^k giving four to ten ticks per half axis.
inline double NiceStep(double range) {
  const double raw = range / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw * (1 - 1e-12)) return m * magnitude;
  return 10 * magnitude;
}

inline std::string TickLabel(double value, double step) {
  if (std::abs(value) < 1e-9 * step) return "0";
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  return Fixed(value, decimals);
}

// Square plot area [−range, range]² (data units, already divided by `factor`);
// the vertical axis has a range and factor of its own when y_range > 0.
struct Panel {
  double x0 = 0, y0 = 0, size = 300;  // top-left corner and side, px
  double range = 1;                   // half-width in displayed units
  double factor = 1;                  // displayed = data / factor
  double y_range = 0, y_factor = 1;   // the vertical axis's, when y_range > 0
  int id = 0;                         // for the clip path
  double YRange() const { return y_range > 0 ? y_range : range; }
  double YFactor() const { return y_range > 0 ? y_factor : factor; }
  double X(double u) const { return x0 + (u / factor + range) / (2 * range) * size; }
  double Y(double v) const { return y0 + size - (v / YFactor() + YRange()) / (2 * YRange()) * size; }
  Vector2d P(const Vector2d& data) const { return Vector2d(X(data.x()), Y(data.y())); }
};

// The half-width shown for data reaching `extent`, the display factor (10^3k)
// and the unit suffix it implies ("×10⁻³ ").
struct Scale {
  double range = 1, factor = 1, step = 0.25;
  std::string prefix;
};
inline Scale ChooseScale(double extent) {
  Scale s;
  if (!(extent > 0) || !std::isfinite(extent)) extent = 1;
  const int exponent = static_cast<int>(std::floor(std::log10(extent) / 3.0)) * 3;
  if (exponent != 0 && (extent < 0.05 || extent >= 1e4)) {
    s.factor = std::pow(10.0, exponent);
    s.prefix = "×10" + Superscript(exponent) + " ";
  }
  const double shown = 1.12 * extent / s.factor;
  s.step = NiceStep(shown);
  s.range = std::ceil(shown / s.step - 1e-9) * s.step;
  return s;
}


// `y_step`: the vertical axis's tick step when it has a range of its own (Panel::y_range).
inline void DrawAxes(Svg& svg, const Panel& p, double step, const std::string& x_label, const std::string& y_label,
                     double y_step = 0) {
  svg.Raw("<defs><clipPath id=\"clip" + std::to_string(p.id) + "\"><rect x=\"" + Px(p.x0) + "\" y=\"" +
          Px(p.y0) + "\" width=\"" + Px(p.size) + "\" height=\"" + Px(p.size) + "\"/></clipPath></defs>");
  svg.Rect(p.x0, p.y0, p.size, p.size, "fill=\"#fbfbfb\" stroke=\"none\"");
  // Tick i of each axis in turn: with one range for both, the order of the elements does not depend on y_step.
  const double sy = y_step > 0 ? y_step : step, ry = p.YRange();
  const int nx = static_cast<int>(std::round(p.range / step)), ny = static_cast<int>(std::round(ry / sy));
  for (int i = -std::max(nx, ny); i <= std::max(nx, ny); ++i) {
    const bool on_x = std::abs(i) <= nx, on_y = std::abs(i) <= ny;
    const double u = i * step, v = i * sy;
    const double x = p.x0 + (u + p.range) / (2 * p.range) * p.size;
    const double y = p.y0 + p.size - (v + ry) / (2 * ry) * p.size;
    const std::string grid = i == 0 ? Stroke("#9a9a9a", 1) : Stroke("#e2e2e2", 1);
    if (on_x) svg.Line(x, p.y0, x, p.y0 + p.size, grid);
    if (on_y) svg.Line(p.x0, y, p.x0 + p.size, y, grid);
    if (on_x) svg.Line(x, p.y0 + p.size, x, p.y0 + p.size + 5, Stroke("#333333", 1));
    if (on_y) svg.Line(p.x0 - 5, y, p.x0, y, Stroke("#333333", 1));
    if (on_x) svg.Text(x, p.y0 + p.size + 18, TickLabel(u, step), 11, "middle");
    if (on_y) svg.Text(p.x0 - 8, y + 4, TickLabel(v, sy), 11, "end");
  }
  svg.Rect(p.x0, p.y0, p.size, p.size, Stroke("#333333", 1));
  svg.Text(p.x0 + p.size / 2, p.y0 + p.size + 38, x_label, 13, "middle");
  const double yx = p.x0 - 58, yy = p.y0 + p.size / 2;
  svg.Text(yx, yy, y_label, 13, "middle", "transform=\"rotate(-90 " + Px(yx) + " " + Px(yy) + ")\"");
}

inline std::string ClipOpen(const Panel& p) { return "<g clip-path=\"url(#clip" + std::to_string(p.id) + ")\">"; }

/// The ticks of a square 2-D slice panel (left x0, top y0, `size` px) in the
/// file's units, absolute coordinates from lo to hi along each axis (spaced for
/// `extent`), placed by X and Y (coordinate → px), and the two axes' labels.
template <class FX, class FY>
void DrawSliceAxes(Svg& svg, double x0, double y0, double size, const std::array<double, 2>& lo,
                   const std::array<double, 2>& hi, const std::array<double, 2>& extent, const FX& X, const FY& Y,
                   const std::string& x_label, const std::string& y_label) {
  const double tx = NiceStep(extent[0] / 1.6), ty = NiceStep(extent[1] / 1.6);
  for (double v = std::ceil(lo[0] / tx) * tx; v <= hi[0] + 1e-9 * tx; v += tx) {
    svg.Line(X(v), y0 + size, X(v), y0 + size + 5, Stroke("#333333", 1));
    svg.Text(X(v), y0 + size + 18, TickLabel(v, tx), 11, "middle");
  }
  for (double v = std::ceil(lo[1] / ty) * ty; v <= hi[1] + 1e-9 * ty; v += ty) {
    svg.Line(x0 - 5, Y(v), x0, Y(v), Stroke("#333333", 1));
    svg.Text(x0 - 8, Y(v) + 4, TickLabel(v, ty), 11, "end");
  }
  svg.Text(x0 + size / 2, y0 + size + 40, x_label, 13, "middle");
  const double yx = x0 - 66, yy = y0 + size / 2;
  svg.Text(yx, yy, y_label, 13, "middle", "transform=\"rotate(-90 " + Px(yx) + " " + Px(yy) + ")\"");
}

/// A legend of colour swatches, one line of text each, from (x, y) down.
struct SwatchLegend {
  Svg& svg;
  double x, y;
  void Swatch(const std::string& colour, const std::string& text, const std::string& stroke = "none") {
    svg.Rect(x, y - 12, 18, 14, "fill=\"" + colour + "\" stroke=\"" + stroke + "\"");
    svg.Text(x + 26, y, text, 12);
    y += 22;
  }
};

/// `text` cut to `limit` characters, "..." marking the cut.
inline std::string Clip(const std::string& text, size_t limit) {
  return text.size() <= limit ? text : text.substr(0, limit - 3) + "...";
}

/// The label of a pose axis of a slice: "rx (roll) [deg]", "x [mm]" (the file's units).
inline std::string PoseAxisLabel(const std::string& axis, const ReportUnits& units) {
  static const char* const words[] = {"rx (roll)", "ry (pitch)", "rz (yaw)", "x", "y", "z"};
  const int i = TaskCoordinateIndex(axis);
  return std::string(words[i]) + " [" + (i < 3 ? units.angle : units.length) + "]";
}

inline constexpr const char* kNominalColour = "#1f5fbf";
inline constexpr const char* kFaultedColour = "#c8281e";
inline constexpr const char* kCorrectedColour = "#1e8c3a";
inline constexpr const char* kDesiredColour = "#202020";

// The symbol of a task coordinate on an axis: ω_x … v_z (velocity), moment m_x … force f_z (force).
inline std::string RateSymbol(int coordinate, EllipseKind kind) {
  static const char* const velocity[6] = {"ω_x", "ω_y", "ω_z", "v_x", "v_y", "v_z"};
  static const char* const force[6] = {"moment m_x", "moment m_y", "moment m_z", "force f_x", "force f_y",
                                       "force f_z"};
  return kind == EllipseKind::kVelocity ? velocity[coordinate] : force[coordinate];
}

inline void LegendItem(Svg& svg, double& x, double y, const char* colour, const std::string& dash,
                const std::string& text) {
  svg.Line(x, y - 4, x + 30, y - 4, Stroke(colour, 2.2, dash));
  svg.Text(x + 36, y, text, 12);
  x += 36 + 7.0 * static_cast<double>(text.size()) + 30;
}

}  // namespace ocmb::io::svg
