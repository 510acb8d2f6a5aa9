#include "ocmb/kinematics/kinematics.hpp"

#include "core/kinematics/kinematics_internal.hpp"

#include "common/number_text.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

std::string ToString(Method method) { return method == Method::kFast ? "fast" : "dense"; }

bool StringToMethod(const std::string& text, Method* method) {
  if (text != "fast" && text != "dense") return false;
  *method = text == "fast" ? Method::kFast : Method::kDense;
  return true;
}


bool Options::IsValid(std::string* error) const {
  if (!(rank_tol >= kMinRankTol && rank_tol <= kMaxRankTol)) {
    *error = "rank_tol " + Significant(rank_tol, 6) + " is outside [" + PowerOfTen(kMinRankTol) + ", " +
             PowerOfTen(kMaxRankTol) + "]; the default is " + PowerOfTen(kDefaultRankTol);
    return false;
  }
  return true;
}

MatrixXd ChainJacobian(const Chain& chain, const Vector3d& p_BO_B, double L) {
  MatrixXd J_i(6, chain.AxisCount());
  ChainJacobian(chain, p_BO_B, L, J_i);
  return J_i;
}

void ChainJacobian(const Chain& chain, const Vector3d& p_BO_B, double L, MatrixXd& J_i) {
  OCMB_DEMAND(J_i.rows() == 6 && J_i.cols() == chain.AxisCount());
  int c = 0;
  for (const Joint& joint : chain.joints) {
    for (const Axis& a : joint.axes) {
      if (a.kind == AxisKind::kRevolute) {
        J_i.col(c).head<3>() = a.u_B;
        J_i.col(c).tail<3>() = a.u_B.cross(p_BO_B - a.p_BQ_B) / L;
      } else {
        J_i.col(c).head<3>().setZero();
        J_i.col(c).tail<3>() = a.u_B;
      }
      ++c;
    }
  }
}

void CanonicalBasis(MatrixXd& T, MatrixXd& Jbar) {
  if (Jbar.cols() == 0) return;
  const Svd svd = FullSvd(Jbar);
  T = T * svd.V;
  Jbar = Jbar * svd.V;
  for (Eigen::Index j = 0; j < T.cols(); ++j) {
    if (NeedsSignFlip(T.col(j))) {
      T.col(j) *= -1;
      Jbar.col(j) *= -1;
    }
  }
}

std::vector<int> ListAxes(const Mechanism& m, const FaultedState& state, Kinematics& k) {
  std::vector<int> stuck_ids;
  int n = 0;
  for (size_t c = 0; c < m.chains.size(); ++c) {
    if (state.chain_lost[c]) continue;
    const Chain& chain = m.chains[c];
    int axis = 0;
    for (const Joint& joint : chain.joints) {
      for (size_t a = 0; a < joint.axes.size(); ++a, ++axis, ++n) {
        k.joint_names.push_back(chain.name + "-" + joint.AxisName(static_cast<int>(a)));
        if (state.active[c][axis]) {
          k.active_ids.push_back(n);
          k.active_is_prismatic.push_back(joint.axes[a].kind == AxisKind::kPrismatic);
        } else {
          k.passive_ids.push_back(n);
        }
        if (state.stuck[c][axis]) stuck_ids.push_back(n);
      }
    }
  }
  return stuck_ids;
}

MatrixXd DenseColumns(const SparseMatrixXd& A, const std::vector<int>& ids) {
  MatrixXd out = MatrixXd::Zero(A.rows(), static_cast<Eigen::Index>(ids.size()));
  for (size_t j = 0; j < ids.size(); ++j)
    for (SparseMatrixXd::InnerIterator it(A, ids[j]); it; ++it) out(it.row(), static_cast<Eigen::Index>(j)) = it.value();
  return out;
}

}  // namespace ocmb
