// The paper's §4 example on a cubic (mutually orthogonal) hexapod, each figure
// checked against an independent computation: M from strut-length finite
// differences, the faulted mobility from rigid-body geometry, M J̄ = T.
#include "ocmb/model/hexapod.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;
using test::Gap;

namespace {

FaultSet Faults(const Mechanism& m, const std::string& text) { return ParseFaultList(m, text); }

// Twists (dimensionless, V = [ω; v/L]) of a body turning about point b and
// sliding along u: the payload's mobility when strut 4's top joint is stuck.
MatrixXd StuckTopMobility(const Mechanism& m, const Vector3d& b, const Vector3d& u,
                          const MatrixXd& rotations) {
  const double L = m.characteristic_length;
  MatrixXd V(6, rotations.cols() + 1);
  for (Eigen::Index c = 0; c < rotations.cols(); ++c) {
    const Vector3d w = rotations.col(c);
    V.col(c) << w, w.cross(m.p_BO_B - b) / L;
  }
  V.col(rotations.cols()) << Vector3d::Zero(), u;
  return V;
}

}  // namespace

TEST_CASE("cubic hexapod: M is decoupled and matches strut-length finite differences", "[hexapod]") {
  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  const Mechanism m = BuildHexapod(spec, spec.home);
  const MatrixXd M = InverseJacobian(*m.hexapod, m.p_BO_B);
  const MatrixXd MtM = M.transpose() * M;
  CHECK((MtM - MatrixXd(MtM.diagonal().asDiagonal())).norm() < 1e-9 * MtM.norm());
  // Finite differences of the strut lengths along each twist direction.
  const double h = 1e-6;
  for (int c = 0; c < 6; ++c) {
    Vector3d w = Vector3d::Zero(), v = Vector3d::Zero();
    (c < 3 ? w : v)[c % 3] = 1;
    auto lengths = [&](double t) {
      Pose p = spec.home;
      p.p_BP_B += t * v;
      // Rotation about the payload origin, applied in base frame.
      const Eigen::Matrix3d R = Eigen::AngleAxisd(t, w.norm() > 0 ? w : Vector3d::UnitX()).toRotationMatrix();
      HexapodSpec moved = spec;
      for (StrutSpec& s : moved.struts) s.p_PT_P = (w.norm() > 0 ? R : Eigen::Matrix3d::Identity()) * s.p_PT_P;
      return StrutLengths(*BuildHexapod(moved, p).hexapod);
    };
    const VectorXd fd = (lengths(h) - lengths(-h)) / (2 * h);
    CHECK((fd - M.col(c)).norm() < 1e-6 * (1 + M.col(c).norm()));
  }
}

TEST_CASE("cubic hexapod nominal: 6 DOF, T = I, J̄ = M⁻¹ (eq. 30)", "[hexapod]") {
  const Mechanism m = test::CubicHexapod();
  const Analysis a = Analyze(m, {});
  CHECK(a.joints() == 42);
  CHECK(a.active() == 6);
  CHECK(a.stable());
  CHECK(a.dof() == 6);
  CHECK(a.redundant_constraints() == 0);
  CHECK(a.case_number() == 1);
  CHECK((a.T_projector - MatrixXd::Identity(6, 6)).norm() < test::kTight);
  REQUIRE(a.hexapod);
  CHECK(a.hexapod->residual_M_Jbar_minus_T < test::kTight);
  // eq. (30): M = T J̄⁻¹; with T = I, J̄ M = I as well.
  CHECK((a.Jbar_file * (a.T_file.transpose() * a.hexapod->M) - MatrixXd::Identity(6, 6)).norm() < 1e-9);
  CHECK(a.verdict.tolerated());
}

TEST_CASE("cubic S-P-S hexapod with strut 4's top joint stuck (paper §4, Fig. 2)", "[hexapod]") {
  Mechanism m = test::CubicHexapod();
  m.task_required = {0, 1};  // rx, ry
  const Analysis nominal = Analyze(m, {});
  const Analysis a = Analyze(m, Faults(m, "strut4-top"));
  CHECK(a.stable());
  CHECK(a.dof() == 4);
  CHECK(a.redundant_constraints() == 2);
  CHECK(a.case_number() == 2);
  REQUIRE(a.T_file.rows() == 6);
  REQUIRE(a.T_file.cols() == 4);
  CHECK((a.T_file.transpose() * a.T_file - MatrixXd::Identity(4, 4)).norm() < test::kTight);
  CHECK(a.hexapod->residual_M_Jbar_minus_T < test::kTight);  // eq. (32)
  CHECK(a.task.available);
  CHECK(a.verdict.tolerated());
  CHECK_FALSE(a.ill_conditioned);

  // Independent: stuck top ⇒ strut 4 is rigid with the payload, which can only
  // turn about strut 4's base point and slide along strut 4.
  const StrutGeometry& s4 = m.hexapod->struts[3];
  const Vector3d u4 = (s4.p_BT_B - s4.p_BB_B).normalized();
  const MatrixXd expected = StuckTopMobility(m, s4.p_BB_B, u4, Eigen::Matrix3d::Identity());
  CHECK(Gap(a.dimensionless.Jbar, expected) < 1e-9);

  // Fig. 2: the nominal rx/ry ellipse is isotropic; the faulted one is not and
  // is smaller on both axes.
  const VectorXd s0 = nominal.task.semi_axes, s1 = a.task.semi_axes;
  CHECK(s0[0] == Approx(s0[1]).epsilon(1e-9));
  CHECK(s1[0] > s1[1] * (1 + 1e-3));
  CHECK(s1[0] < s0[1] * (1 - 1e-3));
  CHECK(s1[1] < s0[1] * (1 - 1e-3));
  CHECK(a.task.manipulability_ratio < 1);
  CHECK(a.task.manipulability_ratio == Approx(s1[0] * s1[1] / (s0[0] * s0[1])));
}

TEST_CASE("with universal base joints the same fault leaves 3 DOF", "[hexapod]") {
  Mechanism m = test::CubicHexapod(JointType::kUniversal);
  const Analysis nominal = Analyze(m, {});
  CHECK(nominal.dof() == 6);
  CHECK(nominal.joints() == 36);
  const Analysis a = Analyze(m, Faults(m, "strut4-top"));
  CHECK(a.stable());
  CHECK(a.dof() == 3);
  CHECK(a.redundant_constraints() == 3);
  CHECK(a.hexapod->residual_M_Jbar_minus_T < test::kTight);
  // Independent: turning about strut 4's two universal axes, sliding along strut 4.
  const Chain& c4 = m.chains[3];
  MatrixXd axes(3, 2);
  axes << c4.joints[0].axes[0].u_B, c4.joints[0].axes[1].u_B;
  const StrutGeometry& s4 = m.hexapod->struts[3];
  const MatrixXd expected =
      StuckTopMobility(m, s4.p_BB_B, (s4.p_BT_B - s4.p_BB_B).normalized(), axes);
  CHECK(Gap(a.dimensionless.Jbar, expected) < 1e-9);
}

TEST_CASE("stuck top axes: the strut's idle spin absorbs one, then DOF drop", "[hexapod]") {
  // An S-P-S strut has 7 axes for 6 DOF: one stuck top axis leaves an S-P-U
  // strut (still 6 DOF), two leave S-P-R (5 DOF), three leave the strut rigid
  // with the payload (4 DOF). A stuck actuator removes one DOF.
  const Mechanism m = test::CubicHexapod();
  const std::vector<std::pair<const char*, int>> cases = {
      {"strut4-top.1", 6}, {"strut4-top.2", 6}, {"strut4-top.3", 6}, {"strut4-top.1,strut4-top.3", 5},
      {"strut4-top.2,strut4-top.3", 5}, {"strut4-top", 4}, {"strut4-actuator", 5}};
  for (const auto& [f, dof] : cases) {
    const Analysis a = Analyze(m, Faults(m, f));
    INFO(f);
    CHECK(a.stable());
    CHECK(a.dof() == dof);
    CHECK(a.hexapod->residual_M_Jbar_minus_T < test::kTight);
  }
  // The stuck actuator's row of T is zero: it cannot move.
  const Analysis a = Analyze(m, Faults(m, "strut4-actuator"));
  CHECK(a.T_file.row(3).norm() < test::kTight);
}

TEST_CASE("finite differences: moving along J̄ changes the struts by T and keeps strut 4 rigid",
          "[hexapod]") {
  const HexapodSpec spec = MakeCubicHexapod(100, 0.1, JointType::kSpherical, JointType::kSpherical);
  const Mechanism m = BuildHexapod(spec, spec.home);
  const Analysis a = Analyze(m, Faults(m, "strut4-top"));
  const double h = 1e-6;
  for (Eigen::Index c = 0; c < a.Jbar_file.cols(); ++c) {
    const Vector3d w = a.Jbar_file.col(c).head<3>(), v = a.Jbar_file.col(c).tail<3>();  // file units
    auto moved = [&](double t) {
      HexapodSpec s = spec;
      const Eigen::Matrix3d R = Eigen::AngleAxisd(t * w.norm(), w.normalized()).toRotationMatrix();
      for (StrutSpec& strut : s.struts) strut.p_PT_P = R * strut.p_PT_P;
      Pose p = spec.home;
      p.p_BP_B += t * v;
      return std::pair{StrutLengths(*BuildHexapod(s, p).hexapod), R};
    };
    const auto [plus, R_plus] = moved(h);
    const auto [minus, R_minus] = moved(-h);
    CHECK(((plus - minus) / (2 * h) - a.T_file.col(c)).norm() < 1e-6);
    // Strut 4's direction seen from the payload does not change (top joint stuck).
    auto strut4_in_payload = [&](double t, const Eigen::Matrix3d& R) {
      HexapodSpec s = spec;
      Pose p = spec.home;
      p.p_BP_B += t * v;
      const Vector3d top = p.p_BP_B + R * s.struts[3].p_PT_P;
      return Vector3d(R.transpose() * (top - s.struts[3].p_BB_B).normalized());
    };
    CHECK(((strut4_in_payload(h, R_plus) - strut4_in_payload(-h, R_minus)) / (2 * h)).norm() < 1e-6);
  }
}

TEST_CASE("torque failure and lost strut: unstable on 6 struts, tolerated on 8", "[hexapod]") {
  std::mt19937 rng(42);
  const HexapodSpec six = test::RandomPlatform(6, rng), eight = test::RandomPlatform(8, rng);
  const Mechanism m6 = BuildHexapod(six, six.home), m8 = BuildHexapod(eight, eight.home);
  REQUIRE(Analyze(m6, {}).dof() == 6);
  const Analysis n8 = Analyze(m8, {});
  REQUIRE(n8.dof() == 6);
  CHECK(n8.redundant_constraints() == 2);
  CHECK(n8.hexapod->residual_M_Jbar_minus_T < test::kTight);
  for (const char* f : {"strut3-actuator:torque", "strut3:lost"}) {
    INFO(f);
    const Analysis a6 = Analyze(m6, Faults(m6, f));
    CHECK_FALSE(a6.stable());
    CHECK(a6.dimensionless.unactuated_task_motion.cols() == 1);
    CHECK_FALSE(a6.verdict.tolerated());
    CHECK_FALSE(a6.counting.stable);  // n = 0 < m1 + m2 = 1
    const Analysis a8 = Analyze(m8, Faults(m8, f));
    CHECK(a8.stable());
    CHECK(a8.dof() == 6);
    CHECK(a8.verdict.tolerated());
    CHECK(a8.counting.stable);
    CHECK(a8.redundant_constraints() == 1);
    CHECK(a8.hexapod->residual_M_Jbar_minus_T < test::kTight);
  }
  // Three lost struts leave five: unstable, and the counting estimate agrees.
  const Analysis a = Analyze(m8, Faults(m8, "strut1:lost,strut4:lost,strut6:lost"));
  CHECK_FALSE(a.stable());
  CHECK_FALSE(a.counting.stable);
}
