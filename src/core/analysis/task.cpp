// The task reference and the verdict's criteria (include/ocmb/analysis/task.hpp).
#include "ocmb/analysis/task.hpp"

#include "ocmb/error.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb {

namespace {

// The product of the first `count` semi-axes: the task manipulability.
double Manipulability(const VectorXd& semi_axes, int count) {
  double product = 1;
  for (int i = 0; i < count && i < semi_axes.size(); ++i) product *= semi_axes[i];
  return product;
}

}  // namespace

TaskReference MakeTaskReference(const Mechanism& m,
                                const std::function<NominalTaskFigures(const TaskReference&)>& evaluate,
                                const std::vector<int>& rows, bool physical) {
  TaskReference ref;
  ref.given = !rows.empty() || !m.task_required.empty();
  ref.rows = !rows.empty() ? rows : !m.task_required.empty() ? m.task_required : std::vector<int>{0, 1, 2, 3, 4, 5};
  ref.min_ratio = m.min_manipulability_ratio;
  if (physical) {
    ref.capacity = MakeCapacityProblem(m);
    ref.within_stroke = WithinStrokes(m);
  }
  // Provisional: every row counts and the ratio is the manipulability itself.
  ref.nominal_rank = static_cast<int>(ref.rows.size());
  ref.nominal_manipulability = 1;
  NominalTaskFigures nominal = evaluate(ref);
  if (nominal.task_rank != ref.nominal_rank) {  // the product of the kept semi-axes only
    ref.nominal_rank = nominal.task_rank;
    nominal = evaluate(ref);
  }
  ref.nominal_dof = nominal.dof;
  ref.nominal_manipulability = nominal.manipulability;
  return ref;
}

TaskReference MakeTaskReference(const Mechanism& m, const Kinematics& nominal, double rank_tol) {
  return MakeTaskReference(m, [&](const TaskReference& ref) {
    const TaskFigures t = EvaluateTask(nominal, ref, rank_tol);
    return NominalTaskFigures{nominal.dof, t.rank.rank, t.manipulability};
  });
}

std::string TaskRateUnit(const std::vector<int>& rows, const std::vector<bool>& active_is_prismatic,
                         const std::string& length_unit) {
  bool rotational = true, translational = true;
  for (int r : rows) (r < 3 ? translational : rotational) = false;
  bool prismatic = true, revolute = true;
  for (bool p : active_is_prismatic) (p ? revolute : prismatic) = false;
  if (!(rotational || translational) || !(prismatic || revolute) || active_is_prismatic.empty()) return "";
  return std::string(rotational ? "rad" : length_unit) + "/" + (prismatic ? length_unit : std::string("rad"));
}

TaskFigures EvaluateTask(const Kinematics& k, const TaskReference& ref, double rank_tol) {
  TaskFigures t;
  MatrixXd SJbar(ref.rows.size(), k.Jbar.cols());
  for (size_t r = 0; r < ref.rows.size(); ++r) SJbar.row(r) = k.Jbar.row(ref.rows[r]);
  const Svd svd = FullSvd(SJbar);
  t.rank = DecideRank("task", "S*Jbar", svd.s, k.scale_J, rank_tol);
  // Semi-axes past the decided rank are zero: rounding noise is not manipulability.
  t.semi_axes = VectorXd::Zero(ref.rows.size());
  t.semi_axes.head(t.rank.rank) = svd.s.head(t.rank.rank);
  t.axes = svd.U;
  FixSigns(t.axes);
  t.available = TaskAvailable(ref, t.rank.rank, k.dof);
  t.manipulability = k.stable ? Manipulability(t.semi_axes, ref.nominal_rank) : 0;  // ManipulabilityRatio's rule
  t.manipulability_ratio = ManipulabilityRatio(k.stable, t.manipulability, ref);
  return t;
}

double ManipulabilityRatio(bool stable, double manipulability, const TaskReference& ref) {
  return stable && ref.nominal_manipulability > 0 ? manipulability / ref.nominal_manipulability : 0;
}

bool TaskAvailable(const TaskReference& ref, int task_rank, int dof) {
  return ref.given ? task_rank == static_cast<int>(ref.rows.size()) : dof == ref.nominal_dof;
}

VerdictCriteria Criteria(const TaskReference& ref, bool stable, bool task_available, double manipulability_ratio,
                         const CapacityFigures* capacity, bool ill_conditioned) {
  VerdictCriteria c;
  c.stable = stable;
  c.task_available = task_available;
  if (ref.min_ratio > 0) c.enough_manipulability = manipulability_ratio >= ref.min_ratio;
  if (capacity && ref.capacity.load) c.load_holds = WithinLimits(capacity->load_utilization);
  if (capacity && ref.capacity.rates) c.rates_reached = WithinLimits(capacity->rate_utilization);
  c.within_stroke = ref.within_stroke;
  c.ill_conditioned = ill_conditioned;
  return c;
}

VerdictCriteria Criteria(const Kinematics& k, const TaskFigures& task, const TaskReference& ref,
                         const CapacityFigures* capacity) {
  return Criteria(ref, k.stable, task.available, task.manipulability_ratio, capacity, VerdictIllConditioned(k, task));
}

CapacityFigures EvaluateCapacity(const Mechanism& m, const FaultedState& state, const Kinematics& k,
                                 const TaskFigures& task, const TaskReference& ref) {
  std::vector<ActuatorSlot> slots;
  ActuatorSlots(m, state, slots);
  OCMB_DEMAND(slots.size() == k.active_ids.size());
  return EvaluateCapacity(k.T, k.Jbar, k.unactuated_task_motion, slots.data(), ref.capacity, ref.rows,
                          task.available && ref.given);
}

bool VerdictIllConditioned(const Kinematics& k, const TaskFigures& task) {
  return k.rank_J_Cp.ill_conditioned || k.rank_unactuated.ill_conditioned ||
         k.rank_constrained.ill_conditioned || k.rank_Jbar.ill_conditioned || task.rank.ill_conditioned;
}

}  // namespace ocmb
