// Multi-finger grasps: k fingers with point contacts (spherical joints) have
// 3k − 6 redundant internal force directions (the squeezing forces), a closed form.
#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;

namespace {

// Finger i: an active base revolute about z, two active flexion revolutes about a
// horizontal axis, and the point contact as a spherical joint on the object.
Mechanism Grasp(int fingers) {
  Mechanism m;
  m.name = "grasp";
  m.p_BO_B = Vector3d(0, 0, 0.1);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < fingers; ++i) {
    const double a = 2 * pi * i / fingers + 0.1 * i * i;
    const Vector3d radial(std::cos(a), std::sin(a), 0), tangent(-std::sin(a), std::cos(a), 0);
    const Vector3d root = 0.08 * radial, knuckle = root + Vector3d(0, 0, 0.05);
    const Vector3d contact = m.p_BO_B + 0.03 * radial + Vector3d(0, 0, 0.005 * i);
    Chain c;
    c.name = "finger" + std::to_string(i + 1);
    c.joints.push_back(MakeRevolute("abduct", Vector3d::UnitZ(), root, true));
    c.joints.push_back(MakeRevolute("flex1", tangent, knuckle, true));
    c.joints.push_back(MakeRevolute("flex2", tangent, 0.5 * (knuckle + contact) + Vector3d(0, 0, 0.02), true));
    c.joints.push_back(MakeSpherical("contact", contact));
    m.chains.push_back(c);
  }
  m.characteristic_length = DefaultCharacteristicLength(m);
  return m;
}

}  // namespace

TEST_CASE("a 3-finger point-contact grasp has 3 redundant internal force directions", "[grasp]") {
  const Analysis a = Analyze(Grasp(3), {});
  CHECK(a.stable());
  CHECK(a.dof() == 6);
  CHECK(a.active() == 9);
  CHECK(a.redundant_constraints() == 3);
  CHECK(a.internal_redundant_dimension() == 3);
  CHECK(a.internal_force_resolvable());
  CHECK(a.actuator_null_directions.cols() == 3);
  // τ_η directions are orthogonal to T: they move nothing and only squeeze.
  CHECK((a.T_file.transpose() * a.actuator_null_directions).norm() < 1e-10);
}

TEST_CASE("k-finger grasps have 3k − 6 internal force directions", "[grasp]") {
  for (int k : {3, 4, 5}) {
    const Analysis a = Analyze(Grasp(k), {});
    INFO(k << " fingers");
    CHECK(a.dof() == 6);
    CHECK(a.internal_redundant_dimension() == 3 * k - 6);
  }
}

TEST_CASE("a stuck finger joint limits the object to that finger's remaining mobility",
          "[grasp]") {
  // Finger 2 keeps 5 independent axes, so the object keeps 5 DOF; the stuck
  // actuator stays counted as active, so redundant = 12 − 5.
  const Mechanism m = Grasp(4);
  const Analysis a = Analyze(m, ParseFaultList(m, "finger2-flex1"));
  CHECK(a.stable());
  CHECK(a.dof() == 5);
  CHECK(a.internal_redundant_dimension() == 7);
  const MatrixXd J2 = ChainJacobian(m.chains[1], m.p_BO_B, m.characteristic_length);
  MatrixXd remaining(6, 5);
  remaining << J2.leftCols(1), J2.rightCols(4);
  CHECK(test::Gap(a.dimensionless.Jbar, remaining) < 1e-9);
}

TEST_CASE("a lost finger leaves two point contacts: the object turns about the line through them",
          "[grasp]") {
  // Counting (n = 3 ≥ m1 = 3) says stable; the numerical test finds the free turn.
  const Mechanism m = Grasp(3);
  const Analysis a = Analyze(m, ParseFaultList(m, "finger1:lost"));
  CHECK(a.counting.stable);
  CHECK_FALSE(a.stable());
  REQUIRE(a.dimensionless.unactuated_task_motion.cols() == 1);
  const Vector3d c2 = *m.chains[1].joints[3].p_BJ_B, c3 = *m.chains[2].joints[3].p_BJ_B;
  const Vector3d w = (c3 - c2).normalized();
  Eigen::Matrix<double, 6, 1> turn;
  turn << w, w.cross(m.p_BO_B - c2) / m.characteristic_length;  // twist about the contact line
  CHECK(test::Gap(a.dimensionless.unactuated_task_motion, turn) < 1e-9);
}
