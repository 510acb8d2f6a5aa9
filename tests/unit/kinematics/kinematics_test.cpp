// The dense paper form against independent computations: finite differences of
// forward kinematics, the constraint equation solved directly, the virtual-work
// balance of eq. (11), chain order and length unit.
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/kinematics.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace ocmb;

namespace {

// Rigid motion g = (R, p) of one one-axis joint moved by t.
Eigen::Isometry3d JointMotion(const Axis& a, double t) {
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  if (a.kind == AxisKind::kPrismatic) {
    g.translation() = t * a.u_B;
  } else {
    g.linear() = Eigen::AngleAxisd(t, a.u_B).toRotationMatrix();
    g.translation() = a.p_BQ_B - g.linear() * a.p_BQ_B;
  }
  return g;
}

// Forward kinematics of the payload frame origin and orientation when the chain's
// joints move by θ: g(θ) = Π exp(ξ_j θ_j) (product of exponentials from the current
// configuration, joints in chain order).
Eigen::Isometry3d ChainMotion(const Chain& chain, const VectorXd& theta) {
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  int c = 0;
  for (const Joint& j : chain.joints)
    for (const Axis& a : j.axes) g = g * JointMotion(a, theta[c++]);
  return g;
}

MatrixXd Permuted(const MatrixXd& rows_by_old, const std::vector<int>& new_of_old) {
  MatrixXd out(rows_by_old.rows(), rows_by_old.cols());
  for (size_t i = 0; i < new_of_old.size(); ++i) out.row(new_of_old[i]) = rows_by_old.row(i);
  return out;
}

}  // namespace

TEST_CASE("chain Jacobians match finite differences of forward kinematics", "[kinematics]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const double L = m.characteristic_length;
    for (const Chain& chain : m.chains) {
      const MatrixXd J_i = ChainJacobian(chain, m.p_BO_B, L);
      const VectorXd rate = VectorXd::Random(chain.AxisCount());
      const double h = 1e-6;
      const Eigen::Isometry3d gp = ChainMotion(chain, h * rate), gm = ChainMotion(chain, -h * rate);
      const Vector3d v = ((gp * m.p_BO_B) - (gm * m.p_BO_B)) / (2 * h);
      const Eigen::Matrix3d dR = (gp.linear() - gm.linear()) / (2 * h);  // = [ω]× at θ = 0
      const Vector3d w(dR(2, 1), dR(0, 2), dR(1, 0));
      Eigen::Matrix<double, 6, 1> V;
      V << w, v / L;
      // Prismatic rates are divided by L in the dimensionless problem.
      VectorXd scaled = rate;
      int c = 0;
      for (const Joint& j : chain.joints)
        for (const Axis& a : j.axes) scaled[c++] /= (a.kind == AxisKind::kPrismatic ? L : 1.0);
      CHECK((J_i * scaled - V).norm() < 1e-6 * (1 + V.norm()));
    }
  }
}

TEST_CASE("J_T and J_C follow Wen & Wilfinger's block structure", "[kinematics]") {
  const Mechanism m = test::CubicHexapod();
  const FaultedState s = ApplyFaults(m, ParseFaultList(m, "strut4-top"));
  const Kinematics k = SolveDense(m, s, {});
  // Stored sparse: a block row holds chain 1's and chain i's 6 × 7 entries only.
  CHECK(k.J_C.nonZeros() <= 5 * 2 * 42 + 3);
  const MatrixXd J_T = k.J_T, J_C = k.J_C;
  CHECK(J_T.rows() == 6);
  CHECK(J_T.cols() == 42);
  CHECK(J_C.rows() == 5 * 6 + 3);
  const MatrixXd J1 = ChainJacobian(m.chains[0], m.p_BO_B, m.characteristic_length);
  const MatrixXd J3 = ChainJacobian(m.chains[2], m.p_BO_B, m.characteristic_length);
  CHECK((J_T.leftCols(7) - J1).norm() == 0);
  CHECK(J_T.rightCols(35).norm() == 0);
  CHECK((J_C.block(6, 0, 6, 7) - J1).norm() == 0);
  CHECK((J_C.block(6, 14, 6, 7) + J3).norm() == 0);
  // Stuck rows e_jᵀ for strut 4's top axes (θ indices 3·7 + 4..6).
  for (int r = 0; r < 3; ++r) CHECK(J_C(30 + r, 21 + 4 + r) == 1.0);
}

TEST_CASE("random mechanisms: J̄ agrees with the constraint equation solved directly", "[kinematics]") {
  // For θ̇_a = T θ̄̇, eq. (2) J_C θ̇ = 0 must have a solution θ̇_p, and V = J_T θ̇ = J̄ θ̄̇.
  std::mt19937 rng(2024);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    const Kinematics k = SolveDense(m, ApplyFaults(m, faults), {});
    if (!k.stable || k.T.cols() == 0 || k.J_C.rows() == 0) continue;
    const VectorXd bar = VectorXd::Random(k.T.cols());
    const VectorXd rate_a = k.T * bar;
    const MatrixXd J_C = k.J_C;
    MatrixXd J_Cp(J_C.rows(), k.passive_ids.size()), J_Ca(J_C.rows(), k.active_ids.size());
    for (size_t j = 0; j < k.passive_ids.size(); ++j) J_Cp.col(j) = J_C.col(k.passive_ids[j]);
    for (size_t j = 0; j < k.active_ids.size(); ++j) J_Ca.col(j) = J_C.col(k.active_ids[j]);
    const VectorXd rhs = -J_Ca * rate_a;
    const VectorXd rate_p = J_Cp.completeOrthogonalDecomposition().solve(rhs);
    CHECK((J_Cp * rate_p - rhs).norm() < 1e-8 * (1 + rhs.norm()));  // constraints honoured
    VectorXd rate(k.J_T.cols());
    for (size_t j = 0; j < k.active_ids.size(); ++j) rate[k.active_ids[j]] = rate_a[j];
    for (size_t j = 0; j < k.passive_ids.size(); ++j) rate[k.passive_ids[j]] = rate_p[j];
    CHECK((k.J_T * rate - k.Jbar * bar).norm() < 1e-8 * (1 + rate.norm()));
    CHECK((k.T.transpose() * k.T - MatrixXd::Identity(k.T.cols(), k.T.cols())).norm() < 1e-10);
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("random mechanisms: τ = T J̄ᵀ f balances f through some internal force (eq. 11)",
          "[kinematics]") {
  std::mt19937 rng(77);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const Kinematics k = SolveDense(m, ApplyFaults(m, test::RandomFaults(m, rng)), {});
    if (!k.stable || k.J_C.rows() == 0) continue;
    // A payload force in range(J̄) (others are resisted by the structure alone).
    const VectorXd f = k.Jbar * VectorXd::Random(k.Jbar.cols());
    const VectorXd tau = k.T * (k.Jbar.transpose() * f);  // eq. (18)–(19) with τ_η = 0
    VectorXd lhs = VectorXd::Zero(k.J_T.cols());
    for (size_t j = 0; j < k.active_ids.size(); ++j) lhs[k.active_ids[j]] = tau[j];
    // [τ; 0] − J_Tᵀ f must lie in range(J_Cᵀ): some f_C balances it.
    const VectorXd residual_target = lhs - k.J_T.transpose() * f;
    const MatrixXd JCt = MatrixXd(k.J_C).transpose();
    const VectorXd f_C = JCt.completeOrthogonalDecomposition().solve(residual_target);
    CHECK((JCt * f_C - residual_target).norm() < 1e-8 * (1 + f.norm()));
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("results do not depend on chain order", "[kinematics]") {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    Mechanism r = m;
    std::reverse(r.chains.begin(), r.chains.end());
    FaultSet rf = faults;
    const int k = static_cast<int>(m.chains.size());
    for (Fault& f : rf) f.chain = k - 1 - f.chain;
    const Kinematics a = SolveDense(m, ApplyFaults(m, faults), {});
    const Kinematics b = SolveDense(r, ApplyFaults(r, rf), {});
    INFO("trial " << trial);
    REQUIRE(a.stable == b.stable);
    CHECK(a.dof == b.dof);
    CHECK(a.redundant_constraints == b.redundant_constraints);
    CHECK(a.dependent_constraints == b.dependent_constraints);
    CHECK(test::Gap(a.unactuated_task_motion, b.unactuated_task_motion) < 1e-8);
    if (!a.stable) continue;
    // Actuator order: a's active i is at position new_of_old[i] in b.
    std::vector<int> new_of_old;
    for (int id : a.active_ids) {
      const std::string& name = a.joint_names[id];
      for (size_t j = 0; j < b.active_ids.size(); ++j)
        if (b.joint_names[b.active_ids[j]] == name) new_of_old.push_back(static_cast<int>(j));
    }
    CHECK(test::Gap(Permuted(a.T, new_of_old), b.T) < 1e-8);
    CHECK(test::Gap(a.Jbar, b.Jbar) < 1e-8);
    REQUIRE(a.Jbar.cols() == b.Jbar.cols());
    if (a.Jbar.cols() == 0) continue;
    const VectorXd sa = a.Jbar.jacobiSvd().singularValues(), sb = b.Jbar.jacobiSvd().singularValues();
    CHECK((sa - sb).norm() < 1e-9 * (1 + sa.norm()));
  }
}

TEST_CASE("results do not depend on the length unit (m vs mm)", "[kinematics]") {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    Mechanism mm = m;
    mm.p_BO_B *= 1000;
    for (Chain& c : mm.chains)
      for (Joint& j : c.joints) {
        if (j.p_BJ_B) *j.p_BJ_B *= 1000;
        for (Axis& a : j.axes) a.p_BQ_B *= 1000;
      }
    mm.characteristic_length = DefaultCharacteristicLength(mm);
    CHECK(mm.characteristic_length == Approx(1000 * m.characteristic_length));
    const Kinematics a = SolveDense(m, ApplyFaults(m, faults), {});
    const Kinematics b = SolveDense(mm, ApplyFaults(mm, faults), {});
    CHECK(a.stable == b.stable);
    CHECK(a.dof == b.dof);
    CHECK(a.redundant_constraints == b.redundant_constraints);
    CHECK(test::Gap(a.T, b.T) < 1e-8);
    CHECK(test::Gap(a.Jbar, b.Jbar) < 1e-8);
  }
}
