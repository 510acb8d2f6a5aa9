// The per-cycle maps: SetEvaluator::Evaluate's dimensionless T and J̄ (paper
// eq. 9–10, the reciprocal-wrench route of reciprocal_wrench.hpp), taken to file units and to the command
// map T (S J̄)⁺, on fixed-capacity matrices so that a cycle allocates nothing.
#include "ocmb/control/controller.hpp"

#include <algorithm>

#include "core/file_units.hpp"
#include "core/numerics/small_qr.hpp"
#include "core/numerics/small_svd.hpp"
#include "ocmb/capacity/capacity.hpp"
#include "ocmb/error.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb {

using small::Index;

namespace {

// The first `count` columns of Q for the reflectors of X (X.rows() rows).
void QColumns(const small::Matrix& X, Index count, const small::Vector& tau, small::Matrix& Q) {
  Q.setZero(X.rows(), count);
  Q.topRows(count).setIdentity();
  small::MultiplyQ(X, count, tau, Q);
}

}  // namespace

namespace {

// The task rows as a set: the reference's (the verdict's availability is on them).
std::vector<int> Sorted(std::vector<int> rows) {
  std::sort(rows.begin(), rows.end());
  return rows;
}

std::vector<int> TaskRows(const Mechanism& m, std::vector<int> rows) {
  if (rows.empty()) rows = m.task_required.empty() ? std::vector<int>{0, 1, 2, 3, 4, 5} : m.task_required;
  for (int r : rows) OCMB_DEMAND(r >= 0 && r < 6);
  return rows;
}

// The verdict's reference with the physical criteria (the stroke, the load and
// the rates, as `ocmb analyze` judges them); the file's rates are on its own task
// rows, so they are judged only when the controller's rows are those.
TaskReference CycleReference(SetEvaluator& analyzer, const Mechanism& m, const std::vector<int>& rows) {
  TaskReference ref = analyzer.Reference(Sorted(rows), /*physical=*/true);
  if (ref.capacity.rates && ref.rows != m.task_required) ref.capacity.rates = false;
  return ref;
}

}  // namespace

Controller::Controller(const Mechanism& model, const FaultSet& faults, std::vector<int> task_rows,
                       const Options& options)
    : model_(model),
      spec_(model.hexapod ? std::optional<HexapodSpec>(HexapodSpecOf(model)) : std::nullopt),
      rows_(TaskRows(model, std::move(task_rows))),
      configuration_(model),
      state_(ApplyFaults(model, faults)),
      analyzer_(configuration_, options),
      reference_(CycleReference(analyzer_, model, rows_)) {
  ListActives();
}

void Controller::UpdatePhysical() {
  reference_.within_stroke = WithinStrokes(configuration_);
  if (reference_.capacity.load) {  // gravity's moment moves with the payload
    const CapacityProblem p = MakeCapacityProblem(configuration_);
    reference_.capacity.f = p.f;
    reference_.capacity.f_half_width = p.f_half_width;
  }
}

void Controller::ListActives() {
  prismatic_.clear();
  active_struts_.clear();
  for (size_t c = 0; c < model_.chains.size(); ++c) {
    if (state_.chain_lost[c]) continue;
    int axis = 0;
    for (const Joint& j : model_.chains[c].joints)
      for (const Axis& a : j.axes) {
        if (state_.active[c][axis++]) {
          prismatic_.push_back(a.kind == AxisKind::kPrismatic);
          active_struts_.push_back(static_cast<int>(c));
        }
      }
  }
}

void Controller::SetFaults(const FaultSet& faults) {
  ApplyFaults(model_, faults, state_);
  ListActives();
}

void Controller::SetPose(const Pose& pose) {
  if (!spec_)
    throw InputError("'" + model_.name + "' is not a hexapod: move a general mechanism by editing its "
                     "joints' axes and points (Controller::configuration()), then Refresh()");
  SetHexapodPose(*spec_, pose, configuration_);
  analyzer_.Refresh();
  UpdatePhysical();
}

void Controller::Refresh() {
  analyzer_.Refresh();
  UpdatePhysical();
}

const CycleMaps& Controller::Evaluate() {
  const SetFigures f = analyzer_.Evaluate(state_, reference_, SetEvaluator::Route::kAuto, &dimensionless_);
  maps_.stable = f.stable;
  maps_.dof = f.dof;
  maps_.task_rank = f.task_rank;
  maps_.status = f.status;
  maps_.within_stroke = reference_.within_stroke;
  maps_.load_utilization = f.load_utilization;
  maps_.rate_utilization = f.rate_utilization;

  const Index n_a = dimensionless_.T.rows(), n_bar = dimensionless_.T.cols();
  small::Matrix T_file;
  small::SixRows Jbar(6, n_bar);
  ToFileUnits(dimensionless_.T, dimensionless_.Jbar, prismatic_, configuration_.characteristic_length, T_file, Jbar);
  maps_.T_file = T_file;
  maps_.Jbar_file = Jbar;

  // The command map T (S J̄)⁺, the pseudo-inverse truncated at the decided task rank.
  const Index task = static_cast<Index>(rows_.size());
  small::SixRows SJbar(task, n_bar);
  for (Index k = 0; k < task; ++k) SJbar.row(k) = Jbar.row(rows_[static_cast<size_t>(k)]);
  maps_.SJbar_file = SJbar;
  small::Matrix K = small::Matrix::Zero(n_a, task);
  if (n_bar > 0 && maps_.task_rank == task && task <= n_bar) {
    // Full row rank: (S J̄)ᵀ = Q R, so (S J̄)⁺ = Q R⁻ᵀ.
    small::Matrix Y = SJbar.transpose();
    small::Vector tau;
    small::FactorColumns(Y, task, tau);
    small::Matrix Q;
    QColumns(Y, task, tau, Q);
    small::SixCols R_inverse;
    small::InvertTriangle(Y, task, R_inverse);
    small::Matrix TQ(n_a, task);
    TQ.noalias() = T_file.lazyProduct(Q);
    K.noalias() = TQ.lazyProduct(R_inverse.transpose());
  } else if (n_bar > 0 && maps_.task_rank > 0) {  // rank-deficient: the truncated SVD
    const small::Svd svd(small::Matrix(SJbar), Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Index r = std::min<Index>(maps_.task_rank, svd.singularValues().size());
    small::Matrix pseudo_inverse(n_bar, task);
    pseudo_inverse.noalias() = svd.matrixV().leftCols(r) *
                               svd.singularValues().head(r).cwiseInverse().asDiagonal() *
                               svd.matrixU().leftCols(r).transpose();
    K.noalias() = T_file * pseudo_inverse;
  }
  maps_.command_map = K;

  // Hexapods: M's rows [((p_T − O) × u)ᵀ, uᵀ] of the struts whose actuator is active (eq. 29).
  if (configuration_.hexapod) {
    maps_.M.resize(n_a, 6);
    for (Index i = 0; i < n_a; ++i) {
      const StrutGeometry& s = configuration_.hexapod->struts[static_cast<size_t>(active_struts_[static_cast<size_t>(i)])];
      const Vector3d u = (s.p_BT_B - s.p_BB_B).normalized();
      maps_.M.row(i) << (s.p_BT_B - configuration_.p_BO_B).cross(u).transpose(), u.transpose();
    }
  }
  return maps_;
}

}  // namespace ocmb
