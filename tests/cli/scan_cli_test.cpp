// ocmb scan and ocmb merge through the executable: shards merge into exactly the
// unsharded report, thread counts do not change a byte, bad options exit 2.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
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
  CHECK(csv.out.rfind("k,sets,tolerated,indeterminate,failing,skipped", 0) == 0);
}

TEST_CASE("the worst ratio of the tolerated sets is the smallest tolerated row's", "[scan-cli]") {
  // The summary against the rows, set by set; merged shards keep it.
  for (const char* file : {"uw_hexapod", "mirror_octopod", "three_finger_grasp"}) {
    INFO(file);
    const std::string scan = std::string("scan mechanisms/") + file + ".yaml --max-faults 2";
    const auto rows = Run(scan + " --rows --format json"), summary = Run(scan + " --format json");
    REQUIRE(rows.code == 0);
    REQUIRE(summary.code == 0);
    double smallest[3] = {-1, -1, -1};  // per k; -1: no tolerated set
    std::istringstream lines(rows.out);
    for (std::string line; std::getline(lines, line);) {
      const json row = json::parse(line);
      if (row.value("status", std::string()) != "tolerated") continue;  // skipped rows have none
      const int k = row["k"].get<int>();
      const double ratio = row["manipulability_ratio"].get<double>();
      if (smallest[k] < 0 || ratio < smallest[k]) smallest[k] = ratio;
    }
    const json j = json::parse(summary.out);
    int with_tolerated = 0;
    for (int k = 1; k <= 2; ++k) {
      const json& z = j["by_size"][k - 1];
      if (smallest[k] < 0) {
        CHECK(z["worst_tolerated_manipulability_ratio"].is_null());
        continue;
      }
      ++with_tolerated;
      CHECK(z["worst_tolerated_manipulability_ratio"].get<double>() == Approx(smallest[k]).epsilon(1e-12));
      CHECK(z["worst_tolerated_manipulability_ratio"].get<double>() >= z["worst_manipulability_ratio"].get<double>());
    }
    CHECK(with_tolerated >= 1);
    const std::string a = TempPath(std::string(file) + ".tol0.json"), b = TempPath(std::string(file) + ".tol1.json");
    REQUIRE(Run(scan + " --format json --shard 0/2 -o " + a).code == 0);
    REQUIRE(Run(scan + " --format json --shard 1/2 -o " + b).code == 0);
    const json merged = json::parse(Run("merge " + a + " " + b).out);
    for (int k = 0; k < 2; ++k)
      for (const char* key : {"worst_tolerated_manipulability_ratio", "worst_tolerated_set", "worst_tolerated_index"})
        CHECK(merged["by_size"][k][key] == j["by_size"][k][key]);
  }
}

// Three-state verdicts: the fast evaluation and the dense paper form must reach
// the same status on every fault set of size ≤ 2 of every shipped mechanism.
TEST_CASE("fast and dense reach the same status on every set of up to two faults", "[scan-cli]") {
  int files = 0, sets = 0, indeterminate = 0, capacity = 0;
  for (const char* file : {"uw_hexapod", "redundant_octopod", "mirror_octopod", "three_finger_grasp",
                           "planar_five_bar", "general_6_6_hexapod"}) {
    INFO(file);
    const std::string scan = std::string("scan mechanisms/") + file + ".yaml --max-faults 2 --rows --method ";
    const auto fast = Run(scan + "fast"), dense = Run(scan + "dense");
    REQUIRE(fast.code == 0);
    REQUIRE(dense.code == 0);
    std::istringstream a(fast.out), b(dense.out);
    std::string line_a, line_b;
    std::getline(a, line_a);
    std::getline(b, line_b);
    REQUIRE(line_a.find(",status,") != std::string::npos);
    auto column = [](const std::string& line, int index) {
      std::istringstream fields(line);
      std::string field;
      for (int i = 0; i <= index; ++i) std::getline(fields, field, ',');
      return field;
    };
    while (std::getline(a, line_a) && std::getline(b, line_b)) {
      INFO(line_a << "\n" << line_b);
      CHECK(column(line_a, 2) == column(line_b, 2));    // the set
      CHECK(column(line_a, 11) == column(line_b, 11));  // status
      ++sets;
      indeterminate += column(line_a, 11) == "indeterminate" ? 1 : 0;
      capacity += column(line_a, 12).empty() ? 0 : 1;
    }
    CHECK_FALSE(std::getline(b, line_b));
    ++files;
  }
  CHECK(files == 6);
  CHECK(sets > 2000);
  CHECK(indeterminate >= 12);  // the UW hexapod's near-singular stuck pairs
  CHECK(capacity >= 780);      // the mirror's sets are judged with their load and rates
}

TEST_CASE("scans judge the load and the rates: the mirror platform", "[scan-cli]") {
  const auto r = Run("scan mechanisms/mirror_octopod.yaml --kinds torque,lost --max-faults 2 --format json");
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  REQUIRE(j.contains("capacity"));
  CHECK(j["capacity"]["load"] == true);
  const json& one = j["by_size"][0];
  CHECK(one["tolerated"] == 16);  // one torque failure or lost strut: held and reached
  CHECK(one["worst_load_utilization"].get<double>() < 1);
  CHECK(one["worst_load_utilization"].get<double>() > j["capacity"]["nominal_load_utilization"].get<double>());
  const json& two = j["by_size"][1];
  CHECK(two["worst_load_utilization"].is_null());  // an unstable pair: the weight is not held
  CHECK_FALSE(two["worst_load_set"].empty());
  // Shards merge into exactly the unsharded report, capacity figures included.
  const std::string scan = "scan mechanisms/mirror_octopod.yaml --kinds torque,lost --max-faults 2 --format json";
  std::string files;
  for (int i = 0; i < 3; ++i) {
    const std::string path = ocmb::test::TempPath("mirror_shard" + std::to_string(i) + ".json");
    REQUIRE(Run(scan + " --shard " + std::to_string(i) + "/3 -o " + path).code == 0);
    files += " " + path;
  }
  CHECK(json::parse(Run("merge" + files).out) == j);
  const auto text = Run("scan mechanisms/mirror_octopod.yaml --kinds torque,lost --max-faults 2");
  CHECK_THAT(text.out, Catch::Contains("Worst load utilization per k"));
  CHECK_THAT(text.out, Catch::Contains("indeterminate"));
}

TEST_CASE("workspace: the failure-tolerant fraction counts the load and the rates", "[scan-cli]") {
  // The mirror platform with 5.5 mm/s actuators: its rates need about 100 % of that at home.
  std::string text = ocmb::test::Slurp(std::string(ocmb::test::kSourceDir) + "/mechanisms/mirror_octopod.yaml");
  const std::string from = "velocity: 0.01}", to = "velocity: 0.0055}";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const std::string path = TempPath("slow_mirror.yaml");
  std::ofstream(path) << text;
  const auto r = Run("scan " + path + " --kinds lost --max-faults 1 --workspace 12 --format json");
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  int reached = 0, tolerant = 0;
  for (const json& pose : j["workspace"]["poses"]) {
    const json& c = pose["capacity"];
    const bool ok = c["nominal_load_utilization"].get<double>() <= 1 && c["nominal_rate_utilization"].get<double>() <= 1;
    reached += ok ? 1 : 0;
    CHECK(pose["nominal_tolerated"] == ok);  // kinematically every pose near home is fine
    tolerant += !pose["fault_tolerance_order"].is_null() && pose["fault_tolerance_order"].get<int>() >= 1 ? 1 : 0;
  }
  CHECK(reached > 0);
  CHECK(reached < 12);  // the rates decide, pose by pose
  CHECK(j["workspace"]["failure_tolerant_fraction"][0]["fraction"].get<double>() == Approx(reached / 12.0));
  CHECK(j["workspace"]["failure_tolerant_fraction"][1]["fraction"].get<double>() == Approx(tolerant / 12.0));
}

TEST_CASE("bad scan options exit 2 with a message", "[scan-cli]") {
  for (const char* args : {"--shard 3/2", "--shard x", "--kinds stuck,broken", "--only 'nothing*'",
                           "--granularity part", "--max-faults -1", "--max-faults 9"}) {
    INFO(args);
    const auto r = Run(std::string("scan mechanisms/uw_hexapod.yaml ") + args);
    CHECK(r.code == 2);
    CHECK_FALSE(r.err.empty());
  }
  CHECK(Run("scan mechanisms/planar_five_bar.yaml --workspace 3").code == 2);
  CHECK(Run("merge mechanisms/uw_hexapod.yaml").code == 2);
}

TEST_CASE("whole-ellipsoid figures per k: rows, summary, shards, CSV, text and diff agree", "[scan-cli]") {
  // A lost-strut universe of the 8-strut platform: r2 has a Cauchy–Binet expectation.
  const std::string scan = "scan mechanisms/redundant_octopod.yaml --kinds lost --max-faults 3";
  const auto rows = Run(scan + " --rows --format json"), summary = Run(scan + " --format json");
  REQUIRE(rows.code == 0);
  REQUIRE(summary.code == 0);
  const json j = json::parse(summary.out);
  double sum[4] = {0, 0, 0, 0}, lo[4] = {9, 9, 9, 9}, hi[4] = {0, 0, 0, 0};
  int count[4] = {0, 0, 0, 0};
  std::istringstream lines(rows.out);
  for (std::string line; std::getline(lines, line);) {
    const json row = json::parse(line);
    const int k = row["k"].get<int>();
    const double f = row["force_ratio"].get<double>(), r2 = row["r2"].get<double>();
    CHECK(r2 == Approx(f * f).epsilon(1e-11));
    if (f > 0) CHECK(row["velocity_ratio"].get<double>() == Approx(1 / f).epsilon(1e-11));
    sum[k] += r2;
    lo[k] = std::min(lo[k], r2);
    hi[k] = std::max(hi[k], r2);
    ++count[k];
  }
  const double expected[4] = {1, 7.0 / 28, 1.0 / 28, 0};  // C(8−k, 6)/C(8, 6)
  for (int k = 1; k <= 3; ++k) {
    INFO("k " << k);
    const json& r2 = j["by_size"][k - 1]["r2"];
    CHECK(r2["mean"].get<double>() == Approx(sum[k] / count[k]).epsilon(1e-11));
    CHECK(r2["min"].get<double>() == Approx(lo[k]).epsilon(1e-11));
    CHECK(r2["max"].get<double>() == Approx(hi[k]).epsilon(1e-11));
    CHECK(r2["expected"].get<double>() == Approx(expected[k]).margin(1e-15));
    CHECK(std::abs(r2["mean"].get<double>() - expected[k]) < 1e-9);
  }
  CHECK(j["by_size"][2]["r2"]["spread"].is_null());  // every 3-set leaves five struts: r2 = 0
  // Shards merge into exactly the unsharded means (exact sums).
  const std::string a = TempPath("cb0.json"), b = TempPath("cb1.json"), c = TempPath("cb2.json");
  for (int i = 0; i < 3; ++i)
    REQUIRE(Run(scan + " --format json --shard " + std::to_string(i) + "/3 -o " + (i == 0 ? a : i == 1 ? b : c)).code == 0);
  CHECK(Run("merge " + c + " " + a + " " + b).out == summary.out);
  // The dense method's sums differ in the last bits only: diff sees no difference but the method.
  const std::string fast = TempPath("cb_fast.json"), dense = TempPath("cb_dense.json");
  REQUIRE(Run(scan + " --format json -o " + fast).code == 0);
  REQUIRE(Run(scan + " --format json --method dense -o " + dense).code == 0);
  const auto d = Run("diff " + fast + " " + dense);
  CHECK(d.out == "options.method: \"fast\" vs \"dense\"\ndifferent: 1 difference(s) (rtol 1e-08, atol 1e-10)\n");
  const auto csv = Run(scan + " --format csv"), text = Run(scan);
  CHECK(csv.out.find(",r2_min,r2_mean,r2_max,r2_spread,r2_expected\n") != std::string::npos);
  CHECK(text.out.find("r2 mean   expected") != std::string::npos);
  // Not a one-fault-per-strut universe: no expectation.
  const json mixed = json::parse(Run("scan mechanisms/redundant_octopod.yaml --max-faults 1 --format json").out);
  CHECK(mixed["by_size"][0]["r2"]["expected"].is_null());
  CHECK(mixed["by_size"][0]["r2"]["mean"].is_number());
}
