#pragma once
// For the tests of the commands that write pictures: run one, check its SVG
// with tests/checks/svg_check.py (parses, renders with rsvg-convert, every label
// inside), and make variants of the shipped mechanisms.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

#include "cli_util.hpp"

namespace ocmb::test {

// Writes the SVG of `args` (an ocmb command line ending in the output option)
// to TempPath(name), checks that it parses, renders and keeps every label
// inside the picture, and returns its text; `err` gets the command's stderr.
inline std::string Svg(const std::string& args, const std::string& name, std::string* err = nullptr) {
  const std::string path = TempPath(name);
  std::remove(path.c_str());
  const auto r = Run(args + " '" + path + "'");
  INFO(args << "\n" << r.err);
  REQUIRE(r.code == 0);
  if (err) *err = r.err;
  const std::string check = "'" + std::string(ocmb::test::kPython) + "' '" + std::string(ocmb::test::kSourceDir) + "/tests/checks/svg_check.py' '" + path +
                            "' --png-dir '" + ocmb::test::kTestTmp + "' > '" + path + ".check' 2>&1";
  const int status = std::system(check.c_str());
  INFO(Slurp(path + ".check"));
  REQUIRE(status == 0);
  return Slurp(path);
}

// A copy of a mechanism file (a name in mechanisms/, or a path from the
// repository root) with `from` replaced by `to`, in the test folder.
inline std::string Variant(const std::string& mechanism, const std::string& from, const std::string& to,
                           const std::string& name) {
  const std::string file = mechanism.find('/') == std::string::npos ? "mechanisms/" + mechanism : mechanism;
  std::string text = Slurp(std::string(ocmb::test::kSourceDir) + "/" + file);
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const std::string path = TempPath(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace ocmb::test
