#include "ocmb/analysis/analysis.hpp"

#include "core/file_units.hpp"
#include "core/kinematics/kinematics_internal.hpp"

#include <algorithm>
#include <cmath>

#include "ocmb/capacity/statics.hpp"
#include "ocmb/error.hpp"
#include "ocmb/kinematics/constraint_jacobian.hpp"
#include "ocmb/kinematics/reciprocal_wrench.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb {

Kinematics Solve(const Mechanism& mechanism, const FaultedState& state, const Options& options) {
  if (options.method == Method::kDense) return SolveDense(mechanism, state, options);
  return ReciprocalWrenchSolver(mechanism, options).Solve(state);
}

namespace {

// File units (units.hpp): T_file, J̄_file in a canonical basis, and the τ_η directions.
void AddFileUnitMaps(const Mechanism& m, const Kinematics& k, Analysis& a) {
  ToFileUnits(k.T, k.Jbar, k.active_is_prismatic, m.characteristic_length, a.T_file, a.Jbar_file);
  CanonicalBasis(a.T_file, a.Jbar_file);
  a.T_projector = a.T_file * a.T_file.transpose();
  // τ_η directions: the orthogonal complement of range(T) in physical rates.
  a.actuator_null_directions =
      RightAnnihilator(FullSvd(a.T_file.transpose()), static_cast<int>(a.T_file.cols()));
  FixSigns(a.actuator_null_directions);
}

void AddEllipsoids(const Kinematics& k, Analysis& a) {
  const Svd svd = FullSvd(k.Jbar);
  const int dof = k.dof;
  MatrixXd axes = svd.U.leftCols(dof);
  FixSigns(axes);
  a.velocity.semi_axes = svd.s.head(dof);
  a.velocity.axes = axes;
  a.force.semi_axes = svd.s.head(dof).cwiseInverse();
  a.force.axes = axes;
  a.force.unbounded_axes = svd.U.rightCols(6 - dof);
  FixSigns(a.force.unbounded_axes);
}

// Task semi-axes in file units when the rows and the actuators are each of one kind.
void PhysicalTaskUnits(const Mechanism& m, const Kinematics& k, const std::vector<int>& rows,
                       const VectorXd& semi_axes, VectorXd& physical, std::string& unit) {
  const std::string rate_unit = TaskRateUnit(rows, k.active_is_prismatic, m.length_unit);
  if (rate_unit.empty()) return;
  const bool rotational = rows.empty() || rows[0] < 3, prismatic = k.active_is_prismatic[0];
  const double L = m.characteristic_length;
  physical = semi_axes * (TwistScale(L)[rotational ? 0 : 3] / ActuatorRateScale(prismatic, L));
  unit = rate_unit;
}


void AddHexapodFigures(const Mechanism& m, Analysis& a) {
  const HexapodGeometry& g = *m.hexapod;
  HexapodResult h;
  // Rows of M: the struts whose actuator is still active, in T's row order.
  std::vector<std::string> actuated;
  for (const std::string& name : a.active_names) actuated.push_back(name.substr(0, name.find('-')));
  h.M = InverseJacobian(g, m.p_BO_B, actuated);
  h.residual_M_Jbar_minus_T = SpectralNorm(h.M * a.Jbar_file - a.T_file);
  const VectorXd lengths = StrutLengths(g);
  h.strut_lengths = lengths;
  for (size_t i = 0; i < g.struts.size(); ++i) {
    h.strut_names.push_back(g.struts[i].chain);
    if (!g.struts[i].stroke) continue;
    h.has_stroke = true;
    const double d = lengths[i] - g.struts[i].home_length;
    const auto [lo, hi] = *g.struts[i].stroke;
    if (!WithinStroke(d, *g.struts[i].stroke, g.struts[i].home_length)) {
      h.within_stroke = false;
      h.out_of_stroke.push_back(StrokeViolation{g.struts[i].chain, d, lo, hi});
    }
  }
  a.hexapod = h;
}

// `nominal` and `k` are the analyses without faults and with all of them (at
// `state`): the stuck-only set is one of the two unless the set mixes stuck
// joints with other faults, and then it is solved (a large mechanism's solve is its cost).
CountingEstimate Counting(const Mechanism& m, const FaultSet& faults, const FaultedState& state,
                          const Options& options, const Kinematics& nominal, const Kinematics& k) {
  CountingEstimate c;
  FaultSet stuck_only;
  for (const Fault& f : faults)
    if (f.kind == FaultKind::kStuck) stuck_only.push_back(f);
  if (stuck_only.empty()) c.n = nominal.redundant_constraints;
  else if (stuck_only.size() == faults.size()) c.n = k.redundant_constraints;
  else c.n = Solve(m, ApplyFaults(m, stuck_only), options).redundant_constraints;
  for (size_t ch = 0; ch < m.chains.size(); ++ch) {
    const Chain& chain = m.chains[ch];
    int axis = 0;
    for (const Joint& j : chain.joints) {
      for (const Axis& ax : j.axes) {
        if (ax.active && (state.chain_lost[ch] || !state.active[ch][axis])) ++c.m1;
        ++axis;
      }
    }
    if (state.chain_lost[ch]) {
      const MatrixXd J_i = ChainJacobian(chain, m.p_BO_B, m.characteristic_length);
      const Svd svd = FullSvd(J_i);
      c.m2 += 6 - DecideRank("chain_mobility", "J_i", svd.s, SpectralNorm(J_i), options.rank_tol).rank;
    }
  }
  c.stable = c.n >= c.m1 + c.m2;
  return c;
}

// The reasons of the verdict, one code per criterion checked (the words are the writers').
std::vector<Reason> Reasons(const Analysis& a, const VerdictCriteria& c) {
  std::vector<Reason> r;
  r.push_back(a.stable() ? Reason::kStable : Reason::kUnstable);
  if (a.task.given) r.push_back(a.task.available ? Reason::kTaskAvailable : Reason::kTaskUnavailable);
  else r.push_back(a.task.available ? Reason::kDofKept : Reason::kDofDropped);
  if (c.enough_manipulability)
    r.push_back(*c.enough_manipulability ? Reason::kManipulabilityEnough : Reason::kManipulabilityTooLow);
  if (c.within_stroke && !*c.within_stroke) r.push_back(Reason::kOutOfStroke);
  if (a.capacity && a.capacity->load) {
    if (a.capacity->load_along_unactuated_motion) r.push_back(Reason::kLoadAlongUnactuatedMotion);
    else r.push_back(a.capacity->load_holds ? Reason::kLoadHeld : Reason::kLoadNotHeld);
  }
  if (a.capacity && a.capacity->rates) {
    if (!a.stable()) r.push_back(Reason::kRatesUnstable);
    else if (!a.task.available) r.push_back(Reason::kRatesTaskUnavailable);
    else r.push_back(a.capacity->rates_reached ? Reason::kRatesReached : Reason::kRatesNotReached);
  }
  if (a.counting.stable != a.stable()) r.push_back(Reason::kCountingDisagrees);
  if (a.ill_conditioned) r.push_back(Reason::kIllConditioned);
  return r;
}

// Names of the slots set in `mask` (bits of T's rows), with the limit they sit at.
void AddLimiting(const std::vector<std::string>& names, std::uint64_t at_max, std::uint64_t at_min,
                 std::vector<std::string>& out) {
  for (size_t i = 0; i < names.size() && i < 64; ++i) {
    if (at_max >> i & 1) out.push_back(names[i] + " (max)");
    if (at_min >> i & 1) out.push_back(names[i] + " (min)");
  }
}

// τ = T J̄ᵀ f in file units, per nominal actuator (NaN: free or lost).
VectorXd ForcesPerActuator(const Mechanism& m, const Kinematics& k, const std::vector<std::string>& actuators) {
  const double L = m.characteristic_length;
  const VectorXd f = -TwistScale(L).cwiseProduct(LoadWrench(m));  // what the mechanism applies, dimensionless
  const VectorXd tau = ActuatorForces(k, f).tau;
  VectorXd out = VectorXd::Constant(static_cast<Eigen::Index>(actuators.size()), std::nan(""));
  for (size_t i = 0; i < k.active_ids.size(); ++i) {
    const std::string& name = k.joint_names[k.active_ids[i]];
    const auto it = std::find(actuators.begin(), actuators.end(), name);
    OCMB_DEMAND(it != actuators.end());
    out[it - actuators.begin()] = tau[static_cast<Eigen::Index>(i)] / ActuatorRateScale(k.active_is_prismatic[i], L);
  }
  return out;
}

// The report's capacity figures: `now` of the fault set, `before` of the nominal mechanism.
CapacityResult Capacity(const Mechanism& m, const Kinematics& nominal, const Kinematics& k,
                        const CapacityFigures& now, const CapacityFigures& before, const TaskReference& ref) {
  CapacityResult c;
  c.load = ref.capacity.load;
  c.rates = ref.capacity.rates;
  for (int id : nominal.active_ids) c.actuators.push_back(nominal.joint_names[id]);
  std::vector<std::string> active;
  for (int id : k.active_ids) active.push_back(k.joint_names[id]);
  if (c.load) {
    c.actuator_forces = ForcesPerActuator(m, k, c.actuators);
    c.nominal_actuator_forces = ForcesPerActuator(m, nominal, c.actuators);
    c.load_utilization = now.load_utilization;
    c.nominal_load_utilization = before.load_utilization;
    c.load_holds = WithinLimits(now.load_utilization);
    c.load_along_unactuated_motion = now.load_along_unactuated_motion;
    c.worst_load_vertex = LoadWrench(m) + now.worst_load_sign.cwiseProduct(m.load->disturbance);
    AddLimiting(active, now.at_max, now.at_min, c.limiting);
  }
  if (c.rates) {
    c.rate_utilization = now.rate_utilization;
    c.nominal_rate_utilization = before.rate_utilization;
    c.rates_reached = WithinLimits(now.rate_utilization);
    c.worst_rate_vertex = now.worst_rate_sign.cwiseProduct(m.task_rates);
    AddLimiting(active, now.rate_at_max, now.rate_at_min, c.rate_limiting);
  }
  return c;
}

}  // namespace

ScrewAxis ScrewOf(const VectorXd& twist, double L, const Vector3d& p_BO_B) {
  ScrewAxis s;
  const Vector3d w = twist.head<3>(), v = L * twist.tail<3>();  // file units: rad and length per unit motion
  if (w.norm() <= kResolvable * twist.norm()) {  // a turn input rounding cannot tell from a slide
    s.translation = true;
    s.direction = v.normalized();
    return s;
  }
  const double w2 = w.squaredNorm();
  s.direction = w / std::sqrt(w2);
  s.pitch = w.dot(v) / w2;
  s.point = p_BO_B + w.cross(v) / w2;  // the point of the axis nearest O
  return s;
}

namespace {

// An orthonormal basis of range(Q) that depends on the subspace only, not on Q
// (a lost subspace often has equal singular values, whose vectors rounding
// picks): Gram–Schmidt on the projector's columns in the order rx ry rz x y z,
// skipping a column with less than 0.4 left (some column always has more:
// the squared residuals sum to the dimension still to find, ≥ 1).
MatrixXd SubspaceBasisByCoordinates(const MatrixXd& Q) {
  const MatrixXd P = Q * Q.transpose();
  MatrixXd out(Q.rows(), Q.cols());
  Eigen::Index found = 0;
  for (Eigen::Index i = 0; i < P.cols() && found < Q.cols(); ++i) {
    VectorXd v = P.col(i);
    for (int pass = 0; pass < 2; ++pass) v -= out.leftCols(found) * (out.leftCols(found).transpose() * v);
    if (v.norm() < 0.4) continue;
    out.col(found++) = v.normalized();
  }
  OCMB_DEMAND(found == Q.cols());
  return out;
}

// range(J̄₀) ∩ range(J̄)^⊥: what the nominal mechanism could do and the faulted one cannot.
MatrixXd LostMotion(const Kinematics& nominal, const Kinematics& k) {
  const MatrixXd U0 = FullSvd(nominal.Jbar).U.leftCols(nominal.dof), U = FullSvd(k.Jbar).U.leftCols(k.dof);
  const MatrixXd rest = U0 - U * (U.transpose() * U0);
  const Svd svd = FullSvd(rest);
  int lost = 0;
  while (lost < svd.s.size() && svd.s[lost] > 1e-6) ++lost;
  MatrixXd out = SubspaceBasisByCoordinates(svd.U.leftCols(lost));
  FixSigns(out);  // the sign convention of every direction in a report
  return out;
}

}  // namespace

Analysis Analyze(const Mechanism& mechanism, const FaultSet& faults, const Options& options) {
  RequireValid(options);
  const Mechanism& m = mechanism;
  Analysis a;
  a.mechanism = m.name;
  a.length_unit = m.length_unit;
  a.force_unit = m.force_unit;
  for (const Fault& f : faults) a.faults.push_back(FaultName(m, f));
  a.characteristic_length = m.characteristic_length;
  a.payload_origin = m.p_BO_B;
  a.rank_tol = options.rank_tol;

  a.method = ToString(options.method);
  // Each fault state once: the nominal and the faulted one.
  const FaultedState nominal_state = ApplyFaults(m, {});
  const FaultedState state = faults.empty() ? nominal_state : ApplyFaults(m, faults);
  const Kinematics nominal = Solve(m, nominal_state, options);
  a.dimensionless = faults.empty() ? nominal : Solve(m, state, options);
  const Kinematics& k = a.dimensionless;
  a.nominal_dof = nominal.dof;
  for (int id : k.active_ids) a.active_names.push_back(k.joint_names[id]);
  AddFileUnitMaps(m, k, a);
  AddEllipsoids(k, a);
  a.manipulability = RatiosOverNominal(k.stable ? VelocityVolume(k.Jbar, k.dof) : 0, k.stable, k.dof,
                                       nominal.stable ? VelocityVolume(nominal.Jbar, nominal.dof) : 0, nominal.dof);
  a.lost_motion = LostMotion(nominal, k);

  const TaskReference ref = MakeTaskReference(m, nominal, options.rank_tol);
  const TaskFigures figures = EvaluateTask(k, ref, options.rank_tol);
  const TaskFigures nominal_figures = EvaluateTask(nominal, ref, options.rank_tol);
  TaskResult& t = a.task;
  t.given = ref.given;
  t.required = ref.rows;
  t.rank = figures.rank;
  t.semi_axes = figures.semi_axes;
  t.axes = figures.axes;
  t.available = figures.available;
  t.manipulability = figures.manipulability;
  t.manipulability_ratio = figures.manipulability_ratio;
  t.min_manipulability_ratio = ref.min_ratio;
  t.nominal_semi_axes = nominal_figures.semi_axes;
  PhysicalTaskUnits(m, k, t.required, t.semi_axes, t.semi_axes_physical, t.physical_unit);
  PhysicalTaskUnits(m, nominal, t.required, t.nominal_semi_axes, t.nominal_semi_axes_physical, t.physical_unit);

  if (m.hexapod) AddHexapodFigures(m, a);

  a.rank_margins = {k.rank_J_Cp, k.rank_unactuated, k.rank_constrained, k.rank_Jbar, t.rank,
                    k.rank_J_C};
  // Resolvability (the last decision) is reported but does not decide the verdict.
  a.ill_conditioned = VerdictIllConditioned(k, figures);
  a.counting = Counting(m, faults, state, options, nominal, k);
  std::optional<CapacityFigures> capacity;
  if (ref.capacity.load || ref.capacity.rates) {
    capacity = EvaluateCapacity(m, state, k, figures, ref);
    const CapacityFigures before = EvaluateCapacity(m, nominal_state, nominal, nominal_figures, ref);
    a.capacity = Capacity(m, nominal, k, *capacity, before, ref);
  }
  const VerdictCriteria criteria = Criteria(k, figures, ref, capacity ? &*capacity : nullptr);
  a.verdict.status = DecideVerdict(criteria);
  a.verdict.reasons = Reasons(a, criteria);
  return a;
}

}  // namespace ocmb
