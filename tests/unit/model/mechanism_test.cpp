#include "ocmb/model/mechanism.hpp"

#include <catch2/catch.hpp>

using namespace ocmb;

TEST_CASE("joint types and task coordinates are spelled one way", "[mechanism]") {
  for (const std::string& name : JointTypeNames()) {
    JointType t;
    REQUIRE(StringToJointType(name, &t));
    CHECK(ToString(t) == name);
  }
  JointType t;
  CHECK_FALSE(StringToJointType("ball", &t));
  CHECK(TaskCoordinateIndex("ry") == 1);
  CHECK(TaskCoordinateIndex("z") == 5);
  CHECK(TaskCoordinateIndex("yaw") == -1);
}

TEST_CASE("compound joints expand to named one-axis joints", "[mechanism]") {
  const Joint s = MakeSpherical("top", Vector3d(1, 2, 3));
  CHECK(s.axes.size() == 3);
  CHECK(s.AxisName(1) == "top.2");
  const Joint c = MakeCylindrical("slide", Vector3d::UnitX(), Vector3d::Zero());
  CHECK(c.axes[0].kind == AxisKind::kRevolute);
  CHECK(c.axes[1].kind == AxisKind::kPrismatic);
  CHECK(MakePrismatic("act", Vector3d::UnitZ(), true).AxisName(0) == "act");
}

TEST_CASE("characteristic length: RMS distance of joint points from the payload origin",
          "[mechanism]") {
  Mechanism m;
  m.p_BO_B = Vector3d(0, 0, 1);
  Chain c;
  c.joints.push_back(MakeSpherical("a", Vector3d(3, 0, 1)));   // distance 3
  c.joints.push_back(MakePrismatic("p", Vector3d::UnitZ()));   // no point
  c.joints.push_back(MakeRevolute("r", Vector3d::UnitZ(), Vector3d(0, 4, 1)));  // distance 4
  m.chains.push_back(c);
  CHECK(DefaultCharacteristicLength(m) == Approx(std::sqrt((9.0 + 16.0) / 2)));
  Mechanism empty;
  CHECK(DefaultCharacteristicLength(empty) == 1.0);
}
