// The static force model (paper §2.2) against independent balances: the
// virtual-work equation (11) on seeded random mechanisms and fault sets, the
// closed form eq. (22) of the internal force, and τ = M⁻ᵀ f for a nominal
// 6-strut hexapod (M the inverse Jacobian, eq. 29).
#include "ocmb/capacity/statics.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"

#include <catch2/catch.hpp>

#include "ocmb/model/hexapod.hpp"
#include "test_util.hpp"

using namespace ocmb;

namespace {

MatrixXd Columns(const MatrixXd& A, const std::vector<int>& ids) {
  MatrixXd out(A.rows(), ids.size());
  for (size_t j = 0; j < ids.size(); ++j) out.col(j) = A.col(ids[j]);
  return out;
}

VectorXd RandomVector(Eigen::Index n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = g(rng);
  return v;
}

}  // namespace

TEST_CASE("statics: eq. (11) [τ; 0] = J_Tᵀ f + J_Cᵀ f_C on random mechanisms and faults", "[statics]") {
  std::mt19937 rng(1511);
  Options dense;
  dense.method = Method::kDense;
  int checked = 0, redundant = 0, with_tau_eta = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Mechanism m = test::RandomMechanism(rng);
    const FaultSet faults = test::RandomFaults(m, rng);
    const Kinematics k = SolveDense(m, ApplyFaults(m, faults), dense);
    if (!k.stable || k.rank_J_Cp.ill_conditioned || k.rank_constrained.ill_conditioned) continue;
    INFO("trial " << trial);
    const VectorXd f = RandomVector(6, rng);
    const VectorXd tau_eta = RandomVector(k.tau_eta_directions.cols(), rng);
    const StaticForces s = SolveStatics(k, f, tau_eta);
    REQUIRE(s.balanced);
    // Eq. (11), every row: actuated joints carry τ, passive ones nothing.
    const VectorXd lhs = MatrixXd(k.J_T).transpose() * f + MatrixXd(k.J_C).transpose() * s.f_C;
    const double scale = 1 + f.norm() + s.tau.norm();
    CHECK((Columns(lhs.transpose(), k.active_ids).transpose() - s.tau).norm() < 1e-9 * scale);
    CHECK(Columns(lhs.transpose(), k.passive_ids).norm() < 1e-9 * scale);
    // Eq. (19) and (18): Tᵀ τ = J̄ᵀ f whatever τ_η, and τ_η lies in range(T)^⊥.
    CHECK((k.T.transpose() * s.tau - k.Jbar.transpose() * f).norm() < 1e-9 * scale);
    CHECK((k.tau_eta_directions.transpose() * s.tau - tau_eta).norm() < 1e-9 * scale);
    // Eq. (22): f_C from τ and f in one closed form (its f_η part where resolvable).
    const MatrixXd J_T = k.J_T, J_C = k.J_C;
    const MatrixXd J_Tp = Columns(J_T, k.passive_ids), J_Ca = Columns(J_C, k.active_ids),
                   J_Cp = Columns(J_C, k.passive_ids);
    const Svd svd_Cp = FullSvd(J_Cp);
    const MatrixXd L_Cp = LeftAnnihilator(svd_Cp, k.rank_J_Cp.rank);
    const Svd svd_A = FullSvd(L_Cp * J_Ca);
    const MatrixXd A_plus = PseudoInverse(svd_A, k.redundant_constraints);
    const MatrixXd J_Cp_plus = PseudoInverse(svd_Cp, k.rank_J_Cp.rank);
    const VectorXd f_C22 = (A_plus * L_Cp).transpose() * s.tau -
                           (k.J * A_plus * L_Cp + J_Tp * J_Cp_plus).transpose() * f;
    CHECK((f_C22 - s.f_C).norm() < 1e-8 * (1 + s.f_C.norm()));
    ++checked;
    redundant += k.redundant_constraints > 0 ? 1 : 0;
    with_tau_eta += tau_eta.size() > 0 ? 1 : 0;
  }
  CHECK(checked >= 150);
  CHECK(redundant >= 50);
  CHECK(with_tau_eta >= 50);
}

TEST_CASE("statics: an unstable set cannot balance a force along its free motion (eq. 13)", "[statics]") {
  const Mechanism m = test::CubicHexapod();
  const Kinematics k = SolveDense(m, ApplyFaults(m, ParseFaultList(m, "strut3:lost")), {Options{1e-9, Method::kDense}});
  REQUIRE_FALSE(k.stable);
  const VectorXd along = k.unactuated_task_motion.col(0);
  CHECK_FALSE(SolveStatics(k, along, {}).balanced);
  // Orthogonal to every free direction it is balanced.
  const VectorXd f = (MatrixXd::Identity(6, 6) - k.unactuated_task_motion * k.unactuated_task_motion.transpose()) *
                     VectorXd::Ones(6);
  CHECK(SolveStatics(k, f, {}).balanced);
}

TEST_CASE("statics: the nominal 6-strut hexapod has τ = M⁻ᵀ f", "[statics]") {
  std::mt19937 rng(77);
  const HexapodSpec platform = test::RandomPlatform(6, rng);
  for (const Mechanism& m : {test::CubicHexapod(), BuildHexapod(platform, platform.home)}) {
    for (Method method : {Method::kFast, Method::kDense}) {
      const Kinematics k = Solve(m, ApplyFaults(m, {}), Options{1e-9, method});
      REQUIRE(k.redundant_constraints == 0);
      // File units: f = [torque; force]; dimensionless f' = [torque; force·L], τ' = τ·L (prismatic).
      const double L = m.characteristic_length;
      const VectorXd f = RandomVector(6, rng);
      VectorXd f_dimensionless = f;
      f_dimensionless.tail(3) *= L;
      const VectorXd tau = ActuatorForces(k, f_dimensionless).tau / L;
      const MatrixXd M = InverseJacobian(*m.hexapod, m.p_BO_B);
      CHECK((tau - M.transpose().fullPivLu().solve(f)).norm() < 1e-9 * (1 + tau.norm()));
    }
  }
}
