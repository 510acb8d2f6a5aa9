// `ocmb map` run as a user would: each cell's order is what `ocmb scan` says
// of a file whose pose is moved to that cell's pose (another path through the
// loader), blank cells are exactly those an independent strut-length
// computation puts outside the stroke, and the SVG shows the same cells.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "svg_util.hpp"
#include "uw_points.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::Slurp;
using ocmb::test::TempPath;

namespace {

const char* const kPose = "pose: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}";
const char* const kTask = "task: {required: [rx, ry]}";

// The UW hexapod with a manipulability threshold between the worst single
// stuck-actuator ratios of the slice (0.8159 … 0.8165), so that the order is 1
// at some poses and 0 at others; home at the file's pose, L fixed.
std::string ThresholdFile() {
  std::string text = Slurp(std::string(ocmb::test::kSourceDir) + "/mechanisms/uw_hexapod.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace(kTask, "task: {required: [rx, ry], min_manipulability_ratio: 0.8163}");
  replace("\n  stroke: 0.025\n", "\n  stroke: 0.025\n  home: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}\n");
  replace("units: {length: in, angle: deg}\n", "units: {length: in, angle: deg}\ncharacteristic_length: 4\n");
  const std::string path = TempPath("map_threshold.yaml");
  std::ofstream(path) << text;
  return path;
}

// That file with its pose moved to `position`.
std::string MovedFile(const std::string& base, const json& position, const std::string& name) {
  std::string text = Slurp(base);
  const size_t at = text.find(kPose);
  REQUIRE(at != std::string::npos);
  char pose[160];
  std::snprintf(pose, sizeof pose, "pose: {position: [%.12g, %.12g, %.12g], rpy: [0, 0, 0]}", position[0].get<double>(),
                position[1].get<double>(), position[2].get<double>());
  text.replace(at, std::string(kPose).size(), pose);
  const std::string path = TempPath(name);
  std::ofstream(path) << text;
  return path;
}

json MapJson(const std::string& args) {
  const auto r = Run("map " + args + " --format json");
  INFO(args << "\n" << r.err);
  REQUIRE(r.code == 0);
  return json::parse(r.out);
}

}  // namespace

TEST_CASE("map: each cell's order is what ocmb scan says at that cell's pose", "[map]") {
  const std::string file = ThresholdFile();
  const json map = MapJson("'" + file + "' --axes x,y --grid 7 --kinds stuck --only '*-actuator' --max-faults 1 --threads 1");
  CHECK(map["format"] == "ocmb-map");
  CHECK(map["axes"] == json({"x", "y"}));
  CHECK(map["figure"] == "fault_tolerance_order");
  REQUIRE(map["cells"].size() == 49);
  int ones = 0, zeros = 0;
  for (const json& c : map["cells"]) {
    if (!c["within_stroke"].get<bool>()) continue;
    // Every other cell (every one would take long); both orders occur among them.
    if ((c["row"].get<int>() + c["column"].get<int>()) % 2 != 0) continue;
    (c["fault_tolerance_order"].get<int>() == 1 ? ones : zeros) += 1;
    const std::string moved = MovedFile(file, c["pose"]["position"], "map_cell.yaml");
    const auto scan = Run("scan '" + moved + "' --kinds stuck --only '*-actuator' --max-faults 1 --format json");
    REQUIRE(scan.code == 0);
    INFO("cell " << c["row"] << ", " << c["column"]);
    CHECK(json::parse(scan.out)["fault_tolerance_order"] == c["fault_tolerance_order"]);
  }
  CHECK(ones > 0);
  CHECK(zeros > 0);
  // The centre cell is the file's pose.
  const json& centre = map["cells"][24];
  CHECK(centre["offset"] == json({0, 0}));
  CHECK(centre["pose"]["position"][2].get<double>() == Approx(1.443376));
}

TEST_CASE("map: the threads take cells in turn, and the map does not depend on their number", "[map]") {
  const std::string file = ThresholdFile();
  const std::string args = "'" + file + "' --axes x,y --grid 9 --span 0.03 --kinds stuck --only '*-actuator' --max-faults 2";
  const json one = MapJson(args + " --threads 1");
  int ones = 0, zeros = 0, blank = 0;
  for (const json& c : one["cells"]) {
    if (!c["within_stroke"].get<bool>()) ++blank;
    else (c["fault_tolerance_order"].get<int>() > 0 ? ones : zeros) += 1;
  }
  CHECK(ones > 0);  // a map with every kind of cell
  CHECK(zeros > 0);
  CHECK(blank > 0);
  for (const char* threads : {" --threads 2", " --threads 3", " --threads 200"})
    CHECK(MapJson(args + threads).dump() == one.dump());
}

TEST_CASE("map: blank cells are exactly the poses that put a strut outside its stroke", "[map]") {
  const ocmb::test::UwHexapod h = ocmb::test::ReadUwHexapod();
  const json map = MapJson("mechanisms/uw_hexapod.yaml --axes x,y --grid 15 --span 0.04 --kinds torque --max-faults 1");
  CHECK(map["span"] == json({0.04, 0.04}));
  int blank = 0;
  for (const json& c : map["cells"]) {
    const double dx = c["offset"][0], dy = c["offset"][1];
    CHECK(c["pose"]["position"][0].get<double>() == Approx(h.position[0] + dx).margin(1e-12));
    bool outside = false;
    for (const auto& s : h.struts) {
      const auto length = [&](double ox, double oy) {
        return std::hypot(s.top[0] + h.position[0] + ox - s.base[0], s.top[1] + h.position[1] + oy - s.base[1],
                          s.top[2] + h.position[2] - s.base[2]);
      };
      outside = outside || std::abs(length(dx, dy) - length(0, 0)) > h.stroke;
    }
    INFO("offset " << dx << ", " << dy);
    CHECK(c["within_stroke"].get<bool>() == !outside);
    CHECK(c.contains("fault_tolerance_order") == !outside);
    blank += outside;
  }
  CHECK(blank > 0);
  CHECK(blank < 15 * 15);
}

TEST_CASE("map: the SVG draws every cell, the blank ones blank, and marks the pose", "[map]") {
  const std::string args = "mechanisms/uw_hexapod.yaml --axes x,y --grid 9 --kinds torque --max-faults 2";
  const json map = MapJson(args);
  const std::string svg = ocmb::test::Svg("map " + args + " -o", "map_uw.svg");
  const auto count = [&](const std::string& pattern) {
    const std::regex re(pattern);
    return std::distance(std::sregex_iterator(svg.begin(), svg.end(), re), std::sregex_iterator());
  };
  long blank = 0;
  for (const json& c : map["cells"]) blank += !c["within_stroke"].get<bool>();
  CHECK(count("class=\"cell") == 81);
  CHECK(count("class=\"cell blank\"") == blank);
  CHECK(count("class=\"pose\"") == 1);
  CHECK(svg.find("x [in]") != std::string::npos);
  CHECK(svg.find("y [in]") != std::string::npos);
  CHECK(svg.find("Fault-tolerance order") != std::string::npos);
  CHECK(svg.find("outside a strut") != std::string::npos);
  // Rotations are labelled in the file's angle unit, and a load file maps utilization.
  const std::string rot = ocmb::test::Svg("map mechanisms/uw_hexapod.yaml --axes rx,ry --grid 5 --kinds torque --max-faults 1 -o",
                                          "map_rot.svg");
  CHECK(rot.find("rx (roll) [deg]") != std::string::npos);
  const json load = MapJson("mechanisms/mirror_octopod.yaml --axes x,z --grid 3 --kinds torque --max-faults 1");
  CHECK(load["figure"] == "worst_load_utilization");
  CHECK(load["cells"][4]["worst_load_utilization"].is_number());
}

TEST_CASE("map: bad options exit 2 with a located message", "[map]") {
  const std::string uw = "map mechanisms/uw_hexapod.yaml --kinds torque --max-faults 1 -o /dev/null ";
  const auto expect = [&](const std::string& args, const std::string& words) {
    const auto r = Run(args);
    INFO(args << "\n" << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("command line: error:") != std::string::npos);
    CHECK(r.err.find(words) != std::string::npos);
  };
  expect(uw + "--axes x,q", "unknown axis 'q'; valid axes: rx, ry, rz, x, y, z");
  expect(uw + "--axes x", "give two pose coordinates");
  expect(uw + "--axes x,x", "the two axes must differ");
  expect(uw + "--grid 0", "--grid 0: give 2 to 401 poses per axis");
  expect(uw + "--grid 1", "--grid 1: give 2 to 401");
  expect(uw + "--span 0", "--span must be positive");
  expect(uw + "--span -0.1", "--span must be positive");
  expect("map mechanisms/planar_five_bar.yaml -o /dev/null", "map needs a hexapod file");
  expect(uw + "--only 'nothing*'", "the fault universe is empty");
}

TEST_CASE("report: bad options exit 2 with a located message", "[map]") {
  const auto expect = [&](const std::string& args, const std::string& words) {
    const auto r = Run("report " + args + " -o /dev/null");
    INFO(args << "\n" << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(words) != std::string::npos);
  };
  expect("mechanisms/uw_hexapod.yaml --map-axes x,w", "--map-axes x,w: unknown axis 'w'");
  expect("mechanisms/uw_hexapod.yaml --map-grid 0", "--map-grid");
  expect("mechanisms/uw_hexapod.yaml --fail strut9-top", "--fail strut9-top");
  expect("mechanisms/uw_hexapod.yaml --coords rx,qq", "--coords rx,qq");
  expect("mechanisms/uw_hexapod.yaml --kinds broken", "--kinds");
}
