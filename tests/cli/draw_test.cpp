// `ocmb draw` run as a user would: every SVG is checked by tests/checks/svg_check.py,
// then its joint marks are compared with an independent projection of the
// file's own points, and its fault marks with the faults asked for.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "svg_util.hpp"
#include "uw_points.hpp"

using ocmb::test::Run;
using ocmb::test::Svg;

namespace {

using ocmb::test::Vec3;

struct Mark {
  std::string cls, view, joint;
  double cx = 0, cy = 0;
};

std::string Attribute(const std::string& element, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(element, m, std::regex(" " + name + "=\"([^\"]*)\""))) return "";
  return m[1];
}

// Every <circle> or <rect> joint mark, with its centre.
std::vector<Mark> JointMarks(const std::string& svg) {
  std::vector<Mark> marks;
  const std::regex element("<(circle|rect|line)[^>]*class=\"joint [^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element); it != std::sregex_iterator(); ++it) {
    const std::string e = it->str();
    Mark m{Attribute(e, "class"), Attribute(e, "data-view"), Attribute(e, "data-joint")};
    if ((*it)[1] == "circle") {
      m.cx = std::stod(Attribute(e, "cx"));
      m.cy = std::stod(Attribute(e, "cy"));
    } else if ((*it)[1] == "rect") {
      m.cx = std::stod(Attribute(e, "x")) + std::stod(Attribute(e, "width")) / 2;
      m.cy = std::stod(Attribute(e, "y")) + std::stod(Attribute(e, "height")) / 2;
    } else {
      m.cx = (std::stod(Attribute(e, "x1")) + std::stod(Attribute(e, "x2"))) / 2;
      m.cy = (std::stod(Attribute(e, "y1")) + std::stod(Attribute(e, "y2"))) / 2;
    }
    marks.push_back(m);
  }
  return marks;
}

// The page axes of each view, as docs/draw.md states them: isometric from
// (1, −1, 1), front along +y, side along −x, top down −z.
const std::map<std::string, std::array<Vec3, 2>>& Views() {
  static const double a = 1 / std::sqrt(2.0), b = 1 / std::sqrt(6.0);
  static const std::map<std::string, std::array<Vec3, 2>> views = {
      {"iso", {{{a, a, 0}, {-b, b, 2 * b}}}},
      {"front", {{{1, 0, 0}, {0, 0, 1}}}},
      {"side", {{{0, 1, 0}, {0, 0, 1}}}},
      {"top", {{{1, 0, 0}, {0, 1, 0}}}}};
  return views;
}

double Dot(const Vec3& u, const Vec3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

// Fits page = offset + s (right·p, −up·p) over the marks of `view` whose joint
// has a known point, checks that every mark lies within 0.02 px of it, and returns s.
double CheckProjection(const std::vector<Mark>& marks, const std::map<std::string, Vec3>& points, const std::string& view) {
  const auto& [right, up] = Views().at(view);
  std::vector<std::array<double, 4>> pairs;  // q.x, q.y, page x, page y
  for (const Mark& m : marks) {
    if (m.view != view || !points.count(m.joint)) continue;
    const Vec3& p = points.at(m.joint);
    pairs.push_back({Dot(p, right), -Dot(p, up), m.cx, m.cy});
  }
  REQUIRE(pairs.size() >= 3);
  std::array<double, 4> mean{};
  for (const auto& q : pairs)
    for (int i = 0; i < 4; ++i) mean[i] += q[i] / static_cast<double>(pairs.size());
  double num = 0, den = 0;
  for (const auto& q : pairs) {
    num += (q[0] - mean[0]) * (q[2] - mean[2]) + (q[1] - mean[1]) * (q[3] - mean[3]);
    den += (q[0] - mean[0]) * (q[0] - mean[0]) + (q[1] - mean[1]) * (q[1] - mean[1]);
  }
  const double s = num / den;
  REQUIRE(s > 0);
  for (const auto& q : pairs) {
    INFO(view << ": page (" << q[2] << ", " << q[3] << ")");
    CHECK(std::abs(mean[2] + s * (q[0] - mean[0]) - q[2]) < 0.02);
    CHECK(std::abs(mean[3] + s * (q[1] - mean[1]) - q[3]) < 0.02);
  }
  return s;
}

// The strut points of uw_hexapod.yaml in the base frame: base points as
// written, top points moved by the pose (rpy 0).
std::map<std::string, Vec3> HexapodPoints() {
  const ocmb::test::UwHexapod h = ocmb::test::ReadUwHexapod();
  std::map<std::string, Vec3> points;
  for (const auto& s : h.struts) {
    points[s.name + "-base"] = s.base;
    points[s.name + "-top"] = {s.top[0] + h.position[0], s.top[1] + h.position[1], s.top[2] + h.position[2]};
  }
  return points;
}

const Mark* Find(const std::vector<Mark>& marks, const std::string& joint, const std::string& view) {
  for (const Mark& m : marks)
    if (m.joint == joint && m.view == view) return &m;
  return nullptr;
}

bool HasClass(const Mark* m, const std::string& c) {
  return m && (" " + m->cls + " ").find(" " + c + " ") != std::string::npos;
}

}  // namespace

TEST_CASE("draw: the hexapod's joints sit where an independent projection of the file's points puts them",
          "[draw]") {
  const std::string svg = Svg("draw mechanisms/uw_hexapod.yaml -o", "draw_uw.svg");
  const std::vector<Mark> marks = JointMarks(svg);
  const auto points = HexapodPoints();
  std::vector<double> scales;
  for (const auto& [view, axes] : Views()) scales.push_back(CheckProjection(marks, points, view));
  for (double s : scales) CHECK(s == Approx(scales.front()).epsilon(1e-3));  // one scale for every view
  // 6 struts × 3 joints × 4 views, the actuators as sleeves halfway along each strut.
  CHECK(marks.size() == 72);
  const Mark* actuator = Find(marks, "strut1-actuator", "front");
  const Mark *base = Find(marks, "strut1-base", "front"), *top = Find(marks, "strut1-top", "front");
  REQUIRE((actuator && base && top));
  CHECK(actuator->cx == Approx((base->cx + top->cx) / 2).margin(0.02));
  CHECK(actuator->cy == Approx((base->cy + top->cy) / 2).margin(0.02));
  CHECK(HasClass(actuator, "prismatic"));
  CHECK(HasClass(actuator, "active"));
  CHECK(HasClass(base, "spherical"));
  CHECK(svg.find("Isometric") != std::string::npos);
  CHECK(svg.find("x [in]") != std::string::npos);
  CHECK(svg.find("z [in]") != std::string::npos);
  CHECK(svg.find("no faults") != std::string::npos);
}

TEST_CASE("draw: a stuck joint, a free actuator and a lost strut are marked, and only they", "[draw]") {
  const std::string svg =
      Svg("draw mechanisms/uw_hexapod.yaml --fail strut4-top,strut2-actuator:torque,strut6:lost -o", "draw_faults.svg");
  const std::vector<Mark> marks = JointMarks(svg);
  for (const auto& [view, axes] : Views()) {
    CHECK(HasClass(Find(marks, "strut4-top", view), "stuck"));
    CHECK(HasClass(Find(marks, "strut2-actuator", view), "free"));
    for (const char* joint : {"strut6-base", "strut6-actuator", "strut6-top"})
      CHECK(HasClass(Find(marks, joint, view), "ghost"));
  }
  int stuck = 0, free = 0, ghost = 0;
  for (const Mark& m : marks) {
    stuck += HasClass(&m, "stuck");
    free += HasClass(&m, "free");
    ghost += HasClass(&m, "ghost");
  }
  CHECK(stuck == 4);
  CHECK(free == 4);
  CHECK(ghost == 12);
  // The lost strut's line is the ghost, the others are not; the free sleeve is dashed.
  CHECK(std::regex_search(svg, std::regex("class=\"chain ghost\" data-view=\"iso\" data-chain=\"strut6\"")));
  CHECK(!std::regex_search(svg, std::regex("class=\"chain ghost\"[^>]*data-chain=\"strut[1-5]\"")));
  CHECK(std::regex_search(svg, std::regex("class=\"joint prismatic active free\"[^>]*stroke-dasharray")));
  CHECK(svg.find("stuck: strut4-top") != std::string::npos);
  CHECK(svg.find("strut2-actuator") != std::string::npos);
  CHECK(svg.find("lost chain, grey: strut6") != std::string::npos);
}

TEST_CASE("draw: a general chain (the five-bar) with its revolute joints and their axes", "[draw]") {
  const std::string svg = Svg("draw mechanisms/planar_five_bar.yaml --fail right-c -o", "draw_five_bar.svg");
  const std::vector<Mark> marks = JointMarks(svg);
  // The points as the file writes them (planar_five_bar.yaml).
  const std::map<std::string, Vec3> points = {{"left-a", {0, 0, 0}},   {"left-b", {0.1, 0.6, 0}},
                                              {"right-c", {0.9, 0, 0}}, {"right-d", {1.0, 0.55, 0}},
                                              {"right-e", {0.5, 0.8, 0}}};
  CheckProjection(marks, points, "top");
  CheckProjection(marks, points, "iso");
  CHECK(HasClass(Find(marks, "right-c", "top"), "stuck"));
  CHECK(HasClass(Find(marks, "left-a", "top"), "active"));
  CHECK(!HasClass(Find(marks, "left-b", "top"), "active"));
  // Axes along z: drawn in the front view (vertical), not in the top view (along the line of sight).
  const std::regex axis("<line[^>]*class=\"axis\"");
  const auto axes = std::distance(std::sregex_iterator(svg.begin(), svg.end(), axis), std::sregex_iterator());
  CHECK(axes == 15);  // five revolute axes in iso, front and side; none seen end-on from the top
  CHECK(svg.find(">left<") != std::string::npos);
  CHECK(svg.find(">right<") != std::string::npos);
  CHECK(svg.find("revolute") != std::string::npos);
}

TEST_CASE("draw: the grasp's spherical contacts, a free finger joint and a lost finger", "[draw]") {
  const std::string svg = Svg(
      "draw mechanisms/three_finger_grasp.yaml --fail finger2-flex1,finger3-abduct:torque,finger1:lost -o",
      "draw_grasp.svg");
  const std::vector<Mark> marks = JointMarks(svg);
  CHECK(HasClass(Find(marks, "finger1-contact", "top"), "ghost"));
  CHECK(HasClass(Find(marks, "finger2-contact", "top"), "spherical"));
  CHECK(HasClass(Find(marks, "finger2-flex1", "top"), "stuck"));
  CHECK(HasClass(Find(marks, "finger3-abduct", "top"), "free"));
  CHECK(std::regex_search(svg, std::regex("data-joint=\"finger3-abduct\"[^>]*stroke-dasharray")));
}

TEST_CASE("draw: bad input exits 2 with a located message", "[draw]") {
  const auto unknown = Run("draw mechanisms/uw_hexapod.yaml --fail strut9-top -o /dev/null");
  CHECK(unknown.code == 2);
  CHECK(unknown.err.find("--fail strut9-top") != std::string::npos);
  const auto missing = Run("draw mechanisms/no_such.yaml -o /dev/null");
  CHECK(missing.code == 2);
  CHECK(missing.err.find("no_such.yaml") != std::string::npos);
  const auto folder = Run("draw mechanisms/uw_hexapod.yaml -o /no/such/folder/x.svg");
  CHECK(folder.code == 2);
  CHECK(folder.err.find("cannot write") != std::string::npos);
}
