// SetEvaluator: one fault set's figures and verdict from the reciprocal-wrench
// route's rank decisions (include/ocmb/analysis/set_evaluator.hpp).
#include "ocmb/analysis/set_evaluator.hpp"

#include <algorithm>
#include <optional>

#include "ocmb/error.hpp"
#include "ocmb/kinematics/manipulability.hpp"

namespace ocmb {

SetEvaluator::SetEvaluator(const Mechanism& mechanism, const Options& options) : solver_(mechanism, options) {
  if (!mechanism.load && mechanism.task_rates.size() == 0) return;  // no capacity to check
  // Every axis's limits on the dimensionless problem, gathered per fault set in Judge.
  FaultedState all_active = ApplyFaults(mechanism, {});
  for (std::vector<bool>& chain : all_active.active) std::fill(chain.begin(), chain.end(), true);
  std::vector<ActuatorSlot> slots;
  ActuatorSlots(mechanism, all_active, slots);
  chain_slots_.resize(mechanism.chains.size());
  for (size_t c = 0, next = 0; c < mechanism.chains.size(); ++c)
    for (int a = 0; a < mechanism.chains[c].AxisCount(); ++a) chain_slots_[c].push_back(slots[next++]);
  slots_.reserve(slots.size());
}

SetFigures SetEvaluator::Evaluate(const FaultedState& state, const TaskReference& reference, Route route,
                                  SetMaps* maps) {
  using Keep = ReciprocalWrenchSolver::Keep;
  const Keep keep = maps                                                   ? Keep::kStackMaps
                    : reference.capacity.load || reference.capacity.rates ? Keep::kT
                                                                           : Keep::kRanks;
  ReciprocalWrenchSolver::Decision decision;
  if (solver_.Decide(state, reference.rows, reference.nominal_rank, route, keep, decision))
    return Judge(decision, reference, maps);
  // Large mechanisms beyond both certified routes: the general path (same decisions, heap allocated).
  const Kinematics k = solver_.Solve(state);
  const SetFigures f = FiguresOf(solver_.mechanism(), state, k, reference, solver_.options().rank_tol);
  if (maps) {
    OCMB_DEMAND(k.T.rows() <= 48 && k.T.cols() <= 48);
    maps->T = k.T;
    maps->Jbar = k.Jbar;
    maps->unactuated = k.unactuated_task_motion;
  }
  return f;
}

// The task, the capacity when the reference asks for it, and the verdict, from
// the route's decisions and the dimensionless T, J̄ and unactuated motion it kept.
SetFigures SetEvaluator::Judge(const ReciprocalWrenchSolver::Decision& d, const TaskReference& reference,
                               SetMaps* maps) {
  SetFigures f;
  f.stable = d.stable;
  f.dof = d.dof;
  f.redundant_constraints = d.redundant_constraints;
  f.task_rank = d.task_rank;
  f.ill_conditioned = d.ill_conditioned;
  f.velocity_volume = d.velocity_volume;
  f.manipulability_ratio = ManipulabilityRatio(f.stable, d.task_manipulability, reference);
  const bool available = TaskAvailable(reference, f.task_rank, f.dof);
  std::optional<CapacityFigures> capacity;
  if (reference.capacity.load || reference.capacity.rates) {
    slots_.clear();
    for (const ReciprocalWrenchSolver::ActiveAxis& a : solver_.active_axes()) {
      slots_.push_back(chain_slots_[static_cast<size_t>(a.chain)][static_cast<size_t>(a.axis)]);
      slots_.back().stuck = a.stuck;
    }
    capacity = EvaluateCapacity(solver_.T(), solver_.Jbar(), solver_.unactuated(), slots_.data(), reference.capacity,
                                reference.rows, available && reference.given);
    f.load_utilization = capacity->load_utilization;
    f.rate_utilization = capacity->rate_utilization;
  }
  const VerdictCriteria c = Criteria(reference, f.stable, available, f.manipulability_ratio,
                                     capacity ? &*capacity : nullptr, f.ill_conditioned);
  f.status = DecideVerdict(c);
  if (maps) {
    maps->T = solver_.T();
    maps->Jbar = solver_.Jbar();
    maps->unactuated = solver_.unactuated();
  }
  return f;
}

TaskReference SetEvaluator::Reference(const std::vector<int>& rows, bool physical) {
  const FaultedState nominal = ApplyFaults(mechanism(), {});
  return MakeTaskReference(
      mechanism(),
      [&](const TaskReference& provisional) {
        TaskReference ref = provisional;
        ref.capacity = {};  // the nominal figures need no capacity
        ref.within_stroke.reset();
        const SetFigures f = Evaluate(nominal, ref);
        return NominalTaskFigures{f.dof, f.task_rank, f.manipulability_ratio};  // over a nominal manipulability of 1
      },
      rows, physical);
}

SetFigures FiguresOf(const Mechanism& m, const FaultedState& state, const Kinematics& k,
                     const TaskReference& reference, double rank_tol) {
  const TaskFigures t = EvaluateTask(k, reference, rank_tol);
  SetFigures f;
  f.stable = k.stable;
  f.dof = k.dof;
  f.redundant_constraints = k.redundant_constraints;
  f.task_rank = t.rank.rank;
  f.manipulability_ratio = t.manipulability_ratio;
  f.velocity_volume = VelocityVolume(k.Jbar, k.dof);
  std::optional<CapacityFigures> capacity;
  if (reference.capacity.load || reference.capacity.rates) {
    capacity = EvaluateCapacity(m, state, k, t, reference);
    f.load_utilization = capacity->load_utilization;
    f.rate_utilization = capacity->rate_utilization;
  }
  f.status = DecideVerdict(Criteria(k, t, reference, capacity ? &*capacity : nullptr));
  f.ill_conditioned = VerdictIllConditioned(k, t);
  return f;
}

}  // namespace ocmb
