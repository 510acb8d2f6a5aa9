// ocmb scan and ocmb merge through the executable: shards merge into exactly the
// unsharded report, thread counts do not change a byte, bad options exit 2.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"

using nlohmann::json;
using ocmb::test::Run;
using ocmb::test::Slurp;
using ocmb::test::TempPath;

TEST_CASE("sharded scans merge into exactly the unsharded report", "[scan-cli]") {
  const std::string scan = "scan mechanisms/uw_hexapod.yaml --granularity axis --max-faults 2 --format json";
  const auto whole = Run(scan);
  REQUIRE(whole.code == 0);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const std::string path = TempPath("shard" + std::to_string(i) + ".json");
    REQUIRE(Run(scan + " --shard " + std::to_string(i) + "/3 -o " + path).code == 0);
    shards = path + " " + shards;  // any order
  }
  const auto merged = Run("merge " + shards);
  INFO(merged.err);
  REQUIRE(merged.code == 0);
  CHECK(merged.out == whole.out);
  // Workspace scans merge pose by pose.
  const std::string ws = "scan mechanisms/uw_hexapod.yaml --kinds stuck --only '*-actuator' --max-faults 3 --workspace 3 --format json";
  const auto ws_whole = Run(ws);
  REQUIRE(ws_whole.code == 0);
  const json report = json::parse(ws_whole.out);
  CHECK(report["workspace"]["poses"].size() == 3);
  CHECK(report["workspace"]["failure_tolerant_fraction"][0]["fraction"] == 1.0);
  REQUIRE(Run(ws + " --shard 0/2 -o " + TempPath("w0.json")).code == 0);
  REQUIRE(Run(ws + " --shard 1/2 -o " + TempPath("w1.json")).code == 0);
  CHECK(Run("merge " + TempPath("w0.json") + " " + TempPath("w1.json")).out == ws_whole.out);
  // A missing shard, or shards of different scans, are bad input.
  CHECK(Run("merge " + TempPath("shard0.json") + " " + TempPath("shard1.json")).code == 2);
  CHECK(Run("merge " + TempPath("shard0.json") + " " + TempPath("w1.json")).code == 2);
}

TEST_CASE("one and two threads write identical scan output", "[scan-cli]") {
  const std::string scan = "scan mechanisms/uw_hexapod.yaml --granularity axis --max-faults 2 ";
  CHECK(Run(scan + "--threads 1 --format json").out == Run(scan + "--threads 2 --format json").out);
  const auto rows1 = Run(scan + "--threads 1 --rows"), rows2 = Run(scan + "--threads 2 --rows");
  CHECK(rows1.code == 0);
  CHECK(rows1.out == rows2.out);
  CHECK(std::count(rows1.out.begin(), rows1.out.end(), '\n') == 1 + 54 + 1431);
}

TEST_CASE("scan JSON keys and the actuator-only figures", "[scan-cli]") {
  const auto r = Run("scan mechanisms/uw_hexapod.yaml --kinds stuck --only '*-actuator' --max-faults 5 --format json");
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["format"] == "ocmb-scan");
  CHECK(j["fault_tolerance_order"] == 3);  // explained by the geometry in scan_test.cpp
  CHECK(j["by_size"].size() == 5);
  CHECK(j["by_size"][3]["failing"] == 3);
  CHECK(j["minimal_failing_sets"].size() == 3);
  const auto csv = Run("scan mechanisms/uw_hexapod.yaml --kinds stuck --only '*-actuator' --max-faults 5 --format csv");
  CHECK(csv.out.rfind("k,sets,tolerated,failing,skipped", 0) == 0);
}

TEST_CASE("bad scan options exit 2 with a message", "[scan-cli]") {
  for (const char* args : {"--shard 3/2", "--shard x", "--kinds stuck,broken", "--only 'nothing*'",
                           "--granularity part", "--max-faults 0"}) {
    INFO(args);
    const auto r = Run(std::string("scan mechanisms/uw_hexapod.yaml ") + args);
    CHECK(r.code == 2);
    CHECK_FALSE(r.err.empty());
  }
  CHECK(Run("scan mechanisms/planar_five_bar.yaml --workspace 3").code == 2);
  CHECK(Run("merge mechanisms/uw_hexapod.yaml").code == 2);
}
