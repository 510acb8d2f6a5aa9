// `ocmb track --svg`: the paper's Fig. 3, a spiral tracked with and without the corrected Jacobian.
#include "ocmb/io/pictures/track_svg.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/pictures/svg_builder.hpp"

namespace ocmb::io {

using namespace svg;

void WriteTrackSvg(const Tracking& r, const Mechanism& mechanism, std::ostream& out) {
  const std::string& mechanism_name = mechanism.name;
  double extent = 0;
  for (const Vector2d& d : r.desired) extent = std::max(extent, d.cwiseAbs().maxCoeff());
  for (const TrackCase& c : r.cases)
    for (const Vector2d& q : c.path)
      if (q.allFinite()) extent = std::max(extent, q.cwiseAbs().maxCoeff());
  const Scale scale = ChooseScale(extent);

  const double left = 90, right = 30, plot = 300, top = 140;
  const double width = 3 * (left + plot + right) + 20;
  const double height = top + plot + 100;
  Svg svg(width, height);
  const std::string c0 = kTaskCoordinateNames[r.coordinates[0]], c1 = kTaskCoordinateNames[r.coordinates[1]];
  std::string faults;
  for (size_t i = 0; i < r.faults.size(); ++i) faults += (i ? ", " : "") + r.faults[i];
  if (faults.empty()) faults = "no faults";

  svg.Text(width / 2, 26, Clip(mechanism_name, 100), 17, "middle", "font-weight=\"bold\"");
  svg.Text(width / 2, 48,
           "Tracking a spiral in " + c0 + ", " + c1 + ": amplitude " + Short(r.spiral.amplitude) + " " + r.unit +
               ", " + Short(r.spiral.turns) + " turns; kinematic simulation, " +
               std::to_string(r.spiral.samples) + " RKMK4 steps, mechanism rebuilt and re-analysed at every stage",
           12, "middle");
  svg.Text(width / 2, 66, "faults: " + Clip(faults, 100), 12, "middle");

  // Each axis in its own unit: with a rotation and a translation, the
  // translation is shown divided by L (Tracking::length_scale).
  auto axis_label = [&](int c) {
    const std::string name = kTaskCoordinateNames[c];
    if (c < 3) return name + " [" + scale.prefix + "rad]";
    if (r.length_scale != 1) {
      const std::string factor = scale.prefix.empty() ? "" : scale.prefix.substr(0, scale.prefix.size() - 1) + ", ";
      return name + " / L [" + factor + "L = " + Short(r.length_scale) + " " + mechanism.length_unit + "]";
    }
    return name + " [" + scale.prefix + mechanism.length_unit + "]";
  };
  const char* colours[3] = {kNominalColour, kFaultedColour, kCorrectedColour};
  const std::string titles[3] = {"Nominal (no faults)", "Faulted, uncorrected", "Faulted, corrected"};
  const std::string subtitles[3] = {"θ̇ = M Sᵀ ẋ_d", "θ̇_cmd = M Sᵀ ẋ_d, realised as θ̇ = T Tᵀ θ̇_cmd",
                                    "θ̇ = T (S·J̄)⁺ ẋ_d"};
  for (int k = 0; k < 3; ++k) {
    Panel p;
    p.x0 = 10 + k * (left + plot + right) + left;
    p.y0 = top;
    p.size = plot;
    p.range = scale.range;
    p.factor = scale.factor;
    p.id = 10 + k;
    const double centre = p.x0 + plot / 2;
    const TrackCase& c = r.cases[k];
    svg.Text(centre, 90, titles[k], 13, "middle", "font-weight=\"bold\" fill=\"" + std::string(colours[k]) + "\"");
    svg.Text(centre, 107, subtitles[k], 12, "middle");
    svg.Text(centre, 124, "RMS error " + Short(c.rms_error, 3) + ", max " + Short(c.max_error, 3) + " " + r.unit,
             12, "middle");
    DrawAxes(svg, p, scale.step, axis_label(r.coordinates[0]), axis_label(r.coordinates[1]));
    std::vector<Vector2d> desired, traced;
    for (const Vector2d& d : r.desired) desired.push_back(p.P(d));
    for (const Vector2d& q : c.path)
      if (q.allFinite()) traced.push_back(p.P(q));
    // The desired spiral on top, dashed, so that a path that follows it shows through.
    svg.Raw(ClipOpen(p));
    svg.Poly(traced, false, Stroke(colours[k], 2.4));
    svg.Poly(desired, false, Stroke(kDesiredColour, 1.1, "4,4"));
    svg.Raw("</g>");
    const Vector2d start = p.P(Vector2d::Zero());
    svg.Circle(start.x(), start.y(), 3.5, "fill=\"#000000\" stroke=\"none\"");
  }
  double x = 10 + left;
  const double legend_y = top + plot + 72;
  LegendItem(svg, x, legend_y, kDesiredColour, "4,4", "desired spiral");
  LegendItem(svg, x, legend_y, kNominalColour, "", "traced: nominal");
  LegendItem(svg, x, legend_y, kFaultedColour, "", "traced: uncorrected");
  LegendItem(svg, x, legend_y, kCorrectedColour, "", "traced: corrected");
  svg.Circle(x + 4, legend_y - 4, 3.5, "fill=\"#000000\" stroke=\"none\"");
  svg.Text(x + 14, legend_y, "start", 12);
  svg.Write(out);
}

}  // namespace ocmb::io
