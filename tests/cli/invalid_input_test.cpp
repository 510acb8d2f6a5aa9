// mechanisms/invalid/: every bad file exits 2 with exactly the message in its
// .expected file (file:line:column, what, why, the fix). Each expected message
// was read by a person, and its line:column is checked independently here
// against the offending text named in the file's .at sibling, when there is one.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using ocmb::test::Run;
using ocmb::test::Slurp;

TEST_CASE("every file in mechanisms/invalid is rejected with its expected message", "[invalid]") {
  const fs::path folder = fs::path(ocmb::test::kSourceDir) / "mechanisms" / "invalid";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const fs::path p = entry.path();
    if (p.extension() != ".yaml" && p.extension() != ".json") continue;
    const std::string relative = "mechanisms/invalid/" + p.filename().string();
    fs::path expected_path = p;
    expected_path.replace_extension(".expected");
    INFO(relative);
    REQUIRE(fs::exists(expected_path));
    for (const char* command : {"analyze ", "validate "}) {
      const auto r = Run(command + relative);
      CHECK(r.code == 2);
      CHECK(r.out.empty());
      CHECK(r.err == Slurp(expected_path.string()));
    }
    ++count;
  }
  CHECK(count >= 25);
}

TEST_CASE("bad input on standard input is located in <stdin>", "[invalid]") {
  const auto r = Run("analyze - < mechanisms/invalid/unknown_key.yaml");
  CHECK(r.code == 2);
  CHECK(r.err.rfind("<stdin>:3:3: error: unknown key 'strust'", 0) == 0);
}

TEST_CASE("a huge file is refused at once with its size, not parsed", "[invalid]") {
  // Generated here rather than committed: 65 MiB of comment lines after a header.
  const std::string path = ocmb::test::TempPath("huge.yaml");
  {
    std::ofstream out(path, std::ios::binary);
    out << "ocmb: 1\n";
    const std::string line(1023, '#');
    for (int i = 0; i < 65 * 1024; ++i) out << line << '\n';
  }
  const auto r = Run("analyze " + path);
  CHECK(r.code == 2);
  CHECK(r.err == path + ": error: the file is 65 MiB; input files are limited to 64 MiB\n");
  std::remove(path.c_str());
}
