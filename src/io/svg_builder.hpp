#pragma once
// The SVG pieces every picture writer shares: a minimal builder whose every
// coordinate goes through Px (no NaN reaches a file), stroke styles, number
// formats and tick steps. Internal to ocmb_io.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "svg_text.hpp"
#include "xml_escape.hpp"

namespace ocmb::io::svg {

using Eigen::Vector2d;

inline constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";

inline std::string Px(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", std::isfinite(value) ? value : 0.0);
  return buffer;
}

inline std::string Short(double value, int digits = 4) {
  if (!std::isfinite(value)) return "unbounded";
  if (std::abs(value) < 1e-300) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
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
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace ocmb::io::svg
