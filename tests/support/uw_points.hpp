#pragma once
// The UW hexapod's strut points and pose, read from mechanisms/uw_hexapod.yaml
// with regular expressions: an independent path to the file's numbers for the
// tests of the pictures (draw_test, map_test).
#include <catch2/catch.hpp>

#include <array>
#include <regex>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace ocmb::test {

using Vec3 = std::array<double, 3>;

inline std::vector<double> Numbers(const std::string& text) {
  std::vector<double> out;
  const std::regex number("-?[0-9]+(\\.[0-9]+)?");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

struct UwStrut {
  std::string name;
  Vec3 base, top;  // base frame; payload frame
};
struct UwHexapod {
  std::vector<UwStrut> struts;
  Vec3 position;  // the pose (its rpy is 0)
  double stroke = 0;
};

inline UwHexapod ReadUwHexapod() {
  const std::string text = Slurp(std::string(kSourceDir) + "/mechanisms/uw_hexapod.yaml");
  UwHexapod h;
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("pose: \\{position: \\[([^\\]]*)\\], rpy: \\[0, 0, 0\\]\\}")));
  const std::vector<double> o = Numbers(m[1]);
  h.position = {o[0], o[1], o[2]};
  REQUIRE(std::regex_search(text, m, std::regex("\n  stroke: ([0-9.]+)\n")));
  h.stroke = std::stod(m[1]);
  const std::regex strut("\\{name: (strut[0-9]), base: \\[([^\\]]*)\\], top: \\[([^\\]]*)\\]\\}");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), strut); it != std::sregex_iterator(); ++it) {
    const std::vector<double> b = Numbers((*it)[2]), t = Numbers((*it)[3]);
    h.struts.push_back({(*it)[1].str(), {b[0], b[1], b[2]}, {t[0], t[1], t[2]}});
  }
  REQUIRE(h.struts.size() == 6);
  return h;
}

}  // namespace ocmb::test
