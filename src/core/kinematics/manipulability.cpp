#include "ocmb/kinematics/manipulability.hpp"

#include <algorithm>
#include <set>

#include "ocmb/numerics/linalg.hpp"

namespace ocmb {

double VelocityVolume(const Eigen::Ref<const Eigen::MatrixXd>& Jbar, int dof) {
  if (dof <= 0) return 1;
  const Eigen::VectorXd s = FullSvd(Jbar).s;  // the fast path has its own (SetFigures)
  return s.head(std::min<Eigen::Index>(dof, s.size())).prod();
}

ManipulabilityRatios RatiosOverNominal(double volume, bool stable, int dof, double nominal_volume, int nominal_dof) {
  ManipulabilityRatios r;
  if (!stable || dof != nominal_dof || !(nominal_volume > 0) || !(volume > 0)) return r;
  r.velocity_ratio = volume / nominal_volume;
  r.force_ratio = nominal_volume / volume;  // the force semi-axes are the inverses (paper §2.3)
  return r;
}

int CauchyBinetStruts(const Mechanism& m, const std::vector<Fault>& universe) {
  if (!m.hexapod) return 0;
  const int n = static_cast<int>(m.chains.size());
  if (n < 6 || static_cast<int>(universe.size()) != n) return 0;
  const FaultKind kind = universe[0].kind;
  if (kind != FaultKind::kLost && kind != FaultKind::kTorque) return 0;
  std::set<int> chains;
  for (const Fault& f : universe) {
    if (f.kind != kind) return 0;
    // A free strut (torque failure of its actuator) transmits no force, as if lost.
    if (kind == FaultKind::kTorque && !m.chains[f.chain].joints[f.joint].IsActive()) return 0;
    chains.insert(f.chain);
  }
  return static_cast<int>(chains.size()) == n ? n : 0;
}

double ExpectedMeanR2(int n, int k) {
  // C(n−k, 6)/C(n, 6) = Π_{i<6} (n−k−i)/(n−i).
  double r = 1;
  for (int i = 0; i < 6; ++i) r *= n - k - i <= 0 ? 0.0 : static_cast<double>(n - k - i) / (n - i);
  return r;
}

}  // namespace ocmb
