// `ocmb draw`: the mechanism at its pose in four parallel projections (
// docs/draw.md): base and payload outlines, the chains through their
// joints, each joint type with its own mark and axes, the payload frame, and
// the faults: a stuck joint in red with a cross, a free (torque-failed)
// actuator dashed, a lost chain as a grey ghost.
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "io/pictures/svg_builder.hpp"
#include "ocmb/io/pictures/mechanism_svg.hpp"
#include "ocmb/model/hexapod.hpp"
#include "ocmb/numerics/linalg.hpp"
#include "ocmb/units.hpp"

namespace ocmb::io {

using namespace svg;

const std::array<DrawingView, 4>& DrawingViews() {
  static const std::array<DrawingView, 4> views = {{
      {"iso", "Isometric, seen from +x −y +z", Vector3d(1, 1, 0).normalized(), Vector3d(-1, 1, 2).normalized(), -1, -1},
      {"front", "Front, looking along +y", Vector3d::UnitX(), Vector3d::UnitZ(), 0, 2},
      {"side", "Side, looking along −x", Vector3d::UnitY(), Vector3d::UnitZ(), 1, 2},
      {"top", "Top, looking down −z", Vector3d::UnitX(), Vector3d::UnitY(), 0, 1},
  }};
  return views;
}

namespace {

constexpr const char* kStuckColour = "#c8281e";
constexpr const char* kFreeColour = "#e08a00";
constexpr const char* kGhostColour = "#b4b4b4";
constexpr const char* kChainColour = "#3a3a3a";
constexpr const char* kBaseColour = "#8a8a8a";
constexpr const char* kPayloadColour = "#1f5fbf";

const char* TypeColour(JointType t) {
  switch (t) {
    case JointType::kRevolute: return "#1f5fbf";
    case JointType::kPrismatic: return "#6a3d9a";
    case JointType::kUniversal: return "#1e8c3a";
    case JointType::kSpherical: return "#127a7a";
    case JointType::kCylindrical: return "#a0522d";
  }
  return "#000000";
}

enum class JointState { kNormal, kStuck, kFree };

// A joint placed in space: its point (prismatic joints, which have none, sit
// halfway between their neighbours on the chain), axes, and fault state.
struct PlacedJoint {
  std::string name;  // CHAIN-JOINT, as faults spell it
  JointType type = JointType::kRevolute;
  Vector3d p_B = Vector3d::Zero();
  std::vector<Vector3d> axes_B;
  bool active = false;
  JointState state = JointState::kNormal;
  std::string stuck_axes;  // "" (all) or ".2" when one axis is stuck
};

struct PlacedChain {
  std::string name;
  bool lost = false;
  std::vector<PlacedJoint> joints;
};

struct Scene {
  std::vector<PlacedChain> chains;
  std::vector<Vector3d> base, payload;  // outline polygons, base frame
  Vector3d p_BO_B = Vector3d::Zero();
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
  double frame_length = 1;  // payload triad, length unit
};

// The convex hull of `points` in their best-fit plane, as a closed polygon in
// space (two points: the segment; one: the point).
std::vector<Vector3d> Outline(const std::vector<Vector3d>& points) {
  if (points.size() < 3) return points;
  Vector3d centre = Vector3d::Zero();
  for (const Vector3d& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Eigen::MatrixXd A(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) A.row(static_cast<Eigen::Index>(i)) = (points[i] - centre).transpose();
  const Svd svd = FullSvd(A);  // linalg's, compiled once
  const Vector3d e1 = svd.V.col(0), e2 = svd.V.col(1);
  std::vector<std::pair<Vector2d, Vector3d>> flat;
  for (const Vector3d& p : points) flat.push_back({Vector2d((p - centre).dot(e1), (p - centre).dot(e2)), p});
  std::sort(flat.begin(), flat.end(), [](const auto& a, const auto& b) {
    return a.first.x() < b.first.x() || (a.first.x() == b.first.x() && a.first.y() < b.first.y());
  });
  const auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  // Andrew's monotone chain.
  std::vector<std::pair<Vector2d, Vector3d>> hull(2 * flat.size());
  size_t k = 0;
  for (size_t i = 0; i < flat.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2].first, hull[k - 1].first, flat[i].first) <= 0) --k;
    hull[k++] = flat[i];
  }
  for (size_t i = flat.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2].first, hull[k - 1].first, flat[i - 1].first) <= 0) --k;
    hull[k++] = flat[i - 1];
  }
  std::vector<Vector3d> out;
  for (size_t i = 0; i + 1 < k; ++i) out.push_back(hull[i].second);
  return out;
}

Scene Place(const Mechanism& m, const FaultSet& faults) {
  Scene s;
  s.p_BO_B = m.p_BO_B;
  s.R_BP = m.R_BP;
  s.frame_length = 0.35 * m.characteristic_length;
  for (size_t c = 0; c < m.chains.size(); ++c) {
    const Chain& chain = m.chains[c];
    PlacedChain pc{chain.name, false, {}};
    for (const Joint& j : chain.joints) {
      PlacedJoint pj;
      pj.name = chain.name + "-" + j.name;
      pj.type = j.type;
      pj.active = j.IsActive();
      if (j.type != JointType::kSpherical)
        for (const Axis& a : j.axes) pj.axes_B.push_back(a.u_B);
      if (j.p_BJ_B) pj.p_B = *j.p_BJ_B;
      pc.joints.push_back(pj);
    }
    // Joints without a point: halfway between the nearest placed neighbours
    // (the payload origin after the last one).
    for (size_t i = 0; i < chain.joints.size(); ++i) {
      if (chain.joints[i].p_BJ_B) continue;
      std::optional<Vector3d> before, after;
      for (size_t b = i; b-- > 0;)
        if (chain.joints[b].p_BJ_B) { before = *chain.joints[b].p_BJ_B; break; }
      for (size_t a = i + 1; a < chain.joints.size() && !after; ++a)
        if (chain.joints[a].p_BJ_B) after = *chain.joints[a].p_BJ_B;
      if (!after) after = m.p_BO_B;
      const Vector3d axis = chain.joints[i].axes.front().u_B;
      pc.joints[i].p_B = before ? Vector3d(0.5 * (*before + *after)) : Vector3d(*after - 0.5 * m.characteristic_length * axis);
    }
    for (const Fault& f : faults) {
      if (f.chain != static_cast<int>(c)) continue;
      if (f.kind == FaultKind::kLost) pc.lost = true;
      if (f.joint < 0) continue;
      PlacedJoint& pj = pc.joints[static_cast<size_t>(f.joint)];
      if (f.kind == FaultKind::kTorque) pj.state = JointState::kFree;
      if (f.kind == FaultKind::kStuck) {
        const bool more = pj.state == JointState::kStuck;
        pj.state = JointState::kStuck;
        const std::string axis = f.axis < 0 ? "" : "." + std::to_string(f.axis + 1);
        pj.stuck_axes = more && (pj.stuck_axes.empty() || axis.empty()) ? "" : pj.stuck_axes + axis;
      }
    }
    if (!pc.joints.empty()) {
      s.base.push_back(pc.joints.front().p_B);
      s.payload.push_back(pc.joints.back().p_B);
    }
    s.chains.push_back(pc);
  }
  s.base = Outline(s.base);
  s.payload = Outline(s.payload);
  return s;
}

// One view in a panel: a parallel projection onto (right, up), scaled and centred.
struct Projection {
  DrawingView view;
  double scale = 1;           // px per length unit
  Vector2d centre_px, centre; // panel centre (px) and the projected point drawn there
  Vector2d operator()(const Vector3d& p_B) const {
    const Vector2d q(p_B.dot(view.right), p_B.dot(view.up));
    return Vector2d(centre_px.x() + scale * (q.x() - centre.x()), centre_px.y() - scale * (q.y() - centre.y()));
  }
  // The page direction of a unit vector, px per length unit.
  Vector2d Direction(const Vector3d& u_B) const { return Vector2d(u_B.dot(view.right), -u_B.dot(view.up)); }
};

std::vector<Vector3d> AllPoints(const Scene& s) {
  std::vector<Vector3d> points{s.p_BO_B};
  for (const PlacedChain& c : s.chains)
    for (const PlacedJoint& j : c.joints) points.push_back(j.p_B);
  for (int i = 0; i < 3; ++i) points.push_back(s.p_BO_B + s.frame_length * s.R_BP.col(i));
  return points;
}

struct Box {
  Vector2d lo = Vector2d::Constant(1e300), hi = Vector2d::Constant(-1e300);
};
Box Bounds(const Scene& s, const DrawingView& v) {
  Box b;
  for (const Vector3d& p : AllPoints(s)) {
    const Vector2d q(p.dot(v.right), p.dot(v.up));
    b.lo = b.lo.cwiseMin(q);
    b.hi = b.hi.cwiseMax(q);
  }
  return b;
}

std::string Cls(const std::string& names, const std::string& view) {
  return "class=\"" + names + "\" data-view=\"" + view + "\"";
}

void DrawPolygon(Svg& svg, const Projection& pr, const std::vector<Vector3d>& points, const std::string& style) {
  std::vector<Vector2d> page;
  for (const Vector3d& p : points) page.push_back(pr(p));
  svg.Poly(page, page.size() >= 3, style);
}

void DrawAxisLines(Svg& svg, const Projection& pr, const PlacedJoint& j, const Vector2d& at, const char* colour) {
  for (const Vector3d& u : j.axes_B) {
    const Vector2d d = pr.Direction(u);
    if (d.norm() < 0.15) continue;  // nearly along the line of sight: the mark alone shows it
    const Vector2d a = at - 20 * d, b = at + 20 * d;
    svg.Line(a.x(), a.y(), b.x(), b.y(), Stroke(colour, 1.6) + " class=\"axis\"");
  }
}

void DrawJoint(Svg& svg, const Projection& pr, const PlacedJoint& j, bool ghost) {
  const Vector2d at = pr(j.p_B);
  const std::string state = ghost ? " ghost" : j.state == JointState::kStuck ? " stuck" : j.state == JointState::kFree ? " free" : "";
  const std::string cls = Cls("joint " + ToString(j.type) + (j.active ? " active" : "") + state, pr.view.name) +
                          " data-joint=\"" + XmlEscape(j.name) + "\"";
  const bool free = j.state == JointState::kFree && !ghost;
  const char* colour = ghost                              ? kGhostColour
                       : j.state == JointState::kStuck ? kStuckColour
                       : free                          ? kFreeColour
                                                       : TypeColour(j.type);
  const std::string fill = j.active && !ghost && !free ? colour : "#ffffff";
  const std::string dash = free ? "3,2" : "";
  if (!ghost && j.type != JointType::kPrismatic) DrawAxisLines(svg, pr, j, at, colour);
  switch (j.type) {
    case JointType::kPrismatic: {
      // A sleeve along the axis; dashed when the actuator is free.
      Vector2d d = pr.Direction(j.axes_B.front());
      if (d.norm() < 0.15) d = Vector2d(1, 0);
      d.normalize();
      const Vector2d a = at - 11 * d, b = at + 11 * d;
      svg.Line(a.x(), a.y(), b.x(), b.y(), cls + " " + Stroke(colour, 7, free ? "4,3" : "") + " stroke-linecap=\"butt\"");
      break;
    }
    case JointType::kUniversal:
      svg.Rect(at.x() - 4.5, at.y() - 4.5, 9, 9, cls + " " + Stroke(colour, 1.8, dash, fill));
      break;
    case JointType::kCylindrical:
      svg.Circle(at.x(), at.y(), 5, cls + " " + Stroke(colour, 3, dash, fill));
      break;
    case JointType::kSpherical:
      svg.Circle(at.x(), at.y(), 4.5, cls + " " + Stroke(colour, 1.5, "", ghost ? "#ffffff" : colour));
      break;
    case JointType::kRevolute:
      svg.Circle(at.x(), at.y(), 5.5, cls + " " + Stroke(colour, 2, dash, fill));
      break;
  }
  if (j.state == JointState::kStuck && !ghost) {
    svg.Line(at.x() - 7, at.y() - 7, at.x() + 7, at.y() + 7, Stroke(kStuckColour, 2.2));
    svg.Line(at.x() - 7, at.y() + 7, at.x() + 7, at.y() - 7, Stroke(kStuckColour, 2.2));
  }
}

void DrawChain(Svg& svg, const Projection& pr, const PlacedChain& c) {
  std::vector<Vector2d> page;
  for (const PlacedJoint& j : c.joints) page.push_back(pr(j.p_B));
  const std::string style = c.lost ? Stroke(kGhostColour, 2.5) + " stroke-opacity=\"0.8\"" : Stroke(kChainColour, 2);
  svg.Poly(page, false, Cls(c.lost ? "chain ghost" : "chain", pr.view.name) + " data-chain=\"" + XmlEscape(c.name) +
                            "\" " + style + " stroke-linejoin=\"round\"");
  for (const PlacedJoint& j : c.joints) DrawJoint(svg, pr, j, c.lost);
}

void DrawFrame(Svg& svg, const Projection& pr, const Scene& s) {
  static const char* const colours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  const Vector2d o = pr(s.p_BO_B);
  for (int i = 0; i < 3; ++i) {
    const Vector2d tip = pr(s.p_BO_B + s.frame_length * s.R_BP.col(i));
    if ((tip - o).norm() < 3) continue;
    svg.Line(o.x(), o.y(), tip.x(), tip.y(), Stroke(colours[i], 2) + " stroke-linecap=\"round\"");
  }
  svg.Circle(o.x(), o.y(), 3, Cls("pose", pr.view.name) + " fill=\"#000000\" stroke=\"none\"");
}

// Chain names beside their ground ends, pushed outwards from the base's centre
// and, where two would overlap, along until they do not.
void LabelChains(Svg& svg, const Projection& pr, const Scene& s, const Vector2d& lo, const Vector2d& hi) {
  Vector2d centre = Vector2d::Zero();
  int n = 0;
  for (const PlacedChain& c : s.chains) {
    if (c.joints.empty()) continue;
    centre += pr(c.joints.front().p_B);
    ++n;
  }
  if (n == 0) return;
  centre /= n;
  std::vector<std::array<double, 4>> placed;  // x0, y0, x1, y1
  for (const PlacedChain& c : s.chains) {
    if (c.joints.empty()) continue;
    const Vector2d at = pr(c.joints.front().p_B);
    Vector2d out = at - centre;
    out = out.norm() > 1 ? Vector2d(out.normalized()) : Vector2d(0, 1);
    const double w = TextWidth(c.name, 11), h = 11;
    // Beside the mark on the side facing away from the centre: start-anchored
    // to the right, end-anchored to the left, centred above or below.
    Vector2d p = at + 13 * out;
    double left = p.x() - w / 2;
    if (out.x() > 0.35) left = p.x();
    if (out.x() < -0.35) left = p.x() - w;
    double base = p.y() + (out.y() > 0.35 ? h : out.y() < -0.35 ? 0 : 4);
    const double first_base = base;
    left = std::clamp(left, lo.x() + 3, hi.x() - w - 3);
    // Clear of the labels placed so far, where it will stand (inside the panel): the first
    // free line of 0, +1, −1, +2, −2, … label heights from its place.
    const auto clamped = [&](double y) { return std::clamp(y, lo.y() + h + 2, hi.y() - 4); };
    const auto clashes = [&](double y) {
      const std::array<double, 4> box = {left - 2, y - h, left + w + 2, y + 3};
      return std::any_of(placed.begin(), placed.end(), [&](const auto& b) {
        return box[0] < b[2] && b[0] < box[2] && box[1] < b[3] && b[1] < box[3];
      });
    };
    const double wanted = base;
    base = clamped(wanted);
    for (int k = 1; k <= 12 && clashes(base); ++k) base = clamped(wanted + (k % 2 ? 1 : -1) * 13.0 * ((k + 1) / 2));
    p = Vector2d(left + w / 2, base);
    if (std::abs(base - first_base) > 1) {  // moved off its mark by another label: a leader line to the mark
      const Vector2d end(std::clamp(at.x(), left, left + w), base < at.y() ? base + 2 : base - h);
      const Vector2d from = at + 6 * (end - at).normalized();
      svg.Line(from.x(), from.y(), end.x(), end.y(), Stroke("#9a9a9a", 0.8));
    }
    placed.push_back({left - 2, base - h, left + w + 2, base + 3});
    svg.Text(p.x(), p.y(), c.name, 11, "middle",
             Cls("chain-name", pr.view.name) + " fill=\"" + (c.lost ? "#8a8a8a" : "#202020") + "\"");
  }
}

// Ticks in the length unit along the panel's bottom and left edges (orthographic views).
void DrawTicks(Svg& svg, const Projection& pr, double x0, double y0, double w, double h, const std::string& unit) {
  const char* names[3] = {"x", "y", "z"};
  const double units_wide = w / pr.scale, step = NiceStep(units_wide / 1.6);
  const Vector2d lo(pr.centre.x() - (pr.centre_px.x() - x0) / pr.scale, pr.centre.y() - (y0 + h - pr.centre_px.y()) / pr.scale);
  const Vector2d hi(lo.x() + w / pr.scale, lo.y() + h / pr.scale);
  for (double v = std::ceil(lo.x() / step) * step; v <= hi.x() + 1e-12; v += step) {
    const double x = pr.centre_px.x() + pr.scale * (v - pr.centre.x());
    svg.Line(x, y0 + h, x, y0 + h + 4, Stroke("#333333", 1));
    svg.Text(x, y0 + h + 15, TickLabel(v, step), 10, "middle");
  }
  for (double v = std::ceil(lo.y() / step) * step; v <= hi.y() + 1e-12; v += step) {
    const double y = pr.centre_px.y() - pr.scale * (v - pr.centre.y());
    svg.Line(x0 - 4, y, x0, y, Stroke("#333333", 1));
    svg.Text(x0 - 6, y + 3.5, TickLabel(v, step), 10, "end");
  }
  svg.Text(x0 + w / 2, y0 + h + 29, std::string(names[pr.view.horizontal]) + " [" + unit + "]", 11, "middle");
  const double yx = x0 - 38, yy = y0 + h / 2;
  svg.Text(yx, yy, std::string(names[pr.view.vertical]) + " [" + unit + "]", 11, "middle",
           "transform=\"rotate(-90 " + Px(yx) + " " + Px(yy) + ")\"");
}

// The isometric view's units: a scale bar and the base axes.
void DrawScaleBar(Svg& svg, const Projection& pr, double x0, double y0, double h, const std::string& unit) {
  const double step = NiceStep(90 / pr.scale * 2.5);
  const double length = step * pr.scale, y = y0 + h - 12;
  svg.Line(x0 + 12, y, x0 + 12 + length, y, Stroke("#333333", 2));
  svg.Line(x0 + 12, y - 4, x0 + 12, y + 4, Stroke("#333333", 1.5));
  svg.Line(x0 + 12 + length, y - 4, x0 + 12 + length, y + 4, Stroke("#333333", 1.5));
  svg.Text(x0 + 12 + length / 2, y - 6, TickLabel(step, step) + " " + unit, 10, "middle");
  // Base axes x, y, z as seen in the view.
  const Vector2d o(x0 + 12 + length + 46, y - 4);
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const Vector2d d = pr.Direction(Vector3d::Unit(i)) * 18;
    svg.Line(o.x(), o.y(), o.x() + d.x(), o.y() + d.y(), Stroke("#555555", 1.2));
    svg.Text(o.x() + 1.35 * d.x(), o.y() + 1.35 * d.y() + 3.5, names[i], 10, "middle", "fill=\"#555555\"");
  }
}

std::string FaultWords(const Mechanism& m, const FaultSet& faults) {
  std::string s;
  for (const Fault& f : faults) s += (s.empty() ? "" : ", ") + FaultName(m, f);
  return s.empty() ? "none" : s;
}

}  // namespace

namespace {

constexpr double kPanelW = 440, kPanelH = 360, kLeft = 62, kGap = 62, kTop = 78, kRowGap = 74;
constexpr double kWidth = kLeft + 2 * kPanelW + kGap + 20;

// View `i` of the drawing in its panel, on the common `scale`.
void DrawView(Svg& svg, const Scene& scene, const Mechanism& mechanism, size_t i, double scale) {
  const DrawingView& v = DrawingViews()[i];
  const double x0 = kLeft + static_cast<double>(i % 2) * (kPanelW + kGap);
  const double y0 = kTop + static_cast<double>(i / 2) * (kPanelH + kRowGap);
  const Box b = Bounds(scene, v);
  const Projection pr{v, scale, Vector2d(x0 + kPanelW / 2, y0 + kPanelH / 2), 0.5 * (b.lo + b.hi)};
  svg.Text(x0 + kPanelW / 2, y0 - 8, v.title, 13, "middle");
  svg.Raw("<defs><clipPath id=\"view" + std::to_string(i) + "\"><rect x=\"" + Px(x0) + "\" y=\"" + Px(y0) +
          "\" width=\"" + Px(kPanelW) + "\" height=\"" + Px(kPanelH) + "\"/></clipPath></defs>");
  svg.Rect(x0, y0, kPanelW, kPanelH, "fill=\"#fbfbfb\" stroke=\"#333333\" stroke-width=\"1\"");
  svg.Raw("<g clip-path=\"url(#view" + std::to_string(i) + ")\">");
  if (scene.base.size() >= 2)
    DrawPolygon(svg, pr, scene.base, Cls("base", v.name) + " " + Stroke(kBaseColour, 1.5, "", "#e6e6e6") +
                                         " fill-opacity=\"0.7\"");
  for (const PlacedChain& c : scene.chains)
    if (c.lost) DrawChain(svg, pr, c);
  if (scene.payload.size() >= 2)
    DrawPolygon(svg, pr, scene.payload, Cls("payload", v.name) + " " + Stroke(kPayloadColour, 1.5, "", "#cfe0f5") +
                                            " fill-opacity=\"0.55\"");
  for (const PlacedChain& c : scene.chains)
    if (!c.lost) DrawChain(svg, pr, c);
  DrawFrame(svg, pr, scene);
  if (v.horizontal < 0 || v.name == "top") LabelChains(svg, pr, scene, Vector2d(x0, y0), Vector2d(x0 + kPanelW, y0 + kPanelH));
  svg.Raw("</g>");
  if (v.horizontal >= 0) DrawTicks(svg, pr, x0, y0, kPanelW, kPanelH, mechanism.length_unit);
  else DrawScaleBar(svg, pr, x0, y0, kPanelH, mechanism.length_unit);
}

// The legend: the joint types present, then the faults, the base, the payload and its frame; from y down.
double DrawLegend(Svg& svg, const Scene& scene, double y) {
  svg.Text(kLeft, y, "Legend", 13, "start", "font-weight=\"bold\"");
  std::set<JointType> types;
  for (const PlacedChain& c : scene.chains)
    for (const PlacedJoint& j : c.joints) types.insert(j.type);
  double x = kLeft + 70;
  const auto item = [&](const std::string& text, const std::function<void(double, double)>& mark) {
    const double w = 30 + TextWidth(text, 12) + 22;
    if (x + w > kWidth - 10) {
      x = kLeft + 70;
      y += 22;
    }
    mark(x + 10, y - 4);
    svg.Text(x + 24, y, text, 12);
    x += w;
  };
  for (JointType t : types) {
    const char* colour = TypeColour(t);
    item(ToString(t), [&](double cx, double cy) {
      if (t == JointType::kPrismatic) svg.Line(cx - 9, cy, cx + 9, cy, Stroke(colour, 7));
      else if (t == JointType::kUniversal) svg.Rect(cx - 4.5, cy - 4.5, 9, 9, Stroke(colour, 1.8, "", "#ffffff"));
      else if (t == JointType::kCylindrical) svg.Circle(cx, cy, 5, Stroke(colour, 3, "", "#ffffff"));
      else if (t == JointType::kSpherical) svg.Circle(cx, cy, 4.5, Stroke(colour, 1.5, "", colour));
      else svg.Circle(cx, cy, 5, Stroke(colour, 1.8, "", "#ffffff"));
    });
  }
  if (types.count(JointType::kRevolute) || types.count(JointType::kUniversal) || types.count(JointType::kCylindrical)) {
    item("filled: active, open: passive", [&](double cx, double cy) {
      svg.Circle(cx - 7, cy, 5, Stroke(TypeColour(JointType::kRevolute), 2, "", TypeColour(JointType::kRevolute)));
      svg.Circle(cx + 5, cy, 5, Stroke(TypeColour(JointType::kRevolute), 2, "", "#ffffff"));
    });
    item("joint axis", [&](double cx, double cy) { svg.Line(cx - 10, cy, cx + 10, cy, Stroke("#555555", 1.6)); });
  }
  bool stuck = false, free = false, lost = false;
  std::string stuck_names, free_names, lost_names;
  for (const PlacedChain& c : scene.chains) {
    if (c.lost) lost_names += (lost_names.empty() ? "" : ", ") + c.name;
    for (const PlacedJoint& j : c.joints) {
      if (j.state == JointState::kStuck) stuck_names += (stuck_names.empty() ? "" : ", ") + j.name + j.stuck_axes;
      if (j.state == JointState::kFree) free_names += (free_names.empty() ? "" : ", ") + j.name;
    }
  }
  stuck = !stuck_names.empty(), free = !free_names.empty(), lost = !lost_names.empty();
  x = kLeft + 70;
  y += 24;
  if (stuck)
    item("stuck: " + stuck_names, [&](double cx, double cy) {
      svg.Line(cx - 7, cy - 7, cx + 7, cy + 7, Stroke(kStuckColour, 2.2));
      svg.Line(cx - 7, cy + 7, cx + 7, cy - 7, Stroke(kStuckColour, 2.2));
    });
  if (free)
    item("free actuator (torque failure), dashed: " + free_names,
         [&](double cx, double cy) { svg.Circle(cx, cy, 5.5, Stroke(kFreeColour, 2, "3,2", "#ffffff")); });
  if (lost)
    item("lost chain, grey: " + lost_names, [&](double cx, double cy) { svg.Line(cx - 10, cy, cx + 10, cy, Stroke(kGhostColour, 2.5)); });
  if (!stuck && !free && !lost) item("no faults", [](double, double) {});
  item("base", [&](double cx, double cy) { svg.Rect(cx - 9, cy - 5, 18, 10, Stroke(kBaseColour, 1.5, "", "#e6e6e6")); });
  item("payload", [&](double cx, double cy) { svg.Rect(cx - 9, cy - 5, 18, 10, Stroke(kPayloadColour, 1.5, "", "#cfe0f5")); });
  item("payload frame x, y, z at the pose", [&](double cx, double cy) {
    svg.Line(cx - 10, cy + 4, cx - 2, cy - 4, Stroke("#d62728", 2));
    svg.Line(cx - 2, cy + 4, cx + 5, cy - 4, Stroke("#2ca02c", 2));
    svg.Line(cx + 4, cy + 4, cx + 11, cy - 4, Stroke("#1f77b4", 2));
  });
  return y;
}

}  // namespace

void WriteMechanismSvg(const Mechanism& mechanism, const FaultSet& faults, std::ostream& out) {
  const Scene scene = Place(mechanism, faults);
  Svg svg(kWidth, 0);
  svg.Text(kWidth / 2, 26, "The mechanism: " + mechanism.name, 17, "middle", "font-weight=\"bold\"");
  const Vector3d rpy = RpyFromRotation(mechanism.R_BP) / kRadiansPerDegree;
  char pose[200];
  std::snprintf(pose, sizeof pose, "payload origin [%s, %s, %s] %s, rpy [%s, %s, %s]°", Short(mechanism.p_BO_B.x()).c_str(),
                Short(mechanism.p_BO_B.y()).c_str(), Short(mechanism.p_BO_B.z()).c_str(), mechanism.length_unit.c_str(),
                Short(rpy.x()).c_str(), Short(rpy.y()).c_str(), Short(rpy.z()).c_str());
  svg.Text(kWidth / 2, 46, std::string(pose) + "; faults: " + FaultWords(mechanism, faults), 12, "middle");

  // One scale for all four views, so that lengths compare between them.
  const double inner_w = kPanelW - 50, inner_h = kPanelH - 50;
  double scale = 1e300;
  for (const DrawingView& v : DrawingViews()) {
    const Box b = Bounds(scene, v);
    const Vector2d extent = (b.hi - b.lo).cwiseMax(Vector2d::Constant(1e-9 * mechanism.characteristic_length));
    scale = std::min({scale, inner_w / extent.x(), inner_h / extent.y()});
  }
  if (!std::isfinite(scale) || scale <= 0) scale = 1;
  for (size_t i = 0; i < DrawingViews().size(); ++i) DrawView(svg, scene, mechanism, i, scale);
  const double y = DrawLegend(svg, scene, kTop + 2 * kPanelH + kRowGap + 62);
  svg.GrowTo(y + 18);
  svg.Write(out);
}

}  // namespace ocmb::io
