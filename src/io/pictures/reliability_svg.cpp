// `ocmb reliability --plot` (docs/reliability.md): R(t) = 1 − p(t) with both
// bounds over the mission. R stays near 1, so the vertical axis is 1 − R(t),
// the probability that the mission is lost, in decades (log scale), labelled
// with R alongside; time in hours, with years under it.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/pictures/svg_builder.hpp"
#include "ocmb/io/pictures/reliability_svg.hpp"

namespace ocmb::io {

void WriteReliabilitySvg(const Reliability& r, std::ostream& out) {
  using svg::Stroke;
  std::vector<double> t, lower, upper;
  for (const CurvePoint& c : r.curve) {
    t.push_back(c.time);
    lower.push_back(c.lower);
    upper.push_back(c.upper);
  }
  // Decades from below the smallest positive lower bound to above the largest upper.
  double smallest = 1, largest = 1e-300;
  for (size_t i = 0; i < t.size(); ++i) {
    if (lower[i] > 0) smallest = std::min(smallest, lower[i]);
    if (upper[i] > 0) smallest = std::min(smallest, upper[i]);
    largest = std::max(largest, upper[i]);
  }
  const int top = std::min(0, static_cast<int>(std::ceil(std::log10(std::max(largest, 1e-300)) - 1e-9)));
  const int bottom = std::min(top - 1, static_cast<int>(std::floor(std::log10(smallest) + 1e-9)));
  const double T = t.empty() ? 1 : t.back();

  const double width = 760, height = 470, x0 = 90, y0 = 70, w = 560, h = 320;
  svg::Svg s(width, height);
  auto X = [&](double time) { return x0 + w * time / T; };
  auto Y = [&](double p) { return y0 + h * (top - std::log10(p)) / (top - bottom); };
  s.Text(width / 2, 26, r.mechanism, 15, "middle");
  const double pl = r.p_lower, pu = r.p_upper;
  s.Text(width / 2, 48,
         "reliability R(t) = 1 − p(mission lost by t); at " + svg::Short(T, 6) + " h: R " +
             (pl == pu ? "= " + Significant(1 - pl, 6) : "in [" + Significant(1 - pu, 6) + ", " + Significant(1 - pl, 6) + "]"),
         12, "middle");
  s.Rect(x0, y0, w, h, Stroke("#444", 1));
  for (int d = bottom; d <= top; ++d) {
    const double y = Y(std::pow(10.0, d));
    s.Line(x0 - 4, y, x0 + w, y, Stroke("#ddd", 1));
    s.Text(x0 - 8, y + 4, "10" + svg::Superscript(d), 11, "end");
    s.Text(x0 + w + 8, y + 4, d == 0 ? "R = 0" : "R = 1 − 10" + svg::Superscript(d), 11, "start");
  }
  const double step = svg::NiceStep(T / 2);
  for (double tick = 0; tick <= T * (1 + 1e-9); tick += step) {
    s.Line(X(tick), y0 + h, X(tick), y0 + h + 4, Stroke("#444", 1));
    s.Text(X(tick), y0 + h + 17, svg::TickLabel(tick, step), 11, "middle");
    s.Text(X(tick), y0 + h + 31, "(" + Significant(tick / 8760, 3) + " y)", 10, "middle");
  }
  s.Text(x0 + w / 2, y0 + h + 52, "time t, hours (years)", 12, "middle");
  s.Text(24, y0 + h / 2, "1 − R(t), log scale", 12, "middle", "transform=\"rotate(-90 24 " + svg::Px(y0 + h / 2) + ")\"");
  // Each bound as a polyline from t = 0 (p = 0 lies off a log axis: start at the first positive point).
  auto draw = [&](const std::vector<double>& p, const std::string& style) {
    std::vector<svg::Vector2d> points;
    for (size_t i = 0; i < t.size(); ++i)
      if (p[i] > 0) points.emplace_back(X(t[i]), std::min(y0 + h, Y(p[i])));
    if (points.size() > 1) s.Poly(points, false, style);
  };
  draw(upper, Stroke("#c0392b", 2, "6 4"));
  draw(lower, Stroke("#1f5fa8", 2));
  const double ly = y0 + 18;
  s.Line(x0 + 16, ly, x0 + 46, ly, Stroke("#1f5fa8", 2));
  s.Text(x0 + 52, ly + 4, "lower bound of p: the failing states enumerated (R upper)", 11);
  s.Line(x0 + 16, ly + 18, x0 + 46, ly + 18, Stroke("#c0392b", 2, "6 4"));
  s.Text(x0 + 52, ly + 22, "upper bound of p: plus every state beyond K (R lower)", 11);
  s.Write(out);
}

}  // namespace ocmb::io
