// The progress line of long commands (scan, map, report, certify;
// docs/command-line.md): the bar, done/total, the rate and the time left, from the
// counts and the elapsed time alone; and that a terminal gets it while a pipe
// does not (scan under script(1), which gives it a terminal).
#include <catch2/catch.hpp>

#include "cli_util.hpp"
#include "cli/progress.hpp"

using ocmb::cli::Progress;

TEST_CASE("the progress line shows the count, the rate and the time left", "[progress]") {
  // 1 000 of 19 900 sets after 2 s: 500/s, 18 900 left at that rate = 37.8 s.
  CHECK(Progress::Line(1000, 19900, 2.0, "sets") == "[#                             ] 1000/19900 sets, 500/s, 38 s left");
  // Minutes past 60 s, hours past an hour.
  CHECK(Progress::Line(100, 19900, 2.0, "sets").find("6 min 36 s left") != std::string::npos);
  CHECK(Progress::Line(10, 19900, 2.0, "sets").find("1 h 6 min left") != std::string::npos);
  // Done: the time it took instead of the time left, a full bar.
  CHECK(Progress::Line(400, 400, 4.0, "poses") == "[##############################] 400/400 poses, 100/s, 4 s");
  // Too early (under half a second, or nothing done) for a rate worth showing.
  CHECK(Progress::Line(5, 100, 0.1, "sets") == "[#                             ] 5/100 sets");
  CHECK(Progress::Line(0, 100, 3.0, "sets") == "[                              ] 0/100 sets");
}

TEST_CASE("a scan draws its progress on a terminal and not into a pipe", "[progress]") {
  using namespace ocmb::test;
  const std::string scan = "scan mechanisms/uw_hexapod.yaml --max-faults 2 -o /dev/null";
  const RunResult piped = Run(scan);
  REQUIRE(piped.code == 0);
  CHECK(piped.err.find("sets") == std::string::npos);
  // script(1) runs the command on a pseudo-terminal and copies what it writes.
  const std::string command = "cd '" + std::string(kSourceDir) + "' && script -qec \"'" + kExe + "' " + scan +
                              "\" /dev/null 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string tty;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) tty.append(buffer, n);
  REQUIRE(pclose(pipe) == 0);
  CHECK(tty.find("[##############################] ") != std::string::npos);
  CHECK(tty.find(" sets") != std::string::npos);
}
