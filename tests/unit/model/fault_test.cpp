#include "ocmb/model/fault.hpp"

#include <catch2/catch.hpp>

#include "ocmb/error.hpp"
#include "test_util.hpp"

using namespace ocmb;

TEST_CASE("the fault grammar (docs/faults.md) round-trips", "[fault]") {
  const Mechanism m = test::CubicHexapod();
  for (const char* text : {"strut4-top", "strut4-top.2", "strut4-actuator", "strut4-actuator:torque",
                           "strut4:lost", "strut1-base.3"}) {
    CHECK(FaultName(m, ParseFault(m, text)) == text);
  }
  CHECK(FaultName(m, ParseFault(m, "strut4-top:stuck")) == "strut4-top");
  const Fault f = ParseFault(m, "strut4-top.2");
  CHECK(f.kind == FaultKind::kStuck);
  CHECK(f.chain == 3);
  CHECK(f.joint == 2);
  CHECK(f.axis == 1);
  CHECK(ParseFaultList(m, "strut4-top, strut2:lost,,").size() == 2);
}

TEST_CASE("bad fault names list the valid ones, nearest first", "[fault]") {
  const Mechanism m = test::CubicHexapod();
  auto message = [&](const std::string& text) {
    try {
      ParseFault(m, text);
    } catch (const InputError& e) {
      return e.message();
    }
    return std::string("no error");
  };
  CHECK_THAT(message("strut9-top"), Catch::Contains("no chain 'strut9'; valid chains: strut1"));
  CHECK_THAT(message("strut4-tip"), Catch::Contains("valid joints: strut4-top, strut4-base, strut4-actuator"));
  CHECK_THAT(message("strut4-top.4"), Catch::Contains("has axes 1..3"));
  CHECK_THAT(message("strut4-actuator.1"), Catch::Contains("has one axis"));
  CHECK_THAT(message("strut4-top:torque"), Catch::Contains("is passive"));
  CHECK_THAT(message("strut4-top:broken"), Catch::Contains("valid kinds: :stuck, :torque, :lost"));
  CHECK_THAT(message("strut4-top:lost"), Catch::Contains("write 'strut4:lost'"));
  CHECK_THAT(message("strut4"), Catch::Contains("CHAIN-JOINT"));
}

TEST_CASE("contradictory fault sets are rejected, duplicates are not", "[fault]") {
  const Mechanism m = test::CubicHexapod();
  CHECK_THAT(Contradiction(m, ParseFaultList(m, "strut4:lost,strut4-top")), Catch::Contains("lost chain"));
  CHECK_THAT(Contradiction(m, ParseFaultList(m, "strut4-actuator,strut4-actuator:torque")),
             Catch::Contains("stuck joint"));
  CHECK(Contradiction(m, ParseFaultList(m, "strut4-top,strut4-top.1,strut5:lost")).empty());
  CHECK_THROWS_AS(ApplyFaults(m, ParseFaultList(m, "strut4:lost,strut4-top")), InputError);
  const FaultedState s = ApplyFaults(m, ParseFaultList(m, "strut4-top.2,strut1-actuator:torque"));
  CHECK(s.stuck[3] == std::vector<bool>{false, false, false, false, false, true, false});
  CHECK_FALSE(s.active[0][3]);
  CHECK(s.active[1][3]);
}

TEST_CASE("one list syntax for --fail, --kinds, --only and --coords", "[fault]") {
  using V = std::vector<std::string>;
  CHECK(SplitList("strut4-top, strut5-top ,strut6:lost") == V{"strut4-top", "strut5-top", "strut6:lost"});
  CHECK(SplitList(" a,,\tb , ") == V{"a", "b"});
  CHECK(SplitList("").empty());
  CHECK(SplitList(" , ").empty());
  CHECK(SplitList("one") == V{"one"});
}
