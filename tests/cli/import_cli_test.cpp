// mechanisms/invalid/import_*: every bad simulator model (
// docs/import.md) exits 2 with exactly the message in its .expected file,
// for every command that reads it. Each message was read by a person; its line
// is checked here against the file: the element it names in quotes is on it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <sstream>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using ocmb::test::Run;
using ocmb::test::Slurp;

namespace {

std::string Line(const std::string& text, int n) {
  std::istringstream in(text);
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) {}
  return line;
}

}  // namespace

TEST_CASE("every model file in mechanisms/invalid is rejected with its expected message", "[import]") {
  const fs::path folder = fs::path(ocmb::test::kSourceDir) / "mechanisms" / "invalid";
  int count = 0, located = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const fs::path p = entry.path();
    if (p.extension() != ".sdf" && p.extension() != ".xml") continue;
    const std::string relative = "mechanisms/invalid/" + p.filename().string();
    fs::path expected_path = p;
    expected_path.replace_extension(".expected");
    INFO(relative);
    REQUIRE(fs::exists(expected_path));
    const std::string expected = Slurp(expected_path.string());
    for (const char* command : {"analyze ", "import ", "validate ", "scan "}) {
      const auto r = Run(command + relative);
      CHECK(r.code == 2);
      CHECK(r.out.empty());
      CHECK(r.err == expected);
    }
    // file:N: error: … 'ELEMENT' …: ELEMENT is on line N (MuJoCo's own "line N" likewise).
    std::smatch m;
    if (std::regex_search(expected, m, std::regex(":([0-9]+): error: [^']*'([^']+)'"))) {
      const std::string line = Line(Slurp(p.string()), std::stoi(m[1]));
      CHECK(line.find(m[2].str()) != std::string::npos);
      ++located;
    } else if (std::regex_search(expected, m, std::regex(":([0-9]+): error: <([a-z]+)>"))) {
      CHECK(Line(Slurp(p.string()), std::stoi(m[1])).find("<" + m[2].str()) != std::string::npos);
      ++located;
    }
    ++count;
  }
  CHECK(count >= 11);
  CHECK(located >= 9);
}

TEST_CASE("a model file read by every command gets the importer's options", "[import]") {
  const auto a = Run("analyze tests/data/import/three_rrr.sdf --actuated '*_base' --task rz,x,y --format json");
  CHECK(a.code == 0);
  CHECK(a.out.find("\"dof\": 3") != std::string::npos);
  const auto s = Run("scan tests/data/import/three_rrr.xml --task rz,x,y --max-faults 1 --format csv");
  CHECK(s.code == 0);
  // Single faults of the 3-RRR: 9 joints stuck, 3 actuators' torque, 3 legs lost.
  CHECK(s.out.find("\n1,15,") != std::string::npos);
  const auto v = Run("validate tests/data/import/stewart.xml tests/data/import/stewart_leg.xml");
  CHECK(v.code == 0);
  const auto missing = Run("analyze tests/data/import/absent.sdf");
  CHECK(missing.code == 2);
  CHECK(missing.err.find("tests/data/import/absent.sdf: error: cannot open") == 0);
}
