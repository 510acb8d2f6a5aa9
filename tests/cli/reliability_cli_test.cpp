// ocmb reliability through the executable (docs/reliability.md): the JSON keys,
// bounds that agree with each other, threads that change no byte, the mission
// time from the command line, the FMEA rows against analyze, bad options exit 2.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <fstream>
#include <sstream>

#include "cli_util.hpp"

using json = nlohmann::ordered_json;  // the report's key order
using ocmb::test::Run;

namespace {

const std::string kMirror = "reliability mechanisms/mirror_octopod.yaml";

std::vector<std::string> Keys(const json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}

}  // namespace

TEST_CASE("reliability JSON has the ocmb-reliability keys and consistent figures", "[reliability-cli]") {
  const auto r = Run(kMirror + " --format json --time-steps 4");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["format"] == "ocmb-reliability");
  CHECK(j["version"] == 1);
  const std::vector<std::string> top = {"format", "version", "mechanism", "options", "mission_time", "max_faults",
                                        "components", "states", "fault_sets", "p_mission_lost", "reliability",
                                        "exact", "per_k", "minimal_failing_sets", "importance",
                                        "non_coherent_states", "curve"};
  std::vector<std::string> keys = Keys(j);
  std::sort(keys.begin(), keys.end());
  std::vector<std::string> expected = top;
  std::sort(expected.begin(), expected.end());
  CHECK(keys == expected);
  CHECK(Keys(j["importance"][0]) == std::vector<std::string>{"component", "mode", "rate", "probability", "birnbaum",
                                                             "fussell_vesely", "raw", "rrw"});
  CHECK(Keys(j["minimal_failing_sets"][0]) == std::vector<std::string>{"faults", "status", "probability", "share"});
  CHECK(Keys(j["curve"][0]) == std::vector<std::string>{"time", "lower", "upper"});
  const double lower = j["p_mission_lost"]["lower"], upper = j["p_mission_lost"]["upper"];
  CHECK(lower > 0);
  CHECK(lower < upper);  // K = 3 of 32 components
  CHECK_FALSE(j["exact"].get<bool>());
  CHECK(j["reliability"]["lower"].get<double>() == Approx(1 - upper).epsilon(1e-11));
  CHECK(j["reliability"]["upper"].get<double>() == Approx(1 - lower).epsilon(1e-11));
  double per_k = 0, shares = 0;
  for (const auto& k : j["per_k"]) per_k += k["probability"].get<double>();
  CHECK(per_k == Approx(lower).epsilon(1e-10));
  for (const auto& s : j["minimal_failing_sets"]) shares += s["share"].get<double>();
  CHECK(shares <= 1);
  CHECK(j["curve"].size() == 4);
  CHECK(j["curve"][3]["lower"] == j["p_mission_lost"]["lower"]);
  CHECK(j["components"].size() == 32);  // 8 struts: base, actuator, top, the strut itself
  CHECK(j["importance"].size() == 40);  // + the actuators' second mode
}

TEST_CASE("reliability output does not depend on the thread count", "[reliability-cli]") {
  const auto one = Run(kMirror + " --format json --threads 1");
  const auto two = Run(kMirror + " --format json --threads 2");
  REQUIRE(one.code == 0);
  CHECK(one.out == two.out);
}

TEST_CASE("a mission time on the command line overrides the file's, and the curve's midpoint is that run", "[reliability-cli]") {
  const json half = json::parse(Run(kMirror + " --format json --mission-time 43800").out);
  const json curve = json::parse(Run(kMirror + " --format json --time-steps 2").out);
  CHECK(half["mission_time"] == 43800.0);
  CHECK(half["p_mission_lost"]["lower"].get<double>() ==
        Approx(curve["curve"][0]["lower"].get<double>()).epsilon(1e-11));
  CHECK(half["p_mission_lost"]["upper"].get<double>() ==
        Approx(curve["curve"][0]["upper"].get<double>()).epsilon(1e-11));
}

TEST_CASE("the FMEA table has one row per mode, each single failure's verdict as analyze gives it", "[reliability-cli]") {
  const auto csv = Run(kMirror + " --format csv");
  REQUIRE(csv.code == 0);
  std::istringstream rows(csv.out);
  std::string line;
  std::getline(rows, line);
  CHECK(line.rfind("component,mode,rate_per_hour,probability,effect,dof,", 0) == 0);
  int count = 0, checked = 0;
  while (std::getline(rows, line)) {
    ++count;
    const std::string component = line.substr(0, line.find(',')), rest = line.substr(line.find(',') + 1);
    const std::string mode = rest.substr(0, rest.find(','));
    if (count % 5 != 1) continue;  // a sample keeps the test quick
    const std::string fault = mode == "lost" ? component + ":lost" : mode == "torque" ? component + ":torque" : component;
    const json a = json::parse(Run("analyze mechanisms/mirror_octopod.yaml --format json --fail " + fault).out);
    INFO(line);
    CHECK(line.find("," + a["verdict"]["status"].get<std::string>() + ",") != std::string::npos);
    ++checked;
  }
  CHECK(count == 40);
  CHECK(checked == 8);
}

TEST_CASE("the open-psa export has a basic event per mode and an AND per minimal set of two or more", "[reliability-cli]") {
  const auto xml = Run(kMirror + " --format open-psa");
  REQUIRE(xml.code == 0);
  const json j = json::parse(Run(kMirror + " --format json").out);
  auto count = [&](const std::string& what) {
    int n = 0;
    for (size_t at = xml.out.find(what); at != std::string::npos; at = xml.out.find(what, at + 1)) ++n;
    return n;
  };
  int multiple = 0;
  for (const auto& s : j["minimal_failing_sets"]) multiple += s["faults"].size() > 1 ? 1 : 0;
  CHECK(count("<define-basic-event ") == 40);
  CHECK(count("<and>") == multiple);
  // An XML comment may not hold "--" (SCRAM refuses the file).
  const size_t open = xml.out.find("<!--"), close = xml.out.find("-->");
  REQUIRE(close != std::string::npos);
  CHECK(xml.out.substr(open + 4, close - open - 4).find("--") == std::string::npos);
}

TEST_CASE("reliability: bad input exits 2 with the fix", "[reliability-cli]") {
  const auto none = Run("reliability mechanisms/uw_hexapod.yaml");
  CHECK(none.code == 2);
  CHECK(none.err.find("no 'reliability' key") != std::string::npos);
  const auto k = Run(kMirror + " --max-faults three");
  CHECK(k.code == 2);
  CHECK(k.err.find("'all'") != std::string::npos);
  CHECK(Run(kMirror + " --mission-time -5").code == 2);
  CHECK(Run(kMirror + " --format pdf").code == 2);
  const auto huge = Run(kMirror + " --max-faults all");
  CHECK(huge.code == 2);
  CHECK(huge.err.find("lower --max-faults") != std::string::npos);
  const auto nothing = Run(kMirror + " --only 'nothing*'");
  CHECK(nothing.code == 2);
}

TEST_CASE("reliability shards merge into exactly the unsharded report", "[reliability-cli]") {
  for (const std::string& run : {kMirror + " --time-steps 7", kMirror + " --kinds lost,torque --max-faults all",
                                 kMirror + " --max-faults 2 --only 'strut1*,strut2*,strut3*,strut4*'"}) {
    const auto whole = Run(run + " --format json");
    REQUIRE(whole.code == 0);
    for (int n : {2, 3}) {
      std::string shards;
      for (int i = 0; i < n; ++i) {
        const std::string path = ocmb::test::TempPath("reliability_shard" + std::to_string(i) + ".json");
        REQUIRE(Run(run + " --format json --shard " + std::to_string(i) + "/" + std::to_string(n) + " -o " + path).code == 0);
        shards = path + " " + shards;  // any order
      }
      const auto merged = Run("merge " + shards);
      INFO(run << ", " << n << " shards: " << merged.err);
      REQUIRE(merged.code == 0);
      CHECK(merged.out == whole.out);
      CHECK(Run("merge " + ocmb::test::TempPath("reliability_shard0.json")).code == 2);  // one of n is missing
    }
  }
  CHECK(Run(kMirror + " --shard 0/2").code == 2);  // shards write JSON
  // An edited shard is bad input, not a crash.
  const std::string edited = ocmb::test::TempPath("reliability_edited.json");
  { std::ofstream(edited) << R"({"format": "ocmb-reliability", "shard": {"index": 0}})"; }
  const auto bad = Run("merge " + edited);
  CHECK(bad.code == 2);
  CHECK(bad.err.find("incomplete or edited") != std::string::npos);
}
